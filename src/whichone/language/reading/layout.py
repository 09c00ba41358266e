"""One group of objects laid out on its own, in its own frame: a row along x, a grid of rows
front to back, a stack up z, a pyramid of centred layers whose objects rest on those below.
The expander (`whichone.language.reading.expand`) then places the groups in the scene."""

from __future__ import annotations

import math
from dataclasses import dataclass

from whichone.language.reading.dimensions import Size, size_of
from whichone.language.reading.groups import Layer, ObjectGroup, pyramid_layers
from whichone.language.reading.values import _Notes
from whichone.language.reading.words import plural

MIN_SPACING = 0.04
"""Centres in a row are at least this far apart, well beyond the 2 cm level tolerance."""
PYRAMID_STEP = 0.75
"""Height gained per pyramid layer, as a share of an object's height (round things nest)."""


@dataclass
class _Member:
    local: tuple[float, float, float]
    below: tuple[int, ...]
    size: Size



def _layout(group: ObjectGroup, notes: _Notes) -> list[_Member]:
    size = size_of(group.category)
    n = group.count
    kind = group.arrangement
    if kind == "pile":
        notes.assume(f"the pile of {n} {plural(group.category)} is read as a stack, one on top of another")
    if kind in ("stack", "pile"):
        return [_Member((0.0, 0.0, size.height * (k + 0.5)), (k - 1,) if k else (), size) for k in range(n)]
    if kind == "pyramid":
        return _pyramid(group, size, notes)
    if kind == "grid":
        rows, columns = _grid_shape(group, notes)
        return _block(rows, columns, n, size, 0.0)
    if kind == "column":
        step = max(size.depth * 1.25, size.depth + 0.01, MIN_SPACING)
        return [_Member((0.0, (k - (n - 1) / 2) * step, size.height / 2), (), size) for k in range(n)]
    if kind == "scattered" and n > 1:
        notes.assume(
            f"where each of the {n} scattered {plural(group.category)} lies was not said: assumed a row",
            "axis:x",
        )
    return _block(1, n, n, size, 0.0)


def _spacing(size: Size) -> tuple[float, float]:
    return (
        max(size.width * 1.25, size.width + 0.01, MIN_SPACING),
        max(size.depth * 1.25, size.depth + 0.01, MIN_SPACING),
    )


def _block(rows: int, columns: int, n: int, size: Size, z: float) -> list[_Member]:
    """`n` objects in rows front to back, each row left to right, centred on the origin."""
    sx, sy = _spacing(size)
    members = []
    for k in range(n):
        i, j = divmod(k, columns)
        in_row = min(columns, n - i * columns)
        x = (j - (in_row - 1) / 2) * sx
        y = (i - (rows - 1) / 2) * sy
        members.append(_Member((x, y, z + size.height / 2), (), size))
    return members


def _grid_shape(group: ObjectGroup, notes: _Notes) -> tuple[int, int]:
    n = group.count
    if group.rows and group.columns:
        return group.rows, group.columns
    if group.rows:
        return group.rows, math.ceil(n / group.rows)
    if group.columns:
        return math.ceil(n / group.columns), group.columns
    rows = max(1, math.isqrt(n))
    while n % rows:
        rows -= 1
    notes.assume(f"the grid of {n} {plural(group.category)} has no rows or columns that hold them: assumed "
                 f"{rows} {'row' if rows == 1 else 'rows'} of {n // rows}", "axis:x", "axis:y")  # fmt: skip
    return rows, n // rows


def _pyramid_shape(group: ObjectGroup, notes: _Notes) -> list[Layer] | None:
    if group.layers:
        return list(group.layers)
    if group.rows and group.columns:
        return pyramid_layers(group.rows, group.columns)
    n = group.count
    many = plural(group.category)
    square = [side for side in range(2, 40) if sum(k * k for k in range(1, side + 1)) == n]
    if square:
        notes.assume(f"the pyramid of {n} {many} has no base given: assumed a square base of "
                     f"{square[0]} by {square[0]}")  # fmt: skip
        return pyramid_layers(square[0], square[0])
    flat = [side for side in range(2, 200) if side * (side + 1) // 2 == n]
    if flat:
        notes.assume(f"the pyramid of {n} {many} has no base given: assumed a flat pyramid of {flat[0]} "
                     f"at the bottom, {flat[0] - 1} on them, and so on")  # fmt: skip
        return pyramid_layers(1, flat[0])
    return None


def _pyramid(group: ObjectGroup, size: Size, notes: _Notes) -> list[_Member]:
    layers = _pyramid_shape(group, notes)
    if layers is None:
        notes.unread.append(
            f"the pyramid of {group.count} {plural(group.category)}: its layers were not said and "
            f"{group.count} is no pyramid number; laid out in a row instead"
        )
        return _block(1, group.count, group.count, size, 0.0)
    sx, sy = _spacing(size)
    members: list[_Member] = []
    previous: list[int] = []
    for k, layer in enumerate(layers):
        z = k * size.height * PYRAMID_STEP
        block = _block(layer.rows, layer.columns, layer.rows * layer.columns, size, z)
        start = len(members)
        for member in block:
            x, y, _ = member.local
            near = [
                i
                for i in previous
                if abs(members[i].local[0] - x) <= sx / 2 + 1e-6
                and abs(members[i].local[1] - y) <= sy / 2 + 1e-6
            ]
            if previous and not near:
                near = [min(previous, key=lambda i: math.dist(members[i].local[:2], (x, y)))]
            members.append(_Member(member.local, tuple(near), size))
        previous = list(range(start, len(members)))
    return members


