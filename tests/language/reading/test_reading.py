"""The rules reader on every example scene: objects, attributes, arrangement and supports as the text says."""

from __future__ import annotations

from itertools import pairwise
from pathlib import Path

import pytest

from whichone.features.values import FeatureContext
from whichone.language.reading import ReadScene, make_reader
from whichone.language.reading.scoring import axis_agreement, match, score
from whichone.scene import Scene
from whichone.scene_io import load_scene, scene_from_data, scene_to_data

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"
EXAMPLE_FILES = sorted(EXAMPLES.glob("*.yaml"))


def read(path: Path) -> tuple[ReadScene, Scene]:
    truth = load_scene(path)
    return make_reader("rules").read(truth.description), truth


def test_every_example_is_covered() -> None:
    assert {p.stem for p in EXAMPLE_FILES} >= {
        "book-stack",
        "four-cups",
        "plum-pyramid",
        "snack-table",
        "twenty-blocks",
    }


@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=lambda p: p.stem)
def test_example_read_matches_ground_truth(path: Path) -> None:
    reading, truth = read(path)
    result = score(reading, truth)
    assert sorted(o.category for o in reading.scene.objects) == sorted(o.category for o in truth.objects)
    assert result.count_accuracy == 1.0
    assert result.attribute_precision == 1.0, "every attribute read must be right"
    assert result.attribute_recall == 1.0, "every attribute the file has, its description says"
    pairs = match(reading.scene, truth)
    assert len(pairs) == len(truth.objects)
    assert axis_agreement(pairs, reading.scene, truth, "x") == 1.0
    assert axis_agreement(pairs, reading.scene, truth, "layer") == 1.0
    assert (result.support_recall, result.support_precision) == (1.0, 1.0)
    assert reading.unread == ()
    # The read scene is a valid scene file in its own right.
    data = scene_to_data(reading.scene)
    requests = [{"text": "any", "targets": [reading.scene.objects[0].id]}]
    scene_from_data(
        {**data, "name": "read-" + truth.name, "description": truth.description, "requests": requests}
    )


@pytest.mark.parametrize("path", [p for p in EXAMPLE_FILES if p.stem != "snack-table"], ids=lambda p: p.stem)
def test_example_rows_front_to_back_as_in_ground_truth(path: Path) -> None:
    reading, truth = read(path)
    assert axis_agreement(match(reading.scene, truth), reading.scene, truth, "y") == 1.0


def test_snack_table_front_to_back_differs_only_by_unstated_offsets() -> None:
    # The file puts the chocolate bars 2 cm nearer and the cup 2 cm further than the
    # apple; the description does not say so, and the reader keeps them in one row.
    reading, truth = read(EXAMPLES / "snack-table.yaml")
    ys = {round(o.y, 3) for o in reading.scene.objects}
    assert len(ys) == 1
    assert axis_agreement(match(reading.scene, truth), reading.scene, truth, "y") >= 0.7


def test_book_stack_reads_colours_bottom_to_top_and_the_pot() -> None:
    reading, _ = read(EXAMPLES / "book-stack.yaml")
    scene = reading.scene
    books = sorted((o for o in scene.objects if o.category == "book"), key=lambda o: o.z)
    assert [b.attributes["color"] for b in books] == ["red", "green", "blue"]
    assert books[1].rests_on == (books[0].id,) and books[2].rests_on == (books[1].id,)
    pot, lid, egg = (next(o for o in scene.objects if o.category == c) for c in ("pot", "lid", "egg"))
    assert lid.rests_on == (pot.id,) and egg.inside == pot.id and not egg.rests_on
    assert pot.x > max(b.x for b in books)  # "to their right"
    assert scene.blockers(egg.id) == (lid.id,)
    assert reading.assumptions == () and reading.assumed_features == frozenset()


def test_four_cups_distribution_is_assumed_and_said() -> None:
    reading, _ = read(EXAMPLES / "four-cups.yaml")
    cups = sorted(reading.scene.objects, key=lambda o: o.x)
    assert sorted(str(c.attributes["color"]) for c in cups) == ["blue", "blue", "green", "green"]
    assert sorted(float(c.attributes["size"]) for c in cups) == [1, 2, 3, 4]
    assert reading.assumed_features == {"attr:color", "ordinal:size"}
    assert any("color" in a and "not said" in a for a in reading.assumptions)
    assert any("size" in a and "not said" in a for a in reading.assumptions)


def test_plum_pyramid_has_three_layers_resting_on_those_below() -> None:
    reading, _ = read(EXAMPLES / "plum-pyramid.yaml")
    scene = reading.scene
    context = FeatureContext(scene)
    layers = sorted(context.layer(o) for o in scene.objects)
    assert layers.count(0) == 9 and layers.count(1) == 4 and layers.count(2) == 1
    top = max(scene.objects, key=lambda o: o.z)
    assert len(top.rests_on) == 4
    assert all(len(o.rests_on) == 4 for o in scene.objects if context.layer(o) == 1)
    assert len(scene.blockers(min(scene.objects, key=lambda o: (o.z, abs(o.x) + abs(o.y - 0.4))).id)) == 5
    assert reading.assumptions == ()


def test_snack_table_relations_and_sides_assumed() -> None:
    reading, _ = read(EXAMPLES / "snack-table.yaml")
    scene = reading.scene
    by = {o.category: o for o in scene.objects}
    assert by["toothbrush"].rests_on == (by["apple"].id,)
    assert by["grapes"].inside == by["cup"].id
    bars = [o for o in scene.objects if o.category == "chocolate bar"]
    assert len(bars) == 2 and by["apple"].x < min(b.x for b in bars) < max(b.x for b in bars) < by["cup"].x
    assert "axis:x" in reading.assumed_features
    assert any("which side of the apple" in a for a in reading.assumptions)


def test_twenty_blocks_is_one_red_line() -> None:
    reading, _ = read(EXAMPLES / "twenty-blocks.yaml")
    blocks = reading.scene.objects
    assert len(blocks) == 20 and {o.attributes["color"] for o in blocks} == {"red"}
    xs = sorted(o.x for o in blocks)
    assert all(b - a > 0.02 for a, b in pairwise(xs))
    assert len({o.y for o in blocks}) == 1


def test_make_reader_names() -> None:
    from whichone.errors import BackendConfigError, UnknownNameError

    assert make_reader().name == "rules"
    with pytest.raises(BackendConfigError, match="needs a language model"):
        make_reader("model")
    with pytest.raises(UnknownNameError, match="rules, model"):
        make_reader("magic")
