"""`check_plan` refuses every malformed tree, now that it checks without a set per child."""

from __future__ import annotations

import pytest

from whichone.errors import PlanningError
from whichone.features.question import IdsIn, Option, Question
from whichone.planners.tree import Action, Plan, PlanNode, check_plan


def leaf(obj: str) -> PlanNode:
    return PlanNode((obj,), actions=(Action("deliver", obj, "it fits"),))


def ask(candidates: tuple[str, ...], groups: list[tuple[str, ...]], children: list[PlanNode]) -> PlanNode:
    options = tuple(Option(f"option {i}", frozenset(g), IdsIn(g)) for i, g in enumerate(groups))
    return PlanNode(candidates, Question("test", "Which?", options), tuple(children))


def plan(root: PlanNode, candidates: tuple[str, ...] = ("a", "b", "c")) -> Plan:
    return Plan("test", candidates, 3, root)


def test_a_sound_tree_passes() -> None:
    inner = ask(("b", "c"), [("b",), ("c",)], [leaf("b"), leaf("c")])
    check_plan(plan(ask(("a", "b", "c"), [("a",), ("b", "c")], [leaf("a"), inner])))


@pytest.mark.parametrize(("root", "message"), [
    # children overlap and one candidate is lost: counts add up, the leaves do not
    (ask(("a", "b", "c"), [("a", "b"), ("b",)],
         [ask(("a", "b"), [("a",), ("b",)], [leaf("a"), leaf("b")]), leaf("b")]), "cover every"),
    # a child that holds other objects than its option
    (ask(("a", "b", "c"), [("a",), ("b", "c")],
         [leaf("b"), ask(("b", "c"), [("b",), ("c",)], [leaf("b"), leaf("c")])]), "does not match"),
    # counts that do not add up to the parent's
    (ask(("a", "b", "c"), [("a",), ("b",)], [leaf("a"), leaf("b")]), "does not split"),
    # a node that lists a candidate twice
    (ask(("a", "b", "b"), [("a",), ("b",)], [leaf("a"), leaf("b")]), "twice"),
    # a child holding an object its parent does not
    (ask(("a", "b", "c"), [("a",), ("b", "d")],
         [leaf("a"), ask(("b", "d"), [("b",), ("d",)], [leaf("b"), leaf("d")])]), "does not split"),
])
def test_malformed_trees_are_refused(root: PlanNode, message: str) -> None:
    with pytest.raises(PlanningError, match=message):
        check_plan(plan(root))
