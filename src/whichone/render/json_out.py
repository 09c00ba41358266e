"""A plan as JSON: the study's action plan and decision tree, and our flat node list.

The study's template repeats keys inside one object, which JSON forbids; we keep its
shape with the steps as a list. Every field name here is read by other tools: keep them.
"""

from __future__ import annotations

from dataclasses import asdict
from typing import Any

from whichone.planners.tree import Plan, PlanNode


def plan_to_json(plan: Plan, request: str = "") -> dict[str, Any]:
    """Every figure and shape of a plan, as plain JSON-ready data."""
    return {
        "planner": plan.planner,
        "request": request,
        "candidates": list(plan.candidates),
        "max_options": plan.max_options,
        "expected_questions": round(plan.expected_questions, 6),
        "max_questions": plan.max_questions,
        "lower_bound": round(plan.lower_bound, 6),
        "proven_optimal": plan.proven_optimal,
        "nothing_fits": plan.root is None,
        "notes": list(plan.notes),
        "planning_seconds": round(plan.planning_seconds, 6),
        "action_plan": action_plan(plan),
        "decision_tree": decision_tree(plan, request),
        "nodes": nodes(plan),
    }


def action_plan(plan: Plan) -> list[dict[str, Any]]:
    """Nested steps: `<ask>` with one branch per answer, `<move away>`, `<deliver>`."""
    if plan.root is None:
        return [{"step": "<say>", "text": "Nothing here fits the request.",
                 "reason": "no object in the scene satisfies it"}]
    return _steps(plan.root)


def _steps(node: PlanNode) -> list[dict[str, Any]]:
    if node.question is None:
        return [
            {"step": f"<{a.action}>", "object": a.object, "reason": a.reason} for a in node.actions
        ]
    n = len(node.candidates)
    return [{
        "step": "<ask>",
        "question": node.question.text,
        "reason": f"{n} candidates remain; the answer splits them "
                  f"{'/'.join(str(len(c.candidates)) for c in node.children)}",
        "branches": [
            {"answer": option.label, "steps": _steps(child)}
            for option, child in zip(node.question.options, node.children, strict=True)
        ],
    }]


def decision_tree(plan: Plan, request: str = "") -> dict[str, Any]:
    """Nested groups down to single objects: {"candidates": ["id", {"left": [...]}, ...]}."""
    key = request or "candidates"
    if plan.root is None:
        return {key: []}
    return {key: _groups(plan.root)}


def _groups(node: PlanNode) -> list[Any]:
    if node.question is None:
        return list(node.candidates)
    out: list[Any] = []
    for option, child in zip(node.question.options, node.children, strict=True):
        if child.question is None and len(child.candidates) == 1:
            out.append(child.candidates[0])
        else:  # a group; a leaf holding several is a failed model plan's merged group
            out.append({option.label: _groups(child)})
    return out


def nodes(plan: Plan) -> list[dict[str, Any]]:
    """The flat node list with parent ids that our own tools read."""
    out: list[dict[str, Any]] = []
    if plan.root is None:
        out.append({"id": 0, "parent": None, "label": None, "question": None, "feature": None,
                    "meaning": None, "candidates": [], "actions": []})
        return out

    def visit(node: PlanNode, parent: int | None, label: str | None, meaning: Any) -> None:
        number = len(out)
        entry: dict[str, Any] = {
            "id": number,
            "parent": parent,
            "label": label,
            "question": node.question.text if node.question else None,
            "feature": node.question.feature if node.question else None,
            "meaning": meaning,
            "candidates": list(node.candidates),
        }
        if node.question is None:
            entry["actions"] = [{"action": a.action, "object": a.object} for a in node.actions]
        out.append(entry)
        if node.question is not None:
            for option, child in zip(node.question.options, node.children, strict=True):
                visit(child, number, option.label, asdict(option.meaning))

    visit(plan.root, None, None, None)
    return out
