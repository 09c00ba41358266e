"""Plans: a decision tree of questions whose leaves hold exactly one candidate each.

A leaf's actions move away the candidate's blockers, topmost first, then deliver it.
The figures every plan reports (expected and worst-case questions, the log_k(n) bound)
are computed here from the tree itself, so no planner can misreport them.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, field
from functools import cached_property
from typing import Literal

from whichone.errors import PlanningError
from whichone.features.question import Question
from whichone.scene import Scene


@dataclass(frozen=True)
class Action:
    """`move away` a blocker or `deliver` the object, with the reason a person would give."""

    action: Literal["move away", "deliver"]
    object: str
    reason: str


@dataclass(frozen=True)
class PlanNode:
    """A question with one child per option, or a leaf (no question) with its actions."""

    candidates: tuple[str, ...]
    question: Question | None = None
    children: tuple[PlanNode, ...] = ()
    actions: tuple[Action, ...] = ()

    @property
    def is_leaf(self) -> bool:
        return self.question is None

    def leaves(self) -> Iterator[tuple[PlanNode, int]]:
        """Every leaf with its depth (the number of questions asked to reach it)."""
        for node, depth in walk(self):
            if node.is_leaf:
                yield node, depth


def walk(root: PlanNode) -> Iterator[tuple[PlanNode, int]]:
    """Every node with its depth, parents before children (iterative: trees can be deep)."""
    stack = [(root, 0)]
    while stack:
        node, depth = stack.pop()
        yield node, depth
        stack.extend((child, depth + 1) for child in reversed(node.children))


@dataclass(frozen=True)
class Plan:
    """What a planner returns. `root` is None when nothing fits the request."""

    planner: str
    candidates: tuple[str, ...]
    max_options: int
    root: PlanNode | None
    proven_optimal: bool = False
    notes: tuple[str, ...] = ()
    planning_seconds: float = 0.0
    extra: dict[str, object] = field(default_factory=dict)

    @cached_property
    def depths(self) -> dict[str, int]:
        """Questions asked before each candidate is singled out."""
        if self.root is None:
            return {}
        return {leaf.candidates[0]: depth for leaf, depth in self.root.leaves()}

    @property
    def expected_questions(self) -> float:
        depths = self.depths
        return sum(depths.values()) / len(depths) if depths else 0.0

    @property
    def max_questions(self) -> int:
        return max(self.depths.values(), default=0)

    @property
    def lower_bound(self) -> float:
        """log_k(n): no tree with k-way questions can average fewer questions."""
        n = len(self.candidates)
        return math.log(n, self.max_options) if n > 1 else 0.0


def leaf_actions(scene: Scene, target: str) -> tuple[Action, ...]:
    """Move away everything that blocks `target`, topmost first, then deliver it."""
    name = scene.get(target).category
    steps = [
        Action("move away", blocker, f"it blocks the {name} ({_how(scene, blocker, target)})")
        for blocker in scene.blockers(target)
    ]
    steps.append(Action("deliver", target, f"it is the only {name} that fits every answer"))
    return tuple(steps)


def _how(scene: Scene, blocker: str, target: str) -> str:
    obj = scene.get(target)
    above = scene.get(blocker)
    if target in above.rests_on:
        return f"the {above.category} rests on it"
    if obj.inside is not None and obj.inside in above.rests_on:
        return f"the {above.category} covers the {scene.get(obj.inside).category} it is in"
    return f"the {above.category} is stacked above it"


def check_plan(plan: Plan) -> None:
    """Raise PlanningError unless every leaf holds one candidate and all are covered."""
    if plan.root is None:
        if plan.candidates:
            raise PlanningError(f"{plan.planner}: no tree for {len(plan.candidates)} candidates")
        return
    seen: list[str] = []
    for node, _ in walk(plan.root):
        if node.is_leaf:
            if len(node.candidates) != 1:
                raise PlanningError(f"{plan.planner}: a leaf holds {len(node.candidates)} candidates")
            if not node.actions or node.actions[-1].action != "deliver":
                raise PlanningError(f"{plan.planner}: a leaf does not end with a delivery")
            if node.actions[-1].object != node.candidates[0]:
                raise PlanningError(f"{plan.planner}: a leaf delivers another object")
            seen.append(node.candidates[0])
        else:
            if node.question is None or len(node.children) != len(node.question.options):
                raise PlanningError(f"{plan.planner}: a question without one child per option")
            if len(node.children) < 2:
                raise PlanningError(f"{plan.planner}: a question with fewer than two options")
            # Each child's ids lie in its option's and its parent's, and their counts add up;
            # with every node's ids distinct and the leaves covering each candidate once
            # (below), that makes every question a partition. No set is built per child:
            # a chain of pointing questions over n candidates holds n^2/2 ids in all.
            here = set(node.candidates)
            if len(here) != len(node.candidates):
                raise PlanningError(f"{plan.planner}: a node lists a candidate twice")
            for child, option in zip(node.children, node.question.options, strict=True):
                kept = child.candidates
                if not kept or len(kept) != len(option.members) or not option.members.issuperset(kept):
                    raise PlanningError(f"{plan.planner}: a branch does not match its option")
            if (sum(len(c.candidates) for c in node.children) != len(here)
                    or not all(here.issuperset(c.candidates) for c in node.children)
                    or any(len(c.candidates) == len(here) for c in node.children)):
                raise PlanningError(f"{plan.planner}: a question does not split its candidates")
    if len(set(plan.candidates)) != len(plan.candidates) or sorted(seen) != sorted(plan.candidates):
        raise PlanningError(f"{plan.planner}: the leaves do not cover every candidate once")
