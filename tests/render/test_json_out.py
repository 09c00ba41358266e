"""JSON output: valid JSON, the field names other tools read, shapes of SPEC.md."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from whichone.planners import Problem, make
from whichone.render.json_out import plan_to_json
from whichone.scene_io import load_scene

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
REQUIRED = {"planner", "candidates", "expected_questions", "max_questions", "lower_bound",
            "proven_optimal", "action_plan", "decision_tree", "nodes"}


def snack_json() -> dict[str, Any]:
    scene = load_scene(EXAMPLES / "snack-table.yaml")
    request = scene.requests[0]
    plan = make("optimal").plan(Problem(scene, request.targets, max_options=2))
    return json.loads(json.dumps(plan_to_json(plan, request.text)))


def test_required_fields_and_figures() -> None:
    data = snack_json()
    assert set(data) >= REQUIRED
    assert data["candidates"] == ["apple-1", "choc-1", "choc-2", "grapes-1"]
    assert data["expected_questions"] == 2.0 and data["max_questions"] == 2
    assert data["lower_bound"] == 2.0 and data["proven_optimal"] is True


def test_nodes_form_a_tree_with_actions_at_leaves() -> None:
    nodes = snack_json()["nodes"]
    by_id = {n["id"]: n for n in nodes}
    assert nodes[0]["parent"] is None and nodes[0]["label"] is None
    assert set(nodes[0]["candidates"]) == {"apple-1", "choc-1", "choc-2", "grapes-1"}
    leaves = [n for n in nodes if n["question"] is None]
    assert sorted(n["candidates"][0] for n in leaves) == sorted(nodes[0]["candidates"])
    for node in nodes[1:]:
        parent = by_id[node["parent"]]
        assert parent["question"] is not None and node["label"]
        assert set(node["candidates"]) < set(parent["candidates"])
        assert node["meaning"]["kind"] in {"value_in", "rank_range", "related", "is_object"}
    apple = next(n for n in leaves if n["candidates"] == ["apple-1"])
    assert apple["actions"] == [{"action": "move away", "object": "toothbrush-1"},
                                {"action": "deliver", "object": "apple-1"}]


def test_action_plan_nests_asks_with_one_branch_per_answer() -> None:
    steps = snack_json()["action_plan"]
    assert len(steps) == 1 and steps[0]["step"] == "<ask>" and steps[0]["reason"]
    delivered = []

    def walk(items: list[dict[str, Any]]) -> None:
        for step in items:
            assert step["step"] in {"<ask>", "<move away>", "<deliver>"} and step["reason"]
            if step["step"] == "<ask>":
                assert len(step["branches"]) >= 2
                for branch in step["branches"]:
                    assert branch["answer"]
                    walk(branch["steps"])
            elif step["step"] == "<deliver>":
                delivered.append(step["object"])
                assert items[-1] is step  # delivery ends its branch

    walk(steps)
    assert sorted(delivered) == ["apple-1", "choc-1", "choc-2", "grapes-1"]


def test_decision_tree_nests_groups_down_to_single_objects() -> None:
    tree = snack_json()["decision_tree"]
    assert list(tree) == ["give me something to eat"]
    found: list[str] = []

    def walk(group: list[Any]) -> None:
        for item in group:
            if isinstance(item, str):
                found.append(item)
            else:
                ((label, inner),) = item.items()
                assert label and isinstance(inner, list) and len(inner) >= 2
                walk(inner)

    walk(tree["give me something to eat"])
    assert sorted(found) == ["apple-1", "choc-1", "choc-2", "grapes-1"]


def test_nothing_fits() -> None:
    scene = load_scene(EXAMPLES / "snack-table.yaml")
    plan = make("optimal").plan(Problem(scene, ()))
    data = plan_to_json(plan, "bring me a banana")
    assert data["nothing_fits"] is True and data["candidates"] == []
    assert data["action_plan"][0]["step"] == "<say>"
    assert data["nodes"] == [{"id": 0, "parent": None, "label": None, "question": None,
                              "feature": None, "meaning": None, "candidates": [], "actions": []}]
