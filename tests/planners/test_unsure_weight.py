"""The optimal planner weighs candidates grounding kept unsure below those that fit.

Checked against a weighted brute force written here: the plan's weighted depth is the
least any tree of the question space has, and on some scenes it is less than the
unweighted optimum's, so the weighting changes which tree is asked.
"""

from __future__ import annotations

from fractions import Fraction
from functools import cache

import pytest

from whichone.dialogue.planning import PlanCache
from whichone.errors import RequestError
from whichone.features.space import QuestionSpace
from whichone.generate import generate_scene
from whichone.planners import Plan, Problem, make
from whichone.planners.base import UNSURE_WEIGHT
from whichone.planners.optimal import min_total_depth, min_weighted_depth


def weighted_brute_force(space: QuestionSpace, weight: dict[str, int]) -> int:
    """Exhaustive recursion: each internal node costs the weight of its candidates."""

    def weigh(mask: int) -> int:
        return sum(weight[space.ids[i]] for i in range(space.n) if mask >> i & 1)

    @cache
    def best(mask: int) -> int:
        if mask.bit_count() <= 1:
            return 0
        return weigh(mask) + min(sum(best(p) for p in s.parts) for s in space.splits(mask))

    return best(space.full)


def weighted_depth(plan: Plan, weight: dict[str, int]) -> int:
    return sum(weight[c] * d for c, d in plan.depths.items())


def test_huffman_bound() -> None:
    for k in (2, 3, 4):
        for n in range(1, 30):
            assert min_weighted_depth(n, 0, 1, 1, k) == min_total_depth(n, k)
    # weights 2, 1, 1, 1 two-way: depths 1, 2, 3, 3
    assert min_weighted_depth(1, 3, 2, 1, 2) == 2 + 2 + 3 + 3


def test_weighted_plans_are_optimal_and_differ_from_unweighted() -> None:
    changed = 0
    for seed in range(8):
        scene = generate_scene(seed, 8, "mixed")
        candidates = scene.requests[0].targets
        unsure = frozenset(candidates[seed % 3::3])
        for k in (2, 3):
            problem = Problem(scene, candidates, max_options=k, unsure=unsure, unsure_weight=Fraction(1, 3))
            weight = {c: 1 if c in unsure else 3 for c in candidates}
            plan = make("optimal").plan(problem)
            assert plan.proven_optimal
            best = weighted_brute_force(problem.space(), weight)
            assert weighted_depth(plan, weight) == best, (seed, k)
            flat = make("optimal").plan(Problem(scene, candidates, max_options=k))
            assert weighted_depth(flat, weight) >= best
            changed += weighted_depth(flat, weight) > best
            fits = [c for c in candidates if c not in unsure]
            assert min(plan.depths[c] for c in fits) <= min(plan.depths[c] for c in unsure)
    assert changed  # the weighting chose another tree at least once


def test_pointing_chains_ask_about_a_fitting_candidate_first() -> None:
    scene = generate_scene(3, 6, "mixed")
    candidates = scene.requests[0].targets
    unsure = frozenset(candidates[:-1])
    plan = make("enumeration").plan(Problem(scene, candidates))  # points in the given order
    assert plan.depths[candidates[-1]] == len(candidates) - 1
    problem = Problem(scene, candidates, max_options=2, unsure=unsure)
    search_plan = make("optimal", families={"pointing"}).plan(problem)
    assert search_plan.depths[candidates[-1]] == 1  # the one that fits is asked about first


def test_the_dialogue_plans_weigh_unsure_candidates() -> None:
    scene = generate_scene(4, 8, "mixed")  # a scene where the weighting changes the tree
    candidates = scene.requests[0].targets
    unsure = candidates[1::2]
    ratio = UNSURE_WEIGHT  # the default the dialogue plans with
    weight = {c: ratio.numerator if c in unsure else ratio.denominator for c in candidates}
    plans = PlanCache()
    weighed = plans.plan(scene, "s", candidates, (), 2, "optimal", unsure=unsure)
    best = weighted_brute_force(Problem(scene, candidates, max_options=2).space(), weight)
    assert weighted_depth(weighed, weight) == best
    assert weighted_depth(plans.plan(scene, "s", candidates, (), 2, "optimal"), weight) > best
    assert plans.plan(scene, "s", candidates, (), 2, "optimal", unsure=unsure) is weighed
    assert plans.plan(scene, "s", candidates, (), 2, "optimal") is not weighed  # keyed by unsure too


@pytest.mark.parametrize("weight", [Fraction(0), Fraction(3, 2), Fraction(-1, 2)])
def test_a_weight_outside_zero_to_one_is_refused(weight: Fraction) -> None:
    scene = generate_scene(1, 3, "mixed")
    with pytest.raises(RequestError, match="unsure_weight"):
        Problem(scene, scene.requests[0].targets, unsure_weight=weight)
