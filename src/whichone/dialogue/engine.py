"""The session engine: ask, interpret, narrow, re-plan, until one candidate is left; then act.

Pure: `Engine.start` and `Engine.answer` take and return `SessionState` values and do no
I/O (the service stores them, the chat prints them). While the answers follow the plan the
engine follows it, so a person answering with the option labels gets exactly the planned
questions; when an answer settles more or less than was asked, or takes a turn the plan
did not foresee, it re-plans from the candidates left. It never delivers while two
candidates remain: an answer that would leave none is refused and explained, and after
repeated dead ends the robot offers to start over, once (only with the person's yes). A question is
never asked again once answered in a way asking cannot change (`recovery.spent`); when
none is left, the robot ends saying it cannot find what is meant. A candidate nothing the
person said picked (brought back alone, or left by elimination after "none of those") is
asked about before it is delivered, and an object they said no to when pointed at stays out.
"""

from __future__ import annotations

import hashlib
import json
import threading
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass

from whichone import phrasing
from whichone.dialogue import recovery
from whichone.dialogue.interpret import Interpretation, Interpreter, read_rules
from whichone.dialogue.mentions import Vocabulary
from whichone.dialogue.planning import FilteredSpace, PlanCache, node_for
from whichone.dialogue.resolve import Constraint, Resolution
from whichone.dialogue.state import (
    ActionRecord,
    ConstraintRecord,
    Mode,
    OptionRecord,
    SessionState,
    TurnRecord,
)
from whichone.errors import RequestError, SessionError
from whichone.features.question import Question
from whichone.features.values import FeatureContext
from whichone.planners.base import DEFAULT_MAX_CANDIDATES, check_candidate_count
from whichone.planners.tree import leaf_actions
from whichone.scene import Scene, SceneObject
from whichone.scene_io import scene_from_data, scene_to_data


class Rephraser:
    """Rewrites a templated question; the base class keeps it as it is."""

    def rephrase(self, text: str, question: Question) -> str:
        return text


@dataclass(frozen=True)
class EngineConfig:
    """How sessions are planned and when the robot offers to start over."""

    max_options: int = 3
    planner: str = "optimal"
    time_budget: float = 2.0
    failures_before_restart_offer: int = 2
    pointing_in_doubt: int = 5
    """After 'none of those' (about the candidates or the layout), at most this many no's to
    objects pointed at one by one: then the robot says it cannot find the thing rather than
    go round the table."""
    max_candidates: int = DEFAULT_MAX_CANDIDATES


@dataclass(frozen=True)
class Loaded:
    """A session's scene, ready to use: parsed once per process and cached by content."""

    scene: Scene
    key: str
    context: FeatureContext
    vocabulary: Vocabulary


def scene_key(data: object) -> str:
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()[:32]


class Engine:
    """Starts and advances sessions; safe to share between threads."""

    def __init__(
        self, interpreter: Interpreter | None = None, config: EngineConfig | None = None,
        rephraser: Rephraser | None = None, plans: PlanCache | None = None,
    ) -> None:
        self.interpreter = interpreter or Interpreter()
        self.config = config or EngineConfig()
        self.rephraser = rephraser or Rephraser()
        self.plans = plans or PlanCache()
        self._scenes: OrderedDict[str, Loaded] = OrderedDict()
        self._lock = threading.Lock()

    # -- loading -----------------------------------------------------------------------------

    def load(self, state: SessionState) -> Loaded:
        key = scene_key(state.scene)
        with self._lock:
            found = self._scenes.get(key)
            if found is not None:
                self._scenes.move_to_end(key)
                return found
        data = state.scene
        if not data.get("requests"):  # a scene read from text has none; the loader wants one
            data = {**data, "requests": [{"text": state.request, "targets": []}]}
        scene = scene_from_data(data, source="session scene")
        return self._remember(scene, key)

    def _remember(self, scene: Scene, key: str) -> Loaded:
        context = FeatureContext(scene)
        loaded = Loaded(scene, key, context, Vocabulary(scene, context))
        with self._lock:
            self._scenes[key] = loaded
            while len(self._scenes) > 64:
                self._scenes.popitem(last=False)
        return loaded

    # -- starting ----------------------------------------------------------------------------

    def start(
        self, scene: Scene, request: str, candidates: Sequence[str], *, mode: Mode = "objects",
        grounding: str = "", unread: Sequence[str] = (), max_options: int | None = None,
        excluded: Sequence[str] = (), held_back: Sequence[str] = (), unsure: Sequence[str] = (),
    ) -> SessionState:
        """A new session for `request`, whose candidates the caller (or grounding) gave.

        `held_back` are the objects grounding left out: when the person says none of the
        options is what they mean, they come back as the candidates and the robot re-plans.
        `unsure` are candidates grounding kept without judging them: a lone one is asked
        about ("Is it this one?") before it is delivered.
        """
        unknown = [c for c in candidates if c not in scene.by_id]
        if unknown:
            raise RequestError(f"candidates: not in the scene: {', '.join(unknown)}")
        if len(set(candidates)) != len(candidates):
            raise RequestError("candidates: contain duplicates")
        check_candidate_count(len(candidates), self.config.max_candidates)
        options = self.config.max_options if max_options is None else max_options
        if options < 2:
            raise RequestError(f"max_options: a question needs at least 2 options, got {options}")
        data = scene_to_data(scene)
        loaded = self._remember(scene, scene_key(data))
        ids = list(candidates)
        back = [o.id for o in scene.objects if o.id in set(held_back) and o.id not in set(ids)]
        state = SessionState(mode=mode, scene=data, request=request, initial=ids, grounding=grounding,
                             unread=list(unread), max_options=options, planner=self.config.planner,
                             remaining=ids, basis=ids, held_back=back, avoided=sorted(set(excluded)),
                             unsure=[i for i in ids if i in set(unsure)])
        if len(ids) == 1 and state.unsure and back:  # not judged: ask before delivering it
            state.confirm = ids[0]
            state.initial = [o.id for o in scene.objects if o.id in {*ids, *back}]
            state.remaining, state.basis = list(state.initial), list(state.initial)
            state.held_back = []
        if not ids:
            state.status = "nothing_fits"
            state.message = phrasing.nothing_fits(request, grounding)
        elif len(state.remaining) == 1:
            self._finish(state, loaded, ids[0], "")
        else:
            if excluded:  # features the reader assumed: not worth asking (one space for all)
                self._exclude(state, loaded, *excluded)
            state.basis = list(state.remaining)
            state.message = self._ask(state, loaded, "")
        return state

    # -- the pending question ----------------------------------------------------------------

    def question(self, state: SessionState) -> Question | None:
        """The question the session waits on (None when it is not asking)."""
        if state.status != "asking":
            return None
        return self._question(state, self.load(state))

    def _question(self, state: SessionState, loaded: Loaded) -> Question | None:
        """The next question: the plan's, unless it was already answered in a way that asking
        again cannot change; then one about another feature. None when none is left."""
        spent = recovery.spent(state.turns)
        confirm = recovery.confirmation(state, loaded.scene, loaded.context)
        if confirm is not None and not recovery.is_spent(confirm, spent) \
                and confirm.feature not in state.excluded:
            return confirm
        question = self._planned(state, loaded, state.basis, state.excluded)
        excluded = list(state.excluded)
        while question is not None and recovery.is_spent(question, spent):
            if question.feature in excluded:  # the planner has nothing else (pointing stays)
                return None
            excluded.append(question.feature)
            try:
                question = self._planned(state, loaded, state.remaining, excluded)
            except RequestError:  # no question of the features left separates them
                return None
        return question

    def _planned(self, state: SessionState, loaded: Loaded, basis: Sequence[str],
                 excluded: Sequence[str]) -> Question | None:
        plan = self.plans.plan(loaded.scene, loaded.key, basis, excluded, state.max_options,
                               state.planner, self.config.time_budget, self.config.max_candidates)
        node = node_for(plan, state.remaining)
        if (node is None or node.question is None) and list(basis) != state.remaining:
            state.basis = list(state.remaining)  # the basis no longer holds what is left
            return self._planned(state, loaded, state.remaining, excluded)
        return None if node is None else node.question

    def _ask(self, state: SessionState, loaded: Loaded, reply: str) -> str:
        question = self._question(state, loaded)
        if question is None:  # every question is spent: an honest end, not a loop
            state.status = "nothing_fits"
            return f"{reply} {phrasing.cannot_find(len(state.remaining))}".strip()
        text = phrasing.question_text(question, loaded.scene, state.remaining, loaded.context)
        text = self.rephraser.rephrase(text, question)
        return f"{reply} {text}".strip()

    # -- answering ---------------------------------------------------------------------------

    def answer(self, state: SessionState, text: str) -> SessionState:
        """The session after the person said `text` (a new value; `state` is not changed)."""
        if state.status in ("done", "nothing_fits"):
            raise SessionError(f"the session is over ({state.status}); it takes no more answers")
        state = state.model_copy(deep=True)
        loaded = self.load(state)
        asked = self._question(state, loaded) if state.status == "asking" else None
        in_play = self._objects(loaded, state.remaining)
        noun = phrasing.noun_for(loaded.scene, state.remaining)
        reading = self.interpreter.interpret(text, asked, in_play, loaded.vocabulary, noun)
        turn = TurnRecord(
            number=len(state.turns) + 1,
            question=state.message if state.status == "asking" else None,
            feature=asked.feature if asked else None,
            options=[OptionRecord(label=o.label, members=sorted(o.members)) for o in asked.options]
            if asked else [],
            answer=text, kind="unclear", tier=reading.tier, confidence=reading.confidence,
            unread=list(reading.unread), note=reading.note or "; ".join(reading.tried),
            candidates_left=list(state.remaining),
        )
        if state.status == "confirm_restart":
            if reading.kind == "restart" or (reading.affirm is True and not reading.mentions_anything):
                self._restart(state, loaded, turn)
            elif reading.affirm is False and not reading.mentions_anything:
                state.status, state.failures = "asking", 0
                turn.kind = "declined_restart"
                state.message = self._ask(state, loaded, "All right, let's go on.")
            else:
                state.status = "asking"
                return self._after_reading(state, loaded, turn, reading, self._question(state, loaded), text)
            turn.reply = state.message
            state.turns.append(turn)
            return state
        return self._after_reading(state, loaded, turn, reading, asked, text)

    def _after_reading(
        self, state: SessionState, loaded: Loaded, turn: TurnRecord, reading: Interpretation,
        asked: Question | None, text: str,
    ) -> SessionState:
        kind = reading.kind
        reply = ""
        if recovery.confirms_alone(state, asked) and asked is not None:
            if _declines(reading) and not (  # "it's a pear": the set-aside pear, as at any question
                    reading.resolution.failed is not None and reading.affirm is not False
                    and recovery.names_set_aside(state, loaded.scene, loaded.vocabulary, text)):  # fmt: skip
                return self._declined_alone(state, loaded, turn)
            if reading.affirm is True:
                return self._accepted_alone(state, loaded, turn, asked, text)
        if kind == "restart":
            self._restart(state, loaded, turn)
            turn.reply = state.message
            state.turns.append(turn)
            return state
        if kind == "any" and not reading.mentions_anything:
            reply = self._narrow(state, loaded, turn, reading, asked, text)
        elif kind == "none_of_these" or recovery.means_other(state, reading, text):
            turn.kind = "none_of_these"
            state.confirm = None
            if asked is not None and recovery.doubts_layout(state, asked):
                features = recovery.stop_asking_layout(state, loaded.scene, asked)
                self._undo_layout_answers(state, loaded, frozenset(features))
                self._exclude(state, loaded, *features)
                turn.note = recovery.DOUBTED
                reply = _DOUBTED_LAYOUT
            elif brought := len(recovery.bring_back(state, loaded.scene)):
                turn.kind = "brought_back"
                turn.note = f"brought back {', '.join(state.remaining)}"
                reply = _BROUGHT_BACK.format(n=brought, them="it" if brought == 1 else f"these {brought}")
            else:
                state.failures += 1
                reply = phrasing.none_of_these([o.label for o in asked.options] if asked else [])
        elif kind == "unclear":
            reply = phrasing.unclear(text, reading.unread)
            if reading.note:
                reply = f"{reply} ({reading.note})"
        elif kind == "dont_know":
            turn.kind = "dont_know"
            if asked is not None:
                self._exclude(state, loaded, asked.feature)
            reply = phrasing.dont_know()
        else:
            reply = self._narrow(state, loaded, turn, reading, asked, text)
        turn.candidates_left = list(state.remaining)
        state.turns.append(turn)  # before the next question: this answer may have spent one
        if state.status == "asking" and self._pointed_enough(state, turn):
            state.status = "nothing_fits"
            state.message = f"{reply} {phrasing.cannot_find(len(state.remaining))}".strip()
        elif state.status == "asking" and len(state.remaining) == 1 and self._confirm_first(state, turn, asked):
            state.message = self._ask(state, loaded, reply)
        elif state.status == "asking" and len(state.remaining) == 1:
            self._finish(state, loaded, state.remaining[0], reply)
        elif state.status == "asking":
            if state.failures >= self.config.failures_before_restart_offer and state.restarts:
                state.status = "nothing_fits"  # started over once already: the same dead ends again
                state.message = f"{reply} {phrasing.cannot_find(len(state.remaining))}".strip()
            elif state.failures >= self.config.failures_before_restart_offer:
                state.status = "confirm_restart"
                state.message = f"{reply} {phrasing.offer_restart()}".strip()
            else:
                state.message = self._ask(state, loaded, reply)
        turn.reply = state.message
        return state

    def _pointed_enough(self, state: SessionState, turn: TurnRecord) -> bool:
        """Whether this no to an object pointed at is one too many, after 'none of those'."""
        if recovery.pointed_rejection(turn) is None:
            return False
        return recovery.pointed_in_doubt(state) >= self.config.pointing_in_doubt

    @staticmethod
    def _confirm_first(state: SessionState, turn: TurnRecord, asked: Question | None) -> bool:
        """Whether the one candidate left is asked about before it is delivered: it came back
        alone after 'none of those', or, once the person has said the candidates or the layout
        were wrong, only the others were ruled out (nothing they said picked it)."""
        left = state.remaining[0]
        if state.confirm == left:
            return True
        if turn.kind == "brought_back" and turn.note.startswith(_NAMED_ASIDE):
            return False  # the person named it ("the apple"): nothing to confirm
        eliminated = any(c.negated for c in turn.constraints) or (
            asked is not None and asked.feature.startswith("point:") and asked.feature != f"point:{left}")
        if turn.constraints and eliminated and recovery.in_doubt(state):
            state.confirm = left
            return True
        return False

    def _accepted_alone(self, state: SessionState, loaded: Loaded, turn: TurnRecord, asked: Question,
                        text: str) -> SessionState:
        """Yes to 'Is it this one?' about the one candidate left: it is delivered, and the
        gesture is recorded as what the answer said."""
        this = asked.options[0]
        turn.kind, turn.option = "option", this.label
        turn.constraints = [_record(Constraint(asked.feature, text.strip(), this.meaning), this.members, False)]
        turn.candidates_left = list(state.remaining)
        state.confirm = None
        state.turns.append(turn)
        self._finish(state, loaded, state.remaining[0], "")
        turn.reply = state.message
        return state

    def _declined_alone(self, state: SessionState, loaded: Loaded, turn: TurnRecord) -> SessionState:
        """No to 'Is it this one?' about the one candidate left: it is set aside for good, and
        what else could be meant comes back; when nothing can, the robot says it cannot find it."""
        pointed = state.remaining[0]
        state.rejected = sorted({*state.rejected, pointed})
        state.confirm = None
        turn.kind = "none_of_these"
        state.remaining = []
        if brought := recovery.bring_back(state, loaded.scene):
            turn.kind = "brought_back"
            turn.note = f"not {pointed}; brought back {', '.join(state.remaining)}"
            reply = _BROUGHT_BACK.format(them="it" if len(brought) == 1 else f"these {len(brought)}")
            turn.candidates_left = list(state.remaining)
            state.turns.append(turn)
            state.message = self._ask(state, loaded, reply)
        else:
            turn.note = f"not {pointed}, and nothing else is left"
            turn.candidates_left = []
            state.turns.append(turn)
            state.status = "nothing_fits"
            state.message = phrasing.cannot_find(1)
        turn.reply = state.message
        return state

    def _narrow(
        self, state: SessionState, loaded: Loaded, turn: TurnRecord, reading: Interpretation,
        asked: Question | None, text: str,
    ) -> str:
        """Apply an answer's constraints; returns the reply to say before the next question."""
        resolution = reading.resolution
        before = frozenset(state.remaining)
        corrects = resolution.failed is not None or self._corrects_earlier(state, resolution)
        if reading.correction and corrects and self._correct(state, loaded, text, turn):
            return "Understood."
        if resolution.failed is not None:
            named = recovery.named_elsewhere(state, loaded.scene, loaded.vocabulary, text)
            if named is not None:  # a kind the candidates had lost: those objects come back
                turn.kind = "brought_back"
                turn.constraints = [_record(s.constraint, s.left, s.snapped) for s in named.steps]
                turn.note = f"{_NAMED_ASIDE}: {', '.join(named.ids)}"
                return _BROUGHT_BACK.format(them="it" if len(named.ids) == 1 else f"these {len(named.ids)}")
            turn.kind = "contradiction"
            turn.note = f"{resolution.failed.phrase!r} fits none of the candidates left"
            state.failures += 1
            earlier = [c.phrase for t in state.turns if t.in_force for c in t.constraints]
            return phrasing.contradiction(resolution.failed.phrase, earlier)
        if not resolution.steps and reading.kind != "any":
            turn.kind = "unclear"
            return phrasing.no_information(list(resolution.skipped))
        turn.constraints = [_record(step.constraint, step.left, step.snapped) for step in resolution.steps]
        left = resolution.left(before)
        if asked is not None and asked.feature.startswith("point:"):
            pointed = asked.feature.partition(":")[2]
            if pointed in before and pointed not in left:  # a no to the object pointed at
                state.rejected = sorted({*state.rejected, pointed})
            elif left == {pointed} and state.confirm == pointed:
                state.confirm = None  # confirmed: delivered next
        if not _passes_over_one(asked, left, before):  # "not that one" shows no way forward
            state.failures = 0
        turn.kind = "option"
        if asked is not None:
            holding = [o for o in asked.options if left <= o.members]
            if holding:
                turn.option = holding[0].label
                if left != holding[0].members:
                    turn.kind = "narrowed"
            else:
                turn.kind = "narrowed"
        reply = ""
        if reading.kind == "any" and len(left) > 1:
            choice = min(left, key=lambda i: (len(loaded.scene.blockers(i)), i))
            turn.kind = "any"
            turn.note = f"any of {len(left)}: chose {choice}, the easiest to reach"
            reply = phrasing.any_chosen(phrasing.describe(loaded.scene, choice, state.initial, loaded.context))
            left = frozenset({choice})
        self._set_remaining(state, loaded, left)
        return reply

    def _set_remaining(self, state: SessionState, loaded: Loaded, left: frozenset[str]) -> None:
        state.remaining = [i for i in state.initial if i in left]
        if len(state.remaining) > 1:
            plan = self.plans.plan(loaded.scene, loaded.key, state.basis, state.excluded,
                                   state.max_options, state.planner, self.config.time_budget,
                                   self.config.max_candidates)
            if node_for(plan, state.remaining) is None:
                state.basis = list(state.remaining)

    def _exclude(self, state: SessionState, loaded: Loaded, *features: str) -> None:
        excluded = frozenset([*state.excluded, *features])
        space = FilteredSpace(loaded.scene, state.remaining, state.max_options, context=loaded.context,
                              excluded=excluded)
        state.excluded = sorted(excluded) if space.splits(space.full) else []
        state.basis = list(state.remaining)

    def _undo_layout_answers(self, state: SessionState, loaded: Loaded, features: frozenset[str]) -> None:
        """Earlier answers about the part of the layout now in doubt no longer count: they were
        given against a layout the robot misread, so what they ruled out comes back (what else
        those answers said still holds)."""
        changed = False
        for turn in state.turns:
            if not turn.in_force or not turn.constraints:
                continue
            kept = [c for c in turn.constraints if c.feature not in features]
            if len(kept) == len(turn.constraints):
                continue
            changed = True
            turn.note = "; ".join(filter(None, (turn.note, _LAYOUT_ANSWER_UNDONE)))
            if kept:
                turn.constraints = kept
            else:
                turn.in_force = False
        if not changed:
            return
        current = frozenset(state.initial) - set(state.rejected)
        for turn in state.turns:
            if turn.in_force and turn.constraints:
                current = self._replay(loaded, current, turn.constraints) or current
        state.remaining = [i for i in state.initial if i in current]

    def _restart(self, state: SessionState, loaded: Loaded, turn: TurnRecord) -> None:
        """Start over from the first candidates; a no to an object pointed at still holds."""
        for earlier in state.turns:
            if recovery.pointed_rejection(earlier) is None:
                earlier.in_force = False
        turn.kind, turn.in_force = "restart", False
        state.restarts += 1
        state.confirm = None
        state.remaining = [i for i in state.initial if i not in set(state.rejected)] or list(state.initial)
        state.basis = list(state.remaining)
        state.excluded, state.failures, state.status = list(state.avoided), 0, "asking"
        turn.candidates_left = list(state.remaining)
        state.message = self._ask(state, loaded, phrasing.restarted())

    # -- corrections ---------------------------------------------------------------------

    def _corrects_earlier(self, state: SessionState, resolution: Resolution) -> bool:
        features = {s.constraint.feature for s in resolution.steps}
        return any(c.feature in features for t in state.turns if t.in_force for c in t.constraints)

    def _correct(self, state: SessionState, loaded: Loaded, text: str, turn: TurnRecord) -> bool:
        """Replace the earlier answer that `text` corrects, replaying the later ones; whether done."""
        answered = [t for t in state.turns if t.in_force and t.constraints]
        if not answered:
            return False
        prefixes = [frozenset(state.initial)]
        for earlier in answered:
            prefixes.append(self._replay(loaded, prefixes[-1], earlier.constraints) or prefixes[-1])
        trials: list[tuple[int, Interpretation]] = []
        for j in range(len(answered) - 1, -1, -1):
            reading = read_rules(text, None, self._objects(loaded, prefixes[j]), loaded.vocabulary)
            if reading.resolution.steps and reading.resolution.failed is None:
                trials.append((j, reading))
        if not trials:
            return False
        mine = {s.constraint.feature for _, r in trials for s in r.resolution.steps}
        matching = [(j, r) for j, r in trials if any(c.feature in mine for c in answered[j].constraints)]
        j, reading = (matching or trials)[0]
        answered[j].in_force = False
        current = reading.resolution.left(prefixes[j])
        turn.constraints = [_record(s.constraint, s.left, s.snapped) for s in reading.resolution.steps]
        for later in answered[j + 1:]:
            kept = self._replay(loaded, current, later.constraints)
            if kept:
                current = kept
            else:
                later.in_force = False
        turn.kind = "correction"
        turn.note = f"replaces turn {answered[j].number} ({answered[j].answer!r})"
        state.failures = 0
        state.basis = [i for i in state.initial if i in current]
        self._set_remaining(state, loaded, current)
        return True

    def _replay(
        self, loaded: Loaded, start: frozenset[str], records: Sequence[ConstraintRecord]
    ) -> frozenset[str]:
        current = start
        for record in records:
            constraint = Constraint.from_data(record.model_dump())
            left = constraint.apply(self._objects(loaded, current), loaded.context)
            if not left:
                return frozenset()
            current = left
        return current

    # -- the end -------------------------------------------------------------------------

    def _finish(self, state: SessionState, loaded: Loaded, target: str, reply: str) -> None:
        actions = leaf_actions(loaded.scene, target)
        said = [phrasing.action_text(loaded.scene, a, state.initial, loaded.context, first=i == 0)
                for i, a in enumerate(actions)]
        state.actions = [ActionRecord(action=a.action, object=a.object, reason=a.reason, said=s)
                         for a, s in zip(actions, said, strict=True)]
        state.remaining = [target]
        state.delivered = target
        state.status = "done"
        state.message = " ".join(part for part in (reply, *said) if part)

    @staticmethod
    def _objects(loaded: Loaded, ids: Sequence[str] | frozenset[str]) -> list[SceneObject]:
        return [loaded.scene.get(i) for i in sorted(ids)]


_LAYOUT_ANSWER_UNDONE = "its answer about the doubted layout no longer counts"
_DOUBTED_LAYOUT = "Then I may have misread where things are; let me ask another way."
_BROUGHT_BACK = "Then it must be one I had left out; let me look at {them} again."
_NAMED_ASIDE = "named what was set aside"


def _declines(reading: Interpretation) -> bool:
    """Whether an answer to 'Is it this one?' says no: a no, 'none of those', or a pick
    that leaves nothing."""
    return reading.kind == "none_of_these" or reading.affirm is False or reading.resolution.failed is not None


def _passes_over_one(asked: Question | None, left: frozenset[str], before: frozenset[str]) -> bool:
    """Whether the answer only said no to the one object pointed at. Such answers do not
    end a run of dead ends: after 'none of those' a robot that points at each object in
    turn is going round the table, and should offer to start over instead."""
    if asked is None or not asked.feature.startswith("point:"):
        return False
    return before - left == {asked.feature.partition(":")[2]}


def _record(constraint: Constraint, left: frozenset[str], snapped: bool) -> ConstraintRecord:
    data = constraint.to_data()
    return ConstraintRecord(feature=data["feature"], phrase=data["phrase"], negated=data["negated"],
                            meaning=data["meaning"], left=sorted(left), snapped=snapped)
