"""Plans for a dialogue: the planners, minus the features the person could not answer.

"I don't know" about a feature removes it from the question space for the rest of the
conversation, so the next plan asks about another one (pointing always remains). Plans
are deterministic functions of (scene, candidates, excluded features, options), so a
stored session needs to keep only those, and `PlanCache` saves re-planning them.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from whichone.features.space import ALL_FAMILIES, QuestionSpace, Split
from whichone.features.values import FeatureContext
from whichone.planners import Plan, Problem, make
from whichone.planners.tree import PlanNode, walk
from whichone.scene import Scene


class FilteredSpace(QuestionSpace):
    """A question space without the splits about `excluded` features (pointing stays)."""

    def __init__(self, *args: object, excluded: frozenset[str], **kwargs: object) -> None:
        # The base space skips what is excluded (cheaper); the splits are filtered again
        # below because pointing questions are made whatever the base space avoids.
        super().__init__(*args, avoid=excluded, **kwargs)  # type: ignore[arg-type, misc]
        self.excluded = excluded
        self._kept: dict[int, list[Split]] = {}

    def splits(
        self, mask: int, size_costs: Sequence[int] | None = None, below: int | None = None,
        distinct: bool = True,
    ) -> list[Split]:
        kept = self._kept.get(mask)
        if kept is None:
            found: dict[frozenset[int], Split] = {}
            for split in super().splits(mask, distinct=False):
                if split.feature in self.excluded:
                    continue
                key = frozenset(split.parts)
                if key not in found or split.rank < found[key].rank:
                    found[key] = split
            kept = list(found.values())
            self._kept[mask] = kept
        if not distinct:
            return [s for s in super().splits(mask, distinct=False) if s.feature not in self.excluded]
        if size_costs is None or below is None:
            return kept
        n = mask.bit_count()
        return [s for s in kept if n + sum(size_costs[p.bit_count()] for p in s.parts) < below]


@dataclass(frozen=True)
class DialogueProblem(Problem):
    """A `Problem` whose question space leaves out `excluded` features."""

    excluded: frozenset[str] = field(default_factory=frozenset)

    def space(self, families: Iterable[str] = ALL_FAMILIES) -> QuestionSpace:
        if not self.excluded:
            return super().space(families)
        context = FeatureContext(self.scene, tolerance=self.tolerance)
        return FilteredSpace(self.scene, self.candidates, self.max_options, families, context,
                             excluded=self.excluded)


class PlanCache:
    """Plans by (scene key, candidates, excluded, options, planner), least recently used out."""

    def __init__(self, size: int = 256) -> None:
        self.size = size
        self._plans: OrderedDict[tuple[object, ...], Plan] = OrderedDict()
        self._lock = threading.Lock()

    def plan(
        self, scene: Scene, scene_key: str, candidates: Sequence[str], excluded: Iterable[str],
        max_options: int, planner: str, time_budget: float = 2.0,
    ) -> Plan:
        ordered = tuple(candidates)
        banned = frozenset(excluded)
        key = (scene_key, ordered, tuple(sorted(banned)), max_options, planner)
        with self._lock:
            cached = self._plans.get(key)
            if cached is not None:
                self._plans.move_to_end(key)
                return cached
        problem = DialogueProblem(scene=scene, candidates=ordered, max_options=max_options,
                                  time_budget=time_budget, excluded=banned)
        plan = make(planner).plan(problem)
        with self._lock:
            self._plans[key] = plan
            while len(self._plans) > self.size:
                self._plans.popitem(last=False)
        return plan


def node_for(plan: Plan, candidates: Iterable[str]) -> PlanNode | None:
    """The node of `plan` whose candidates are exactly `candidates`, if the answers followed it."""
    if plan.root is None:
        return None
    wanted = frozenset(candidates)
    for node, _ in walk(plan.root):
        if frozenset(node.candidates) == wanted:
            return node
        if not wanted <= frozenset(node.candidates):
            continue
    return None
