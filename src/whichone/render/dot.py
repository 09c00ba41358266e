"""A plan as a Graphviz graph, drawn like the study's Figure 4; rendered where `dot` exists."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

from whichone.errors import InputError
from whichone.planners.tree import Plan, PlanNode


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def render_dot(plan: Plan, request: str = "") -> str:
    """DOT source: questions as boxes, answers on the edges, leaves with their actions."""
    lines = ["digraph plan {", "  rankdir=TB;", '  node [fontname="Helvetica"];',
             '  edge [fontname="Helvetica", fontsize=10];']
    if request:
        lines.append(f"  labelloc=t; label={_quote(request)};")
    if plan.root is None:
        lines.append('  n0 [shape=note, label="nothing here fits"];')
    else:
        _emit(plan.root, lines)
    lines.append("}")
    return "\n".join(lines) + "\n"


def _emit(root: PlanNode, lines: list[str]) -> None:
    """Nodes numbered depth first, each edge after its child's subtree; a stack, not
    recursion, so that trees of any depth render."""
    counter = 0
    # (node, its parent's name, the answer leading to it) or an edge line still to write
    stack: list[str | tuple[PlanNode, str | None, str]] = [(root, None, "")]
    while stack:
        item = stack.pop()
        if isinstance(item, str):
            lines.append(item)
            continue
        node, parent, answer = item
        name = f"n{counter}"
        counter += 1
        if parent is not None:
            stack.append(f"  {parent} -> {name} [label={_quote(answer)}];")
        if node.question is None:
            steps = "\n".join(f"{a.action} {a.object}" for a in node.actions)
            lines.append(f"  {name} [shape=ellipse, style=filled, fillcolor=\"#e8f4e8\", "
                         f"label={_quote(steps)}];")
            continue
        lines.append(f"  {name} [shape=box, style=rounded, label={_quote(node.question.text)}];")
        pairs = list(zip(node.question.options, node.children, strict=True))
        stack.extend((child, name, option.label) for option, child in reversed(pairs))


def write_dot(plan: Plan, path: Path, request: str = "") -> Path:
    """Write DOT source, or an image when `path` ends in .svg/.png/.pdf and `dot` exists."""
    source = render_dot(plan, request)
    suffix = path.suffix.lower().lstrip(".")
    if suffix in ("dot", "gv", ""):
        path.write_text(source, encoding="utf-8")
        return path
    if suffix not in ("svg", "png", "pdf"):
        raise InputError(f"{path}: use a .dot, .svg, .png or .pdf file name")
    program = shutil.which("dot")
    if program is None:
        raise InputError(
            f"{path}: rendering needs Graphviz's 'dot' program (apt-get install graphviz); "
            "write a .dot file instead"
        )
    result = subprocess.run([program, f"-T{suffix}", "-o", str(path)], input=source, text=True,
                            capture_output=True, check=False, timeout=60)
    if result.returncode != 0:
        raise InputError(f"{path}: dot failed: {result.stderr.strip()}")
    return path
