"""A lone candidate grounding could not judge is asked about before it is handed over.

Grounding keeps an object it cannot judge (`unsure`) rather than lose the target. When
that object is all it kept, nothing the person said picked it: the dialogue points at it
first ("Is it this one?"), and a no brings back what grounding left out. A plan printed
for the same request must say the same, or it hands over a guess unasked: its root is
that question, "this one" delivers the object, and "another one" goes on with a plan over
the objects grounding left out.
"""

from __future__ import annotations

from collections.abc import Iterable

from whichone.features.question import IsObject, Option, Question, point_ranks
from whichone.features.values import FeatureContext
from whichone.planners.base import Planner, Problem
from whichone.planners.tree import Plan, PlanNode, check_plan
from whichone.scene import Scene


def is_this_one(scene: Scene, target: str, others: Iterable[str], context: FeatureContext) -> Question:
    """'Is it this one?', pointing at `target`; the other option holds `others` (the objects in
    play besides it, none when it is the only one)."""
    rest = [i for i in others if i != target]
    in_play = [target, *rest]
    ranks = point_ranks([scene.get(i) for i in in_play], context)[0]
    position = scene.get(target).position
    options = (Option("this one", frozenset({target}), IsObject(target, position, True, ranks)),
               Option("another one", frozenset(rest), IsObject(target, position, False, ranks)))
    return Question(feature=f"point:{target}", text=f"Is it this one? (pointing at {target})", options=options)


def asks_first(plan: Plan, problem: Problem, left_out: Iterable[str], planner: Planner) -> Plan:
    """`plan` with 'Is it this one?' first when it hands over its one candidate, which
    grounding kept unsure (`problem.unsure`), and grounding left other objects out
    (`left_out`): "another one" then plans over those. Any other plan comes back as it is."""
    if plan.root is None or not plan.root.is_leaf or len(plan.candidates) != 1:
        return plan
    target = plan.candidates[0]
    wanted = set(left_out) - {target}
    rest = tuple(o.id for o in problem.scene.objects if o.id in wanted)
    if target not in problem.unsure or not rest:
        return plan
    others = planner.plan(Problem(
        scene=problem.scene, candidates=rest, max_options=problem.max_options, request=problem.request,
        time_budget=problem.time_budget, tolerance=problem.tolerance, avoid=problem.avoid,
        max_candidates=problem.max_candidates))
    if others.root is None:
        return plan
    context = FeatureContext(problem.scene, tolerance=problem.tolerance)
    question = is_this_one(problem.scene, target, rest, context)
    root = PlanNode(candidates=(target, *rest), question=question, children=(plan.root, others.root))
    note = (f"grounding could not judge {target}, the one object it kept: it is asked about first, "
            f"and a no goes on over the {len(rest)} it left out")
    confirmed = Plan(planner=plan.planner, candidates=(target, *rest), max_options=plan.max_options,
                     root=root, proven_optimal=False, notes=(*plan.notes, note),
                     planning_seconds=plan.planning_seconds + others.planning_seconds, extra=dict(plan.extra))
    check_plan(confirmed)
    return confirmed
