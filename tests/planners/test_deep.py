"""Candidates that only pointing can tell apart, by the hundred and the thousand (issue 12).

Each gives a complete plan or a clear input error within the time budget plus one second,
in objects mode and in text mode, and no search or builder recurses once per question.
Times are this process's CPU time: the test machine is shared, so wall time also counts
other processes' work (the planner's own deadline is wall time, which only makes it
stop sooner).
"""

from __future__ import annotations

import sys
import time

import pytest

from whichone.errors import InputError, RequestError
from whichone.features.space import QuestionSpace
from whichone.pipeline import PlanSettings, plan_for, plan_from_text, read_scene
from whichone.planners import Plan, Problem, make
from whichone.planners.tree import check_plan
from whichone.scene import Request, Scene, SceneObject

BUDGET = 1.0
SLACK = 1.0  # the "within the time budget plus one second"
SIZES = (600, 1000, 2000)


def heap(n: int, spots: int = 1, colours: dict[int, str] | None = None) -> Scene:
    """n identical marbles; `spots` places them on, so nothing but pointing splits a spot."""
    objects = tuple(
        SceneObject(id=f"m{i:04d}", category="marble", position=(0.1 * (i % spots), 0.0, 0.01),
                    attributes={"color": colours[i]} if colours and i in colours else {})
        for i in range(n))
    return Scene(name=f"heap-{n}", description=f"{n} marbles", objects=objects,
                 requests=(Request("a marble", tuple(o.id for o in objects)),))


def chain_total(n: int) -> int:
    """Questions over all leaves of "is it this one?" asked n - 1 times: n + (n-1) + ... + 2."""
    return n * (n + 1) // 2 - 1


def timed_plan(planner: str, problem: Problem) -> tuple[Plan, float]:
    started = time.process_time()
    plan = make(planner).plan(problem)
    return plan, time.process_time() - started


@pytest.mark.parametrize("n", SIZES)
def test_objects_mode_identical_heap_gets_a_complete_plan_in_time(n: int) -> None:
    scene = heap(n)
    plan, seconds = timed_plan("optimal", Problem(scene, scene.requests[0].targets, time_budget=BUDGET))
    check_plan(plan)
    assert seconds < BUDGET + SLACK, f"{n} candidates took {seconds:.2f} s"
    assert len(plan.depths) == n and plan.max_questions == n - 1
    assert round(plan.expected_questions * n) == chain_total(n)
    assert plan.proven_optimal  # every tree over look-alikes is a chain: its cost is known exactly


@pytest.mark.parametrize("n", SIZES)
def test_objects_mode_scatter_without_usable_features(n: int) -> None:
    """A scatter whose positions may not be asked (as text mode avoids assumed placements)."""
    scene = heap(n)
    objects = tuple(SceneObject(id=o.id, category=o.category,
                                position=(0.07 * (i % 45), 0.07 * (i // 45), 0.03))
                    for i, o in enumerate(scene.objects))
    scatter = Scene(name="scatter", description="", objects=objects, requests=scene.requests)
    avoid = frozenset({"axis:x", "axis:y", "layer", "region"})
    problem = Problem(scatter, scatter.requests[0].targets, time_budget=BUDGET, avoid=avoid)
    plan, seconds = timed_plan("optimal", problem)
    assert seconds < BUDGET + SLACK, f"{n} candidates took {seconds:.2f} s"
    assert all(node.question.feature.startswith("point:")
               for node, _ in plan.root.leaves() if node.question)  # type: ignore[union-attr]
    assert round(plan.expected_questions * n) == chain_total(n)


@pytest.mark.parametrize("planner", ["greedy", "enumeration", "attr"])
def test_the_baselines_plan_a_thousand_look_alikes_in_time(planner: str) -> None:
    scene = heap(1000)
    plan, seconds = timed_plan(planner, Problem(scene, scene.requests[0].targets, time_budget=BUDGET))
    check_plan(plan)
    assert seconds < BUDGET + SLACK
    assert round(plan.expected_questions * 1000) == chain_total(1000)


@pytest.mark.parametrize(("n", "description"), [
    (600, "500 marbles, 100 marbles."),
    (1000, "500 marbles, 500 marbles."),
    (2000, "500 marbles, 500 marbles, 500 marbles and 500 marbles."),
])
def test_text_mode_look_alikes_through_the_pipeline(n: int, description: str) -> None:
    """The reader lays them out in a row it assumed, so only pointing may be asked."""
    settings = PlanSettings(time_budget=BUDGET)
    read = read_scene(description, settings)  # the reader is another issue's: not timed here
    started = time.process_time()
    plan = plan_for(read.scene, "a marble", settings, read=read).plan
    seconds = time.process_time() - started
    check_plan(plan)
    assert len(plan.candidates) == n
    assert seconds < BUDGET + SLACK, f"grounding and planning {n} took {seconds:.2f} s"
    assert round(plan.expected_questions * n) == chain_total(n)


def test_too_many_candidates_is_an_input_error_naming_the_limit() -> None:
    scene = heap(600)
    with pytest.raises(RequestError, match=r"600 candidates .* limit of 500 .*--max-candidates"):
        Problem(scene, scene.requests[0].targets, max_candidates=500)
    with pytest.raises(RequestError, match="limit of 500"):
        plan_from_text("500 marbles, 100 marbles.", "a marble", PlanSettings(max_candidates=500))


def test_the_exact_search_goes_deeper_than_the_recursion_limit() -> None:
    """Two marbles have colours, so the set is not a plain chain and the search must go down
    it, one pointing question per level, deeper than Python lets a function recurse."""
    n = sys.getrecursionlimit() + 200
    scene = heap(n, colours={n - 2: "red", n - 1: "blue"})
    space = QuestionSpace(scene, scene.requests[0].targets)
    assert not space.only_pointing(space.full)  # the closed form does not apply at the top
    plan, _ = timed_plan("optimal", Problem(scene, scene.requests[0].targets, time_budget=30.0))
    check_plan(plan)
    assert plan.proven_optimal and round(plan.expected_questions * n) == chain_total(n)


def test_stacked_and_spread_look_alikes_mix_questions_and_pointing() -> None:
    """Two spots of 300: one question about the spot, then pointing within it."""
    scene = heap(600, spots=2)
    plan, seconds = timed_plan("optimal", Problem(scene, scene.requests[0].targets, time_budget=BUDGET))
    check_plan(plan)
    assert seconds < BUDGET + SLACK
    assert plan.root is not None and plan.root.question is not None
    assert plan.root.question.feature == "axis:x"
    assert round(plan.expected_questions * 600) == 600 + 2 * chain_total(300)


def test_paracetamol_description_plans_or_refuses() -> None:
    """Issue 12's report: once an internal RecursionError; a plan or an input error now."""
    try:
        grounded = plan_from_text("Paracetamol 500 mg bottle, cough syrup, thermometer.", "something",
                                  PlanSettings(time_budget=BUDGET))
    except InputError:
        return
    check_plan(grounded.plan)
