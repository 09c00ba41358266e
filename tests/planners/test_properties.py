"""Properties every planner must hold on generated scenes (lines, grids, pyramids, stacks)."""

from __future__ import annotations

import math
import random

from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from whichone.generate import LAYOUTS, generate_scene
from whichone.planners import Plan, Problem, make, registered
from whichone.scene import Scene


def resting_closure(scene: Scene, target: str) -> set[str]:
    """Written here from rests_on/in alone: what transitively rests on the target or on a
    container holding it, minus what travels with it."""
    holders = []
    current = scene.get(target)
    while current.inside is not None:
        holders.append(current.inside)
        current = scene.get(current.inside)
    below = {target, *holders}
    found: set[str] = set()
    changed = True
    while changed:
        changed = False
        for obj in scene.objects:
            if obj.id not in found and any(b in below | found for b in obj.rests_on):
                found.add(obj.id)
                changed = True
    return found - below


def check_leaves(scene: Scene, plan: Plan) -> None:
    assert plan.root is not None
    delivered = []
    for leaf, _ in plan.root.leaves():
        assert len(leaf.candidates) == 1
        *moves, deliver = leaf.actions
        assert deliver.action == "deliver" and deliver.object == leaf.candidates[0]
        moved = [a.object for a in moves]
        assert all(a.action == "move away" for a in moves)
        assert set(moved) == resting_closure(scene, deliver.object)  # only and all blockers
        for i, earlier in enumerate(moved):  # topmost first: nothing moved later rests on it
            for later in moved[i + 1:]:
                assert earlier not in scene.get(later).rests_on
        delivered.append(deliver.object)
    assert sorted(delivered) == sorted(plan.candidates)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    seed=st.integers(0, 100_000),
    n=st.integers(1, 40),
    layout=st.sampled_from(LAYOUTS),
    k=st.integers(2, 4),
    share=st.floats(0.3, 1.0),
)
# The examples always run, whatever hypothesis draws: the largest size on the layouts that
# stack, and the smallest sizes (one candidate: no question; two: one yes/no).
@example(seed=7, n=40, layout="pyramid", k=3, share=1.0)
@example(seed=8, n=40, layout="stacks", k=2, share=1.0)
@example(seed=9, n=40, layout="mixed", k=4, share=0.9)
@example(seed=10, n=40, layout="grid", k=3, share=1.0)
@example(seed=11, n=1, layout="line", k=2, share=1.0)
@example(seed=12, n=2, layout="stacks", k=3, share=1.0)
def test_planners_on_generated_scenes(seed: int, n: int, layout: str, k: int, share: float) -> None:
    scene = generate_scene(seed, n, layout)
    rng = random.Random(seed)
    ids = [o.id for o in scene.objects]
    candidates = tuple(sorted(rng.sample(ids, max(1, round(share * n)))))
    problem = Problem(scene, candidates, max_options=k, time_budget=30.0)
    model_planners = {"llm-zeroshot", "llm-fewshot"}  # need a language model: see test_study.py
    names = [spec.name for spec in registered() if spec.name not in model_planners]
    plans = {name: make(name).plan(problem) for name in names}
    for plan in plans.values():
        check_leaves(scene, plan)
    optimal = plans["optimal"]
    assert optimal.proven_optimal
    bound = math.log(len(candidates), k) if len(candidates) > 1 else 0.0
    assert optimal.expected_questions >= bound - 1e-9
    for name, plan in plans.items():
        assert optimal.expected_questions <= plan.expected_questions + 1e-9, name

