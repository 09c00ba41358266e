"""Which objects stand next to which: a grid over the table, built once per scene.

Comparing every candidate with every object made a scene of a few hundred objects cost
minutes; bucketing positions into cells as wide as the "next to" distance leaves each
object only its 3x3 neighbourhood to check, so the index costs about the scene's size.
"""

from __future__ import annotations

import math
import threading
from collections import defaultdict

from whichone.features.values import FeatureContext
from whichone.scene import Scene


class NearIndex:
    """For each object id, the ids of the objects `context.next_to` it, in scene order."""

    def __init__(self, context: FeatureContext) -> None:
        scene, reach = context.scene, context.next_to_distance
        cells: dict[tuple[int, int], list[int]] = defaultdict(list)
        size = reach if reach > 0 else 1.0
        keys = []
        for i, obj in enumerate(scene.objects):
            key = (math.floor(obj.x / size), math.floor(obj.y / size))
            keys.append(key)
            cells[key].append(i)
        self._near: dict[str, tuple[str, ...]] = {}
        for i, obj in enumerate(scene.objects):
            cx, cy = keys[i]
            found = [j for dx in (-1, 0, 1) for dy in (-1, 0, 1) for j in cells.get((cx + dx, cy + dy), ())
                     if context.next_to(obj, scene.objects[j])]
            found.sort()
            self._near[obj.id] = tuple(scene.objects[j].id for j in found)

    def near(self, object_id: str) -> tuple[str, ...]:
        return self._near.get(object_id, ())


def near_index(context: FeatureContext) -> NearIndex:
    """The scene's index for this context's distance, made on first use and kept with the
    scene (in its instance dict, as `functools.cached_property` keeps `Scene.by_id`)."""
    scene: Scene = context.scene
    with _LOCK:
        kept: dict[float, NearIndex] = vars(scene).setdefault("_near_indexes", {})
        index = kept.get(context.next_to_distance)
        if index is None:
            index = kept[context.next_to_distance] = NearIndex(context)
    return index


_LOCK = threading.Lock()
