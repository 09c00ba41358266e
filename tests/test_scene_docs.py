"""docs/scenes.md documents the format the loader reads: every field it accepts is named.

The field lists come from the loader's own constants, and the constants are checked
against what the loader does, so a field added to the loader and not to the page fails.
"""

from __future__ import annotations

import ast
import inspect
import re
import subprocess
import sys
from pathlib import Path

import pytest

from whichone import scene_check, scene_io
from whichone.errors import SceneError
from whichone.scene_io import parse_scene, scene_from_data

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "scenes.md"


def minimal() -> dict[str, object]:
    return {"name": "s", "description": "a cup", "requests": [{"text": "a cup", "targets": ["c"]}],
            "objects": [{"id": "c", "category": "cup", "position": [0, 0, 0]},
                        {"id": "d", "category": "cup", "position": [1, 0, 0], "rests_on": "table"},
                        {"id": "e", "category": "egg", "position": [0, 0, 0.01], "in": "c"}]}


def named_fields() -> set[str]:
    """Every `code` span of the page."""
    return set(re.findall(r"`([^`\n]+)`", DOC.read_text(encoding="utf-8")))


def test_every_field_the_loader_accepts_is_named_in_the_page() -> None:
    fields = {*scene_io.SCENE_KEYS, *scene_io.REQUEST_KEYS, *scene_io.RESERVED_OBJECT_KEYS,
              *scene_io.NOTE_KEYS, *scene_io.NOTE_PREFIXES, *scene_io.SCENE_SUFFIXES}
    missing = sorted(fields - named_fields())
    assert not missing, f"docs/scenes.md does not name {missing}"


def keys_the_loader_reads() -> set[str]:
    """Every literal key the loader's code looks up: `self.text(data, "key", ...)`,
    `self.items(top, "key", ...)`, `"key" in data`, `data["key"]`, `data.get("key")`; read from
    its source."""
    found: set[str] = set()

    def literal(node: ast.AST) -> str | None:
        return node.value if isinstance(node, ast.Constant) and isinstance(node.value, str) else None

    for node in ast.walk(ast.parse(inspect.getsource(scene_check))):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute):
            if node.func.attr in ("text", "items") and len(node.args) >= 2 and literal(node.args[1]):
                found.add(literal(node.args[1]) or "")
            if node.func.attr == "get" and node.args and literal(node.args[0]):
                found.add(literal(node.args[0]) or "")
        elif (isinstance(node, ast.Compare) and isinstance(node.ops[0], ast.In | ast.NotIn)
              and isinstance(node.comparators[0], ast.Name) and literal(node.left)):
            found.add(literal(node.left) or "")
        elif isinstance(node, ast.Subscript) and isinstance(node.value, ast.Name) and literal(node.slice):
            found.add(literal(node.slice) or "")
    return found


def test_the_constants_are_the_keys_the_loader_reads() -> None:
    read = keys_the_loader_reads()
    assert {"name", "objects", "targets", "rests_on", "in"} <= read  # the scan sees the loader
    assert read == {*scene_io.SCENE_KEYS, *scene_io.REQUEST_KEYS, *scene_io.RESERVED_OBJECT_KEYS}
    assert not read - named_fields()


@pytest.mark.parametrize("key", scene_io.SCENE_KEYS)
def test_each_top_level_field_is_one_the_loader_requires(key: str) -> None:
    data = minimal()
    del data[key]
    with pytest.raises(SceneError) as caught:
        scene_from_data(data)
    assert caught.value.field == key and "missing" in caught.value.problem


@pytest.mark.parametrize("key", scene_io.REQUEST_KEYS)
def test_each_request_field_is_one_the_loader_requires(key: str) -> None:
    data = minimal()
    del data["requests"][0][key]  # type: ignore[index]
    with pytest.raises(SceneError) as caught:
        scene_from_data(data)
    assert caught.value.field == f"requests[0].{key}"


@pytest.mark.parametrize("key", scene_io.REQUIRED_OBJECT_KEYS)
def test_each_required_object_field_is_required(key: str) -> None:
    data = minimal()
    del data["objects"][0][key]  # type: ignore[index]
    with pytest.raises(SceneError, match=re.escape(key)):
        scene_from_data(data)


def test_the_other_reserved_object_keys_are_read_as_links_not_attributes() -> None:
    scene = scene_from_data(minimal())
    optional = set(scene_io.RESERVED_OBJECT_KEYS) - set(scene_io.REQUIRED_OBJECT_KEYS)
    assert optional == {"rests_on", "in"}
    assert scene.get("e").inside == "c" and scene.get("d").rests_on == ()
    assert all(not o.attributes for o in scene.objects)


def test_note_keys_and_prefixes_are_not_attributes_and_other_keys_are() -> None:
    data = minimal()
    notes = {**{key: "a note" for key in scene_io.NOTE_KEYS},
             **{f"{prefix}origin": "a note" for prefix in scene_io.NOTE_PREFIXES}}
    data["objects"][0].update(notes, color="blue")  # type: ignore[index]
    assert dict(scene_from_data(data).get("c").attributes) == {"color": "blue"}


def test_the_worked_example_of_the_page_loads_as_it_says() -> None:
    text = DOC.read_text(encoding="utf-8")
    example = re.search(r"## A worked example\n\n```yaml\n(.*?)```", text, re.S)
    assert example is not None
    scene = parse_scene(example.group(1), source="docs/scenes.md")
    assert sum(max(1, len(r.targets)) for r in scene.requests) == 5
    assert scene.blockers("book-red") == ("book-blue", "book-green")
    assert scene.blockers("egg-1") == ("lid-1",)


def test_readme_links_the_page_and_nothing_cites_the_missing_file() -> None:
    assert "](docs/scenes.md)" in (ROOT / "README.md").read_text(encoding="utf-8")
    old = "SCENES" + ".md"  # case-sensitive: the old name of a file the repository never had
    citing = [str(p.relative_to(ROOT)) for folder in ("src", "tests", "benchmarks", "examples", "scripts")
              for p in (ROOT / folder).rglob("*") if p.is_file() and p.suffix in (".py", ".md", ".yaml", ".sh")
              and old in p.read_text(encoding="utf-8", errors="replace")]
    citing += ["README.md"] if old in (ROOT / "README.md").read_text(encoding="utf-8") else []
    assert citing == []


def test_a_scene_error_at_the_command_line_points_to_the_page(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\ndescription: x\nrequests: []\nobjects: []\n", encoding="utf-8")
    run = subprocess.run([sys.executable, "-m", "whichone.cli", "plan", str(bad), "--request-index", "0"],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 2
    assert "bad.yaml" in run.stderr and "docs/scenes.md" in run.stderr and "Traceback" not in run.stderr
