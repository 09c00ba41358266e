"""Expand object groups into objects with coordinates (docs/scenes.md frame, metres).

Each group is laid out on its own first (`layout`: a row along x, a grid of rows front to back,
a stack up z, a pyramid of centred layers whose objects rest on those below), then the
groups are placed: what is on or in another group goes on top of or inside it, the
groups standing on the table go into cells of a coarse plan (left/right/behind/in
front of one another) that become coordinates. Where the text was silent (which side
"next to" is, which of four cups are the blue ones) a default is taken and said in
`assumptions`, and the features it decides go into `assumed_features`.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, field

from whichone.errors import ContradictionError
from whichone.language.reading.dimensions import Size
from whichone.language.reading.groups import (
    ObjectGroup,
    check_groups,
    repair_groups,
)
from whichone.language.reading.layout import _layout, _Member
from whichone.language.reading.result import ReadScene
from whichone.language.reading.values import (
    _Notes,
    _values,
    brands_as_written,
    contents_as_written,
    sizes_as_compared,
    wines_as_contents,
)
from whichone.language.reading.words import plural
from whichone.scene import AttributeValue, Scene, SceneObject

TABLE_Y = 0.40
"""Metres from the near edge to the middle of the part of the table in use."""
GROUP_GAP = 0.05

_DIRECTIONS = {
    "right_of": (1, 0), "left_of": (-1, 0), "behind": (0, 1), "in_front_of": (0, -1), "next_to": (1, 0),
}  # fmt: skip


@dataclass
class _Placed:
    """One object in world coordinates while the scene is built."""

    id: str
    group: int
    position: tuple[float, float, float]
    size: Size
    rests_on: tuple[str, ...] = ()
    inside: str | None = None
    attributes: dict[str, AttributeValue] = field(default_factory=dict)

    @property
    def top(self) -> float:
        return self.position[2] + self.size.height / 2


def expand(
    groups: Sequence[ObjectGroup],
    *,
    description: str = "",
    name: str = "read",
    unread: Sequence[str] = (),
    assumptions: Sequence[str] = (),
    assumed_features: Sequence[str] = (),
    conflicts: Sequence[str] = (),
    strict: bool = False,
    corrected: str | None = None,
) -> ReadScene:
    """The objects of `groups`, with every problem reported.

    A part whose numbers clash (a 3 by 3 grid of eight) is dropped and noted in
    `conflicts`, or raises `ContradictionError` when `strict`. Other problems (a relation
    to an unknown group) drop the part at fault and are reported in `unread`; the notes
    given by the caller come first in the result. `corrected`: the description with its
    misspellings corrected, where contents are looked up as written ('a box of nials').
    """
    notes = _Notes(list(unread), list(assumptions), set(assumed_features))
    clashes = list(conflicts)
    problems = check_groups(list(groups))
    for problem in problems:
        if problem.contradiction and strict:
            raise ContradictionError(_group_phrase(groups, problem.group), problem.message)
        if problem.contradiction:
            clashes.append(f"{_group_phrase(groups, problem.group)!r}: {problem.message}; that part left out")
        else:
            notes.unread.append(problem.message)
    clean = repair_groups(list(groups), problems)
    layouts = [_layout(g, notes) for g in clean]
    placed = _place(clean, layouts, notes)
    objects = tuple(
        SceneObject(
            id=p.id,
            category=clean[p.group].category.strip().lower(),
            position=(_round(p.position[0]), _round(p.position[1]), _round(p.position[2])),
            rests_on=p.rests_on,
            inside=p.inside,
            attributes=p.attributes,
        )
        for p in placed
    )
    objects = wines_as_contents(brands_as_written(sizes_as_compared(objects), description))
    objects = contents_as_written(objects, description if corrected is None else corrected)
    scene = Scene(name=name, description=description, objects=objects)
    return ReadScene(scene, tuple(notes.unread), tuple(notes.assumptions), frozenset(notes.features),
                     conflicts=tuple(clashes))


def _round(value: float) -> float:
    return round(value, 4) + 0.0  # + 0.0 turns -0.0 into 0.0


def _group_phrase(groups: Sequence[ObjectGroup], group_id: str) -> str:
    for group in groups:
        if group.id == group_id:
            return f"{group.count} {group.category if group.count == 1 else plural(group.category)}"
    return group_id


# --- placing the groups ------------------------------------------------------------------------


def _slug(category: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", category.strip().lower()).strip("-") or "object"


def _place(groups: list[ObjectGroup], layouts: list[list[_Member]], notes: _Notes) -> list[_Placed]:
    index = {g.id: i for i, g in enumerate(groups)}
    support: dict[int, tuple[str, int]] = {}
    which: dict[int, int] = {}  # group -> the one object of its support it stands on or in (0-based)
    for i, group in enumerate(groups):
        for relation in group.relations:
            t = index[relation.target]
            if relation.kind in ("on", "in") and i not in support:
                support[i] = (relation.kind, t)
                if relation.index is not None:
                    which[i] = relation.index - 1
            elif relation.kind == "under" and t not in support:
                support[t] = ("on", i)
    _break_cycles(groups, support, notes)
    # Ids first, in group order, numbered per category across the scene.
    counters: dict[str, int] = {}
    objects: list[list[_Placed]] = []
    for i, (group, members) in enumerate(zip(groups, layouts, strict=True)):
        values = [_values(group, a, notes) for a in group.attributes]
        row: list[_Placed] = []
        for k, member in enumerate(members):
            slug = _slug(group.category)
            counters[slug] = counters.get(slug, 0) + 1
            attributes: dict[str, AttributeValue] = {}
            for a, v in zip(group.attributes, values, strict=True):
                value = v[k]
                if value is not None:
                    attributes[a.name.strip().lower()] = value
            row.append(_Placed(f"{slug}-{counters[slug]}", i, member.local, member.size, attributes=attributes))
        for k, member in enumerate(members):
            row[k].rests_on = tuple(row[b].id for b in member.below)
        objects.append(row)
    roots = [i for i in range(len(groups)) if i not in support]
    origins = _plan_roots(groups, roots, support, layouts, notes)
    done: set[int] = set()
    for i in range(len(groups)):
        _settle(i, groups, support, which, objects, origins, done)
    return [p for row in objects for p in row]


def _break_cycles(groups: list[ObjectGroup], support: dict[int, tuple[str, int]], notes: _Notes) -> None:
    for start in list(support):
        seen = {start}
        current = start
        while current in support:
            current = support[current][1]
            if current in seen:
                kind, target = support.pop(start)
                notes.unread.append(
                    f"{groups[start].category} {kind} {groups[target].category}: a loop, left out"
                )
                break
            seen.add(current)


def _root(i: int, support: dict[int, tuple[str, int]]) -> int:
    while i in support:
        i = support[i][1]
    return i


def _plan_roots(
    groups: list[ObjectGroup],
    roots: list[int],
    support: dict[int, tuple[str, int]],
    layouts: list[list[_Member]],
    notes: _Notes,
) -> dict[int, tuple[float, float]]:
    """Cells for the groups on the table, from their relations, then cells to coordinates."""
    edges: list[tuple[int, str, int, int, int]] = []  # (a root, kind, b root, a group, b group)
    index = {g.id: k for k, g in enumerate(groups)}
    for i, group in enumerate(groups):
        for relation in group.relations:
            if relation.kind in _DIRECTIONS:
                t = index[relation.target]
                a, b = _root(i, support), _root(t, support)
                if a != b:
                    edges.append((a, relation.kind, b, i, t))
                else:
                    notes.unread.append(f"{group.category} {relation.kind} {groups[t].category}: "
                                        "both stand on or in the same thing; not placed apart")  # fmt: skip
    cells: dict[int, tuple[int, int]] = {}
    taken: dict[tuple[int, int], int] = {}

    def put(root: int, cell: tuple[int, int], step: tuple[int, int]) -> None:
        while cell in taken:
            cell = (cell[0] + step[0], cell[1] + step[1])
        cells[root] = cell
        taken[cell] = root

    for root in roots:
        if root in cells:
            continue
        if cells:
            right = max(c[0] for c in cells.values()) + 1
            put(root, (right, 0), (1, 0))
            notes.assume(f"where the {_name(groups[root])} stands relative to the rest was not said: "
                         "assumed to their right", "axis:x")  # fmt: skip
        else:
            put(root, (0, 0), (1, 0))
        progress = True
        while progress:
            progress = False
            for a, kind, b, ga, gb in edges:
                if (a in cells) == (b in cells):
                    continue
                dx, dy = _DIRECTIONS[kind]
                if b in cells:
                    mover, anchor, step = a, b, (dx, dy)
                else:
                    mover, anchor, step = b, a, (-dx, -dy)
                start = (cells[anchor][0] + step[0], cells[anchor][1] + step[1])
                if kind == "next_to":
                    free_side = start if start not in taken else (cells[anchor][0] - step[0], cells[anchor][1])
                    start = free_side if free_side not in taken else start
                    side = "right" if start[0] > cells[anchor][0] else "left"
                    verb = "is" if groups[ga].count == 1 else "are"
                    notes.assume(f"which side of the {_name(groups[gb])} the {_name(groups[ga])} {verb} on was "
                                 f"not said: assumed its {side}", "axis:x")  # fmt: skip
                put(mover, start, step)
                progress = True
    _apply_places(groups, cells)
    return _coordinates(cells, layouts)


def _name(group: ObjectGroup) -> str:
    return group.category if group.count == 1 else plural(group.category)


def _apply_places(groups: list[ObjectGroup], cells: dict[int, tuple[int, int]]) -> None:
    for root, cell in list(cells.items()):
        place = groups[root].place
        others = [c for r, c in cells.items() if r != root]
        if place is None or not others:
            continue
        col, row = cell
        if "left" in place and col >= min(c[0] for c in others):
            col = min(c[0] for c in others) - 1
        if "right" in place and col <= max(c[0] for c in others):
            col = max(c[0] for c in others) + 1
        if "back" in place and row <= max(c[1] for c in others):
            row = max(c[1] for c in others) + 1
        if "front" in place and row >= min(c[1] for c in others):
            row = min(c[1] for c in others) - 1
        cells[root] = (col, row)


def _coordinates(
    cells: dict[int, tuple[int, int]], layouts: list[list[_Member]]
) -> dict[int, tuple[float, float]]:
    def extent(root: int, axis: int) -> tuple[float, float]:
        members = layouts[root]
        span = [m.local[axis] - (m.size.width if axis == 0 else m.size.depth) / 2 for m in members]
        end = [m.local[axis] + (m.size.width if axis == 0 else m.size.depth) / 2 for m in members]
        return min(span), max(end)

    origins: dict[int, tuple[float, float]] = {}
    positions: list[dict[int, float]] = []
    for axis in (0, 1):
        lines = sorted({cell[axis] for cell in cells.values()})
        at: dict[int, float] = {}
        edge = 0.0
        for line in lines:
            members = [r for r, c in cells.items() if c[axis] == line]
            low = min(extent(r, axis)[0] for r in members)
            high = max(extent(r, axis)[1] for r in members)
            at[line] = edge - low
            edge += high - low + GROUP_GAP
        middle = (edge - GROUP_GAP) / 2
        positions.append({line: value - middle for line, value in at.items()})
    for root, (col, row) in cells.items():
        origins[root] = (positions[0][col], TABLE_Y + positions[1][row])
    return origins


def _settle(
    i: int,
    groups: list[ObjectGroup],
    support: dict[int, tuple[str, int]],
    which: dict[int, int],
    objects: list[list[_Placed]],
    origins: dict[int, tuple[float, float]],
    done: set[int],
) -> None:
    """World coordinates of group `i` (after whatever it stands on or in)."""
    if i in done:
        return
    done.add(i)
    row = objects[i]
    if i not in support:
        ox, oy = origins[i]
        for p in row:
            p.position = (ox + p.position[0], oy + p.position[1], p.position[2])
        return
    kind, t = support[i]
    _settle(t, groups, support, which, objects, origins, done)
    below = objects[t] if i not in which else [objects[t][which[i]]]
    if kind == "on":
        top = max(p.top for p in below)
        bases = [p for p in below if p.top >= top - 1e-6]
    else:
        bases = below
    cx = sum(p.position[0] for p in bases) / len(bases)
    cy = sum(p.position[1] for p in bases) / len(bases)
    per = len(row) // len(bases) if len(bases) > 1 and len(row) % len(bases) == 0 else 0
    one_each = per > 0 and not any(p.rests_on for p in row)
    for k, p in enumerate(row):
        if one_each:  # three lids on three pots: one on each; six cups on three trays: two on each
            nearest = bases[k // per]
            shift = (k % per - (per - 1) / 2) * p.size.width * 1.1
            x, y, z = nearest.position[0] + shift, nearest.position[1], p.size.height / 2
        else:
            x, y, z = cx + p.position[0], cy + p.position[1], p.position[2]
            nearest = min(bases, key=lambda b: math.dist(b.position[:2], (x, y)))
        if kind == "on":
            p.position = (x, y, top + z)
            if not p.rests_on:
                under = [b for b in bases if abs(b.position[0] - x) <= b.size.width / 2 and
                         abs(b.position[1] - y) <= b.size.depth / 2]  # fmt: skip
                p.rests_on = (nearest.id,) if one_each else tuple(b.id for b in under) or (nearest.id,)
        else:
            floor = nearest.position[2] - nearest.size.height / 2
            p.position = (x, y, floor + z)
            if not p.rests_on:
                p.inside = nearest.id
