from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from whichone.errors import InputError
from whichone.planners import Problem, make
from whichone.render.dot import render_dot, write_dot
from whichone.render.text import render_text
from whichone.scene_io import load_scene

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def pyramid_plan():  # type: ignore[no-untyped-def]
    scene = load_scene(EXAMPLES / "plum-pyramid.yaml")
    return make("optimal").plan(Problem(scene, scene.requests[0].targets, max_options=3))


def test_text_tree_shows_figures_questions_and_actions() -> None:
    text = render_text(pyramid_plan(), "bring me a plum")
    assert text.splitlines()[0] == "Request: bring me a plum"
    assert "2.571 expected questions, 3 at most" in text and "proven optimal" in text
    assert text.count("deliver ") == 14
    assert "move away p-t-00, then move away p-m-00, then deliver p-b-00" in text


def test_dot_has_one_node_per_tree_node_and_labelled_edges() -> None:
    plan = pyramid_plan()
    source = render_dot(plan, 'say "plum"')
    assert source.startswith("digraph plan {") and source.rstrip().endswith("}")
    nodes = re.findall(r"^  (n\d+) \[", source, flags=re.M)
    edges = re.findall(r"^  n\d+ -> n\d+ \[label=", source, flags=re.M)
    total = sum(1 for _ in _all(plan.root))
    assert len(nodes) == total and len(edges) == total - 1
    assert '\\"plum\\"' in source  # quotes escaped


def _all(node):  # type: ignore[no-untyped-def]
    yield node
    for child in node.children:
        yield from _all(child)


def test_write_dot_file_and_refuse_unknown_suffix(tmp_path: Path) -> None:
    plan = pyramid_plan()
    out = write_dot(plan, tmp_path / "tree.dot")
    assert out.read_text().startswith("digraph")
    with pytest.raises(InputError, match=r"tree\.txt"):
        write_dot(plan, tmp_path / "tree.txt")


@pytest.mark.skipif(shutil.which("dot") is None, reason="Graphviz 'dot' is not installed")
def test_render_svg(tmp_path: Path) -> None:
    out = write_dot(pyramid_plan(), tmp_path / "tree.svg")
    assert "<svg" in out.read_text()
