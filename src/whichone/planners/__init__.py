"""Planners, registered by name: `make("optimal")`, `registered()` lists them all."""

from whichone.planners import attr, enumeration, greedy, optimal, study  # noqa: F401  (registers them)
from whichone.planners.base import Planner, PlannerSpec, Problem, make, register, registered
from whichone.planners.tree import Action, Plan, PlanNode

__all__ = [
    "Action", "Plan", "PlanNode", "Planner", "PlannerSpec", "Problem", "make", "register",
    "registered",
]
