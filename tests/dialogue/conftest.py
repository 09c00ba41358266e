"""Shared helpers for the dialogue tests: example scenes and sessions on them."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest

from whichone.dialogue import Session
from whichone.scene import Scene
from whichone.scene_io import load_scene

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.fixture
def scene_named() -> Callable[[str], Scene]:
    def load(name: str) -> Scene:
        return load_scene(EXAMPLES / f"{name}.yaml")

    return load


@pytest.fixture
def session_for(scene_named: Callable[[str], Scene]) -> Callable[[str, int], Session]:
    """A session on an example scene's request (objects mode, the file's targets)."""

    def start(name: str, request_index: int = 0) -> Session:
        scene = scene_named(name)
        request = scene.requests[request_index]
        return Session.from_objects(scene, request.text, request.targets)

    return start
