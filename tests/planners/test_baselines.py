"""Greedy, enumeration and POMDP-ATTR baselines behave as described."""

from __future__ import annotations

from pathlib import Path

import pytest

from whichone.errors import UnknownNameError
from whichone.generate import generate_scene
from whichone.planners import Problem, make, registered
from whichone.scene_io import load_scene

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.mark.parametrize("n", [1, 2, 3, 7, 14, 20])
def test_enumeration_asks_n_plus_one_over_two_minus_one_over_n(n: int) -> None:
    scene = generate_scene(1, n, "line")
    result = make("enumeration").plan(Problem(scene, scene.requests[0].targets))
    expected = (n + 1) / 2 - 1 / n if n > 1 else 0.0
    assert result.expected_questions == pytest.approx(expected)
    questions = [node.question for node, _ in result.root.leaves()]  # type: ignore[union-attr]
    assert all(q is None for q in questions)
    node = result.root
    while node is not None and node.question is not None:
        assert node.question.feature.startswith("point:")
        assert [o.label for o in node.question.options] == ["this one", "another one"]
        node = node.children[1]


def test_attr_asks_only_colours_regions_and_pointing() -> None:
    scene = load_scene(EXAMPLES / "plum-pyramid.yaml")
    result = make("attr").plan(Problem(scene, scene.requests[0].targets))
    features = set()
    stack = [result.root]
    while stack:
        node = stack.pop()
        if node is not None and node.question is not None:
            features.add(node.question.feature.partition(":")[0])
            stack.extend(node.children)
    assert features <= {"basic_color", "region", "point"}
    assert "point" in features  # stacked plums share regions: it must point
    optimal = make("optimal").plan(Problem(scene, scene.requests[0].targets))
    assert result.expected_questions > optimal.expected_questions


def test_greedy_handles_a_thousand_objects() -> None:
    scene = generate_scene(2, 1000, "grid")
    result = make("greedy").plan(Problem(scene, scene.requests[0].targets, max_options=3))
    assert len(result.depths) == 1000
    assert result.max_questions <= 12


def test_registry_lists_and_builds_every_planner() -> None:
    names = [spec.name for spec in registered()]
    assert {"optimal", "greedy", "enumeration", "attr"} <= set(names)
    assert all(spec.description for spec in registered())
    for name in names:
        if name in ("llm-zeroshot", "llm-fewshot"):
            continue  # they need a language model: tests/planners/test_study.py builds them
        assert make(name).name == name
    with pytest.raises(UnknownNameError, match=r"known: .*optimal"):
        make("oracle")
