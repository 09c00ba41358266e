"""Read scene files (docs/scenes.md) from YAML or JSON, rejecting malformed ones clearly.

Every problem raises `SceneError` naming the file and the field path
(``objects[3] (id 'p-b-02').rests_on``). YAML is read with duplicate keys refused, so
that nothing written in the file is silently dropped.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import yaml

from whichone.errors import SceneError
from whichone.scene import Scene, SceneObject
from whichone.scene_check import (  # noqa: F401  (the format's keys, re-exported for readers of this module)
    NOTE_KEYS,
    NOTE_PREFIXES,
    REQUEST_KEYS,
    REQUIRED_OBJECT_KEYS,
    RESERVED_OBJECT_KEYS,
    SCENE_KEYS,
    Validator,
)

SCENE_SUFFIXES = (".yaml", ".yml", ".json")


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader that refuses duplicate keys instead of keeping the last one."""


def _construct_mapping(loader: _StrictLoader, node: yaml.MappingNode, deep: bool = False) -> Any:
    seen: dict[Any, int] = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        if isinstance(key, list | dict):
            continue  # unhashable: reported later as a non-string key
        if key in seen:
            raise yaml.constructor.ConstructorError(
                None,
                None,
                f"duplicate key {key!r} (first on line {seen[key] + 1})",
                key_node.start_mark,
            )
        seen[key] = key_node.start_mark.line
    return loader.construct_mapping(node, deep=deep)


_StrictLoader.add_constructor(
    yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG,
    _construct_mapping,
)


def load_scene(path: str | Path) -> Scene:
    """Read and validate one scene file (.yaml, .yml or .json)."""
    path = Path(path)
    source = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SceneError(source, "", "no such file") from None
    except IsADirectoryError:
        raise SceneError(source, "", "is a folder, not a scene file") from None
    except UnicodeDecodeError as exc:
        raise SceneError(source, "", f"not UTF-8 text ({exc.reason})") from None
    except OSError as exc:
        raise SceneError(source, "", f"cannot read: {exc.strerror}") from None
    return parse_scene(text, source=source, as_json=path.suffix.lower() == ".json")


def parse_scene(text: str, *, source: str = "<data>", as_json: bool = False) -> Scene:
    """Parse scene text (YAML, or JSON when `as_json`) and validate it."""
    if not text.strip():
        raise SceneError(source, "", "the file is empty")
    data: Any
    if as_json:
        try:
            data = json.loads(text, object_pairs_hook=_json_pairs)
        except json.JSONDecodeError as exc:
            raise SceneError(
                source, "", f"not valid JSON (line {exc.lineno}, column {exc.colno}: {exc.msg})"
            ) from None
        except _DuplicateKey as exc:
            raise SceneError(source, "", f"not valid JSON: duplicate key {exc.key!r}") from None
    else:
        try:
            data = yaml.load(text, Loader=_StrictLoader)
        except yaml.YAMLError as exc:
            raise SceneError(source, "", f"not valid YAML ({_yaml_problem(exc)})") from None
    if data is None:
        raise SceneError(source, "", "the file holds no scene (only comments or nulls)")
    return scene_from_data(data, source=source)


class _DuplicateKey(ValueError):
    def __init__(self, key: str) -> None:
        self.key = key
        super().__init__(key)


def _json_pairs(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise _DuplicateKey(key)
        out[key] = value
    return out


def _yaml_problem(exc: yaml.YAMLError) -> str:
    mark = getattr(exc, "problem_mark", None)
    problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
    if mark is not None:
        return f"line {mark.line + 1}, column {mark.column + 1}: {problem}"
    return str(problem)


def scene_from_data(data: Any, *, source: str = "<data>") -> Scene:
    """Validate a scene given as plain data (what YAML or JSON yields)."""
    return Validator(source).scene(data)


def scene_to_data(scene: Scene) -> dict[str, Any]:
    """The docs/scenes.md structure of a scene (inverse of `scene_from_data`)."""
    return {
        "name": scene.name,
        "description": scene.description,
        "requests": [{"text": r.text, "targets": list(r.targets)} for r in scene.requests],
        "objects": [object_to_data(o) for o in scene.objects],
    }


def object_to_data(obj: SceneObject) -> dict[str, Any]:
    data: dict[str, Any] = {"id": obj.id, "category": obj.category, "position": list(obj.position)}
    if obj.rests_on:
        data["rests_on"] = obj.rests_on[0] if len(obj.rests_on) == 1 else list(obj.rests_on)
    if obj.inside is not None:
        data["in"] = obj.inside
    data.update(obj.attributes)
    return data


def scene_files(paths: list[str | Path]) -> list[Path]:
    """Expand files and folders (recursively) into a sorted list of scene files."""
    found: list[Path] = []
    for item in paths:
        path = Path(item)
        if path.is_dir():
            found.extend(
                p for p in sorted(path.rglob("*")) if p.is_file() and p.suffix.lower() in SCENE_SUFFIXES
            )
        else:
            found.append(path)
    return found
