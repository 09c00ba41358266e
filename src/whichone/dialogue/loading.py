"""A session's scene, parsed once per process: a stored session keeps only its data."""

from __future__ import annotations

import hashlib
import json
import threading
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass

from whichone.dialogue.mentions import Vocabulary
from whichone.dialogue.state import SessionState
from whichone.features.values import FeatureContext
from whichone.scene import Scene, SceneObject
from whichone.scene_io import scene_from_data


@dataclass(frozen=True)
class Loaded:
    """A session's scene, ready to use: parsed once per process and cached by content."""

    scene: Scene
    key: str
    context: FeatureContext
    vocabulary: Vocabulary

    def objects(self, ids: Sequence[str] | frozenset[str]) -> list[SceneObject]:
        """The objects of `ids`, in id order."""
        return [self.scene.get(i) for i in sorted(ids)]


def scene_key(data: object) -> str:
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()[:32]


class SceneCache:
    """The last scenes used, by content; safe to share between threads."""

    SIZE = 64

    def __init__(self) -> None:
        self._scenes: OrderedDict[str, Loaded] = OrderedDict()
        self._lock = threading.Lock()

    def load(self, state: SessionState) -> Loaded:
        key = scene_key(state.scene)
        with self._lock:
            found = self._scenes.get(key)
            if found is not None:
                self._scenes.move_to_end(key)
                return found
        data = state.scene
        if not data.get("requests"):  # a scene read from text has none; the loader wants one
            data = {**data, "requests": [{"text": state.request, "targets": []}]}
        scene = scene_from_data(data, source="session scene")
        return self.remember(scene, key)

    def remember(self, scene: Scene, key: str) -> Loaded:
        context = FeatureContext(scene)
        loaded = Loaded(scene, key, context, Vocabulary(scene, context))
        with self._lock:
            self._scenes[key] = loaded
            while len(self._scenes) > self.SIZE:
                self._scenes.popitem(last=False)
        return loaded
