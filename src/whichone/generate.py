"""Seeded generators of synthetic scenes: lines, grids, pyramids, stacks and mixtures.

For property tests and benchmarks; every scene is valid under docs/scenes.md. The same
seed always gives the same scene (Gymnasium's `reset(seed=...)` contract).
"""

from __future__ import annotations

import math
import random
from collections.abc import Sequence
from dataclasses import dataclass

from whichone.scene import AttributeValue, Request, Scene, SceneObject

LAYOUTS = ("line", "grid", "pyramid", "stacks", "scatter", "mixed")
CATEGORIES = ("cup", "plum", "block", "book", "apple", "can")
COLORS = ("red", "green", "blue", "yellow", "white", "navy", "crimson", "black")
MATERIALS = ("glass", "steel", "wood", "plastic")
SPACING = 0.07


@dataclass(frozen=True)
class _Slot:
    position: tuple[float, float, float]
    rests_on: tuple[int, ...]  # indices of slots below


def _line(n: int, x0: float, y0: float) -> list[_Slot]:
    return [_Slot((round(x0 + i * SPACING, 4), y0, 0.03), ()) for i in range(n)]


def _grid(n: int, x0: float, y0: float) -> list[_Slot]:
    columns = max(1, math.ceil(math.sqrt(n)))
    return [
        _Slot((round(x0 + (i % columns) * SPACING, 4), round(y0 + (i // columns) * SPACING, 4), 0.03), ())
        for i in range(n)
    ]


def _pyramid(n: int, x0: float, y0: float) -> list[_Slot]:
    base = 1
    while sum(s * s for s in range(1, base + 1)) < n:
        base += 1
    slots: list[_Slot] = []
    previous: dict[tuple[int, int], int] = {}
    for layer, side in enumerate(range(base, 0, -1)):
        current: dict[tuple[int, int], int] = {}
        offset = layer * SPACING / 2
        for r in range(side):
            for c in range(side):
                if len(slots) == n:
                    return slots
                below = tuple(previous[(r + dr, c + dc)] for dr in (0, 1) for dc in (0, 1)) if layer else ()
                current[(r, c)] = len(slots)
                slots.append(_Slot((round(x0 + offset + c * SPACING, 4),
                                    round(y0 + offset + r * SPACING, 4),
                                    round(0.03 + layer * 0.045, 4)), below))
        previous = current
    return slots


def _stacks(n: int, x0: float, y0: float, rng: random.Random) -> list[_Slot]:
    slots: list[_Slot] = []
    column = 0
    while len(slots) < n:
        height = min(n - len(slots), rng.randint(1, 4))
        for level in range(height):
            below = (len(slots) - 1,) if level else ()
            slots.append(_Slot((round(x0 + column * SPACING * 1.5, 4), y0,
                                round(0.02 + level * 0.04, 4)), below))
        column += 1
    return slots


def _scatter(n: int, x0: float, y0: float, rng: random.Random) -> list[_Slot]:
    cells = rng.sample(range(max(4 * n, 16)), n)
    width = max(2, math.ceil(math.sqrt(4 * n)))
    return [_Slot((round(x0 + (c % width) * SPACING, 4), round(y0 + (c // width) * SPACING, 4), 0.03), ())
            for c in cells]


def _slots(layout: str, n: int, x0: float, y0: float, rng: random.Random) -> list[_Slot]:
    if layout == "line":
        return _line(n, x0, y0)
    if layout == "grid":
        return _grid(n, x0, y0)
    if layout == "pyramid":
        return _pyramid(n, x0, y0)
    if layout == "stacks":
        return _stacks(n, x0, y0, rng)
    if layout == "scatter":
        return _scatter(n, x0, y0, rng)
    raise ValueError(f"unknown layout {layout!r}; known: {', '.join(LAYOUTS)}")


def generate_scene(
    seed: int,
    n: int,
    layout: str = "mixed",
    categories: Sequence[str] | None = None,
    attribute_rate: float = 0.5,
) -> Scene:
    """A scene of `n` objects; every object is a target of its one request."""
    if n < 1:
        raise ValueError("a scene needs at least one object")
    rng = random.Random(seed)
    kinds = list(categories) if categories else rng.sample(CATEGORIES, rng.randint(1, 3))
    groups: list[tuple[str, int]] = []
    if layout == "mixed":
        remaining = n
        while remaining:
            size = min(remaining, rng.randint(1, max(1, n // 2)))
            groups.append((rng.choice(LAYOUTS[:-1]), size))
            remaining -= size
    else:
        groups.append((layout, n))
    use_color = rng.random() < attribute_rate
    use_size = rng.random() < attribute_rate
    use_material = rng.random() < attribute_rate / 2
    objects: list[SceneObject] = []
    x0 = -0.4
    for group_layout, size in groups:
        slots = _slots(group_layout, size, x0, 0.3, rng)
        first = len(objects)
        for slot in slots:
            attributes: dict[str, AttributeValue] = {}
            if use_color:
                attributes["color"] = rng.choice(COLORS[:4] if rng.random() < 0.7 else COLORS)
            if use_size:
                attributes["size"] = rng.randint(1, 4)
            if use_material:
                attributes["material"] = rng.choice(MATERIALS)
            index = len(objects)
            objects.append(SceneObject(
                id=f"o{index:04d}",
                category=rng.choice(kinds),
                position=slot.position,
                rests_on=tuple(f"o{first + b:04d}" for b in slot.rests_on),
                attributes=attributes,
            ))
        x0 = max(o.x for o in objects) + 2 * SPACING
    ids = tuple(o.id for o in objects)
    return Scene(
        name=f"generated-{layout}-{n}-{seed}",
        description=f"{n} generated objects ({layout}).",
        objects=tuple(objects),
        requests=(Request(text="give me one of them", targets=ids),),
    )
