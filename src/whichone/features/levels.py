"""Group coordinates that line up into levels (columns, rows, layers).

Values whose gaps stay within `tolerance` form one level (single linkage along one
axis), so a slightly crooked row still reads as one row. Levels are always computed
over the candidates still in play: removing objects can only split levels.
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import combinations
from math import comb

DEFAULT_TOLERANCE = 0.02
"""Metres: coordinates closer than this (gap to the neighbour) belong to one level."""
MAX_CUT_SETS = 5000
"""Most ways to cut a line into one number of runs: all of C(levels-1, parts-1) grows past
hundreds of millions for 8 options over 64 levels, and each is tried at every search node."""


def cluster_levels(values: Sequence[float], tolerance: float | None) -> list[int]:
    """The level index (0 = lowest) of each value; `None` tolerance = exact equality."""
    if not values:
        return []
    order = sorted(range(len(values)), key=lambda i: values[i])
    levels = [0] * len(values)
    level = 0
    previous = values[order[0]]
    for i in order:
        gap = values[i] - previous
        if (tolerance is None and gap > 0) or (tolerance is not None and gap > tolerance):
            level += 1
        levels[i] = level
        previous = values[i]
    return levels


def contiguous_runs(levels: int, max_parts: int, limit: int = 64) -> list[tuple[tuple[int, int], ...]]:
    """Every way to cut `levels` ordered levels into 2..max_parts contiguous runs.

    Each result is a tuple of (first, last) level ranges. Beyond `limit` levels, or
    beyond `MAX_CUT_SETS` ways for one number of runs, only cuts near the balanced points
    are kept (the nearer, the more runs), so long lines and many options stay tractable.
    """
    if levels < 2:
        return []
    out: list[tuple[tuple[int, int], ...]] = []
    for parts in range(2, min(max_parts, levels) + 1):
        for cuts in _cut_sets(levels, parts, limit):
            bounds = (0, *cuts, levels)
            out.append(tuple((bounds[j], bounds[j + 1] - 1) for j in range(parts)))
    return out


def _cut_sets(levels: int, parts: int, limit: int) -> list[tuple[int, ...]]:
    if levels <= limit and comb(levels - 1, parts - 1) <= MAX_CUT_SETS:
        return _combinations(range(1, levels), parts - 1)
    for window in (2, 1, 0):
        near = sorted(
            {
                c
                for j in range(1, parts)
                for c in range(round(j * levels / parts) - window, round(j * levels / parts) + window + 1)
                if 0 < c < levels
            }
        )
        if comb(len(near), parts - 1) <= MAX_CUT_SETS:
            break
    return _combinations(near, parts - 1)


def _combinations(items: Sequence[int] | range, r: int) -> list[tuple[int, ...]]:
    return list(combinations(items, r))
