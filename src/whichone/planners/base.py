"""What a planner is, how planners are registered by name, and the shared tree builder.

Planners are built by name (`make("optimal")`), as Gymnasium builds environments, so
the CLI and the benchmark list and construct them the same way.
"""

from __future__ import annotations

import inspect
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Protocol

from whichone.errors import RequestError, UnknownNameError
from whichone.features.levels import DEFAULT_TOLERANCE
from whichone.features.space import ALL_FAMILIES, QuestionSpace, Split
from whichone.features.values import FeatureContext
from whichone.planners.tree import Plan, PlanNode, check_plan, leaf_actions
from whichone.scene import Scene

DEFAULT_MAX_CANDIDATES = 5000
"""Most candidates one plan is made for. A plan over n look-alikes that only pointing can
tell apart holds n^2/2 ids; past this many, planning is refused as an input error rather
than left to run out of time or memory."""

UNSURE_WEIGHT = Fraction(1, 4)
"""How likely a candidate grounding kept unjudged (`unsure`) is meant, against one that
fits (weight 1): the optimal planner minimises questions weighted so. Requests that keep
both far more often mean one that fits; chosen on the train batches (1/2 and 1/8 were
measured too: 1/8 gained nothing more)."""


@dataclass(frozen=True)
class Problem:
    """Which candidates of a scene the request leaves, and how questions may look."""

    scene: Scene
    candidates: tuple[str, ...]
    max_options: int = 3
    request: str = ""
    time_budget: float = 2.0
    tolerance: float = DEFAULT_TOLERANCE
    avoid: frozenset[str] = frozenset()
    """Features not to ask about: in text mode, those whose per-object values the reader
    assumed (which cups are blue was not said), so an answer could not be trusted."""
    max_candidates: int = DEFAULT_MAX_CANDIDATES
    unsure: frozenset[str] = frozenset()
    """Candidates grounding kept without judging them: thought less likely meant than
    those that fit, by `unsure_weight`."""
    unsure_weight: Fraction = UNSURE_WEIGHT

    def __post_init__(self) -> None:
        check_candidate_count(len(self.candidates), self.max_candidates)
        if not 0 < self.unsure_weight <= 1:
            raise RequestError(f"unsure_weight must be above 0 and at most 1, got {self.unsure_weight}")

    def leaf_weights(self, space: QuestionSpace) -> tuple[int, int, int]:
        """(mask of the unsure candidates in `space`, integer weight of one that fits, of
        one unsure): integers, so weighted costs compare exactly."""
        unsure_mask = sum(1 << i for i, c in enumerate(space.ids) if c in self.unsure)
        if not unsure_mask or self.unsure_weight == 1:
            return 0, 1, 1
        weight = Fraction(self.unsure_weight)
        return unsure_mask, weight.denominator, weight.numerator

    def space(self, families: Iterable[str] = ALL_FAMILIES) -> QuestionSpace:
        context = FeatureContext(self.scene, tolerance=self.tolerance)
        return QuestionSpace(self.scene, self.candidates, self.max_options, families, context,
                             avoid=self.avoid)


def check_candidate_count(count: int, limit: int) -> None:
    """Refuse more candidates than `limit`, naming the limit and how to change it."""
    if limit < 1:
        raise RequestError(f"max_candidates must be at least 1, got {limit}")
    if count > limit:
        raise RequestError(
            f"{count} candidates fit the request, more than the limit of {limit} that one plan "
            "is made for (max_candidates; --max-candidates N on the command line): narrow the "
            "request or raise the limit")


class Planner(Protocol):
    """Anything that turns a problem into a plan."""

    name: str

    def plan(self, problem: Problem) -> Plan: ...


Chooser = Callable[[int], Split]


class SplitPlanner:
    """A planner that picks one split per candidate set; subclasses say which."""

    name = "split"
    families: frozenset[str] = ALL_FAMILIES

    def plan(self, problem: Problem) -> Plan:
        started = time.perf_counter()
        if not problem.candidates:
            return Plan(self.name, (), problem.max_options, None,
                        proven_optimal=True, notes=("nothing in the scene fits the request",))
        space = problem.space(self.families)
        chooser, proven, notes = self.prepare(space, problem)
        root = build_tree(space, chooser)
        plan = Plan(
            planner=self.name,
            candidates=problem.candidates,
            max_options=problem.max_options,
            root=root,
            proven_optimal=proven,
            notes=tuple(notes),
            planning_seconds=time.perf_counter() - started,
        )
        check_plan(plan)
        return plan

    def prepare(self, space: QuestionSpace, problem: Problem) -> tuple[Chooser, bool, list[str]]:
        """Return the chooser, whether its tree is proven optimal, and notes."""
        raise NotImplementedError


def build_tree(space: QuestionSpace, choose: Chooser, mask: int | None = None) -> PlanNode:
    """Materialise the tree that `choose` defines, from `mask` (default: all candidates).

    Iterative, so that deep trees (pointing at a thousand objects) build too.
    """
    root = space.full if mask is None else mask
    splits: dict[int, Split] = {}
    order: list[int] = []
    stack = [root]
    while stack:
        current = stack.pop()
        order.append(current)
        if current & (current - 1):
            split = choose(current)
            splits[current] = split
            stack.extend(split.parts)
    built: dict[int, PlanNode] = {}
    for current in reversed(order):  # children before parents
        ids = space.ids_of(current)
        split_or_none = splits.get(current)
        if split_or_none is None:
            built[current] = PlanNode(candidates=ids, actions=leaf_actions(space.scene, ids[0]))
        else:
            built[current] = PlanNode(
                candidates=ids,
                question=space.question(split_or_none),
                children=tuple(built[part] for part in split_or_none.parts),
            )
    return built[root]


def tree_cost(choose: Chooser, mask: int, weigh: Callable[[int], int] = int.bit_count) -> int:
    """Total depth over all leaves of the tree `choose` defines (expected x n), each leaf
    counted `weigh` times (default: once)."""
    total = 0
    stack = [mask]
    while stack:
        current = stack.pop()
        if current & (current - 1):
            total += weigh(current)
            stack.extend(choose(current).parts)
    return total


@dataclass(frozen=True)
class PlannerSpec:
    name: str
    description: str
    factory: Callable[..., Planner]


_REGISTRY: dict[str, PlannerSpec] = {}


def register(name: str, description: str, factory: Callable[..., Planner]) -> None:
    """Make a planner buildable by name; re-registering a name replaces it."""
    _REGISTRY[name] = PlannerSpec(name, description, factory)


def make(name: str, **options: Any) -> Planner:
    """Build the planner registered under `name`.

    Options are checked against the factory's signature before it runs, so a bad option
    is a `RequestError` naming it, while an error raised inside the constructor (a
    `TypeError` from a bug included) comes out as it is, not disguised as a bad option.
    """
    spec = _REGISTRY.get(name)
    if spec is None:
        raise UnknownNameError("planner", name, sorted(_REGISTRY))
    problem = _option_problem(spec.factory, options)
    if problem:
        raise RequestError(f"planner {name!r} does not take these options: {problem}")
    return spec.factory(**options)


def _option_problem(factory: Callable[..., Planner], options: dict[str, Any]) -> str:
    """Why `options` do not fit the factory's parameters, or "" when they do."""
    try:
        signature = inspect.signature(factory)
    except (TypeError, ValueError):  # no signature to read (a builtin): let the call decide
        return ""
    try:
        signature.bind(**options)
    except TypeError as exc:
        accepted = [p.name for p in signature.parameters.values()
                    if p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)]
        return f"{exc} (it takes: {', '.join(accepted) or 'no options'})"
    return ""


def registered() -> list[PlannerSpec]:
    """Every registered planner, in registration order."""
    return list(_REGISTRY.values())
