"""Checking scene data against the format (docs/scenes.md): every problem named by field.

`Validator` turns plain data (what YAML or JSON yields) into a `Scene`, or raises
`SceneError` naming the source and the field path (``objects[3] (id 'p-b-02').rests_on``)
and what was found there. Loading files and parsing text live in `whichone.scene_io`.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from typing import Any

from whichone.errors import SceneError
from whichone.scene import TABLE, AttributeValue, Request, Scene, SceneObject

SCENE_KEYS = ("name", "description", "requests", "objects")
"""The top-level fields, all required; other top-level keys are ignored."""
REQUEST_KEYS = ("text", "targets")
"""The fields of a request, both required; other keys are ignored."""
REQUIRED_OBJECT_KEYS = ("id", "category", "position")
RESERVED_OBJECT_KEYS = (*REQUIRED_OBJECT_KEYS, "rests_on", "in")
"""Object keys that are not attributes; every other key (but a note key) is one."""
NOTE_KEYS = frozenset({"note", "notes", "comment", "comments", "source", "provenance"})
NOTE_PREFIXES = ("_", "x-")
"""Object keys that carry notes, not attributes: `NOTE_KEYS` and any key starting so."""

KEBAB = re.compile(r"^[a-z0-9]+(-[a-z0-9]+)*$")
MAX_COORDINATE = 1e6  # metres: far beyond any table, well inside a float's exact range
MAX_NUMBER = 1e6  # an ordinal attribute's magnitude


def _number_problem(number: int | float, limit: float, unit: str) -> str:
    """Why `number` is not usable ('' when it is); never converts a huge int to float."""
    if isinstance(number, float) and not math.isfinite(number):
        return f"must be a finite number, found {number}"
    if not -limit <= number <= limit:  # exact for ints of any size
        shown = repr(number)
        if isinstance(number, int) and abs(number) >= 10 ** 15:  # str() refuses huge ints
            digits = (len(str(abs(number))) if number.bit_length() < 14_000
                      else int(number.bit_length() * math.log10(2)) + 1)
            shown = f"an integer of {digits} digits"
        return f"must be within ±{limit:g}{unit}, found {shown}"
    return ""


def _describe(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return f"a boolean ({str(value).lower()})"
    if isinstance(value, str):
        return f"the text {value!r}"
    if isinstance(value, int | float):
        return f"the number {value}"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a mapping"
    return type(value).__name__


_BOOLEAN_HINT = " (YAML reads unquoted yes/no/on/off/true/false as booleans: quote the word)"


class Validator:
    """One validation pass over plain data; knows the source name for messages."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, field: str, problem: str) -> SceneError:
        return SceneError(self.source, field, problem)

    def mapping(self, value: Any, field: str) -> Mapping[str, Any]:
        if not isinstance(value, dict):
            where = field or "the top level"
            raise self.fail(field, f"expected a mapping of keys to values at {where}, "
                                   f"found {_describe(value)}")
        for key in value:
            if not isinstance(key, str):
                hint = _BOOLEAN_HINT if isinstance(key, bool) else ""
                raise self.fail(field, f"key {key!r} is not text{hint}")
        return value

    def items(self, top: Mapping[str, Any], key: str, noun: str) -> list[Any]:
        """The required, non-empty top-level list `key` of `noun`s ('objects', 'requests')."""
        if key not in top:
            raise self.fail(key, "missing (required)")
        raw = top[key]
        if not isinstance(raw, list):
            raise self.fail(key, f"expected a list of {noun}s, found {_describe(raw)}")
        if not raw:
            raise self.fail(key, f"the list is empty; a scene needs at least one {noun}")
        return raw

    def text(self, data: Mapping[str, Any], key: str, field: str) -> str:
        where = f"{field}.{key}" if field else key
        if key not in data:
            raise self.fail(where, "missing (required)")
        value = data[key]
        if not isinstance(value, str):
            hint = _BOOLEAN_HINT if isinstance(value, bool) else ""
            raise self.fail(where, f"expected text, found {_describe(value)}{hint}")
        if not value.strip():
            raise self.fail(where, "is empty")
        return value.strip()

    def scene(self, data: Any) -> Scene:
        top = self.mapping(data, "")
        name = self.text(top, "name", "")
        if not KEBAB.match(name):
            raise self.fail("name", f"{name!r} is not kebab-case (like 'plum-pyramid')")
        description = self.text(top, "description", "")
        objects = self.objects(top)
        by_id = {o.id: o for o in objects}
        requests = self.requests(top, by_id)
        self.check_links(objects, by_id)
        return Scene(name=name, description=description, objects=objects, requests=requests)

    def objects(self, top: Mapping[str, Any]) -> tuple[SceneObject, ...]:
        raw = self.items(top, "objects", "object")
        objects: list[SceneObject] = []
        first_index: dict[str, int] = {}
        for index, item in enumerate(raw):
            obj = self.object(item, index)
            if obj.id in first_index:
                raise self.fail(
                    f"objects[{index}].id",
                    f"duplicate id {obj.id!r} (already used by objects[{first_index[obj.id]}])",
                )
            first_index[obj.id] = index
            objects.append(obj)
        return tuple(objects)

    def object(self, item: Any, index: int) -> SceneObject:
        field = f"objects[{index}]"
        data = self.mapping(item, field)
        object_id = self.text(data, "id", field)
        if object_id == TABLE:
            raise self.fail(f"{field}.id", f"{TABLE!r} is reserved for the table itself")
        field = f"{field} (id {object_id!r})"
        category = self.text(data, "category", field)
        position = self.position(data, field)
        rests_on = self.rests_on(data, field)
        inside: str | None = None
        if "in" in data:
            inside = self.text(data, "in", field)
            if rests_on == (TABLE,):
                raise self.fail(
                    f"{field}.rests_on",
                    f"says 'table' but the object is in {inside!r}; an object in a container "
                    "rests in it, not on the table",
                )
        attributes: dict[str, AttributeValue] = {}
        for key, value in data.items():
            if key in RESERVED_OBJECT_KEYS or _is_note(key):
                continue
            attributes[key] = self.attribute(value, f"{field}.{key}")
        return SceneObject(
            id=object_id,
            category=category,
            position=position,
            rests_on=() if rests_on == (TABLE,) else rests_on,
            inside=inside,
            attributes=attributes,
        )

    def position(self, data: Mapping[str, Any], field: str) -> tuple[float, float, float]:
        where = f"{field}.position"
        if "position" not in data:
            raise self.fail(where, "missing (required): [x, y, z] in metres")
        value = data["position"]
        if not isinstance(value, list):
            raise self.fail(where, f"expected a list [x, y, z] of numbers, found {_describe(value)}")
        if len(value) != 3:
            raise self.fail(where, f"expected 3 numbers [x, y, z], found {len(value)}")
        numbers: list[float] = []
        for axis, number in zip("xyz", value, strict=True):
            if isinstance(number, bool) or not isinstance(number, int | float):
                raise self.fail(where, f"{axis} must be a number, found {_describe(number)}")
            problem = _number_problem(number, MAX_COORDINATE, " m")
            if problem:
                raise self.fail(where, f"{axis} {problem}")
            numbers.append(float(number))
        return (numbers[0], numbers[1], numbers[2])

    def rests_on(self, data: Mapping[str, Any], field: str) -> tuple[str, ...]:
        where = f"{field}.rests_on"
        if "rests_on" not in data:
            return ()
        value = data["rests_on"]
        items = value if isinstance(value, list) else [value]
        if not items:
            raise self.fail(where, "is an empty list; leave it out or write 'table'")
        ids: list[str] = []
        for item in items:
            if not isinstance(item, str) or not item.strip():
                hint = _BOOLEAN_HINT if isinstance(item, bool) else ""
                raise self.fail(where, f"expected an id or a list of ids, found {_describe(item)}"
                                       f"{hint}")
            if item.strip() in ids:
                raise self.fail(where, f"names {item.strip()!r} twice")
            ids.append(item.strip())
        if TABLE in ids and len(ids) > 1:
            raise self.fail(where, "mixes 'table' with object ids; an object rests either on "
                                   "the table or on objects")
        return tuple(ids)

    def attribute(self, value: Any, where: str) -> AttributeValue:
        if isinstance(value, bool):
            raise self.fail(where, f"booleans are not allowed as attribute values{_BOOLEAN_HINT}")
        if isinstance(value, str):
            if not value.strip():
                raise self.fail(where, "is empty text")
            return value.strip()
        if isinstance(value, int | float):
            problem = _number_problem(value, MAX_NUMBER, "")
            if problem:
                raise self.fail(where, problem)
            return value
        raise self.fail(
            where,
            f"an attribute must be text (categorical) or a number (ordinal), "
            f"found {_describe(value)}",
        )

    def requests(
        self, top: Mapping[str, Any], by_id: Mapping[str, SceneObject]
    ) -> tuple[Request, ...]:
        raw = self.items(top, "requests", "request")
        requests: list[Request] = []
        for index, item in enumerate(raw):
            field = f"requests[{index}]"
            data = self.mapping(item, field)
            text = self.text(data, "text", field)
            where = f"{field}.targets"
            if "targets" not in data:
                raise self.fail(where, "missing (required); write [] when nothing fits")
            targets = data["targets"]
            if not isinstance(targets, list):
                raise self.fail(where, f"expected a list of object ids, found {_describe(targets)}")
            seen: list[str] = []
            for target in targets:
                if not isinstance(target, str):
                    raise self.fail(where, f"expected object ids, found {_describe(target)}")
                if target not in by_id:
                    raise self.fail(where, f"unknown object id {target!r}")
                if target in seen:
                    raise self.fail(where, f"names {target!r} twice")
                seen.append(target)
            requests.append(Request(text=text, targets=tuple(seen)))
        return tuple(requests)

    def check_links(self, objects: tuple[SceneObject, ...], by_id: Mapping[str, SceneObject]) -> None:
        for index, obj in enumerate(objects):
            field = f"objects[{index}] (id {obj.id!r})"
            for below in obj.rests_on:
                if below not in by_id:
                    raise self.fail(f"{field}.rests_on", f"unknown object id {below!r}")
                if below == obj.id:
                    raise self.fail(f"{field}.rests_on", "an object cannot rest on itself")
            if obj.inside is not None:
                if obj.inside not in by_id:
                    raise self.fail(f"{field}.in", f"unknown object id {obj.inside!r}")
                if obj.inside == obj.id:
                    raise self.fail(f"{field}.in", "an object cannot be inside itself")
        cycle = _find_cycle(objects)
        if cycle:
            index = next(i for i, o in enumerate(objects) if o.id == cycle[0])
            path = " -> ".join([*cycle, cycle[0]])
            raise self.fail(
                f"objects[{index}] (id {cycle[0]!r}).rests_on/in",
                f"objects support or contain each other in a cycle: {path}",
            )


def _is_note(key: str) -> bool:
    return key in NOTE_KEYS or key.startswith(NOTE_PREFIXES)


def _find_cycle(objects: tuple[SceneObject, ...]) -> list[str]:
    """A cycle in the 'rests on or is inside' graph, as a list of ids, or []."""
    edges = {o.id: [*o.rests_on, *([o.inside] if o.inside else [])] for o in objects}
    state: dict[str, int] = {}  # 1 = on the current path, 2 = finished
    for start in edges:
        if state.get(start):
            continue
        path: list[str] = []
        stack: list[tuple[str, int]] = [(start, 0)]
        while stack:
            node, next_edge = stack.pop()
            if next_edge == 0:
                state[node] = 1
                path.append(node)
            targets = edges[node]
            if next_edge < len(targets):
                stack.append((node, next_edge + 1))
                target = targets[next_edge]
                if state.get(target) == 1:
                    return path[path.index(target):]
                if not state.get(target):
                    stack.append((target, 0))
            else:
                state[node] = 2
                path.pop()
    return []
