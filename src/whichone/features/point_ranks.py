"""Where a pointed-at candidate lies among the others: its rank along each axis.

"Is it this one?" names the object by where it stands among the candidates still in play
("the second from the left"); a chain of such questions over a thousand candidates asks
for ranks a thousand times, so each axis is sorted once here.
"""

from __future__ import annotations

import operator
from bisect import bisect_right
from collections.abc import Sequence
from itertools import compress
from typing import NamedTuple

from whichone.features.question import POINT_AXES, point_ranks
from whichone.features.splits import bits, flags
from whichone.features.values import FeatureContext
from whichone.scene import SceneObject


class _AxisTable(NamedTuple):
    """Candidates along one axis: sorted order, values in that order and by candidate, and
    each distinct value (ascending) with the mask of candidates at it."""

    order: list[int]
    ordered: list[float]
    values: list[float]
    distinct: list[float]
    groups: list[int]


FEW_VALUES = 64


class PointRanks:
    """Ranks of candidates (by index into `objects`) among any subset of them."""

    def __init__(self, objects: Sequence[SceneObject], context: FeatureContext) -> None:
        self.objects = tuple(objects)
        self.n = len(self.objects)
        self.context = context
        self._tables: dict[str, _AxisTable | None] = {}
        self._memo: tuple[int, int, tuple[int, int, int]] | None = None

    def ranks(self, mask: int, target: int) -> tuple[int, int, int]:
        """`point_ranks` of candidate `target` among those in `mask`, without sorting them again.

        A chain of pointing questions over a thousand candidates asks this a thousand times,
        so each axis is sorted once and every question filters and counts at C speed.
        """
        memo = self._memo
        if memo is not None and memo[0] == mask and memo[1] == target:
            return memo[2]
        in_mask = flags(mask).ljust(self.n, b"\x00")
        found: list[int] = []
        for axis in POINT_AXES:
            table = self._table(axis)
            if table is None:  # some candidate has no value on this axis: the slow, general way
                in_play = [self.objects[i] for i in bits(mask)]
                ranks = point_ranks(in_play, self.context)[in_play.index(self.objects[target])]
                self._memo = (mask, target, ranks)
                return ranks
            tolerance = self.context.tolerance if axis.startswith("axis:") else None
            value = table.values[target]
            if len(table.distinct) <= FEW_VALUES:  # few values (rows, layers): one AND each
                present = [v for v, group in zip(table.distinct, table.groups, strict=True)
                           if v <= value and group & mask]
            else:  # many values (a long row): pick the candidates at C speed
                end = bisect_right(table.ordered, value)  # only what lies up to it counts
                if table.ordered[0] == table.ordered[end - 1]:
                    found.append(0)  # nothing lies before it on this axis
                    continue
                picked = operator.itemgetter(*table.order[:end])(in_mask)  # end > 1 here: a tuple
                present = list(compress(table.ordered[:end], picked))
            if tolerance is not None:
                found.append(sum(map(tolerance.__lt__, map(operator.sub, present[1:], present[:-1]))))
            else:
                found.append(sum(map(operator.lt, present[:-1], present[1:])))
        ranks = (found[0], found[1], found[2])
        self._memo = (mask, target, ranks)
        return ranks

    def _table(self, axis: str) -> _AxisTable | None:
        """The candidates sorted along `axis` (None if one has no value there)."""
        if axis not in self._tables:
            raw = [self.context.value(o, axis) for o in self.objects]
            values = [v for v in raw if isinstance(v, float)]
            if len(values) != len(raw):
                self._tables[axis] = None
            else:
                order = sorted(range(self.n), key=values.__getitem__)
                groups: dict[float, int] = {}
                for i in order:
                    groups[values[i]] = groups.get(values[i], 0) | (1 << i)
                self._tables[axis] = _AxisTable(order, [values[i] for i in order], values,
                                                list(groups), list(groups.values()))
        return self._tables[axis]
