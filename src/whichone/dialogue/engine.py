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

from collections.abc import Sequence

from whichone import phrasing
from whichone.dialogue import recovery
from whichone.dialogue.asking import Asking, Rephraser, exclude
from whichone.dialogue.config import EngineConfig
from whichone.dialogue.corrections import undo_layout_answers
from whichone.dialogue.delivery import accepted_alone, confirm_first, declined_alone, declines, finish
from whichone.dialogue.interpret import Interpretation, Interpreter
from whichone.dialogue.loading import Loaded, SceneCache, scene_key
from whichone.dialogue.narrowing import narrow
from whichone.dialogue.planning import PlanCache
from whichone.dialogue.state import Mode, OptionRecord, SessionState, TurnRecord
from whichone.errors import RequestError, SessionError
from whichone.features.question import Question
from whichone.planners.base import check_candidate_count
from whichone.scene import Scene
from whichone.scene_io import scene_to_data

__all__ = ["Engine", "EngineConfig", "Loaded", "Rephraser", "scene_key"]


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
        self.asking = Asking(self.config, self.plans, self.rephraser)
        self._scenes = SceneCache()

    def load(self, state: SessionState) -> Loaded:
        return self._scenes.load(state)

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
        loaded = self._scenes.remember(scene, scene_key(data))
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
            finish(state, loaded, ids[0], "")
        else:
            if excluded:  # features the reader assumed: not worth asking (one space for all)
                exclude(state, loaded, *excluded)
            state.basis = list(state.remaining)
            state.message = self.asking.ask(state, loaded, "")
        return state

    # -- the pending question ----------------------------------------------------------------

    def question(self, state: SessionState) -> Question | None:
        """The question the session waits on (None when it is not asking)."""
        if state.status != "asking":
            return None
        return self.asking.question(state, self.load(state))

    # -- answering ---------------------------------------------------------------------------

    def answer(self, state: SessionState, text: str) -> SessionState:
        """The session after the person said `text` (a new value; `state` is not changed)."""
        if state.status in ("done", "nothing_fits"):
            raise SessionError(f"the session is over ({state.status}); it takes no more answers")
        state = state.model_copy(deep=True)
        loaded = self.load(state)
        asked = self.asking.question(state, loaded) if state.status == "asking" else None
        in_play = loaded.objects(state.remaining)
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
                state.message = self.asking.ask(state, loaded, "All right, let's go on.")
            else:
                state.status = "asking"
                asked = self.asking.question(state, loaded)
                return self._after_reading(state, loaded, turn, reading, asked, text)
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
            if declines(reading) and not (  # "it's a pear": the set-aside pear, as at any question
                    reading.resolution.failed is not None and reading.affirm is not False
                    and recovery.names_set_aside(state, loaded.scene, loaded.vocabulary, text)):  # fmt: skip
                return declined_alone(state, loaded, turn, self.asking)
            if reading.affirm is True:
                return accepted_alone(state, loaded, turn, asked, text)
        if kind == "restart":
            self._restart(state, loaded, turn)
            turn.reply = state.message
            state.turns.append(turn)
            return state
        if kind == "any" and not reading.mentions_anything:
            reply = narrow(state, loaded, turn, reading, asked, text, self.asking)
        elif kind == "none_of_these" or recovery.means_other(state, reading, text):
            turn.kind = "none_of_these"
            state.confirm = None
            if asked is not None and recovery.doubts_layout(state, asked):
                features = recovery.stop_asking_layout(state, loaded.scene, asked)
                undo_layout_answers(state, loaded, frozenset(features))
                exclude(state, loaded, *features)
                turn.note = recovery.DOUBTED
                reply = _DOUBTED_LAYOUT
            elif brought := len(recovery.bring_back(state, loaded.scene, turn)):
                turn.kind = "brought_back"
                turn.note = f"brought back {', '.join(state.remaining)}"
                them = "it" if brought == 1 else f"these {brought}"
                reply = recovery.BROUGHT_BACK.format(them=them)
            elif recovery.all_refused(state, loaded.scene, turn):  # objects mode: no to all it sees
                turn.note = "every object that could be meant was refused"
                state.status = "nothing_fits"
                state.message = recovery.NOT_HERE
            else:
                state.failures += 1
                reply = phrasing.none_of_these([o.label for o in asked.options] if asked else [])
                if recovery.placed_nowhere(state, asked):  # ask what it is, not where
                    exclude(state, loaded, *recovery.place_features(loaded.scene))
        elif kind == "unclear":
            reply = phrasing.unclear(text, reading.unread)
            if reading.note:
                reply = f"{reply} ({reading.note})"
        elif kind == "dont_know":
            turn.kind = "dont_know"
            if asked is not None:
                exclude(state, loaded, asked.feature)
            reply = phrasing.dont_know()
        else:
            reply = narrow(state, loaded, turn, reading, asked, text, self.asking)
        turn.candidates_left = list(state.remaining)
        state.turns.append(turn)  # before the next question: this answer may have spent one
        if state.status == "asking" and self._pointed_enough(state, turn):
            state.status = "nothing_fits"
            state.message = f"{reply} {phrasing.cannot_find(len(state.remaining))}".strip()
        elif state.status == "asking" and len(state.remaining) == 1 and confirm_first(state, turn, asked):
            state.message = self.asking.ask(state, loaded, reply)
        elif state.status == "asking" and len(state.remaining) == 1:
            finish(state, loaded, state.remaining[0], reply)
        elif state.status == "asking":
            if state.failures >= self.config.failures_before_restart_offer and state.restarts:
                state.status = "nothing_fits"  # started over once already: the same dead ends again
                state.message = f"{reply} {phrasing.cannot_find(len(state.remaining))}".strip()
            elif state.failures >= self.config.failures_before_restart_offer:
                state.status = "confirm_restart"
                state.message = f"{reply} {phrasing.offer_restart()}".strip()
            else:
                state.message = self.asking.ask(state, loaded, reply)
        turn.reply = state.message
        return state

    def _pointed_enough(self, state: SessionState, turn: TurnRecord) -> bool:
        """Whether this no to an object pointed at is one too many, after 'none of those'."""
        if recovery.pointed_rejection(turn) is None:
            return False
        return recovery.pointed_in_doubt(state) >= self.config.pointing_in_doubt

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
        state.message = self.asking.ask(state, loaded, phrasing.restarted())


_DOUBTED_LAYOUT = "Then I may have misread where things are; let me ask another way."
