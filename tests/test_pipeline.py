"""The reading as grounding sees it (`whichone.pipeline.grounding_scene`, `ground_read`).

A compound category answers to its modifier as a kind ("the flathead" of a flathead
screwdriver), as a screwdriver whose kind is flathead does in objects mode; values the
reader only assumed are left out, and each object that lost one is judged with every value
the text gave its kind: a candidate, unsure, when one fits.
"""

from __future__ import annotations

from whichone.language.reading.result import ReadScene
from whichone.pipeline import PlanSettings, grounding_scene, plan_for
from whichone.scene import Scene
from whichone.scene_io import parse_scene

SCENE: Scene = parse_scene("""
name: tools
description: a flathead screwdriver, a Phillips screwdriver, a hammer and two cups
requests:
  - {text: placeholder, targets: []}
objects:
  - {id: flathead-screwdriver-1, category: flathead screwdriver, position: [-0.3, 0.4, 0.02]}
  - {id: phillips-screwdriver-1, category: phillips screwdriver, position: [-0.1, 0.4, 0.02]}
  - {id: hammer-1, category: hammer, position: [0.1, 0.4, 0.02]}
  - {id: cup-1, category: cup, color: blue, position: [0.2, 0.4, 0.05]}
  - {id: cup-2, category: cup, color: green, kind: tea, position: [0.3, 0.4, 0.05]}
""", source="<test>")


def test_a_compound_category_carries_its_modifier_as_the_kind() -> None:
    seen = grounding_scene(ReadScene(SCENE))
    assert seen.get("flathead-screwdriver-1").attributes["kind"] == "flathead"
    assert seen.get("phillips-screwdriver-1").attributes["kind"] == "phillips"
    assert "kind" not in seen.get("hammer-1").attributes
    assert seen.get("cup-2").attributes["kind"] == "tea"  # a kind read is kept
    assert seen.get("flathead-screwdriver-1").category == "flathead screwdriver"


def test_assumed_values_are_left_out() -> None:
    seen = grounding_scene(ReadScene(SCENE, assumed_features=frozenset({"attr:color"})))
    assert "color" not in seen.get("cup-1").attributes
    assert "kind" in seen.get("flathead-screwdriver-1").attributes


def test_the_modifier_alone_grounds_the_compound() -> None:
    read = ReadScene(SCENE)
    for request, wanted in (("the flathead", ("flathead-screwdriver-1",)),
                            ("a phillips one", ("phillips-screwdriver-1",)),
                            ("a screwdriver", ("flathead-screwdriver-1", "phillips-screwdriver-1"))):
        grounded = plan_for(SCENE, request, PlanSettings(), read=read)
        assert grounded.grounding.candidates == wanted, request


def test_a_food_modifier_says_what_the_thing_is_for_not_its_kind() -> None:
    """'Some wine' is no empty wine glass, 'the butter' no butter knife (a wrong delivery before)."""
    scene = parse_scene("""
name: kitchen
description: a wine glass, a butter knife and a mug of tea
requests:
  - {text: placeholder, targets: []}
objects:
  - {id: wine-glass-1, category: wine glass, position: [-0.2, 0.4, 0.05]}
  - {id: butter-knife-1, category: butter knife, position: [0.0, 0.4, 0.01]}
  - {id: mug-1, category: mug, contents: tea, position: [0.2, 0.4, 0.05]}
""", source="<test>")
    seen = grounding_scene(ReadScene(scene))
    assert "kind" not in seen.get("wine-glass-1").attributes
    assert "kind" not in seen.get("butter-knife-1").attributes
    grounded = plan_for(scene, "some wine", PlanSettings(), read=ReadScene(scene))
    assert "wine-glass-1" not in grounded.grounding.candidates


def _read_and_plan(description: str, request: str) -> tuple[str, ...]:
    from whichone.language.reading import make_reader

    read = make_reader("rules").read(description)
    return tuple(plan_for(read.scene, request, PlanSettings(), read=read).grounding.candidates)


def test_a_thing_read_as_not_in_a_state_is_never_the_one_in_that_state() -> None:
    # 'not empty' ends in 'empty', but the red cup is the one cup known not to be empty
    read_cups = _read_and_plan("A red cup and a blue cup. The red cup is not empty.", "the empty cup")
    assert read_cups == ("cup-2",)
    read_mugs = _read_and_plan("A red mug and a blue mug. The blue mug is not dirty.", "the dirty mug")
    assert read_mugs == ("mug-1",)
    # asked for 'not empty', the cup said to be so fits; the other may be: both stay
    assert set(_read_and_plan("A red cup and a blue cup. The red cup is not empty.",
                              "the cup that is not empty")) == {"cup-1", "cup-2"}


GLASSES: Scene = parse_scene("""
name: drinks
description: four glasses, two of cider and two of apple juice, and a jug of water
requests:
  - {text: placeholder, targets: []}
objects:
  - {id: glass-1, category: glass, contents: cider, position: [-0.3, 0.4, 0.06]}
  - {id: glass-2, category: glass, contents: cider, position: [-0.1, 0.4, 0.06]}
  - {id: glass-3, category: glass, contents: apple juice, position: [0.1, 0.4, 0.06]}
  - {id: glass-4, category: glass, contents: apple juice, position: [0.3, 0.4, 0.06]}
  - {id: jug-1, category: jug, contents: water, position: [0.5, 0.4, 0.1]}
""", source="<test>")


def test_the_only_object_of_its_kind_keeps_what_was_read_of_it() -> None:
    """Which glass has which contents was assumed; the one jug's water was read, and fits surely."""
    read = ReadScene(GLASSES, assumed_features=frozenset({"attr:contents"}))
    seen = grounding_scene(read)
    assert seen.get("jug-1").attributes["contents"] == "water"
    assert "contents" not in seen.get("glass-1").attributes
    water = plan_for(GLASSES, "the water", PlanSettings(), read=read).grounding
    assert water.candidates == ("jug-1",)
    assert water.unsure == ()


def test_an_assumed_value_leaves_each_object_that_may_have_it_a_candidate() -> None:
    """Which glass holds the cider was assumed: any glass may be the one asked for, none is sure."""
    read = ReadScene(GLASSES, assumed_features=frozenset({"attr:contents"}))
    grounding = plan_for(GLASSES, "a glass of cider", PlanSettings(), read=read).grounding
    assert grounding.candidates == ("glass-1", "glass-2", "glass-3", "glass-4")
    assert set(grounding.unsure) == set(grounding.candidates)
    assert "assumed" in grounding.reason
    # a value the text gave no glass still fits none
    assert plan_for(GLASSES, "a glass of milk", PlanSettings(), read=read).grounding.candidates == ()


DRINKS: Scene = parse_scene("""
name: drinks
description: a bottle of water, a cola, a juice and a tonic
requests:
  - {text: placeholder, targets: []}
objects:
  - {id: water-1, category: water, position: [0.1, 0.1, 0]}
  - {id: cola-1, category: cola, position: [0.3, 0.1, 0]}
  - {id: juice-1, category: juice, position: [0.5, 0.1, 0]}
  - {id: tonic-1, category: tonic, position: [0.7, 0.1, 0]}
""", source="<test>")


def test_the_plan_asks_the_candidates_that_fit_before_one_grounding_is_unsure_of() -> None:
    grounded = plan_for(DRINKS, "a drink that is not hot", PlanSettings(max_options=3))
    unsure = set(grounded.grounding.unsure)
    fits = set(grounded.grounding.candidates) - unsure
    assert unsure and fits  # whether the water is hot it cannot tell; the others fit
    depths = grounded.plan.depths
    assert max(depths[c] for c in fits) <= min(depths[c] for c in unsure)
    assert sorted(depths[c] for c in fits) == [1, 1, 2]  # all equally likely would put the water first
