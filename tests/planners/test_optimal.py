"""The optimal planner on the study's scenes, checked against brute force written here."""

from __future__ import annotations

from fractions import Fraction
from functools import cache
from itertools import combinations
from pathlib import Path

import pytest

from whichone.features.space import QuestionSpace
from whichone.generate import generate_scene
from whichone.planners import Plan, Problem, make
from whichone.planners.optimal import min_total_depth
from whichone.scene import Scene
from whichone.scene_io import load_scene

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def plan(scene: Scene, k: int, planner: str = "optimal", request: int = 0, **options: object) -> Plan:
    problem = Problem(scene, scene.requests[request].targets, max_options=k)
    return make(planner, **options).plan(problem)


def brute_force_over_space(space: QuestionSpace) -> int:
    """Plain exhaustive recursion (no bounds, no pruning) over the library's question space."""

    @cache
    def best(mask: int) -> int:
        if mask.bit_count() <= 1:
            return 0
        return mask.bit_count() + min(sum(best(p) for p in s.parts) for s in space.splits(mask))

    return best(space.full)


def independent_spatial_optimum(points: list[tuple[float, float, int]], k: int) -> int:
    """Brute force written from scratch: contiguous runs of columns, rows and layers only."""

    def levels(values: list[float], tolerance: float) -> list[int]:
        order = sorted(set(values))
        groups: list[list[float]] = []
        for v in order:
            if groups and v - groups[-1][-1] <= tolerance:
                groups[-1].append(v)
            else:
                groups.append([v])
        return [next(g for g, group in enumerate(groups) if v in group) for v in values]

    @cache
    def best(items: frozenset[int]) -> int:
        if len(items) <= 1:
            return 0
        members = sorted(items)
        found = None
        for axis, tolerance in ((0, 0.02), (1, 0.02), (2, 0.0)):
            lv = levels([float(points[i][axis]) for i in members], tolerance)
            m = max(lv) + 1
            for parts in range(2, min(k, m) + 1):
                for cuts in combinations(range(1, m), parts - 1):
                    bounds = (0, *cuts, m)
                    groups = [frozenset(i for i, v in zip(members, lv, strict=True)
                                        if bounds[j] <= v < bounds[j + 1]) for j in range(parts)]
                    cost = sum(best(g) for g in groups)
                    found = cost if found is None else min(found, cost)
        assert found is not None
        return len(items) + found

    return best(frozenset(range(len(points))))


def test_plum_pyramid_three_options() -> None:
    scene = load_scene(EXAMPLES / "plum-pyramid.yaml")
    result = plan(scene, 3)
    assert all(len(leaf.candidates) == 1 for leaf, _ in result.root.leaves())  # type: ignore[union-attr]
    assert sorted(result.depths) == sorted(scene.requests[0].targets)
    space = QuestionSpace(scene, scene.requests[0].targets, max_options=3)
    total = round(result.expected_questions * 14)
    assert Fraction(total, 14) == Fraction(result.expected_questions).limit_denominator(100)
    assert total == brute_force_over_space(space)
    layers = {o.id: (2 if o.id.startswith("p-t") else 1 if o.id.startswith("p-m") else 0)
              for o in scene.objects}
    points = [(scene.get(i).x, scene.get(i).y, layers[i]) for i in scene.requests[0].targets]
    independent = independent_spatial_optimum(points, 3)
    assert independent == 36  # columns, rows and layers alone reach 36/14
    assert total <= independent
    assert result.expected_questions <= 36 / 14 + 1e-9
    assert result.expected_questions < 40 / 14  # the study's layer -> row -> position tree
    assert result.proven_optimal


def test_plum_pyramid_beats_the_study_tree_but_that_tree_is_in_the_space() -> None:
    scene = load_scene(EXAMPLES / "plum-pyramid.yaml")
    spatial = plan(scene, 3, families={"spatial"})
    assert spatial.expected_questions == pytest.approx(36 / 14)
    layered = QuestionSpace(scene, scene.requests[0].targets, 3, families={"spatial"})
    layer_first = [s for s in layered.splits(layered.full) if s.feature == "layer" and len(s.parts) == 3]
    assert layer_first, "the study's first question (which layer?) must be askable"


def test_four_cups() -> None:
    scene = load_scene(EXAMPLES / "four-cups.yaml")
    two = plan(scene, 2)
    assert set(two.depths.values()) == {2}
    three = plan(scene, 3)
    assert three.expected_questions == pytest.approx(1.5)
    by_position = plan(scene, 3, families={"spatial"})
    assert by_position.expected_questions == pytest.approx(1.5)


def test_ties_prefer_the_natural_question() -> None:
    scene = load_scene(EXAMPLES / "four-cups.yaml")
    two = plan(scene, 2)
    assert two.root is not None and two.root.question is not None
    assert two.root.question.feature == "attr:color"  # the study's tree: colour, then size
    assert {c.question.feature for c in two.root.children if c.question} == {"ordinal:size"}


def test_one_candidate_needs_no_question_and_none_says_nothing_fits() -> None:
    scene = load_scene(EXAMPLES / "four-cups.yaml")
    single = plan(scene, 3, request=1)
    assert single.max_questions == 0 and single.root is not None and single.root.is_leaf
    snack = load_scene(EXAMPLES / "snack-table.yaml")
    nothing = plan(snack, 3, request=2)
    assert nothing.root is None and nothing.candidates == ()
    assert "nothing" in nothing.notes[0]


def test_twenty_blocks_reach_the_lower_bound() -> None:
    scene = load_scene(EXAMPLES / "twenty-blocks.yaml")
    for k in (2, 3, 4):
        result = plan(scene, k)
        assert round(result.expected_questions * 20) == min_total_depth(20, k)


def test_min_total_depth() -> None:
    assert min_total_depth(1, 3) == 0
    assert min_total_depth(3, 2) == 5  # depths 1, 2, 2
    assert min_total_depth(14, 3) == 36
    assert min_total_depth(4, 3) == 6
    assert min_total_depth(9, 3) == 18


def test_time_budget_falls_back_and_says_so() -> None:
    scene = generate_scene(5, 200, "scatter")
    problem = Problem(scene, scene.requests[0].targets, max_options=3, time_budget=0.01)
    result = make("optimal").plan(problem)
    greedy = make("greedy").plan(problem)
    assert not result.proven_optimal
    assert any("budget" in note for note in result.notes)
    assert result.expected_questions <= greedy.expected_questions + 1e-9
    assert sorted(result.depths) == sorted(problem.candidates)


def test_optimal_matches_brute_force_on_small_generated_scenes() -> None:
    for seed in range(12):
        scene = generate_scene(seed, 9, "mixed")
        for k in (2, 3):
            result = plan(scene, k)
            space = QuestionSpace(scene, scene.requests[0].targets, max_options=k)
            assert round(result.expected_questions * 9) == brute_force_over_space(space), (seed, k)
