"""Questions in mask form: the `Split` value, bit helpers, and the generators of splits.

A planner's search visits thousands of candidate sets, so questions are made as cheap
`Split` tuples over bit masks (bit i = candidate i); `QuestionSpace` decides which
features to ask and turns the chosen split into a `Question`.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from functools import lru_cache
from itertools import combinations
from typing import NamedTuple

from whichone.features.colors import basic_color
from whichone.features.levels import cluster_levels, contiguous_runs
from whichone.scene import Scene

FAMILY_RANK = {
    "category": 0, "attribute": 1, "ordinal": 2, "spatial": 3, "relation": 4,
    "basic_color": 5, "region": 6, "pointing": 7,
}
ALL_FAMILIES = frozenset(FAMILY_RANK)
SPATIAL_FEATURES = ("layer", "axis:y", "axis:x")  # the study's order: layer, row, column
MAX_VALUES_FOR_PAIRS = 12  # beyond this many values, "other" options single out one value
DEAD_KEPT = 2  # sets remembered per feature where it has one value: a chain needs the last


class Split(NamedTuple):
    """A question in mask form. `spec[j]` says what option j means (values, run or flag).

    A named tuple, not a dataclass: planners make hundreds of thousands of them.
    """

    feature: str
    parts: tuple[int, ...]
    spec: tuple[object, ...]
    levels: int
    rank: tuple[int, ...]


DERIVED_FEATURES = {"basic_color": "attr:color"}
"""Feature -> the feature its values are computed from."""


def placement_features(scene: Scene) -> frozenset[str]:
    """Features that hang on absolute coordinates (the table's thirds, a distance for
    "next to"): meaningless when a reader laid the objects out from words."""
    return frozenset({"region", *(f"next_to:{o.id}" for o in scene.objects)})


_BIT_BYTES = bytes.maketrans(b"01", b"\x00\x01")


def flags(mask: int) -> bytes:
    """The bits of `mask` as bytes 0/1, bit i at position i: `compress` picks by them at C speed."""
    return bin(mask)[:1:-1].encode("ascii").translate(_BIT_BYTES)


def bits(mask: int) -> Iterator[int]:
    """Indices of the set bits of `mask`, lowest first."""
    while mask:
        low = mask & -mask
        yield low.bit_length() - 1
        mask ^= low


@lru_cache(maxsize=4096)
def _runs(levels: int, max_parts: int) -> tuple[tuple[tuple[tuple[int, int], ...], tuple[int, ...], int], ...]:
    """Each way to cut `levels` into runs, with its cut points (0, ..., levels) and the
    number of runs spanning several levels (less natural to name)."""
    table = []
    for runs in contiguous_runs(levels, max_parts):
        cuts = (0, *(last + 1 for _, last in runs))
        table.append((runs, cuts, sum(1 for first, last in runs if last > first)))
    return tuple(table)


def categorical_splits(
    feature: str, sub: int, values: list[str | None], index: list[int], mask: int,
    k: int, costs: Sequence[int], below: int, mark_dead: Callable[[str, int], None],
) -> Iterator[Split]:
    """The questions "which value of `feature`?" over the candidates in `index`: every
    value its own option when they fit, else some values against "another one"."""
    groups: dict[str, int] = {}
    for i in index:
        value = values[i]
        if value is None:
            return  # the feature says nothing about one candidate: cannot ask it
        groups[value] = groups.get(value, 0) | (1 << i)
    m = len(groups)
    if m < 2:
        mark_dead(feature, mask)
        return
    n = len(index)
    family = FAMILY_RANK[family_of(feature)]
    ordered = list(groups)
    sizes = {v: groups[v].bit_count() for v in ordered}
    if m <= k and n + sum(costs[sizes[v]] for v in ordered) < below:
        yield Split(feature, tuple(groups[v] for v in ordered), tuple((v,) for v in ordered), 0,
                    (family, sub, 0, m))
    most = min(k - 1, m - 2) if m <= MAX_VALUES_FOR_PAIRS else 1
    hue = {v: basic_color(v) for v in ordered} if feature == "attr:color" else {}
    kinds = kinds_named_by_heads(tuple(ordered)) if feature == "category" else {}
    for j in range(1, most + 1):
        for chosen in combinations(ordered, j):
            if hue and names_a_hue_left_over(chosen, ordered, hue):
                continue
            if kinds and names_a_kind_left_over(chosen, kinds):
                continue
            picked_size = sum(sizes[v] for v in chosen)
            if n + sum(costs[sizes[v]] for v in chosen) + costs[n - picked_size] >= below:
                continue
            picked = 0
            for v in chosen:
                picked |= groups[v]
            rest = tuple(v for v in ordered if v not in chosen)
            yield Split(
                feature,
                (*(groups[v] for v in chosen), mask & ~picked),
                (*((v,) for v in chosen), rest),
                0,
                (family, sub, 1, j + 1),
            )

def ordered_splits(
    feature: str, sub: int, numbers: list[float | None], index: list[int], mask: int,
    k: int, costs: Sequence[int], below: int, tolerance: float | None,
    mark_dead: Callable[[str, int], None],
) -> Iterator[Split]:
    """The questions that cut the levels of a numeric `feature` into runs (rows, layers,
    ordinals); `tolerance` clusters nearby positions into one level."""
    present: list[float] = []
    for i in index:
        value = numbers[i]
        if value is None:
            return
        present.append(value)
    levels = cluster_levels(present, tolerance)
    m = max(levels) + 1
    if m < 2:
        if min(present) == max(present):  # one value: no subset has two levels either
            mark_dead(feature, mask)
        return
    level_masks = [0] * m
    for i, level in zip(index, levels, strict=True):
        level_masks[level] |= 1 << i
    prefix = [0]
    for level_mask in level_masks:
        prefix.append(prefix[-1] | level_mask)
    count = [p.bit_count() for p in prefix]
    n = count[m]
    family = FAMILY_RANK[family_of(feature)]
    full = prefix[m]
    for runs, cuts, composite in _runs(m, k):
        if len(runs) == 2:
            c = cuts[1]
            if n + costs[count[c]] + costs[n - count[c]] >= below:
                continue
            low = prefix[c]
            parts: tuple[int, ...] = (low, full ^ low)
        elif len(runs) == 3:
            c1, c2 = cuts[1], cuts[2]
            if n + costs[count[c1]] + costs[count[c2] - count[c1]] + costs[n - count[c2]] >= below:
                continue
            low, high = prefix[c1], prefix[c2]
            parts = (low, high ^ low, full ^ high)
        else:
            if n + sum(costs[count[cuts[j + 1]] - count[cuts[j]]]
                       for j in range(len(runs))) >= below:
                continue
            parts = tuple(prefix[cuts[j + 1]] ^ prefix[cuts[j]] for j in range(len(runs)))
        yield Split(feature, parts, runs, m, (family, sub, composite, len(runs)))


def names_a_hue_left_over(chosen: tuple[str, ...], values: list[str], hue: dict[str, str | None]) -> bool:
    """Whether a named colour is also the hue of a colour left to "another colour": asked
    "blue or another colour?", a person wanting the navy cup says "blue"."""
    named = set(chosen)
    return any(hue[v] in named for v in values if v not in named)


@lru_cache(maxsize=4096)
def kinds_named_by_heads(values: tuple[str, ...]) -> dict[str, frozenset[str]]:
    """Each category that ends another one ("bottle" of "water bottle"), with those it ends:
    a compound is a kind of its head (a spray can is a can), so the head's name is true of it."""
    out: dict[str, frozenset[str]] = {}
    for head in values:
        longer = frozenset(v for v in values if v.endswith(f" {head}"))
        if longer:
            out[head] = longer
    return out


def names_a_kind_left_over(chosen: tuple[str, ...], kinds: dict[str, frozenset[str]]) -> bool:
    """Whether a named category also names a category left to "something else": asked
    "bottle, can or something else?", a person wanting the water bottle says "bottle"."""
    named = set(chosen)
    return any(not kinds[v] <= named for v in chosen if v in kinds)


def family_of(feature: str) -> str:
    kind = feature.partition(":")[0]
    return {
        "category": "category", "attr": "attribute", "ordinal": "ordinal", "axis": "spatial",
        "layer": "spatial", "support": "relation", "under": "relation", "next_to": "relation",
        "basic_color": "basic_color", "region": "region", "point": "pointing",
    }[kind]
