"""Every blind batch kept in benchmarks/blind loads, and carries its provenance."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from whichone.scene_io import load_scene, scene_files

BLIND = Path(__file__).resolve().parent.parent / "benchmarks" / "blind"
BATCHES = sorted(p for p in BLIND.iterdir() if p.is_dir())


def test_there_are_batches() -> None:
    assert {"reading-r1", "grounding-r1"} <= {p.name for p in BATCHES}


@pytest.mark.parametrize("batch", BATCHES, ids=lambda p: p.name)
def test_batch_loads_with_unique_names_and_its_label(batch: Path) -> None:
    files = scene_files([batch])
    assert files, batch
    names = set()
    for f in files:
        scene = load_scene(f)
        assert f.stem == scene.name
        names.add(scene.name)
        assert yaml.safe_load(f.read_text())["batch"] == batch.name
    assert len(names) == len(files)
