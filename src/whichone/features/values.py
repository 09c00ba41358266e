"""What each feature says about each object: the values a question can be about.

Feature names are plain strings so that they travel in JSON:

- ``category``; ``attr:NAME`` (a categorical attribute); ``ordinal:NAME`` (a number);
- ``axis:x`` (left-right), ``axis:y`` (front-back), ``layer`` (stacking height: 0 on the
  table, one more than the highest object it rests on; contents share their container's);
- ``support`` (what it is on or in), ``under:ID``, ``next_to:ID``;
- ``basic_color`` and ``region`` (POMDP-ATTR's colour names and 3x3 table regions);
- ``point:ID`` (pointing at one object).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property

from whichone.features.colors import basic_color
from whichone.features.levels import DEFAULT_TOLERANCE, cluster_levels
from whichone.scene import TABLE, Scene, SceneObject

NEXT_TO_DISTANCE = 0.15
"""Metres between centres, measured on the table plane, for "next to"."""

REGION_ROWS = ("front", "middle", "back")
REGION_COLUMNS = ("left", "centre", "right")


@dataclass(frozen=True)
class FeatureContext:
    """The scene a feature is evaluated in, with the tolerances used for levels."""

    scene: Scene
    tolerance: float = DEFAULT_TOLERANCE
    next_to_distance: float = NEXT_TO_DISTANCE
    _layer_cache: dict[str, int] = field(default_factory=dict, compare=False, repr=False)

    def layer(self, obj: SceneObject) -> int:
        """Stacking height: 0 on the table, 1 + the highest support; contents as container."""
        cache = self._layer_cache
        if obj.id in cache:
            return cache[obj.id]
        # Depth first on a stack, not recursion: a stack of a thousand plates has a layer too.
        # scene_io refuses cycles; a cycle built in code would count as layer 0 here.
        stack, opened = [obj.id], set()
        while stack:
            current = stack[-1]
            if current in cache:
                stack.pop()
                continue
            item = self.scene.get(current)
            below = item.rests_on or ((item.inside,) if item.inside is not None else ())
            waiting = [b for b in below if b not in cache and b not in opened]
            if waiting and current not in opened:
                opened.add(current)
                stack.extend(waiting)
                continue
            stack.pop()
            if item.rests_on:
                cache[current] = 1 + max(cache.get(b, 0) for b in item.rests_on)
            elif item.inside is not None:
                cache[current] = cache.get(item.inside, 0)
            else:
                cache[current] = 0
        return cache[obj.id]

    @cached_property
    def table_bounds(self) -> tuple[float, float, float, float]:
        """(min x, max x, min y, max y) of every object: the part of the table in use."""
        xs = [o.x for o in self.scene.objects]
        ys = [o.y for o in self.scene.objects]
        return (min(xs), max(xs), min(ys), max(ys))

    def region(self, obj: SceneObject) -> str:
        """One of the 9 regions of the table seen from above, e.g. 'back-left'."""
        x0, x1, y0, y1 = self.table_bounds
        column = _third(obj.x, x0, x1)
        row = _third(obj.y, y0, y1)
        if row == 1 and column == 1:
            return "middle"
        return f"{REGION_ROWS[row]}-{REGION_COLUMNS[column]}"

    def support(self, obj: SceneObject) -> str | None:
        """'table', 'in:ID' or 'on:ID'; None when it rests on several objects."""
        if obj.inside is not None:
            return f"in:{obj.inside}"
        if not obj.rests_on:
            return TABLE
        if len(obj.rests_on) == 1:
            return f"on:{obj.rests_on[0]}"
        return None

    def next_to(self, obj: SceneObject, anchor: SceneObject) -> bool:
        if obj.id == anchor.id or anchor.id in obj.rests_on or obj.id in anchor.rests_on:
            return False
        if obj.inside == anchor.id or anchor.inside == obj.id:
            return False
        return math.dist(obj.position[:2], anchor.position[:2]) <= self.next_to_distance

    def under(self, obj: SceneObject, anchor: SceneObject) -> bool:
        return obj.id in anchor.rests_on

    def value(self, obj: SceneObject, feature: str) -> str | float | None:
        """The value of a categorical or ordered feature for one object (None = unknown)."""
        if feature == "category":
            return obj.category
        if feature == "axis:x":
            return obj.x
        if feature == "axis:y":
            return obj.y
        if feature == "layer":
            return float(self.layer(obj))
        if feature == "support":
            return self.support(obj)
        if feature == "region":
            return self.region(obj)
        if feature == "basic_color":
            color = obj.attributes.get("color")
            return basic_color(color) if isinstance(color, str) else None
        kind, _, name = feature.partition(":")
        if kind == "attr":
            value = obj.attributes.get(name)
            return value if isinstance(value, str) else None
        if kind == "ordinal":
            value = obj.attributes.get(name)
            return float(value) if isinstance(value, int | float) else None
        raise KeyError(feature)


def _third(value: float, low: float, high: float) -> int:
    if high - low < 1e-9:
        return 1
    return min(2, int(3 * (value - low) / (high - low)))


def arrangement_order(scene: Scene) -> dict[str, tuple[float, ...]]:
    """Layer, front-to-back level, left-to-right level, height of each object: equal for
    objects in the same place of two scenes laid out alike (the judge's map and the
    reading scorer pair objects in this order)."""
    context = FeatureContext(scene)
    objects = scene.objects
    xs = cluster_levels([o.x for o in objects], DEFAULT_TOLERANCE)
    ys = cluster_levels([o.y for o in objects], DEFAULT_TOLERANCE)
    return {o.id: (context.layer(o), ys[i], xs[i], o.z) for i, o in enumerate(objects)}
