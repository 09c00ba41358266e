"""What the robot says: questions from the plan, objects named as a person would, replies.

Templates per feature, filled with the option labels of the planned question (the
interpreter reads answers against those labels, so the wording here is free). Objects
are named by what sets them apart among the candidates ("the blue mug", "the plum in
the bottom layer, back row, leftmost"). A configured language model may rephrase a
question (`whichone.dialogue.rephrase`); these templates are the default and the fallback.
"""

from __future__ import annotations

from collections.abc import Sequence

from whichone.dialogue.mentions import RankWords
from whichone.dialogue.resolve import rank_meaning
from whichone.features.labels import join_or, ordinal
from whichone.features.question import Question, select
from whichone.features.values import FeatureContext
from whichone.planners.tree import Action
from whichone.scene import Scene, SceneObject


def plural(noun: str) -> str:
    if noun.endswith(("s", "x", "ch", "sh")):
        return noun if noun.endswith("s") and not noun.endswith("ss") else noun + "es"
    if noun.endswith("y") and len(noun) > 2 and noun[-2] not in "aeiou":
        return noun[:-1] + "ies"
    return noun + "s"


def noun_for(scene: Scene, ids: Sequence[str]) -> str:
    """The category all `ids` share, or 'one' when they differ."""
    categories = {scene.get(i).category for i in ids}
    return categories.pop() if len(categories) == 1 else "one"


def _article(label: str) -> str:
    """'front row' -> 'the front row'; labels that already read as a phrase stay."""
    first = label.split(" ", 1)[0]
    if first in ("the", "one", "a", "an", "another", "not", "under", "next", "on", "in", "this", "somewhere",
                 "something", "rows", "columns") or first[0].isdigit():
        return label
    if " from the " in label or label.endswith((" row", " column", " layer", " rows", " columns")):
        return f"the {label}"
    return label


def question_text(question: Question, scene: Scene, in_play: Sequence[str],
                  context: FeatureContext | None = None) -> str:
    """The planned question as a person would ask it."""
    noun = noun_for(scene, in_play)
    labels = [o.label for o in question.options]
    kind, _, name = question.feature.partition(":")
    choices = join_or([_article(label) for label in labels])
    if kind == "category":
        named = [_category_choice(scene, in_play, o.label) for o in question.options]
        return f"Which do you mean: {join_or(named)}?"
    if kind == "attr":
        word = "colour" if name == "color" else name.replace("_", " ")
        return f"Which {word} is the {noun} you want: {choices}?"
    if kind == "basic_color":
        return f"Which colour is the {noun} you want: {choices}?"
    if question.feature == "axis:y":
        return f"Which row is the {noun} in: {choices}?"
    if question.feature == "axis:x":
        return f"Which {noun}, from left to right: {choices}?"
    if question.feature == "layer":
        return f"Which layer is the {noun} on: {choices}?"
    if kind == "ordinal":
        return f"Which {noun}, by {name.replace('_', ' ')}: {choices}?"
    if kind == "support":
        return f"Where is the {noun} you want: {choices}?"
    if kind == "region":
        return f"Where on the table is the {noun}: {choices}?"
    if kind in ("under", "next_to"):
        return f"Is it the {noun} {labels[0]}?"
    if kind == "point":
        target = scene.get(name)
        description = describe(scene, target.id, in_play, context)
        return f"Is it this one, {description}? (pointing at {target.id})"
    return question.text


def _category_choice(scene: Scene, in_play: Sequence[str], label: str) -> str:
    count = sum(1 for i in in_play if scene.get(i).category == label)
    if count == 0:
        return label  # "something else"
    return f"the {label}" if count == 1 else f"one of the {plural(label)}"


_PLACES = (
    ("layer", {"low": "in the bottom layer", "high": "at the top"}),
    ("axis:y", {"low": "in the front row", "high": "in the back row"}),
    ("axis:x", {"low": "on the left", "high": "on the right"}),
)


def describe(scene: Scene, target: str, among: Sequence[str], context: FeatureContext | None = None) -> str:
    """A description that singles `target` out among `among` ("the blue cup", "the plum at the top")."""
    context = context or FeatureContext(scene)
    obj = scene.get(target)
    pool: list[SceneObject] = [scene.get(i) for i in among if i in scene.by_id] or [obj]
    pool = [o for o in pool if o.category == obj.category] or [obj]
    adjectives: list[str] = []
    for name, value in sorted(obj.categorical().items(), key=lambda kv: (kv[0] != "color", kv[0])):
        if len(pool) == 1:
            break
        narrowed = [o for o in pool if o.attributes.get(name) == value]
        if len(narrowed) < len(pool):
            adjectives.append(value)
            pool = narrowed
    places: list[str] = []
    for feature, sides in _PLACES:
        if len(pool) == 1:
            break
        phrase = _place(feature, sides, obj, pool, context)
        if phrase is not None:
            places.append(phrase[0])
            pool = phrase[1]
    head = " ".join(["the", *adjectives, obj.category])
    if len(pool) > 1:
        return f"{head} ({target})"
    return head + ("" if not places else " " + ", ".join(places))


def _place(
    feature: str, sides: dict[str, str], obj: SceneObject, pool: list[SceneObject], context: FeatureContext
) -> tuple[str, list[SceneObject]] | None:
    for end in ("low", "high"):
        meaning = rank_meaning(RankWords(feature, end), pool, context)
        if meaning is None or meaning.levels < 2:
            return None
        picked = select(meaning, pool, context)
        if obj.id in picked:
            return sides[end], [o for o in pool if o.id in picked]
    meaning = rank_meaning(RankWords(feature, "low"), pool, context)
    if meaning is None:
        return None
    levels = meaning.levels
    for nth in range(2, levels):
        ranged = rank_meaning(RankWords(feature, "low", nth=nth), pool, context)
        if ranged is not None and obj.id in select(ranged, pool, context):
            noun = {"layer": "layer", "axis:y": "row", "axis:x": "column"}[feature]
            side = {"layer": "from the bottom", "axis:y": "from the front", "axis:x": "from the left"}[feature]
            if levels % 2 and nth == (levels + 1) // 2:
                return f"in the middle {noun}", [o for o in pool if o.id in select(ranged, pool, context)]
            return (f"in the {ordinal(nth)} {noun} {side}",
                    [o for o in pool if o.id in select(ranged, pool, context)])
    return None


def action_text(
    scene: Scene, action: Action, among: Sequence[str], context: FeatureContext | None = None,
    first: bool = True,
) -> str:
    """What the robot says as it acts: blockers named among everything on the table."""
    if action.action == "move away":
        everything = [o.id for o in scene.objects]
        lead = "First I'll move" if first else "Then I'll move"
        return f"{lead} {describe(scene, action.object, everything, context)} out of the way."
    return f"Here is {describe(scene, action.object, among, context)}."


def nothing_fits(request: str, reason: str) -> str:
    why = f" ({reason})" if reason else ""
    return f"Nothing here fits {request!r}{why}."


def unclear(answer: str, unread: Sequence[str]) -> str:
    if not answer.strip():
        return "Sorry, I didn't hear an answer."
    if unread:
        return f"Sorry, I didn't understand {', '.join(repr(w) for w in unread)}."
    return f"Sorry, I couldn't tell which one you mean from {answer.strip()!r}."


def no_information(phrases: Sequence[str]) -> str:
    said = ", ".join(repr(p) for p in phrases) or "that"
    return f"{said[0].upper()}{said[1:]} fits all of them, so I still can't tell."


def contradiction(phrase: str, earlier: Sequence[str]) -> str:
    if earlier:
        before = "; ".join(repr(e) for e in earlier)
        return (f"None of the ones left is {phrase!r}, given what you said before ({before}). "
                "If you meant something else earlier, say so (\"sorry, I meant ...\"), or say \"start over\".")
    return f"None of them is {phrase!r}."


def none_of_these(options: Sequence[str]) -> str:
    return (f"Those are the only ones I see that fit ({join_or(list(options))}). "
            "If something you said earlier was wrong, tell me (\"sorry, I meant ...\"), or say \"start over\".")


def dont_know() -> str:
    return "No problem, let me ask another way."


def offer_restart() -> str:
    return "We seem to be stuck. Shall we start over from the beginning? (yes or no)"


def restarted() -> str:
    return "All right, let's start over."


def any_chosen(description: str) -> str:
    return f"Then I'll take {description}."
