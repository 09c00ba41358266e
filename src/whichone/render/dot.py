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
        counter = [0]
        _emit(plan.root, lines, counter)
    lines.append("}")
    return "\n".join(lines) + "\n"


def _emit(node: PlanNode, lines: list[str], counter: list[int]) -> str:
    name = f"n{counter[0]}"
    counter[0] += 1
    if node.question is None:
        steps = "\n".join(f"{a.action} {a.object}" for a in node.actions)
        lines.append(f"  {name} [shape=ellipse, style=filled, fillcolor=\"#e8f4e8\", "
                     f"label={_quote(steps)}];")
        return name
    lines.append(f"  {name} [shape=box, style=rounded, label={_quote(node.question.text)}];")
    for option, child in zip(node.question.options, node.children, strict=True):
        child_name = _emit(child, lines, counter)
        lines.append(f"  {name} -> {child_name} [label={_quote(option.label)}];")
    return name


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
