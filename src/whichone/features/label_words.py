"""The label reader's own vocabulary and its reading of ordered runs ("second from the left",
"the two largest"): kept apart from `whichone.phrasing`, which writes the labels, so a wrong
label is caught instead of agreeing with itself."""

from __future__ import annotations

import re
from dataclasses import dataclass

from whichone.scene import SceneObject

ORDINALS = {w: i + 1 for i, w in enumerate((
    "first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth",
    "eleventh", "twelfth", "thirteenth", "fourteenth", "fifteenth", "sixteenth", "seventeenth",
    "eighteenth", "nineteenth", "twentieth"))}
ORDINAL_DIGITS = re.compile(r"^(\d+)(st|nd|rd|th)$")


@dataclass(frozen=True)
class Scale:
    """Words for the two ends of an ordered feature and for its levels."""

    low: frozenset[str]
    high: frozenset[str]
    nouns: frozenset[str]
    middle: frozenset[str] = frozenset({"middle"})


SPATIAL = {
    "axis:x": Scale(frozenset({"left", "leftmost"}), frozenset({"right", "rightmost"}),
                     frozenset({"column", "columns"})),
    "axis:y": Scale(frozenset({"front", "frontmost", "nearest"}), frozenset({"back", "furthest"}),
                     frozenset({"row", "rows"})),
    "layer": Scale(frozenset({"bottom", "lower", "lowest"}), frozenset({"top", "upper", "highest"}),
                    frozenset({"layer", "layers"})),
}
NUMBER_ENDS = {
    "size": ({"small", "smaller", "smallest"}, {"large", "larger", "largest", "big", "bigger", "biggest"}),
    "height": ({"short", "shorter", "shortest", "low", "lower", "lowest"},
               {"tall", "taller", "tallest", "high", "higher", "highest", "greatest"}),
    "weight": ({"light", "lighter", "lightest"}, {"heavy", "heavier", "heaviest"}),
    "length": ({"short", "shorter", "shortest"}, {"long", "longer", "longest", "greatest"}),
    "width": ({"narrow", "narrower", "narrowest"}, {"wide", "wider", "widest", "greatest"}),
}
GENERIC_ENDS = ({"low", "lower", "lowest", "least"}, {"high", "higher", "highest", "most"})
REGIONS = frozenset(f"{r}-{c}" for r in ("front", "middle", "back") for c in ("left", "centre", "right")) | {
    "middle"}
OTHER = {"something else", "somewhere else", "another part of the table", "another one"}


def tokens(text: str) -> list[str]:
    return re.sub(r"[^a-z0-9]+", " ", text.lower()).split()


def ordinal(token: str) -> int | None:
    if token in ORDINALS:
        return ORDINALS[token]
    match = ORDINAL_DIGITS.match(token)
    return int(match.group(1)) if match else None


def count(token: str) -> int | None:
    return int(token) if token.isdigit() else None


def word_key(text: str) -> str:
    return " ".join(tokens(text))


@dataclass(frozen=True)
class Run:
    """Items lo..hi (1-based) counted from `end`, or the middle `lo` items; in objects or levels."""

    end: str  # low, high, middle
    lo: int
    hi: int
    levels: bool


def read_run(toks: list[str], scale: Scale, generic: bool) -> Run | None:
    """The run a label names, from its tokens ("one of the 3 on the left", "the 2nd or 3rd
    row from the front", "the middle 2 columns", "second smallest size")."""
    if toks[:3] == ["one", "of", "the"]:
        toks = toks[3:]
    elif toks[:1] == ["the"]:
        toks = toks[1:]
    if not toks:
        return None
    if toks[0] == "medium":  # "medium-sized": the middle one of three
        return Run("middle", 1, 1, False) if len(toks) == 2 else None
    levels = bool(scale.nouns & set(toks)) or generic
    body = [t for t in toks if t not in scale.nouns]
    if body[:1] and body[0] in scale.middle:
        if len(body) == 1:
            return Run("middle", 1, 1, levels)
        k = count(body[1])
        return Run("middle", k, k, levels) if k is not None and len(body) == 2 else None
    end, rest = end_of(body, scale)
    if end is None:
        return None
    if not rest:
        return Run(end, 1, 1, levels)
    if len(rest) == 1:
        k = count(rest[0])
        if k is not None:
            return Run(end, 1, k, levels)
        n = ordinal(rest[0])
        return Run(end, n, n, levels) if n is not None else None
    if len(rest) == 3 and rest[1] in ("or", "to"):
        lo, hi = ordinal(rest[0]), ordinal(rest[2])
        if lo is None or hi is None or hi <= lo or (rest[1] == "or") != (hi == lo + 1):
            return None
        return Run(end, lo, hi, levels)
    return None


def end_of(body: list[str], scale: Scale) -> tuple[str | None, list[str]]:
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


def select_run(run: Run, groups: list[list[str]]) -> frozenset[str] | None:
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


def names_kind(label: str, obj: SceneObject) -> bool:
    """Whether a category label names `obj`'s kind in other words: its head noun ("juice"
    of "orange juice"), or its category with one of its values before it ("orange juice"
    of a juice whose colour is orange). Only where no option names its category itself."""
    said, kind = tokens(label), tokens(obj.category)
    if not said or not kind or said == kind:
        return False
    if len(kind) > len(said) and kind[-len(said):] == said:
        return True
    values = {word_key(str(v)) for v in obj.categorical().values()}
    return len(said) > len(kind) and said[-len(kind):] == kind and " ".join(said[:-len(kind)]) in values


def is_other(label: str) -> bool:
    return label in OTHER or label.startswith("another ")


def single(objects: list[SceneObject]) -> SceneObject | None:
    return objects[0] if len(objects) == 1 else None


def extreme(objects: list[SceneObject], values: list[float], high: bool, gap: float) -> list[SceneObject]:
    """The object alone at the low (or high) end: every other value beyond `gap` from it."""
    if not objects:
        return []
    best = max(values) if high else min(values)
    at_end = [o for o, v in zip(objects, values, strict=True) if abs(v - best) <= gap]
    return at_end if len(at_end) == 1 else []
