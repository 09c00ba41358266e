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
from whichone.planners.base import DEFAULT_MAX_CANDIDATES
from whichone.planners.tree import PlanNode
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
        distinct: bool = True, one_pointing: bool = False,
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
        pointed = frozenset(f for f in self.excluded if f.startswith("point:"))
        if not pointed:  # whole features: left out when the space is made, so its fast paths hold
            return QuestionSpace(self.scene, self.candidates, self.max_options, families, context,
                                 avoid=self.avoid | self.excluded)
        return FilteredSpace(self.scene, self.candidates, self.max_options, families, context,
                             excluded=self.excluded)


class PlanCache:
    """Plans by (scene key, candidates, excluded, options, planner, unsure), least recently used out."""

    def __init__(self, size: int = 256) -> None:
        self.size = size
        self._plans: OrderedDict[tuple[object, ...], Plan] = OrderedDict()
        self._lock = threading.Lock()

    def plan(
        self, scene: Scene, scene_key: str, candidates: Sequence[str], excluded: Iterable[str],
        max_options: int, planner: str, time_budget: float = 2.0,
        max_candidates: int = DEFAULT_MAX_CANDIDATES, unsure: Iterable[str] = (),
    ) -> Plan:
        """`unsure` are the candidates grounding could not judge: less likely meant."""
        ordered = tuple(candidates)
        banned = frozenset(excluded)
        doubted = frozenset(unsure) & frozenset(ordered)
        key = (scene_key, ordered, tuple(sorted(banned)), max_options, planner, tuple(sorted(doubted)))
        with self._lock:
            cached = self._plans.get(key)
            if cached is not None:
                self._plans.move_to_end(key)
                return cached
        problem = DialogueProblem(scene=scene, candidates=ordered, max_options=max_options,
                                  time_budget=time_budget, excluded=banned, max_candidates=max_candidates,
                                  unsure=doubted)
        plan = make(planner).plan(problem)
        with self._lock:
            self._plans[key] = plan
            while len(self._plans) > self.size:
                self._plans.popitem(last=False)
        return plan


def node_for(plan: Plan, candidates: Iterable[str]) -> PlanNode | None:
    """The node of `plan` whose candidates are exactly `candidates`, if the answers followed it.

    Goes down the one branch that holds them (options partition their question's
    candidates), rather than over the whole tree: a chain of pointing questions over a
    thousand candidates holds half a million ids.
    """
    wanted = frozenset(candidates)
    node = plan.root
    if node is None or not wanted:
        return None
    probe = next(iter(wanted))
    while True:
        if len(node.candidates) == len(wanted) and frozenset(node.candidates) == wanted:
            return node
        if node.question is None or len(wanted) >= len(node.candidates):
            return None
        branch = next((i for i, option in enumerate(node.question.options) if probe in option.members), None)
        if branch is None or not wanted <= node.question.options[branch].members:
            return None  # the answers left candidates of several options: no node holds them
        node = node.children[branch]
