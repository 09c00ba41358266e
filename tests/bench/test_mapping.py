"""The map from the robot's objects onto the true ones: names, containers, order, counts."""

from __future__ import annotations

from pathlib import Path

import pytest

from whichone.bench.mapping import lemma, map_objects
from whichone.language.wordnet import WordNet, open_wordnet, wordnet_installed
from whichone.pipeline import PlanSettings, read_scene
from whichone.scene import Scene, SceneObject
from whichone.scene_io import load_scene

ROOT = Path(__file__).resolve().parents[2]
requires_wordnet = pytest.mark.skipif(
    not wordnet_installed(), reason="WordNet not installed: apt-get install -y wordnet-base; pip install nltk"
)


def obj(id: str, category: str, x: float, y: float = 0.4, z: float = 0.03, **attributes: str | float
        ) -> SceneObject:
    return SceneObject(id, category, (x, y, z), attributes=attributes)


def scene(*objects: SceneObject) -> Scene:
    return Scene("s", "", tuple(objects))


def read(path: Path) -> tuple[Scene, Scene, frozenset[str]]:
    truth = load_scene(path)
    reading = read_scene(truth.description, PlanSettings(), None)
    return reading.scene, truth, reading.assumed_features


def test_categories_compare_as_lemmas_case_insensitive_in_the_order_of_the_row() -> None:
    robot = scene(obj("a", "Plums", 0.5), obj("b", "PLUM", 0.1), obj("c", "Cup", 0.3))
    truth = scene(obj("p1", "plum", -0.1), obj("p2", "plum", 0.2), obj("c1", "cup", 0.0))
    found = map_objects(robot, truth, wordnet=False)
    assert dict(found.pairs) == {"b": "p1", "a": "p2", "c": "c1"} and not found.unmapped


def test_lemmas_of_irregular_plurals() -> None:
    assert lemma("Chocolate Bars") == "chocolate bar" and lemma("boxes") == "box"
    assert lemma("strawberries") == "strawberry" and lemma("glass") == "glass"


@requires_wordnet
def test_wordnet_lemmas_and_synonyms(tmp_path: Path) -> None:
    net = open_wordnet(cache=tmp_path)
    assert isinstance(net, WordNet)
    assert lemma("glasses", net) == "glass" and lemma("knives", net) == "knife"
    assert lemma("teeth", net) == "tooth"
    robot = scene(obj("r1", "cube", 0.0), obj("r2", "cube", 0.1))
    truth = scene(obj("t1", "block", 0.0), obj("t2", "block", 0.1))
    assert dict(map_objects(robot, truth, wordnet=net).pairs) == {"r1": "t1", "r2": "t2"}
    assert not map_objects(robot, truth, wordnet=False).pairs  # without WordNet they are not alike


def test_unequal_counts_pair_nothing_of_that_kind_and_say_why() -> None:
    robot = scene(obj("a", "cup", 0.0), obj("b", "cup", 0.1), obj("p", "plate", 0.3))
    truth = scene(obj("c1", "cup", 0.0), obj("c2", "cup", 0.1), obj("c3", "cup", 0.2), obj("p1", "plate", 0.3))
    found = map_objects(robot, truth, wordnet=False)
    assert dict(found.pairs) == {"p": "p1"} and found.unmapped == ("a", "b")
    assert found.notes == ("2 'cup' read but 3 in the truth: not paired",)


def test_a_thing_in_a_container_maps_by_either_name() -> None:
    """The truth has one object for "a bottle of water"; the reader may read two."""
    robot = Scene("s", "", (obj("w", "water", 0.0), obj("b", "bottle", 0.0, z=0.1),
                            obj("c", "can", 0.2, z=0.06), obj("k", "cola", 0.2)))
    robot = Scene("s", "", tuple(o if o.id not in ("w", "k") else
                                 SceneObject(o.id, o.category, o.position, inside={"w": "b", "k": "c"}[o.id])
                                 for o in robot.objects))
    truth = scene(obj("water-1", "water", 0.0, container="bottle"), obj("cola-1", "cola", 0.2, container="can"))
    assert dict(map_objects(robot, truth, wordnet=False).pairs) == {
        "w": "water-1", "b": "water-1", "k": "cola-1", "c": "cola-1"}
    written_as_container = scene(obj("bottle-1", "bottle", 0.0, contents="water"))
    only_water = scene(obj("w", "water", 0.1))
    assert dict(map_objects(only_water, written_as_container, wordnet=False).pairs) == {"w": "bottle-1"}


def test_drinks_map_onto_the_one_object_each() -> None:
    """Each "can of cola" is read as one container with its contents, as the truth writes it."""
    robot, truth, assumed = read(ROOT / "benchmarks" / "scenes" / "drinks.yaml")
    found = map_objects(robot, truth, assumed, wordnet=False)
    assert not found.unmapped
    assert sorted(found.pairs.values()) == sorted(o.id for o in truth.objects)
    carton = next(o.id for o in robot.objects if o.category == "carton")
    assert found.pairs[carton] == "juice-1"  # the carton of orange juice
    cans = {robot.get(r).attributes.get("contents"): t for r, t in found.pairs.items()
            if robot.get(r).category == "can"}
    assert cans == {"cola": "cola-1", "lemonade": "soda-1"}  # paired by what is in them


def test_stated_attributes_pair_before_the_layout() -> None:
    """Toy cars: the reader's layout puts the small red car in front of the big one."""
    robot, truth, assumed = read(ROOT / "benchmarks" / "scenes" / "toy-cars.yaml")
    found = map_objects(robot, truth, assumed, wordnet=False)
    for r, t in found.pairs.items():
        mine, theirs = robot.get(r), truth.get(t)
        assert mine.attributes["color"] == theirs.attributes["color"]
    big_red = next(o.id for o in robot.objects if o.attributes["color"] == "red" and o.attributes["size"] == 4)
    assert found.pairs[big_red] == "car-1"


def test_assumed_attributes_are_not_evidence() -> None:
    """Four cups: which is blue was assumed, so only the row order pairs them."""
    robot, truth, assumed = read(ROOT / "examples" / "four-cups.yaml")
    assert "attr:color" in assumed
    found = map_objects(robot, truth, assumed, wordnet=False)
    by_x = sorted(robot.objects, key=lambda o: o.x)
    assert [found.pairs[o.id] for o in by_x] == ["cup-1", "cup-2", "cup-3", "cup-4"]


def test_objects_left_by_a_count_mismatch_may_still_pair_by_a_stated_value() -> None:
    """Two white cups read, a red one missed: the white ones are still the white ones."""
    robot = scene(obj("a", "cup", 0.0, color="white"), obj("b", "cup", 0.1, color="white"))
    truth = scene(obj("w1", "cup", 0.0, color="white"), obj("w2", "cup", 0.1, color="white"),
                  obj("r1", "cup", 0.2, color="red"))
    found = map_objects(robot, truth, wordnet=False)
    assert dict(found.pairs) == {"a": "w1", "b": "w2"} and found.notes == ()


def test_a_value_stated_once_on_each_side_pairs_those_two_first() -> None:
    """Only one dinosaur is said to be orange; the others state no colour on one side."""
    robot = scene(obj("d1", "dinosaur", 0.0), obj("d2", "dinosaur", 0.1, color="orange"),
                  obj("d3", "dinosaur", 0.2))
    truth = scene(obj("big", "dinosaur", 0.0, y=0.42, color="green"), obj("small", "dinosaur", 0.1, y=0.45),
                  obj("orange", "dinosaur", 0.2, y=0.35, color="orange"))
    found = map_objects(robot, truth, wordnet=False)
    assert found.pairs["d2"] == "orange"
    assert {found.pairs["d1"], found.pairs["d3"]} == {"big", "small"}
    assumed = map_objects(robot, truth, frozenset({"attr:color"}), wordnet=False)
    assert assumed.pairs["d2"] != "orange"  # an assumed colour settles nothing: row order decides


def test_a_brand_read_as_contents_names_its_can() -> None:
    """ "a can of Coke": the reader's coke in a can is the truth's can whose brand is coke."""
    robot = Scene("s", "", (obj("can-1", "can", 0.0, z=0.06), obj("can-2", "can", 0.1, z=0.06),
                            SceneObject("coke-1", "coke", (0.0, 0.4, 0.03), inside="can-1")))
    truth = scene(obj("can-coke", "can", 0.0, brand="coke"), obj("can-a", "can", 0.1, brand="pepsi"),
                  obj("can-b", "can", 0.2, brand="pepsi"))
    found = map_objects(robot, truth, wordnet=False)
    assert found.pairs == {"coke-1": "can-coke", "can-1": "can-coke"}
    assert set(found.unmapped) == {"can-2"}  # two cans read, three true: the other is not guessed
    loose = scene(obj("coke-1", "coke", 0.0))  # not read inside anything: a brand is no category
    assert not map_objects(loose, truth, wordnet=False).pairs


def test_a_compound_maps_onto_its_head_noun_either_way_once_the_names_are_done() -> None:
    """Writers split on "coffee mug" against "mug": the thing is the same, so a read compound
    pairs with a true head noun (and the other way), but only over what the names left."""
    robot = scene(obj("m", "coffee mug", 0.0), obj("g", "glass", 0.2), obj("w", "wine glass", 0.4))
    truth = scene(obj("m1", "mug", 0.0), obj("g1", "water glass", 0.2), obj("w1", "wine glass", 0.4))
    found = map_objects(robot, truth, wordnet=False)
    assert dict(found.pairs) == {"m": "m1", "g": "g1", "w": "w1"} and not found.unmapped


def test_two_compounds_with_the_same_head_do_not_pair() -> None:
    """A "travel mug" read is not the truth's "coffee mug": neither is the bare head."""
    robot = scene(obj("m", "travel mug", 0.0))
    truth = scene(obj("m1", "coffee mug", 0.0))
    assert not map_objects(robot, truth, wordnet=False).pairs
