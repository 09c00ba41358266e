"""Typical sizes of household objects, so that expanded objects do not overlap.

Only relative positions matter downstream (rows, columns and layers come from the
order and grouping of coordinates), so rough figures do; an unknown category gets a
6 cm cube.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Size:
    """Width (x), depth (y) and height (z) in metres."""

    width: float
    depth: float
    height: float


DEFAULT = Size(0.06, 0.06, 0.06)

_SIZES = {
    "apple": Size(0.08, 0.08, 0.08), "plum": Size(0.06, 0.06, 0.06), "orange": Size(0.08, 0.08, 0.08),
    "pear": Size(0.07, 0.07, 0.09), "banana": Size(0.18, 0.05, 0.04), "lemon": Size(0.06, 0.06, 0.06),
    "egg": Size(0.045, 0.045, 0.06), "grapes": Size(0.12, 0.10, 0.06), "strawberry": Size(0.03, 0.03, 0.03),
    "cup": Size(0.08, 0.08, 0.10), "mug": Size(0.09, 0.09, 0.10), "glass": Size(0.07, 0.07, 0.12),
    "bottle": Size(0.07, 0.07, 0.22), "can": Size(0.066, 0.066, 0.12), "jar": Size(0.08, 0.08, 0.12),
    "bowl": Size(0.16, 0.16, 0.08), "plate": Size(0.24, 0.24, 0.02), "pot": Size(0.20, 0.20, 0.12),
    "pan": Size(0.26, 0.26, 0.05), "lid": Size(0.20, 0.20, 0.01), "box": Size(0.15, 0.15, 0.10),
    "book": Size(0.15, 0.22, 0.03), "notebook": Size(0.15, 0.21, 0.01), "block": Size(0.04, 0.04, 0.04),
    "cube": Size(0.04, 0.04, 0.04), "bar": Size(0.08, 0.18, 0.02), "pen": Size(0.015, 0.14, 0.015),
    "pencil": Size(0.01, 0.18, 0.01), "scissors": Size(0.08, 0.18, 0.01), "knife": Size(0.02, 0.22, 0.01),
    "fork": Size(0.03, 0.20, 0.01), "spoon": Size(0.04, 0.18, 0.01), "toothbrush": Size(0.02, 0.19, 0.02),
    "napkin": Size(0.16, 0.16, 0.005), "sandwich": Size(0.12, 0.12, 0.04), "yogurt": Size(0.07, 0.07, 0.08),
    "phone": Size(0.07, 0.15, 0.01), "remote": Size(0.05, 0.18, 0.02), "coin": Size(0.025, 0.025, 0.003),
    "key": Size(0.03, 0.07, 0.005), "tray": Size(0.40, 0.30, 0.02), "vase": Size(0.10, 0.10, 0.25),
    "candle": Size(0.05, 0.05, 0.15), "car": Size(0.05, 0.10, 0.04), "ball": Size(0.07, 0.07, 0.07),
    "stapler": Size(0.04, 0.15, 0.05), "cutter": Size(0.03, 0.14, 0.02), "carton": Size(0.30, 0.10, 0.06),
    "sponge": Size(0.10, 0.07, 0.03), "towel": Size(0.30, 0.30, 0.02), "tomato": Size(0.07, 0.07, 0.06),
}  # fmt: skip


def size_of(category: str) -> Size:
    """The size of a category, by its whole name, then its last word ('chocolate bar' -> bar)."""
    name = category.strip().lower()
    if name in _SIZES:
        return _SIZES[name]
    return _SIZES.get(name.rsplit(" ", 1)[-1], DEFAULT)
