"""Enumeration, as INVIGORATE asks: point at one candidate at a time, "is it this one?".

Candidates are pointed at in their given order; when two remain, one question
settles both, so n candidates take (n+1)/2 - 1/n questions on average.
"""

from __future__ import annotations

from whichone.features.space import FAMILY_RANK, QuestionSpace, Split
from whichone.planners.base import Chooser, Problem, SplitPlanner, register


def pointing_chooser(space: QuestionSpace, last: int = 0) -> Chooser:
    """'Is it this one?', one candidate after another in id order; those in the mask `last`
    (the optimal planner's unsure ones, less likely meant) only once no other is left."""
    rank = (FAMILY_RANK["pointing"], 0, 0, 2)

    def choose(mask: int) -> Split:
        among = mask & ~last or mask
        bit = among & -among
        index = bit.bit_length() - 1
        return Split(f"point:{space.ids[index]}", (bit, mask ^ bit), (True, False), 0, rank)

    return choose


class EnumerationPlanner(SplitPlanner):
    name = "enumeration"
    families = frozenset({"pointing"})

    def prepare(self, space: QuestionSpace, problem: Problem) -> tuple[Chooser, bool, list[str]]:
        return pointing_chooser(space), False, []


register("enumeration", "INVIGORATE-style pointing: 'is it this one?', one candidate at a time",
         EnumerationPlanner)
