"""Read what an option's words denote, from the words and the scene alone.

This is the check on the labels: given a question's words (its text and its options'
labels, never their meanings or members) and the objects in play, it returns the set of
objects a person would take the label to mean, or None when the words denote nothing
definite ("leftmost" when two objects share the leftmost column). It has its own small
grammar and vocabulary, written apart from `whichone.phrasing` that writes the labels,
so that a label that says the wrong thing is caught instead of agreeing with itself.

Ordered words count objects unless they name a level ("column", "row", "layer", a
value's noun such as "size"): "second from the left" is the second object from the
left, "the second column from the left" every object in it.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from whichone.features.colors import basic_color
from whichone.features.label_words import (
    GENERIC_ENDS,
    NUMBER_ENDS,
    REGIONS,
    SPATIAL,
    Scale,
    extreme,
    is_other,
    names_kind,
    read_run,
    select_run,
    single,
    tokens,
    word_key,
)
from whichone.features.levels import cluster_levels
from whichone.features.question import Question, other_names
from whichone.features.values import FeatureContext
from whichone.scene import Scene, SceneObject


@dataclass(frozen=True)
class QuestionWords:
    """What a person hears: the question and its options' labels, nothing else."""

    text: str
    labels: tuple[str, ...]

    @staticmethod
    def of(question: Question) -> QuestionWords:
        return QuestionWords(question.text, tuple(o.label for o in question.options))


@dataclass(frozen=True)
class Topic:
    """What a question is about, read from its text: a kind and, for some, a name."""

    kind: str  # category, colour, attribute, number, axis:x, axis:y, layer, region, support,
    # relation, pointing
    name: str = ""


# -- reading the question ---------------------------------------------------------------------

_HEADS = (
    ("which do you mean", Topic("category")), ("which colour", Topic("colour")),
    ("which color", Topic("colour")), ("where on the table", Topic("region")),
    ("where is it", Topic("support")), ("which one from left to right", Topic("axis:x")),
    ("which column", Topic("axis:x")), ("which row", Topic("axis:y")),
    ("which layer", Topic("layer")), ("is it this one", Topic("pointing")),
    ("is it the one", Topic("relation")),
)


def topic(text: str, in_play: Sequence[SceneObject]) -> Topic | None:
    """What the question asks about, from its words (None: not a question this reads)."""
    head = word_key(text.split(":", 1)[0].split("?", 1)[0])
    for words, found in _HEADS:
        if head == words or (found.kind in ("pointing", "relation") and head.startswith(words + " ")):
            return found
    if head.startswith("which one by "):
        said = head.removeprefix("which one by ")
        name = _attribute_named(said, {k for o in in_play for k in o.ordinal()})
        return Topic("number", name) if name else None
    if head.startswith("which "):
        said = head.removeprefix("which ")
        name = _attribute_named(said, {k for o in in_play for k in o.categorical()})
        return Topic("attribute", name) if name else None
    return None


def _attribute_named(said: str, keys: set[str]) -> str | None:
    for key in keys:
        if word_key(key) == said or (key == "color" and said == "colour"):
            return key
    return None


class LabelReader:
    """Reads labels against one scene (the whole scene names relation anchors)."""

    def __init__(self, scene: Scene, context: FeatureContext | None = None) -> None:
        self.scene = scene
        self.context = context or FeatureContext(scene)

    def denoted(
        self, words: QuestionWords, index: int, in_play: Sequence[SceneObject], pointed: str | None = None,
    ) -> frozenset[str] | None:
        """The ids among `in_play` that label `index` denotes, or None when it denotes
        nothing definite. `pointed`: the object the robot's gesture points at, where its
        id in the words means nothing here (it read the scene itself)."""
        about = topic(words.text, in_play)
        if about is None or not 0 <= index < len(words.labels):
            return None
        label = words.labels[index]
        objects = list(in_play)
        if about.kind in ("axis:x", "axis:y", "layer", "number"):
            return self._ordered(about, label, objects)
        if about.kind == "pointing":
            return self._pointing(words.text, label, objects, pointed)
        if about.kind == "relation":
            return self._relation(label, objects)
        named = [i for i, other in enumerate(words.labels) if not is_other(other)]
        if is_other(label):
            taken: set[str] = set()
            for i in named:
                picked = self._named(about, words, i, objects)
                if picked is None:
                    return None
                taken |= picked
            return frozenset(o.id for o in objects if o.id not in taken)
        return self._named(about, words, index, objects)

    # -- named values ---------------------------------------------------------------------

    def _named(self, about: Topic, words: QuestionWords, index: int,
               objects: list[SceneObject]) -> frozenset[str] | None:
        label = word_key(words.labels[index])
        if about.kind == "category":
            named = {word_key(w) for w in words.labels if not is_other(w)}
            return frozenset(o.id for o in objects if word_key(o.category) == label
                             or (word_key(o.category) not in named
                                 and (names_kind(label, o) or label in {word_key(v) for v in other_names(o)})))
        if about.kind == "attribute":
            return frozenset(o.id for o in objects if word_key(str(o.attributes.get(about.name, ""))) == label)
        if about.kind == "colour":
            named = {word_key(w) for w in words.labels if not is_other(w)}
            out = set()
            for obj in objects:
                colour = obj.attributes.get("color")
                if not isinstance(colour, str):
                    continue
                if word_key(colour) == label:
                    out.add(obj.id)
                elif word_key(colour) not in named and (basic_color(colour) or "") == label:
                    out.add(obj.id)  # "blue" takes the navy cup when no option says navy
            return frozenset(out)
        if about.kind == "region":
            if words.labels[index] not in REGIONS:
                return None
            return frozenset(o.id for o in objects if self.context.region(o) == words.labels[index])
        if about.kind == "support":
            return self._support(label, objects)
        return None

    def _support(self, label: str, objects: list[SceneObject]) -> frozenset[str] | None:
        if label == "on the table":
            return frozenset(o.id for o in objects if not o.rests_on and o.inside is None)
        relation, _, name = label.partition(" ")
        anchor = self.resolve_name(name)
        if anchor is None or relation not in ("in", "on"):
            return None
        if relation == "in":
            return frozenset(o.id for o in objects if o.inside == anchor.id)
        return frozenset(o.id for o in objects if o.inside is None and o.rests_on == (anchor.id,))

    # -- relations and pointing -----------------------------------------------------------

    def _relation(self, label: str, objects: list[SceneObject]) -> frozenset[str] | None:
        words = word_key(label)
        negated = words.startswith("not ")
        words = words.removeprefix("not ")
        if words.startswith("under "):
            anchor = self.resolve_name(words.removeprefix("under "))
            holds = None if anchor is None else {o.id for o in objects if o.id in anchor.rests_on}
        elif words.startswith("next to "):
            anchor = self.resolve_name(words.removeprefix("next to "))
            holds = None if anchor is None else {o.id for o in objects if self.context.next_to(o, anchor)}
        else:
            return None
        if holds is None:
            return None
        return frozenset(o.id for o in objects if (o.id in holds) != negated)

    def _pointing(self, text: str, label: str, objects: list[SceneObject],
                  pointed: str | None) -> frozenset[str] | None:
        if pointed is None:
            match = re.search(r"\(pointing at ([^)]+)\)", text)
            pointed = match.group(1).strip() if match else None
        if pointed is None or pointed not in {o.id for o in objects}:
            return None
        if label == "this one":
            return frozenset({pointed})
        if label == "another one":
            return frozenset(o.id for o in objects if o.id != pointed)
        return None

    def resolve_name(self, name: str) -> SceneObject | None:
        """The one object of the scene that a name such as "the blue bowl" picks, or None."""
        toks = tokens(name)
        if toks and toks[0] == "the":
            toks = toks[1:]
        categories = sorted({o.category for o in self.scene.objects}, key=lambda c: -len(tokens(c)))
        for category in categories:
            cat = tokens(category)
            if cat and toks[-len(cat):] == cat:
                same = [o for o in self.scene.objects if o.category == category]
                return single(self._modified(same, toks[:-len(cat)]))
        return None

    def _modified(self, same: list[SceneObject], modifier: list[str]) -> list[SceneObject]:
        if not modifier:
            return same
        said = " ".join(modifier)
        by_value = [o for o in same if any(word_key(v) == said for v in o.categorical().values())]
        if by_value:
            return by_value
        low_words, high_words = GENERIC_ENDS
        if modifier[0] in low_words | high_words:  # "the lowest-price book"
            for name in {k for o in same for k in o.ordinal()}:
                if tokens(name.replace("_", " ")) == modifier[1:] and all(name in o.ordinal() for o in same):
                    return extreme(same, [o.ordinal()[name] for o in same], modifier[0] in high_words, 0.0)
        if len(modifier) != 1:
            return []
        word = modifier[0]
        for name, (low, high) in NUMBER_ENDS.items():
            if word in low | high and all(name in o.ordinal() for o in same):
                return extreme(same, [o.ordinal()[name] for o in same], word in high, 0.0)
        for feature, scale in SPATIAL.items():
            if word in scale.low | scale.high:
                values = [float(v) if isinstance(v := self.context.value(o, feature), float) else 0.0
                          for o in same]
                gap = self.context.tolerance if feature.startswith("axis:") else 0.0
                return extreme(same, values, word in scale.high, gap)
        return []

    # -- ordered features -----------------------------------------------------------------

    def _ordered(self, about: Topic, label: str, objects: list[SceneObject]) -> frozenset[str] | None:
        if about.kind == "number":
            low, high = NUMBER_ENDS.get(about.name, GENERIC_ENDS)
            said = tokens(about.name.replace("_", " "))
            nouns = {*said, *(t + "s" for t in said)}
            scale = Scale(frozenset(low), frozenset(high), frozenset(nouns),
                           frozenset({"middle", "medium"}))
            values: list[float] = []
            for obj in objects:
                value = obj.ordinal().get(about.name)
                if value is None:
                    return None
                values.append(float(value))
            levels = cluster_levels(values, None)
        else:
            scale = SPATIAL[about.kind]
            values = []
            for obj in objects:
                place = self.context.value(obj, about.kind)
                if not isinstance(place, float):
                    return None
                values.append(place)
            tolerance = self.context.tolerance if about.kind.startswith("axis:") else None
            levels = cluster_levels(values, tolerance)
        generic = about.kind == "number" and about.name not in NUMBER_ENDS
        run = read_run(tokens(label), scale, generic=generic)
        if run is None:
            return None
        groups: list[list[str]] = [[] for _ in range(max(levels, default=-1) + 1)]
        for obj, level in zip(objects, levels, strict=True):
            groups[level].append(obj.id)
        return select_run(run, groups)


# -- ordered runs -------------------------------------------------------------------------------
