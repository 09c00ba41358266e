"""A chain of 2,000 leaves renders as text, DOT and JSON, and the JSON nests boundedly."""

from __future__ import annotations

import json
import re
from typing import Any

import pytest

from whichone.planners import Plan, Problem, make
from whichone.render.dot import render_dot
from whichone.render.json_out import MAX_NESTED_QUESTIONS, plan_to_json
from whichone.render.text import render_text
from whichone.scene import Request, Scene, SceneObject

N = 2000


@pytest.fixture(scope="module")
def chain() -> Plan:
    objects = tuple(SceneObject(id=f"m{i:04d}", category="marble", position=(0.0, 0.0, 0.01))
                    for i in range(N))
    scene = Scene(name="heap", description="", objects=objects,
                  requests=(Request("a marble", tuple(o.id for o in objects)),))
    plan = make("enumeration").plan(Problem(scene, scene.requests[0].targets))
    assert plan.max_questions == N - 1  # a chain: every question peels one marble off
    return plan


def depth_of(data: Any) -> int:
    """Nesting depth of JSON data, counted without recursion."""
    deepest, stack = 0, [(data, 1)]
    while stack:
        item, depth = stack.pop()
        if isinstance(item, dict | list):
            deepest = max(deepest, depth)
            stack.extend((v, depth + 1) for v in (item.values() if isinstance(item, dict) else item))
    return deepest


def test_text_of_a_deep_chain(chain: Plan) -> None:
    text = render_text(chain, "a marble")
    assert text.count("deliver ") == N
    assert text.count("? Is it this one?") == N - 1


def test_dot_of_a_deep_chain(chain: Plan) -> None:
    source = render_dot(chain)
    nodes = re.findall(r"^  (n\d+) \[", source, flags=re.M)
    edges = re.findall(r"^  n\d+ -> n\d+ \[label=", source, flags=re.M)
    assert len(nodes) == 2 * N - 1 and len(edges) == 2 * N - 2


def test_json_of_a_deep_chain_is_complete_and_nests_boundedly(chain: Plan) -> None:
    data = plan_to_json(chain, "a marble")
    back = json.loads(json.dumps(data, indent=2))  # both directions, Python's own JSON
    assert back == json.loads(json.dumps(data))
    assert depth_of(back) <= 4 * MAX_NESTED_QUESTIONS + 8
    assert len(back["nodes"]) == 2 * N - 1
    assert len(back["continued"]) >= (N - 1) // MAX_NESTED_QUESTIONS

    delivered: list[str] = []
    pending: list[list[dict[str, Any]]] = [back["action_plan"]]
    followed: set[str] = set()
    while pending:  # the action plan, following every <continue> into `continued`
        for step in pending.pop():
            if step["step"] == "<ask>":
                pending.extend(branch["steps"] for branch in step["branches"])
            elif step["step"] == "<continue>":
                key = str(step["node"])
                assert key not in followed and back["nodes"][step["node"]]["question"]
                followed.add(key)
                pending.append(back["continued"][key]["action_plan"])
            elif step["step"] == "<deliver>":
                delivered.append(step["object"])
    assert followed == set(back["continued"])
    assert sorted(delivered) == sorted(chain.candidates)

    found: list[str] = []
    groups: list[list[Any]] = [back["decision_tree"]["a marble"]]
    while groups:  # the decision tree, the same way
        for item in groups.pop():
            if isinstance(item, str):
                found.append(item)
                continue
            ((_, inner),) = item.items()
            if isinstance(inner, dict):
                groups.append(back["continued"][str(inner["continued"])]["decision_tree"])
            else:
                groups.append(inner)
    assert sorted(found) == sorted(chain.candidates)
