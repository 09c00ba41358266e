"""Question texts: the plan's (short, as in the tree) and the dialogue's (with the noun).

Both are written here from the option labels, so a plan and a conversation ask the same
thing in the same words; the dialogue only adds what is being chosen ("the cup").
"""

from __future__ import annotations

from collections.abc import Sequence

from whichone.features.question import Question
from whichone.features.values import FeatureContext
from whichone.phrasing.labels import COLOUR, attribute_word, join_or, plural
from whichone.scene import Scene


def plan_question_text(feature: str, labels: Sequence[str], pointed: str = "") -> str:
    """The question of a plan's node, from its feature and its options' labels."""
    kind, _, name = feature.partition(":")
    choices = join_or(list(labels))
    if kind == "category":
        return f"Which do you mean: {choices}?"
    if kind == "attr":
        return f"Which {attribute_word(name)}: {choices}?"
    if kind == "basic_color":
        return f"Which {COLOUR}: {choices}?"
    if kind == "region":
        return f"Where on the table: {choices}?"
    if kind == "support":
        return f"Where is it: {choices}?"
    if kind == "ordinal":
        return f"Which one by {attribute_word(name)}: {choices}?"
    if feature == "axis:x":
        if _counts_columns(labels):
            return f"Which column: {choices}?"
        return f"Which one from left to right: {choices}?"
    if feature == "axis:y":
        return f"Which row: {choices}?"
    if feature == "layer":
        return f"Which layer: {choices}?"
    if kind in ("under", "next_to"):
        return f"Is it the one {labels[0]}?"
    return f"Is it this one? (pointing at {pointed or name})"


def _counts_columns(labels: Sequence[str]) -> bool:
    """Left-right labels count columns (not objects) when they name them."""
    return any({"column", "columns"} & set(label.split()) for label in labels)


def noun_for(scene: Scene, ids: Sequence[str]) -> str:
    """The category all `ids` share, or 'one' when they differ."""
    categories = {scene.get(i).category for i in ids}
    return categories.pop() if len(categories) == 1 else "one"


_AS_PHRASE = ("the", "one", "a", "an", "another", "not", "under", "next", "on", "in", "this",
              "somewhere", "something")


def _article(label: str) -> str:
    """'front row' -> 'the front row'; labels that already read as a phrase stay."""
    first = label.split(" ", 1)[0]
    if first in _AS_PHRASE or first[0].isdigit():
        return label
    if " from the " in label or label.endswith((" row", " column", " layer", " rows", " columns")):
        return f"the {label}"
    return label


def question_text(question: Question, scene: Scene, in_play: Sequence[str],
                  context: FeatureContext | None = None) -> str:
    """The planned question as the robot says it in a conversation."""
    from whichone.phrasing.objects import describe

    noun = noun_for(scene, in_play)
    labels = [o.label for o in question.options]
    kind, _, name = question.feature.partition(":")
    choices = join_or([_article(label) for label in labels])
    if kind == "category":
        named = [_category_choice(scene, in_play, o.label) for o in question.options]
        return f"Which do you mean: {join_or(named)}?"
    if kind == "attr":
        return f"Which {attribute_word(name)} is the {noun} you want: {choices}?"
    if kind == "basic_color":
        return f"Which {COLOUR} is the {noun} you want: {choices}?"
    if question.feature == "axis:y":
        return f"Which row is the {noun} in: {choices}?"
    if question.feature == "axis:x":
        if _counts_columns(labels):
            return f"Which column is the {noun} in: {choices}?"
        return f"Which {noun}, from left to right: {choices}?"
    if question.feature == "layer":
        return f"Which layer is the {noun} on: {choices}?"
    if kind == "ordinal":
        return f"Which {noun}, by {attribute_word(name)}: {choices}?"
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
