"""The reading scores: a perfect reading scores 1.0, and each kind of mistake lowers its own figure."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from whichone.language.reading import ReadScene
from whichone.language.reading.scoring import score
from whichone.scene import Scene
from whichone.scene_io import load_scene

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"


def truth(name: str) -> Scene:
    return load_scene(EXAMPLES / f"{name}.yaml")


def test_the_ground_truth_itself_scores_perfectly() -> None:
    scene = truth("book-stack")
    result = score(ReadScene(scene), scene)
    assert (result.count_accuracy, result.attribute_recall, result.attribute_precision) == (1.0, 1.0, 1.0)
    assert (result.position_agreement, result.support_recall, result.support_precision) == (1.0, 1.0, 1.0)


def test_each_mistake_lowers_its_figure() -> None:
    scene = truth("four-cups")
    objects = list(scene.objects)
    missing = replace(scene, objects=tuple(objects[1:]))
    assert score(ReadScene(missing), scene).count_accuracy == 0.75
    recoloured = [replace(o, attributes={**o.attributes, "color": "red"}) for o in objects]
    result = score(ReadScene(replace(scene, objects=tuple(recoloured))), scene)
    assert result.attribute_precision == 0.5 and result.attribute_recall == 0.5
    moved = [replace(o, position=(o.x, o.y + 0.1 * i, o.z)) for i, o in enumerate(objects)]
    assert score(ReadScene(replace(scene, objects=tuple(moved))), scene).position_agreement < 1.0


def test_assumed_placement_is_scored_as_a_multiset() -> None:
    scene = truth("four-cups")
    swapped_colours = ["green", "blue", "green", "blue"]  # truth: blue, green, blue, green
    objects = tuple(
        replace(o, attributes={**o.attributes, "color": c})
        for o, c in zip(scene.objects, swapped_colours, strict=True)
    )
    wrong = score(ReadScene(replace(scene, objects=objects)), scene)
    assumed = score(
        ReadScene(replace(scene, objects=objects), assumed_features=frozenset({"attr:color"})), scene
    )
    assert wrong.attribute_recall == 0.5 and assumed.attribute_recall == 1.0


def test_support_links_are_compared_through_the_matching() -> None:
    scene = truth("book-stack")
    loose = tuple(replace(o, rests_on=(), inside=None) for o in scene.objects)
    result = score(ReadScene(replace(scene, objects=loose)), scene)
    assert result.support_recall == 0.0 and result.support_precision == 1.0
