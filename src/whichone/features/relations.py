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
    """For each object id, the ids of the objects `context.next_to` it, in scene order.

    Neighbours are found when first asked for: a search asks only about anchors that are
    not candidates, so a heap of a thousand look-alikes, every one next to every other,
    costs nothing until one of them is an anchor.
    """

    def __init__(self, context: FeatureContext) -> None:
        self._context = context
        scene, reach = context.scene, context.next_to_distance
        self._size = reach if reach > 0 else 1.0
        self._cells: dict[tuple[int, int], list[int]] = defaultdict(list)
        self._keys: dict[str, tuple[int, int]] = {}
        for i, obj in enumerate(scene.objects):
            key = (math.floor(obj.x / self._size), math.floor(obj.y / self._size))
            self._keys[obj.id] = key
            self._cells[key].append(i)
        self._near: dict[str, tuple[str, ...]] = {}

    def near(self, object_id: str) -> tuple[str, ...]:
        found = self._near.get(object_id)
        if found is None:
            found = self._near[object_id] = self._neighbours(object_id)
        return found

    def _neighbours(self, object_id: str) -> tuple[str, ...]:
        key = self._keys.get(object_id)
        if key is None:
            return ()
        scene, cx, cy = self._context.scene, key[0], key[1]
        obj = scene.get(object_id)
        around = (j for dx in (-1, 0, 1) for dy in (-1, 0, 1) for j in self._cells.get((cx + dx, cy + dy), ()))
        found = sorted(j for j in around if self._context.next_to(obj, scene.objects[j]))
        return tuple(scene.objects[j].id for j in found)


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
