"""A plan as JSON: the study's action plan and decision tree, and our flat node list.

The study's template repeats keys inside one object, which JSON forbids; we keep its
shape with the steps as a list. Every field name here is read by other tools: keep them.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

from whichone.features.question import Question
from whichone.planners.tree import Plan, PlanNode

MAX_NESTED_QUESTIONS = 32
"""Questions nested in one piece of `action_plan` or `decision_tree`. A deeper branch (a
chain of pointing questions over many candidates) goes on in `continued`, under the id
its node has in `nodes`, so no document nests more than about 4 x 32 levels: any JSON
reader, Python's own included, can read it, and no writer recurses past its limit."""


def plan_to_json(plan: Plan, request: str = "") -> dict[str, Any]:
    """Every figure and shape of a plan, as plain JSON-ready data."""
    pieces = _pieces(plan)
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
        "action_plan": pieces.steps,
        "decision_tree": {request or "candidates": pieces.groups},
        "continued": pieces.continued,
        "nodes": nodes(plan),
    }


@dataclass
class _Pieces:
    steps: list[dict[str, Any]]
    groups: list[Any]
    continued: dict[str, dict[str, Any]] = field(default_factory=dict)


def action_plan(plan: Plan) -> list[dict[str, Any]]:
    """Nested steps: `<ask>` with one branch per answer, `<move away>`, `<deliver>`.

    A branch deeper than `MAX_NESTED_QUESTIONS` is one `<continue>` step naming the node
    whose steps `continued` holds (see `plan_to_json`).
    """
    return _pieces(plan).steps


def decision_tree(plan: Plan, request: str = "") -> dict[str, Any]:
    """Nested groups down to single objects: {"candidates": ["id", {"left": [...]}, ...]}.

    A group deeper than `MAX_NESTED_QUESTIONS` is {"label": {"continued": NODE_ID}}.
    """
    return {request or "candidates": _pieces(plan).groups}


def _pieces(plan: Plan) -> _Pieces:
    """The nested shapes, built bottom-up from a depth-first listing: no recursion."""
    if plan.root is None:
        return _Pieces([{"step": "<say>", "text": "Nothing here fits the request.",
                         "reason": "no object in the scene satisfies it"}], [])
    # Depth first, numbered as in `nodes`; depth counts questions within the node's piece.
    listing: list[tuple[PlanNode, int]] = []
    kids: list[list[int]] = []
    stack: list[tuple[PlanNode, int, int]] = [(plan.root, -1, 0)]
    while stack:
        node, parent, depth = stack.pop()
        number = len(listing)
        listing.append((node, depth))
        kids.append([])
        if parent >= 0:
            kids[parent].append(number)
        for child in reversed(node.children):
            cut = depth + 1 >= MAX_NESTED_QUESTIONS and child.question is not None
            stack.append((child, number, 0 if cut else depth + 1))
    steps: list[list[dict[str, Any]]] = [[] for _ in listing]
    groups: list[list[Any]] = [[] for _ in listing]
    pieces = _Pieces([], [])
    for number in range(len(listing) - 1, -1, -1):  # children before parents
        node, depth = listing[number]
        if node.question is None:
            steps[number] = [{"step": f"<{a.action}>", "object": a.object, "reason": a.reason}
                             for a in node.actions]
            groups[number] = list(node.candidates)
        else:
            options = list(zip(node.question.options, kids[number], strict=True))
            steps[number] = [_ask(node, node.question, [
                (option.label, _continue(kid) if listing[kid][1] == 0 else steps[kid])
                for option, kid in options
            ])]
            groups[number] = [_group(option.label, listing[kid][0], kid, listing[kid][1] == 0, groups[kid])
                              for option, kid in options]
        for kid in kids[number]:
            steps[kid], groups[kid] = [], []  # parents hold them now
        if depth == 0 and number > 0:
            pieces.continued[str(number)] = {"action_plan": steps[number], "decision_tree": groups[number]}
    pieces.steps, pieces.groups = steps[0], groups[0]
    pieces.continued = dict(sorted(pieces.continued.items(), key=lambda item: int(item[0])))
    return pieces


def _ask(node: PlanNode, question: Question, branches: list[tuple[str, list[dict[str, Any]]]]
         ) -> dict[str, Any]:
    n = len(node.candidates)
    return {
        "step": "<ask>",
        "question": question.text,
        "reason": f"{n} candidates remain; the answer splits them "
                  f"{'/'.join(str(len(c.candidates)) for c in node.children)}",
        "branches": [{"answer": answer, "steps": inner} for answer, inner in branches],
    }


def _continue(number: int) -> list[dict[str, Any]]:
    return [{"step": "<continue>", "node": number,
             "reason": f"the plan goes on under continued[{str(number)!r}]"}]


def _group(label: str, child: PlanNode, number: int, cut: bool, inner: list[Any]) -> Any:
    if child.question is None and len(child.candidates) == 1:
        return child.candidates[0]
    if cut:
        return {label: {"continued": number}}
    return {label: inner}  # a group; a leaf holding several is a failed model plan's merged group


def nodes(plan: Plan) -> list[dict[str, Any]]:
    """The flat node list with parent ids that our own tools read (depth first)."""
    if plan.root is None:
        return [{"id": 0, "parent": None, "label": None, "question": None, "feature": None,
                 "meaning": None, "candidates": [], "actions": []}]
    out: list[dict[str, Any]] = []
    stack: list[tuple[PlanNode, int | None, str | None, Any]] = [(plan.root, None, None, None)]
    while stack:
        node, parent, label, meaning = stack.pop()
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
            pairs = list(zip(node.question.options, node.children, strict=True))
            stack.extend((child, number, option.label, asdict(option.meaning))
                         for option, child in reversed(pairs))
    return out
