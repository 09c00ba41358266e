"""A plan as a readable tree for terminals."""

from __future__ import annotations

from whichone.planners.tree import Plan, PlanNode


def summary(plan: Plan) -> str:
    """One line of figures: expected and worst-case questions, the bound, optimality."""
    if plan.root is None:
        return f"{plan.planner}: nothing fits the request; no question to ask"
    proof = "proven optimal" if plan.proven_optimal else "not proven optimal"
    n = len(plan.candidates)
    plural = "s" if n != 1 else ""
    return (f"{plan.planner}: {n} candidate{plural}, "
            f"{plan.expected_questions:.3f} expected questions, {plan.max_questions} at most, "
            f"lower bound log_{plan.max_options}(n) = {plan.lower_bound:.3f}, {proof}")


def render_text(plan: Plan, request: str = "") -> str:
    lines = []
    if request:
        lines.append(f"Request: {request}")
    lines.append(summary(plan))
    lines.extend(f"note: {note}" for note in plan.notes)
    if plan.root is None:
        lines.append("-> say: nothing here fits the request")
    else:
        lines.extend(_node(plan.root, ""))
    return "\n".join(lines)


def _actions(node: PlanNode) -> str:
    return ", then ".join(f"{a.action} {a.object}" for a in node.actions)


def _node(root: PlanNode, indent: str) -> list[str]:
    """The tree as lines, depth first, each branch followed by its subtree.

    A stack of lines still to print and questions still to open, not recursion: a chain
    of pointing questions over thousands of candidates prints too.
    """
    lines: list[str] = []
    stack: list[str | tuple[PlanNode, str]] = [(root, indent)]
    while stack:
        item = stack.pop()
        if isinstance(item, str):
            lines.append(item)
            continue
        node, here = item
        if node.question is None:
            lines.append(f"{here}-> {_actions(node)}")
            continue
        lines.append(f"{here}? {node.question.text}")
        todo: list[str | tuple[PlanNode, str]] = []
        count = len(node.children)
        for index, (option, child) in enumerate(zip(node.question.options, node.children, strict=True)):
            last = index == count - 1
            branch = "└─ " if last else "├─ "
            if child.question is None:
                todo.append(f"{here}{branch}{option.label} -> {_actions(child)}")
            else:
                todo.append(f"{here}{branch}{option.label} ({len(child.candidates)} left)")
                todo.append((child, here + ("   " if last else "│  ")))
        stack.extend(reversed(todo))
    return lines
