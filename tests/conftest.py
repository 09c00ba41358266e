"""Shared fixtures: writing scene files under tmp_path, and the example scenes."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


@pytest.fixture
def write_scene(tmp_path: Path) -> Callable[..., Path]:
    """Write text (or raw bytes) to a file under tmp_path and return its path."""

    def write(content: str | bytes, name: str = "scene.yaml") -> Path:
        path = tmp_path / name
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content, encoding="utf-8")
        return path

    return write


@pytest.fixture
def examples_dir() -> Path:
    assert EXAMPLES.is_dir(), f"examples folder not found at {EXAMPLES}"
    return EXAMPLES
