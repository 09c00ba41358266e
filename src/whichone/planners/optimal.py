"""Optimal: the tree with the fewest expected questions, found exactly.

Cost of a candidate set S = the total depth of its leaves, each weighted by how likely
it is meant (expected questions x the total weight): a candidate grounding kept unsure
weighs less than one that fits (`Problem.unsure_weight`), every other one the same.
Memoised branch and bound over candidate sets:

- lower bound: the least weighted depth any tree with at most k-way questions can have
  for the leaves of S (a complete k-ary tree when all weigh the same, else k-ary Huffman
  over their weights), so a split whose children's bounds already reach the best cost
  found is never explored, and a set that meets its bound stops;
- splits are tried most balanced first, so the first tree found is already good.

Among trees of equal cost it keeps, at every node, the most natural question. Past the
time budget it stops, completes the tree greedily where the search had not finished,
and returns the best of that and of every baseline tree, saying it is not proven.
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Generator, Iterable
from functools import cache

from whichone.features.space import ALL_FAMILIES, QuestionSpace, Split
from whichone.planners.attr import attr_chooser
from whichone.planners.base import Chooser, Problem, SplitPlanner, register, tree_cost
from whichone.planners.enumeration import pointing_chooser
from whichone.planners.greedy import greedy_chooser


@cache
def min_total_depth(n: int, k: int) -> int:
    """Least total leaf depth of a tree with n leaves and at most k children per node."""
    if n <= 1:
        return 0
    depth, capacity = 0, 1
    while capacity < n:
        capacity *= k
        depth += 1
    return n * depth - (capacity - n) // (k - 1)


@cache
def min_weighted_depth(fits: int, unsure: int, fit_weight: int, unsure_weight: int, k: int) -> int:
    """Least weighted leaf depth of a tree with at most k children per node over `fits`
    leaves of one weight and `unsure` of another: k-ary Huffman, zero-weight leaves
    padding the count so that every merge takes k."""
    n = fits + unsure
    if n <= 1:
        return 0
    heap = [fit_weight] * fits + [unsure_weight] * unsure + [0] * (-(n - 1) % (k - 1))
    heapq.heapify(heap)
    total = 0
    while len(heap) > 1:
        merged = sum(heapq.heappop(heap) for _ in range(min(k, len(heap))))
        total += merged
        heapq.heappush(heap, merged)
    return total


Step = Generator[tuple[int, int], int, int]
"""A search step: yields (mask, limit) for each sub-set to cost, receives its cost."""


class OutOfTime(Exception):
    """Raised inside the search when the time budget is spent."""


class ExactSearch:
    """Branch and bound over candidate masks of one question space."""

    CHECK_EVERY = 128

    def __init__(self, space: QuestionSpace, deadline: float, unsure_mask: int = 0,
                 fit_weight: int = 1, unsure_weight: int = 1) -> None:
        self.space = space
        self.unsure_mask = unsure_mask if fit_weight != unsure_weight else 0
        self.fit_weight, self.unsure_weight = fit_weight, unsure_weight
        self.k = space.max_options
        self.deadline = deadline
        self.exact: dict[int, tuple[int, Split]] = {}
        self.lower: dict[int, int] = {}
        self._ordered: dict[int, tuple[int, list[tuple[int, Split]]]] = {}
        self.chains: set[int] = set()  # sets where only pointing is left: costed in closed form
        self.point = pointing_chooser(space, last=self.unsure_mask)  # heaviest first
        self._ticks = 0
        self._bounds = [min_total_depth(n, self.k) for n in range(space.n + 1)]
        self._lightest = min(fit_weight, unsure_weight) if self.unsure_mask else 1

    def weight(self, mask: int) -> int:
        """The total weight of the candidates in `mask` (their count when all weigh 1)."""
        if not self.unsure_mask:
            return mask.bit_count()
        unsure = (mask & self.unsure_mask).bit_count()
        return self.fit_weight * (mask.bit_count() - unsure) + self.unsure_weight * unsure

    def bound(self, mask: int) -> int:
        if not self.unsure_mask:
            return self._bounds[mask.bit_count()]
        unsure = (mask & self.unsure_mask).bit_count()
        return min_weighted_depth(mask.bit_count() - unsure, unsure, self.fit_weight,
                                  self.unsure_weight, self.k)

    def chain_cost(self, mask: int) -> int:
        """The cost of pointing at one candidate after another, heaviest first."""
        n = mask.bit_count()
        if not self.unsure_mask:
            return n * (n + 1) // 2 - 1
        weights = sorted((self.weight(1 << i) for i in range(self.space.n) if mask >> i & 1),
                         reverse=True)
        return sum(w * min(m, n - 1) for m, w in enumerate(weights, 1))

    def ordered_splits(self, mask: int, limit: int) -> list[tuple[int, Split]]:
        """Splits whose bound is below `limit`, with their bounds, most promising first.

        A set is often met again with a looser limit; the list made for the loosest
        limit so far serves every tighter one.
        """
        cached = self._ordered.get(mask)
        if cached is not None and cached[0] >= limit:
            return cached[1]
        # The space prunes by counts; scaled by the lightest weight they bound the weighted
        # cost from below, so it keeps every split the weighted bound would.
        below = -(-limit // self._lightest)
        weight = self.weight(mask)
        scored = []
        for split in self.space.splits(mask, self._bounds, below):
            total = weight
            for part in split.parts:
                total += self.bound(part)
            scored.append((total, split))
        scored.sort(key=lambda item: (item[0], item[1].rank))
        self._ordered[mask] = (limit, scored)
        return scored

    def cost(self, mask: int, limit: int) -> int:
        """The exact cost of `mask` when it is below `limit`; otherwise a value >= limit."""
        known = self._settled(mask, limit)
        if known is not None:
            return known
        return self._drive(self._search(mask, limit))

    def children_cost(self, split: Split, weight: int, split_bound: int, limit: int) -> int:
        """weight + the children's exact costs if that stays below `limit`, else >= limit."""
        return self._drive(self._children(split, weight, split_bound, limit))

    def _settled(self, mask: int, limit: int) -> int | None:
        """The answer for `mask` without searching it (a leaf, memoised, or bound), else None."""
        if mask & (mask - 1) == 0:
            return 0
        known = self.exact.get(mask)
        if known is not None:
            return known[0]
        floor = max(self.bound(mask), self.lower.get(mask, 0))
        return floor if floor >= limit else None

    def _drive(self, root: Step) -> int:
        """Run a search step and the sub-searches it asks for on an explicit stack.

        Each step is a generator that yields `(mask, limit)` for every sub-set it needs
        costed and receives the cost back, so the search is as deep as the tree (pointing
        at thousands of candidates) without recursing in Python.
        """
        stack = [root]
        value: int | None = None
        while True:
            step = stack[-1]
            try:  # a fresh step is started with next(), a waiting one gets its cost
                mask, limit = next(step) if value is None else step.send(value)
            except StopIteration as done:
                stack.pop()
                if not stack:
                    return int(done.value)
                value = done.value
                continue
            value = self._settled(mask, limit)
            if value is None:
                stack.append(self._search(mask, limit))

    def _search(self, mask: int, limit: int) -> Step:
        """Cost `mask` (not settled by `_settled`) by trying its splits, best bound first."""
        floor = max(self.bound(mask), self.lower.get(mask, 0))
        self._ticks += 1
        if self._ticks % self.CHECK_EVERY == 0 and time.perf_counter() > self.deadline:
            raise OutOfTime
        ordered = self.ordered_splits(mask, limit)
        if (ordered and all(split.feature.startswith("point:") for _, split in ordered)
                and self.space.only_pointing(mask)):
            # Every tree is a chain of "is it this one?": n + (n-1) + ... + 2 questions in
            # all, whichever order (weighted: heaviest first). Known exactly, so no search
            # goes down a deep chain.
            self.exact[mask] = (self.chain_cost(mask), self.point(mask))
            self.chains.add(mask)
            return self.exact[mask][0]
        best, best_split = limit, None
        for split_bound, split in ordered:
            if split_bound >= best:
                break
            total = yield from self._children(split, self.weight(mask), split_bound, best)
            if total < best:
                best, best_split = total, split
                if best == floor:
                    break
        if best_split is None:
            self.lower[mask] = limit
            return limit
        self.exact[mask] = (best, best_split)
        return best

    def _children(self, split: Split, weight: int, split_bound: int, limit: int) -> Step:
        total = weight
        remaining = split_bound - weight  # sum of the children's lower bounds not yet replaced
        for part in sorted(split.parts, key=int.bit_count, reverse=True):
            remaining -= self.bound(part)
            total += yield (part, limit - total - remaining)
            if total + remaining >= limit:
                return limit
        return total

    def natural_chooser(self, fallback: Chooser) -> Chooser:
        """At each set, the most natural split that reaches the optimal cost."""

        @cache
        def choose(mask: int) -> Split:
            known = self.exact.get(mask)
            if known is None:
                return fallback(mask)
            optimum, chosen = known
            if mask in self.chains:
                return chosen
            weight = self.weight(mask)
            try:
                for split_bound, split in sorted(self.ordered_splits(mask, optimum + 1),
                                                 key=lambda i: i[1].rank):
                    if split is chosen:
                        break
                    if split_bound <= optimum and self.children_cost(
                        split, weight, split_bound, optimum + 1
                    ) == optimum:
                        return split
            except OutOfTime:
                pass
            return chosen

        return choose


class OptimalPlanner(SplitPlanner):
    """Exact over `families` (default: every feature), for ablations and proofs."""

    name = "optimal"

    def __init__(self, families: Iterable[str] = ALL_FAMILIES) -> None:
        self.families = frozenset(families)

    def prepare(self, space: QuestionSpace, problem: Problem) -> tuple[Chooser, bool, list[str]]:
        greedy = greedy_chooser(space)
        search = ExactSearch(space, time.perf_counter() + problem.time_budget,
                             *problem.leaf_weights(space))
        # No greedy tree as first upper bound: bound-ordered depth-first search finds a
        # good tree at once, and building the greedy one cost more than it saved.
        n = space.n
        try:
            search.cost(space.full, search.weight(space.full) * (n + 1))
        except OutOfTime:
            return self._fallback(space, search, greedy, problem)
        natural = search.natural_chooser(greedy)
        return natural, True, []

    def _fallback(
        self, space: QuestionSpace, search: ExactSearch, greedy: Chooser, problem: Problem
    ) -> tuple[Chooser, bool, list[str]]:
        # The natural chooser may search a little more; give it a short, fresh budget.
        search.deadline = time.perf_counter() + min(0.5, problem.time_budget / 4)
        choices = [search.natural_chooser(greedy), greedy]
        if "pointing" in self.families:  # the baselines' trees, within this planner's families
            choices.append(attr_chooser(problem.space(ATTR_FAMILIES & self.families)))
            choices.append(search.point)
        costs = [tree_cost(choose, space.full, search.weight) for choose in choices]
        best = min(range(len(choices)), key=lambda i: costs[i])
        proven = costs[best] == search.bound(space.full)
        note = (f"exact search stopped at the {problem.time_budget:g} s budget; the tree was "
                "completed greedily and is not proven optimal")
        return choices[best], proven, [] if proven else [note]


ATTR_FAMILIES = frozenset({"basic_color", "region", "pointing"})

register("optimal", "fewest expected questions over the whole question space, found exactly",
         OptimalPlanner)
