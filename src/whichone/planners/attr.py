"""POMDP-ATTR's question space: basic colour names and the 9 regions of the table.

No height, no other attribute: stacked scenes defeat it, as the study found. It asks
the most informative of those questions and points at single objects only when none
of them splits the candidates.
"""

from __future__ import annotations

from functools import cache

from whichone.features.space import QuestionSpace, Split
from whichone.planners.base import Chooser, Problem, SplitPlanner, register
from whichone.planners.enumeration import pointing_chooser
from whichone.planners.greedy import greedy_key


def attr_chooser(space: QuestionSpace) -> Chooser:
    point = pointing_chooser(space)

    @cache
    def choose(mask: int) -> Split:
        total = mask.bit_count()
        splits = [s for s in space.splits(mask, one_pointing=True) if not s.feature.startswith("point:")]
        if not splits:
            return point(mask)
        return min(splits, key=lambda s: greedy_key(s, total))

    return choose


class AttrPlanner(SplitPlanner):
    name = "attr"
    families = frozenset({"basic_color", "region", "pointing"})

    def prepare(self, space: QuestionSpace, problem: Problem) -> tuple[Chooser, bool, list[str]]:
        return attr_chooser(space), False, []


register("attr", "POMDP-ATTR's questions: basic colours and 9 table regions, then pointing",
         AttrPlanner)
