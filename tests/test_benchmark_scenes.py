"""The public benchmark set: at least 12 valid scenes in the spirit of the study."""

from __future__ import annotations

from pathlib import Path

from whichone.scene_io import load_scene, scene_files

SCENES = Path(__file__).resolve().parent.parent / "benchmarks" / "scenes"


def test_public_set_is_valid_and_varied() -> None:
    files = scene_files([SCENES])
    scenes = [load_scene(f) for f in files]
    assert len(scenes) >= 12
    assert len({s.name for s in scenes}) == len(scenes)
    assert all(f.stem == s.name for f, s in zip(files, scenes, strict=True))
    stacked = [s for s in scenes if any(o.rests_on for o in s.objects)]
    flat = [s for s in scenes if not any(o.rests_on for o in s.objects)]
    assert len(stacked) >= 4 and len(flat) >= 4
    # Identical objects: a request whose targets share category and every attribute.
    identical = [s for s in scenes for r in s.requests if len(r.targets) > 2 and len(
        {(s.get(t).category, tuple(sorted(s.get(t).attributes.items()))) for t in r.targets}) == 1]
    assert len(identical) >= 3
    # Vague requests: targets of more than one category.
    vague = [r for s in scenes for r in s.requests if len({s.get(t).category for t in r.targets}) > 1]
    assert len(vague) >= 4
    # Occlusion: some target has a blocker; and some request fits nothing.
    assert any(s.blockers(t) for s in scenes for r in s.requests for t in r.targets)
    assert any(not r.targets for s in scenes for r in s.requests)
    # Containers: some target is inside something.
    assert any(s.get(t).inside for s in scenes for r in s.requests for t in r.targets)
