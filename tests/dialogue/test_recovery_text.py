"""Recovery when the robot's own reading may be wrong, and without going in circles.

Text mode: the reader lays objects out from words, and it can be wrong (two piles read as
one, rows counted from the other side). A person who sees their thing among the
candidates but in none of the places the robot named says "none of those": the robot
stops asking about that part of the layout and asks another way; only a second "none of
those" brings back what grounding left out. In objects mode the layout is seen, so the
first one brings them back. In any mode, options refused are not named again over fewer
candidates, and saying no to each object pointed at does not hide a run of dead ends.
"""

from __future__ import annotations

from whichone.dialogue import Engine
from whichone.dialogue.recovery import LAYOUT_KINDS, doubts_layout, layout_features
from whichone.dialogue.state import Mode, SessionState
from whichone.features.space import placement_features
from whichone.scene import Scene
from whichone.scene_io import parse_scene

SCENE: Scene = parse_scene("""
name: row-of-cups
description: four cups in a row and a plate
requests:
  - {text: placeholder, targets: []}
objects:
  - {id: cup-1, category: cup, position: [-0.3, 0.4, 0.05]}
  - {id: cup-2, category: cup, position: [-0.1, 0.4, 0.05]}
  - {id: cup-3, category: cup, position: [0.1, 0.4, 0.05]}
  - {id: cup-4, category: cup, position: [0.3, 0.4, 0.05]}
  - {id: plate-1, category: plate, position: [0.0, 0.2, 0.01]}
""", source="<test>")
CUPS = ["cup-1", "cup-2", "cup-3", "cup-4"]


def start(mode: Mode) -> tuple[Engine, SessionState]:
    engine = Engine()
    state = engine.start(SCENE, "a cup", CUPS, mode=mode, held_back=["plate-1"],
                         excluded=sorted(placement_features(SCENE)))  # as text mode does
    asked = engine.question(state)
    assert asked is not None and asked.feature.partition(":")[0] in LAYOUT_KINDS  # where they are
    return engine, state


def test_text_mode_none_of_those_about_the_layout_asks_another_way() -> None:
    engine, state = start("text")
    state = engine.answer(state, "none of those")
    assert state.status == "asking" and state.layout_doubted
    assert state.remaining == CUPS and state.held_back == ["plate-1"]
    assert "misread" in state.message
    asked = engine.question(state)
    assert asked is not None and asked.feature.partition(":")[0] not in LAYOUT_KINDS
    assert set(layout_features(SCENE, "axis")) <= set(state.avoided)


def test_the_doubt_covers_the_part_of_the_layout_refused() -> None:
    assert set(layout_features(SCENE, "axis")) == {"axis:x", "axis:y"}
    stacking = set(layout_features(SCENE, "under"))
    assert {"layer", "support", "under:cup-1", "under:plate-1"} <= stacking
    assert not any(f.startswith(("axis", "next_to", "region")) for f in stacking)


def test_text_mode_a_second_none_of_those_brings_back_what_grounding_left_out() -> None:
    engine, state = start("text")
    state = engine.answer(state, "none of those")
    state = engine.answer(state, "none of those")
    assert state.turns[-1].kind == "brought_back"
    assert state.status == "asking" and state.remaining == ["plate-1"]  # alone: asked about first
    state = engine.answer(state, "yes")
    assert state.status == "done" and state.delivered == "plate-1"


def test_the_doubted_layout_stays_unasked_after_a_restart() -> None:
    engine, state = start("text")
    state = engine.answer(state, "none of those")
    state = engine.answer(state, "start over")
    asked = engine.question(state)
    assert asked is not None and asked.feature.partition(":")[0] not in LAYOUT_KINDS


def test_objects_mode_brings_back_at_once() -> None:
    engine, state = start("objects")
    state = engine.answer(state, "none of those")
    assert not state.layout_doubted and state.turns[-1].kind == "brought_back"
    assert state.remaining == ["plate-1"] and state.delivered is None
    assert engine.answer(state, "yes").delivered == "plate-1"


def test_pointing_still_finds_each_cup_after_the_doubt() -> None:
    for target in CUPS:
        engine, state = start("text")
        state = engine.answer(state, "none of those")
        for _ in range(len(CUPS)):
            if state.status != "asking":
                break
            asked = engine.question(state)
            assert asked is not None and asked.feature.startswith("point:")
            state = engine.answer(state, "yes" if asked.feature == f"point:{target}" else "no, another one")
        assert state.status == "done" and state.delivered == target


MIXED: Scene = parse_scene("""
name: cups-plates-bowls
description: two cups, two plates and two bowls in a heap
requests:
  - {text: placeholder, targets: []}
objects:
  - {id: cup-1, category: cup, position: [0.0, 0.4, 0.05]}
  - {id: cup-2, category: cup, position: [0.0, 0.4, 0.05]}
  - {id: plate-1, category: plate, position: [0.0, 0.4, 0.05]}
  - {id: plate-2, category: plate, position: [0.0, 0.4, 0.05]}
  - {id: bowl-1, category: bowl, position: [0.0, 0.4, 0.05]}
  - {id: bowl-2, category: bowl, position: [0.0, 0.4, 0.05]}
""", source="<test>")


def test_options_refused_with_none_of_those_are_not_named_again_over_fewer_candidates() -> None:
    engine = Engine()
    state = engine.start(MIXED, "something", [o.id for o in MIXED.objects])
    asked = engine.question(state)
    assert asked is not None and asked.feature == "category"
    refused = [o.label for o in asked.options]
    state = engine.answer(state, "none of those")
    for _ in range(8):
        if state.status != "asking":
            break
        asked = engine.question(state)
        assert asked is not None
        assert not (asked.feature == "category" and [o.label for o in asked.options] == refused)
        pointing = asked.feature.startswith("point:")
        state = engine.answer(state, "no, another one" if pointing else "none of those")
    assert state.status != "asking"  # it ends (delivers or says it cannot find it), never loops


def test_after_an_earlier_none_of_those_the_candidates_are_doubted_not_the_layout() -> None:
    engine, state = start("text")
    asked = engine.question(state)
    assert doubts_layout(state, asked)
    refused = engine.answer(state, "none of those").turns[-1]
    state.turns = [refused.model_copy(update={"kind": "brought_back"})]
    assert not doubts_layout(state, asked)


def test_saying_no_to_each_object_pointed_at_does_not_end_a_run_of_dead_ends() -> None:
    engine = Engine()
    state = engine.start(MIXED, "something", [o.id for o in MIXED.objects])
    state = engine.answer(state, "none of those")  # nothing to bring back: a dead end
    assert state.failures == 1
    asked = engine.question(state)
    assert asked is not None and asked.feature.startswith("point:")
    state = engine.answer(state, "no, another one")
    assert state.failures == 1 and len(state.remaining) == len(MIXED.objects) - 1
    state = engine.answer(state, "none of those")
    assert state.status == "confirm_restart"  # going round the table: it offers to start over
