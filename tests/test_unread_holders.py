"""Text mode keeps the container that may hold a thing the reader mentioned but did not read
(`whichone.unread_holders`, used by `whichone.pipeline.ground_read`).

The scenes are written as a reader might have read them, with the thing asked for left
out, so that these tests hold whatever the reader learns to read.
"""

from __future__ import annotations

from whichone.language.reading.result import ReadScene
from whichone.pipeline import PlanSettings, plan_for
from whichone.scene import Scene
from whichone.scene_io import parse_scene
from whichone.unread_holders import mentions, unread_holders

KITCHEN: Scene = parse_scene("""
name: kitchen
description: >
  On the stove sits a saucepan with its lid on, and there is stew in it from last night.
  A jar of jam stands by the kettle. Next to the toaster is an empty basket.
requests:
  - {text: placeholder, targets: []}
objects:
  - {id: saucepan-1, category: saucepan, position: [-0.3, 0.4, 0.06]}
  - {id: lid-1, category: lid, rests_on: saucepan-1, position: [-0.3, 0.4, 0.13]}
  - {id: jar-1, category: jar, contents: jam, position: [0.0, 0.4, 0.05]}
  - {id: kettle-1, category: kettle, position: [0.1, 0.4, 0.1]}
  - {id: toaster-1, category: toaster, position: [0.3, 0.4, 0.1]}
  - {id: basket-1, category: basket, position: [0.4, 0.4, 0.05]}
""", source="<test>")


def test_a_thing_mentioned_but_not_read_may_be_in_a_container_of_its_sentence() -> None:
    grounded = plan_for(KITCHEN, "the stew", PlanSettings(), read=ReadScene(KITCHEN))
    assert grounded.grounding.candidates == ("saucepan-1",)  # not the basket of another sentence
    assert grounded.grounding.unsure == ("saucepan-1",)
    assert "mentions stew" in grounded.grounding.reason
    assert not grounded.grounding.confident
    never = plan_for(KITCHEN, "the porridge", PlanSettings(), read=ReadScene(KITCHEN))
    assert never.grounding.candidates == ()  # never mentioned: not on the table
    assert never.grounding.reason.startswith("nothing fits")


def test_a_container_whose_contents_were_read_holds_nothing_else() -> None:
    scene = parse_scene("""
name: breakfast
description: A jar of jam and a bowl sit by the toaster, with peanuts in the bowl.
requests:
  - {text: placeholder, targets: []}
objects:
  - {id: jar-1, category: jar, contents: jam, position: [0.0, 0.4, 0.05]}
  - {id: bowl-1, category: bowl, position: [0.05, 0.4, 0.03]}
  - {id: toaster-1, category: toaster, position: [0.1, 0.4, 0.1]}
""", source="<test>")
    grounded = plan_for(scene, "the peanuts", PlanSettings(), read=ReadScene(scene))
    assert grounded.grounding.candidates == ("bowl-1",)
    assert grounded.grounding.unsure == ("bowl-1",)
    jam = plan_for(scene, "the jam", PlanSettings(), read=ReadScene(scene))
    assert jam.grounding.candidates == ("jar-1",)  # what fits is left as it is
    assert jam.grounding.unsure == ()


def test_mentions_match_word_forms_and_compounds() -> None:
    found = mentions("Two mugs. Three tea bags sit in a box.", "tea bag")
    assert found is not None and len(found.places) == 1
    words, at = found.places[0]
    assert "bags" in words[at] and "bag" in words[at] and "box" in words[-1]
    assert mentions("Two mugs. Three tea bags sit in a box.", "bag of tea") is None
    assert mentions("A pot of peppers.", "pepper") is not None
    assert mentions("A wine glass and a jug.", "wine", {"wine glass"}) is None  # names the glass
    assert unread_holders(KITCHEN, ["stew"]).keys() == {"saucepan-1"}


LIST: Scene = parse_scene("""
name: breakfast-list
description: a bowl, two mugs, a jug, a toast rack with four slices of toast, a jar of honey
requests:
  - {text: placeholder, targets: []}
objects:
  - {id: bowl-1, category: bowl, position: [-0.3, 0.4, 0.03]}
  - {id: mug-1, category: mug, position: [-0.2, 0.4, 0.05]}
  - {id: mug-2, category: mug, position: [-0.1, 0.4, 0.05]}
  - {id: jug-1, category: jug, position: [0.0, 0.4, 0.08]}
  - {id: toast-rack-1, category: toast rack, position: [0.1, 0.4, 0.05]}
  - {id: jar-1, category: jar, contents: honey, position: [0.2, 0.4, 0.05]}
""", source="<test>")


def test_of_the_containers_in_the_sentence_the_one_named_nearest_may_hold_it() -> None:
    grounded = plan_for(LIST, "a slice of toast", PlanSettings(), read=ReadScene(LIST))
    assert grounded.grounding.candidates == ("toast-rack-1",)
