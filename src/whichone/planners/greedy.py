"""Greedy: at each node, the question of maximal information gain.

Fast enough for thousands of objects; ties go to fewer options, then the more
natural feature (category before colour before position before pointing).
"""

from __future__ import annotations

import math
from functools import cache

from whichone.errors import RequestError
from whichone.features.space import QuestionSpace, Split
from whichone.planners.base import Chooser, Problem, SplitPlanner, register


def information_gain(split: Split, total: int) -> float:
    """Entropy (bits) of the answer when every candidate is equally likely."""
    gain = 0.0
    for part in split.parts:
        p = part.bit_count() / total
        gain -= p * math.log2(p)
    return gain


def greedy_key(split: Split, total: int) -> tuple[float, int, tuple[int, ...]]:
    return (-round(information_gain(split, total), 9), len(split.parts), split.rank)


def greedy_chooser(space: QuestionSpace) -> Chooser:
    """Choose by `greedy_key`, remembering each set's choice."""

    @cache
    def choose(mask: int) -> Split:
        splits = space.splits(mask, one_pointing=True)  # pointing questions all tie here
        if not splits:
            raise RequestError(f"no question of the families {', '.join(sorted(space.families))} "
                               f"separates {_listing(sorted(space.members(mask)))}")
        total = mask.bit_count()
        return min(splits, key=lambda s: greedy_key(s, total))

    return choose


def _listing(ids: list[str], shown: int = 8) -> str:
    more = len(ids) - shown
    return ", ".join(ids[:shown]) + (f" and {more} more" if more > 0 else "")


class GreedyPlanner(SplitPlanner):
    name = "greedy"

    def prepare(self, space: QuestionSpace, problem: Problem) -> tuple[Chooser, bool, list[str]]:
        return greedy_chooser(space), False, []


register("greedy", "the most informative question at each step (fast, for large scenes)",
         GreedyPlanner)
