"""After an answer that settled nothing: what comes back, and which questions are spent.

A person who says none of the options holds their thing, or names a kind the robot had
set aside, tells the robot that its candidates are wrong: the objects grounding left out
(or earlier answers ruled out, or the kind named) come back and the robot re-plans over
them. A question that has had its answer is never asked again in the same words over the
same candidates: after "none of those" once, after a reply it could not use twice (the
person already rephrased it once). When no other question is left, the robot ends
saying it cannot find what is meant instead of going round in circles.

In objects mode the options name what the robot sees, so "none of those" to a question
about what things are (their kind, brand, colour...) refuses every object its options
held: those never come back (as an object said no to when pointed at), and once every
object that could be meant is refused the robot says it is not here, rather than ask
about every feature in turn. Rows and places are another matter: a person may count them
otherwise, so "none of those" there, with nothing left to bring back, turns the robot to
asking what the thing is. In text mode the robot's picture was read from words and may
be wrong (two piles read as one, a tin read as a jar): there nothing is refused for good.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from whichone.dialogue.interpret import Interpretation, read_rules
from whichone.dialogue.mentions import Vocabulary, find_phrase
from whichone.dialogue.resolve import Resolution, Step
from whichone.dialogue.state import SessionState, TurnRecord
from whichone.dialogue.words import OTHER_THING, tokens
from whichone.features.question import Question
from whichone.features.values import FeatureContext
from whichone.planners.confirm import is_this_one
from whichone.scene import Scene

Signature = tuple[str, tuple[tuple[str, tuple[str, ...]], ...]]
"""A question as the person met it: its feature and each option's label and members."""

BROUGHT_BACK = "Then it must be one I had left out; let me look at {them} again."
"""What the robot says when what it had left out comes back."""
NOT_HERE = "Then I don't think it is here: you have said no to everything I see that could be it."
"""What the robot says when the person has refused every object that could be meant."""
NAMED_ASIDE = "named what was set aside"
"""The note of a turn whose answer named a kind the candidates had lost."""

SPENT_AT_ONCE = frozenset({"none_of_these", "brought_back"})
"""Answers saying no option holds the thing: the same question can only get them again."""
SPENT_ON_REPEAT = frozenset({"contradiction", "unclear"})
"""Answers the robot could not use: the person may rephrase once, not forever."""


def signature_of(question: Question) -> Signature:
    return _signature(question.feature, ((o.label, o.members) for o in question.options))


def _signature(feature: str, options: Iterable[tuple[str, Iterable[str]]]) -> Signature:
    return feature, tuple((label, tuple(sorted(members))) for label, members in options)


def is_spent(question: Question, spent: frozenset[Signature]) -> bool:
    """Whether `question` was answered in a way that asking it again cannot change: the same
    question over the same candidates, or, after 'none of those', the same options named
    again over fewer of them (none of those kinds or places holds the thing among those
    candidates: asking it again would go round in circles). The same labels over other
    objects (brought back, or left after a restart) are a new question."""
    if signature_of(question) in spent:
        return True
    labels = tuple(o.label for o in question.options)
    for feature, options in spent:
        if feature != question.feature or tuple(label for label, _ in options) != labels:
            continue
        if all(o.members <= set(members) for o, (_, members) in zip(question.options, options, strict=True)):
            return True
    return False


def spent(turns: Sequence[TurnRecord]) -> frozenset[Signature]:
    """The questions already answered in a way that asking them again cannot change (see
    `is_spent`: after 'none of those' a question also spends its options over fewer of the
    same candidates). Kept over a restart: what held none of it still holds none of it."""
    seen: Counter[Signature] = Counter()
    out: set[Signature] = set()
    for turn in turns:
        if turn.feature is None or not turn.options:
            continue
        sig = _signature(turn.feature, ((o.label, o.members) for o in turn.options))
        if turn.kind in SPENT_AT_ONCE:
            out.add(sig)
        elif turn.kind in SPENT_ON_REPEAT:
            seen[sig] += 1
            if seen[sig] >= 2:
                out.add(sig)
    return frozenset(out)


def refused(state: SessionState, answering: TurnRecord | None = None) -> frozenset[str]:
    """Objects mode: what the person has refused, answering 'none of those' (or naming a kind
    set aside) to a question about what things are whose options held it; `answering` is
    the turn being answered. Not by a question about where things are (`is_about_places`),
    nor by a no to an object pointed at: that is `rejected`, and refuses only the one.
    Kept over a restart, as spent questions are. In text mode nothing is refused for good:
    the options may have named a picture misread from the description."""
    if state.mode != "objects":
        return frozenset()
    turns = [*state.turns, *([answering] if answering is not None else [])]
    return frozenset(i for turn in turns if turn.kind in SPENT_AT_ONCE and turn.feature is not None
                     and not is_about_places(turn.feature) for o in turn.options for i in o.members)


def is_about_places(feature: str) -> bool:
    """Whether a question's feature is where things are (rows, layers, what rests on what,
    parts of the table) or a gesture at one of them, not what they are."""
    kind = feature.partition(":")[0]
    return kind in LAYOUT_KINDS or kind == "point"


def placed_nowhere(state: SessionState, asked: Question | None) -> bool:
    """Objects mode: 'none of those' to a question about where things are, with nothing left
    to bring back. The person may count rows or see parts of the table otherwise: the
    robot asks what the thing is instead (`place_features`), which they cannot misplace."""
    return state.mode == "objects" and asked is not None and is_about_places(asked.feature) \
        and not asked.feature.startswith("point:")


def asks_what_first(state: SessionState, scene: Scene) -> bool:
    """Objects mode: whether the next question, the first over what 'none of those' brought
    back, asks what the thing is rather than where (when the objects back are of several
    kinds). The person has a kind of thing in mind (their request named one), so "which do
    you mean: a bag, butter or something else?" finds it as well as a row would, and its
    'none of those' refuses every object it names (`refused`): a thing that is not on the
    table is found missing after one question over what was left out, not one per feature."""
    if state.mode != "objects" or not state.turns or state.turns[-1].kind != "brought_back":
        return False
    if state.turns[-1].note.startswith(NAMED_ASIDE):
        return False
    return len({scene.get(i).category for i in state.remaining}) > 1


def place_features(scene: Scene) -> list[str]:
    """Every feature about where the objects of `scene` are."""
    return sorted({f for group in LAYOUT_GROUPS for f in layout_features(scene, next(iter(group)))})


def all_refused(state: SessionState, scene: Scene, answering: TurnRecord) -> bool:
    """Whether the person has refused every object the robot sees (objects mode): each said
    no to when pointed at or held by the options of a question about what things are that
    they answered 'none of those'. Then the thing is not here. Candidates that a caller
    chose among more objects are not all there is: there the robot asks another way."""
    said_no = refused(state, answering)
    return bool(said_no) and all(o.id in said_no or o.id in state.rejected for o in scene.objects)


def means_other(state: SessionState, reading: Interpretation, text: str) -> bool:
    """'Something else', 'no, I meant a drink': an answer the options cannot read that says
    the thing is none of them."""
    if reading.kind != "unclear" or reading.mentions_anything:
        return False
    other = find_phrase(tokens(text), OTHER_THING) is not None
    return other or (reading.affirm is False and bool(reading.unread) and bool(state.held_back))


LAYOUT_GROUPS = (
    frozenset({"layer", "support", "under"}), frozenset({"axis"}), frozenset({"next_to", "region"}),
)
"""Features about where things are, by what the reader read to place them: stacking (what
rests on what), rows and columns, nearness. In text mode the reader laid them out from words."""
LAYOUT_KINDS = frozenset().union(*LAYOUT_GROUPS)


def layout_features(scene: Scene, kind: str) -> list[str]:
    """The features about where the objects of `scene` are that stand or fall with `kind`
    ("layer": every question about what rests on what)."""
    group = next((g for g in LAYOUT_GROUPS if kind in g), frozenset({kind}))
    fixed = [f for f in ("layer", "support", "axis:x", "axis:y", "region") if f.partition(":")[0] in group]
    return [*fixed, *(f"{k}:{o.id}" for o in scene.objects for k in ("under", "next_to") if k in group)]


def doubts_layout(state: SessionState, asked: Question | None) -> bool:
    """Whether 'none of those' says the layout read from the description is wrong rather
    than the candidates: in text mode, once, to a question about where things are whose
    options hold every candidate left, before any other 'none of those'. A person who
    sees their thing among the candidates but in none of the places the robot named is
    answering about a layout the robot misread (two piles read as one, rows counted from
    the other side); asking by another part of the layout, by what the things are like,
    or pointing, still finds it, and only a second 'none of those' brings back what
    grounding left out."""
    if state.mode != "text" or state.layout_doubted or asked is None:
        return False
    if any(t.kind in SPENT_AT_ONCE for t in state.turns):  # it was refused before: the candidates are
        return False  # in doubt, not only the layout
    if asked.feature.partition(":")[0] not in LAYOUT_KINDS:
        return False
    held = set().union(*(o.members for o in asked.options))
    return set(state.remaining) <= held


DOUBTED = "doubted the layout read from the description"


def stop_asking_layout(state: SessionState, scene: Scene, asked: Question) -> list[str]:
    """The robot no longer asks about that part of the layout it read (stacking, rows or
    nearness), for the rest of the session."""
    state.layout_doubted = True
    features = layout_features(scene, asked.feature.partition(":")[0])
    state.avoided = sorted({*state.avoided, *features})
    return features


def bring_back(state: SessionState, scene: Scene, answering: TurnRecord | None = None) -> list[str]:
    """The target is none of the candidates left: bring back what grounding left out, else
    (once) what earlier answers ruled out, as the candidates. The ids that came back. An
    object the person said no to when pointed at never comes back: a gesture is not misread;
    nor, in objects mode, one they refused by saying 'none of those' (`refused`)."""
    left = set(state.remaining)
    rejected = set(state.rejected) | refused(state, answering)
    back = [i for i in state.held_back if i not in left and i not in rejected]
    if back:
        state.held_back = []
    elif not state.recovered:
        back = [i for i in state.initial if i not in left and i not in rejected]
        state.recovered = True
        _undo_answers(state)
    if back:
        _take(state, scene, back)
    return back


def _undo_answers(state: SessionState) -> None:
    """Earlier answers no longer count, except a no to an object pointed at."""
    for earlier in state.turns:
        if pointed_rejection(earlier) is None:
            earlier.in_force = False


def pointed_rejection(turn: TurnRecord) -> str | None:
    """The object a turn said no to when the robot pointed at it, if it did."""
    if turn.feature is None or not turn.feature.startswith("point:") or not turn.constraints:
        return None
    pointed = turn.feature.partition(":")[2]
    return pointed if pointed not in turn.constraints[-1].left else None


@dataclass(frozen=True)
class Named:
    """A kind the person named that the candidates had lost: the objects it picks."""

    ids: list[str]
    steps: tuple[Step, ...]


def named_elsewhere(state: SessionState, scene: Scene, vocabulary: Vocabulary, text: str) -> Named | None:
    """An answer naming a kind none of the candidates is ("it's a paper clip" after the paper
    clips were set aside) means those objects: they come back and are the candidates,
    and the earlier answers that ruled them out no longer count."""
    found = _named_aside(state, scene, vocabulary, text)
    if found is None:
        return None
    picked, resolution = found
    _undo_answers(state)
    state.recovered = True
    state.held_back = [i for i in state.held_back if i not in picked]
    ids = [o.id for o in scene.objects if o.id in picked]
    _take(state, scene, ids)
    state.confirm = None  # the person named it: nothing to confirm
    return Named(ids, resolution.steps)


def names_set_aside(state: SessionState, scene: Scene, vocabulary: Vocabulary, text: str) -> bool:
    """Whether the answer names a kind that none of the candidates is but set-aside objects
    are ("it's a pear" at "Is it this one?"): `named_elsewhere` would bring them back."""
    return _named_aside(state, scene, vocabulary, text) is not None


def _named_aside(state: SessionState, scene: Scene, vocabulary: Vocabulary,
                 text: str) -> tuple[set[str], Resolution] | None:
    reading = read_rules(text, None, list(scene.objects), vocabulary)
    resolution = reading.resolution
    if resolution.failed is not None or not any(s.constraint.feature == "category" for s in resolution.steps):
        return None
    picked = set(resolution.left(frozenset(o.id for o in scene.objects))) - set(state.rejected)
    if not picked or picked & set(state.remaining):
        return None
    return picked, resolution


def _take(state: SessionState, scene: Scene, ids: Sequence[str]) -> None:
    """`ids` become the candidates, part of the session's from now on; re-plan over them.
    One alone is asked about before it is delivered: nothing the person said picked it."""
    order = {o.id: n for n, o in enumerate(scene.objects)}
    state.initial = sorted(dict.fromkeys([*state.initial, *ids]), key=lambda i: order.get(i, 0))
    state.remaining = [i for i in state.initial if i in set(ids)]
    state.basis = list(state.remaining)
    state.excluded, state.failures = list(state.avoided), 0
    state.confirm = state.remaining[0] if len(state.remaining) == 1 else None


def in_doubt(state: SessionState) -> bool:
    """Whether the person has said that the robot's candidates or its layout are wrong: then a
    candidate left only because the others were ruled out may not be the thing either."""
    return state.layout_doubted or state.recovered or state.restarts > 0 or any(
        t.kind in SPENT_AT_ONCE for t in state.turns)


def pointed_in_doubt(state: SessionState) -> int:
    """How many objects the person has said no to, pointed at one by one, since they first
    said the candidates or the layout read from the description were wrong."""
    count, doubted = 0, state.restarts > 0
    for turn in state.turns:
        if doubted and turn.feature is not None and turn.feature.startswith("point:") and (
                pointed_rejection(turn) is not None or turn.kind in SPENT_AT_ONCE):
            count += 1
        doubted = doubted or turn.kind in SPENT_AT_ONCE
    return count


def confirms_alone(state: SessionState, asked: Question | None) -> bool:
    """Whether `asked` is 'Is it this one?' about the one candidate left (see `confirmation`)."""
    return (asked is not None and state.confirm is not None and state.remaining == [state.confirm]
            and asked.feature == f"point:{state.confirm}")


def confirmation(state: SessionState, scene: Scene, context: FeatureContext) -> Question | None:
    """'Is it this one?' about the candidate to confirm, before it is delivered blind; the
    other option is every other object in play (none, when it is the one left)."""
    target = state.confirm
    if target is None or target not in state.remaining:
        return None
    return is_this_one(scene, target, state.remaining, context)
