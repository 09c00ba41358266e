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


# -- vocabulary -------------------------------------------------------------------------------

_ORDINALS = {w: i + 1 for i, w in enumerate((
    "first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth",
    "eleventh", "twelfth", "thirteenth", "fourteenth", "fifteenth", "sixteenth", "seventeenth",
    "eighteenth", "nineteenth", "twentieth"))}
_ORDINAL_DIGITS = re.compile(r"^(\d+)(st|nd|rd|th)$")


@dataclass(frozen=True)
class _Scale:
    """Words for the two ends of an ordered feature and for its levels."""

    low: frozenset[str]
    high: frozenset[str]
    nouns: frozenset[str]
    middle: frozenset[str] = frozenset({"middle"})


_SPATIAL = {
    "axis:x": _Scale(frozenset({"left", "leftmost"}), frozenset({"right", "rightmost"}),
                     frozenset({"column", "columns"})),
    "axis:y": _Scale(frozenset({"front", "frontmost", "nearest"}), frozenset({"back", "furthest"}),
                     frozenset({"row", "rows"})),
    "layer": _Scale(frozenset({"bottom", "lower", "lowest"}), frozenset({"top", "upper", "highest"}),
                    frozenset({"layer", "layers"})),
}
_NUMBER_ENDS = {
    "size": ({"small", "smaller", "smallest"}, {"large", "larger", "largest", "big", "bigger", "biggest"}),
    "height": ({"short", "shorter", "shortest", "low", "lower", "lowest"},
               {"tall", "taller", "tallest", "high", "higher", "highest", "greatest"}),
    "weight": ({"light", "lighter", "lightest"}, {"heavy", "heavier", "heaviest"}),
    "length": ({"short", "shorter", "shortest"}, {"long", "longer", "longest", "greatest"}),
    "width": ({"narrow", "narrower", "narrowest"}, {"wide", "wider", "widest", "greatest"}),
}
_GENERIC_ENDS = ({"low", "lower", "lowest", "least"}, {"high", "higher", "highest", "most"})
_REGIONS = frozenset(f"{r}-{c}" for r in ("front", "middle", "back") for c in ("left", "centre", "right")) | {
    "middle"}
_OTHER = {"something else", "somewhere else", "another part of the table", "another one"}


def _tokens(text: str) -> list[str]:
    return re.sub(r"[^a-z0-9]+", " ", text.lower()).split()


def _ordinal(token: str) -> int | None:
    if token in _ORDINALS:
        return _ORDINALS[token]
    match = _ORDINAL_DIGITS.match(token)
    return int(match.group(1)) if match else None


def _count(token: str) -> int | None:
    return int(token) if token.isdigit() else None


def _key(text: str) -> str:
    return " ".join(_tokens(text))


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
    head = _key(text.split(":", 1)[0].split("?", 1)[0])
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
        if _key(key) == said or (key == "color" and said == "colour"):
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
        named = [i for i, other in enumerate(words.labels) if not _is_other(other)]
        if _is_other(label):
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
        label = _key(words.labels[index])
        if about.kind == "category":
            named = {_key(w) for w in words.labels if not _is_other(w)}
            return frozenset(o.id for o in objects if _key(o.category) == label
                             or (_key(o.category) not in named
                                 and (_names_kind(label, o) or label in {_key(v) for v in other_names(o)})))
        if about.kind == "attribute":
            return frozenset(o.id for o in objects if _key(str(o.attributes.get(about.name, ""))) == label)
        if about.kind == "colour":
            named = {_key(w) for w in words.labels if not _is_other(w)}
            out = set()
            for obj in objects:
                colour = obj.attributes.get("color")
                if not isinstance(colour, str):
                    continue
                if _key(colour) == label:
                    out.add(obj.id)
                elif _key(colour) not in named and (basic_color(colour) or "") == label:
                    out.add(obj.id)  # "blue" takes the navy cup when no option says navy
            return frozenset(out)
        if about.kind == "region":
            if words.labels[index] not in _REGIONS:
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
        words = _key(label)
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
        toks = _tokens(name)
        if toks and toks[0] == "the":
            toks = toks[1:]
        categories = sorted({o.category for o in self.scene.objects}, key=lambda c: -len(_tokens(c)))
        for category in categories:
            cat = _tokens(category)
            if cat and toks[-len(cat):] == cat:
                same = [o for o in self.scene.objects if o.category == category]
                return _single(self._modified(same, toks[:-len(cat)]))
        return None

    def _modified(self, same: list[SceneObject], modifier: list[str]) -> list[SceneObject]:
        if not modifier:
            return same
        said = " ".join(modifier)
        by_value = [o for o in same if any(_key(v) == said for v in o.categorical().values())]
        if by_value:
            return by_value
        low_words, high_words = _GENERIC_ENDS
        if modifier[0] in low_words | high_words:  # "the lowest-price book"
            for name in {k for o in same for k in o.ordinal()}:
                if _tokens(name.replace("_", " ")) == modifier[1:] and all(name in o.ordinal() for o in same):
                    return _extreme(same, [o.ordinal()[name] for o in same], modifier[0] in high_words, 0.0)
        if len(modifier) != 1:
            return []
        word = modifier[0]
        for name, (low, high) in _NUMBER_ENDS.items():
            if word in low | high and all(name in o.ordinal() for o in same):
                return _extreme(same, [o.ordinal()[name] for o in same], word in high, 0.0)
        for feature, scale in _SPATIAL.items():
            if word in scale.low | scale.high:
                values = [float(v) if isinstance(v := self.context.value(o, feature), float) else 0.0
                          for o in same]
                gap = self.context.tolerance if feature.startswith("axis:") else 0.0
                return _extreme(same, values, word in scale.high, gap)
        return []

    # -- ordered features -----------------------------------------------------------------

    def _ordered(self, about: Topic, label: str, objects: list[SceneObject]) -> frozenset[str] | None:
        if about.kind == "number":
            low, high = _NUMBER_ENDS.get(about.name, _GENERIC_ENDS)
            said = _tokens(about.name.replace("_", " "))
            nouns = {*said, *(t + "s" for t in said)}
            scale = _Scale(frozenset(low), frozenset(high), frozenset(nouns),
                           frozenset({"middle", "medium"}))
            values: list[float] = []
            for obj in objects:
                value = obj.ordinal().get(about.name)
                if value is None:
                    return None
                values.append(float(value))
            levels = cluster_levels(values, None)
        else:
            scale = _SPATIAL[about.kind]
            values = []
            for obj in objects:
                place = self.context.value(obj, about.kind)
                if not isinstance(place, float):
                    return None
                values.append(place)
            tolerance = self.context.tolerance if about.kind.startswith("axis:") else None
            levels = cluster_levels(values, tolerance)
        generic = about.kind == "number" and about.name not in _NUMBER_ENDS
        run = _read_run(_tokens(label), scale, generic=generic)
        if run is None:
            return None
        groups: list[list[str]] = [[] for _ in range(max(levels, default=-1) + 1)]
        for obj, level in zip(objects, levels, strict=True):
            groups[level].append(obj.id)
        return _select_run(run, groups)


# -- ordered runs -------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Run:
    """Items lo..hi (1-based) counted from `end`, or the middle `lo` items; in objects or levels."""

    end: str  # low, high, middle
    lo: int
    hi: int
    levels: bool


def _read_run(toks: list[str], scale: _Scale, generic: bool) -> _Run | None:
    """The run a label names, from its tokens ("one of the 3 on the left", "the 2nd or 3rd
    row from the front", "the middle 2 columns", "second smallest size")."""
    if toks[:3] == ["one", "of", "the"]:
        toks = toks[3:]
    elif toks[:1] == ["the"]:
        toks = toks[1:]
    if not toks:
        return None
    if toks[0] == "medium":  # "medium-sized": the middle one of three
        return _Run("middle", 1, 1, False) if len(toks) == 2 else None
    levels = bool(scale.nouns & set(toks)) or generic
    body = [t for t in toks if t not in scale.nouns]
    if body[:1] and body[0] in scale.middle:
        if len(body) == 1:
            return _Run("middle", 1, 1, levels)
        k = _count(body[1])
        return _Run("middle", k, k, levels) if k is not None and len(body) == 2 else None
    end, rest = _end_of(body, scale)
    if end is None:
        return None
    if not rest:
        return _Run(end, 1, 1, levels)
    if len(rest) == 1:
        k = _count(rest[0])
        if k is not None:
            return _Run(end, 1, k, levels)
        n = _ordinal(rest[0])
        return _Run(end, n, n, levels) if n is not None else None
    if len(rest) == 3 and rest[1] in ("or", "to"):
        lo, hi = _ordinal(rest[0]), _ordinal(rest[2])
        if lo is None or hi is None or hi <= lo or (rest[1] == "or") != (hi == lo + 1):
            return None
        return _Run(end, lo, hi, levels)
    return None


def _end_of(body: list[str], scale: _Scale) -> tuple[str | None, list[str]]:
    """Which end the words count from, and the words before it ("2nd", "3 ... on the")."""
    if not body:
        return None, []
    last = body[-1]
    end = "low" if last in scale.low else "high" if last in scale.high else None
    if end is None:
        return None, []
    rest = body[:-1]
    if rest[-2:] in (["from", "the"], ["on", "the"], ["at", "the"]):
        rest = rest[:-2]
    return end, rest


def _select_run(run: _Run, groups: list[list[str]]) -> frozenset[str] | None:
    """The objects of a run over level `groups` (low to high). Counted in objects, a run
    whose edge falls inside a level (two objects level with each other) denotes nothing."""
    sizes = [len(g) for g in groups]
    total = len(groups) if run.levels else sum(sizes)
    if run.end == "middle":
        k = run.lo
        if k > total or (total - k) % 2:
            return None
        first, last = (total - k) // 2, (total - k) // 2 + k - 1
    elif run.end == "low":
        first, last = run.lo - 1, run.hi - 1
    else:
        first, last = total - run.hi, total - run.lo
    if first < 0 or last >= total or first > last:
        return None
    if run.levels:
        return frozenset(i for g in groups[first:last + 1] for i in g)
    edges = {0}
    running = 0
    for size in sizes:
        running += size
        edges.add(running)
    if first not in edges or last + 1 not in edges:
        return None
    ordered = [i for g in groups for i in g]
    return frozenset(ordered[first:last + 1])


def _names_kind(label: str, obj: SceneObject) -> bool:
    """Whether a category label names `obj`'s kind in other words: its head noun ("juice"
    of "orange juice"), or its category with one of its values before it ("orange juice"
    of a juice whose colour is orange). Only where no option names its category itself."""
    said, kind = _tokens(label), _tokens(obj.category)
    if not said or not kind or said == kind:
        return False
    if len(kind) > len(said) and kind[-len(said):] == said:
        return True
    values = {_key(str(v)) for v in obj.categorical().values()}
    return len(said) > len(kind) and said[-len(kind):] == kind and " ".join(said[:-len(kind)]) in values


def _is_other(label: str) -> bool:
    return label in _OTHER or label.startswith("another ")


def _single(objects: list[SceneObject]) -> SceneObject | None:
    return objects[0] if len(objects) == 1 else None


def _extreme(objects: list[SceneObject], values: list[float], high: bool, gap: float) -> list[SceneObject]:
    """The object alone at the low (or high) end: every other value beyond `gap` from it."""
    if not objects:
        return []
    best = max(values) if high else min(values)
    at_end = [o for o, v in zip(objects, values, strict=True) if abs(v - best) <= gap]
    return at_end if len(at_end) == 1 else []
