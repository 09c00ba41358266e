"""The example scenes say what the study's scenes say."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

from whichone.scene_io import load_scene, scene_files

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def test_every_example_is_valid_and_names_are_unique() -> None:
    files = scene_files([EXAMPLES])
    assert len(files) >= 4
    names = [load_scene(f).name for f in files]
    assert len(names) == len(set(names))
    assert all(f.stem == name for f, name in zip(files, names, strict=True))


def test_four_cups() -> None:
    scene = load_scene(EXAMPLES / "four-cups.yaml")
    cups = [o for o in scene.objects if o.category == "cup"]
    assert len(cups) == 4
    assert Counter(o.attributes["color"] for o in cups) == {"blue": 2, "green": 2}
    assert len({o.attributes["size"] for o in cups}) == 4


def test_plum_pyramid() -> None:
    scene = load_scene(EXAMPLES / "plum-pyramid.yaml")
    assert len(scene.objects) == 14 and {o.category for o in scene.objects} == {"plum"}
    heights = Counter(round(o.z, 3) for o in scene.objects)
    assert sorted(heights.values()) == [1, 4, 9]
    for obj in scene.objects:
        assert len(obj.rests_on) in (0, 4)  # every upper plum rests on four below


def test_snack_table_and_twenty_blocks() -> None:
    snack = load_scene(EXAMPLES / "snack-table.yaml")
    assert snack.get("toothbrush-1").rests_on == ("apple-1",)
    assert snack.get("grapes-1").inside == "cup-1"
    assert [o.category for o in snack.objects].count("chocolate bar") == 2
    line = load_scene(EXAMPLES / "twenty-blocks.yaml")
    assert len(line.objects) == 20 and len({(o.category, *o.attributes.values()) for o in line.objects}) == 1
    assert len({o.y for o in line.objects}) == 1 and len({o.x for o in line.objects}) == 20
