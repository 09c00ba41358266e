"""Recovery when the robot's own reading may be wrong, and without going in circles.

Text mode: the reader lays objects out from words, and it can be wrong (two piles read as
one, rows counted from the other side). A person who sees their thing among the
candidates but in none of the places the robot named says "none of those": the robot
stops asking about that part of the layout and asks another way; only a second "none of
those" brings back what grounding left out. In objects mode the layout is seen, so the
first one brings them back. In any mode, options refused are not named again over fewer
candidates; in text mode (where nothing refused is refused for good, the options having
named a picture read from words), saying no to each object pointed at does not hide a run
of dead ends.
"""

from __future__ import annotations

from whichone.dialogue import Engine, recovery
from whichone.dialogue.engine import EngineConfig
from whichone.dialogue.recovery import LAYOUT_KINDS, doubts_layout, layout_features
from whichone.dialogue.state import Mode, SessionState
from whichone.features.question import Option, Question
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
    state = engine.start(MIXED, "something", [o.id for o in MIXED.objects], mode="text")
    state = engine.answer(state, "none of those")  # nothing to bring back: a dead end
    assert state.failures == 1
    asked = engine.question(state)
    assert asked is not None and asked.feature.startswith("point:")
    state = engine.answer(state, "no, another one")
    assert state.failures == 1 and len(state.remaining) == len(MIXED.objects) - 1
    state = engine.answer(state, "none of those")
    assert state.status == "confirm_restart"  # going round the table: it offers to start over


def test_a_restart_is_offered_once_then_the_robot_says_it_cannot_find_it() -> None:
    engine = Engine()
    state = engine.start(MIXED, "something", [o.id for o in MIXED.objects], mode="text")
    state = engine.answer(state, "none of those")
    state = engine.answer(state, "no, another one")
    state = engine.answer(state, "none of those")
    assert state.status == "confirm_restart"
    state = engine.answer(state, "yes")
    assert state.restarts == 1
    for _ in range(12):
        if state.status != "asking":
            break
        asked = engine.question(state)
        assert asked is not None
        pointing = asked.feature.startswith("point:")
        state = engine.answer(state, "no, another one" if pointing else "none of those")
    assert state.status == "nothing_fits" and state.delivered is None  # no second offer, no loop
    assert sum(t.kind == "restart" for t in state.turns) == 1


def test_a_no_to_an_object_pointed_at_still_holds_after_a_restart() -> None:
    engine = Engine()
    state = engine.start(MIXED, "something", [o.id for o in MIXED.objects], mode="text")
    state = engine.answer(state, "none of those")
    pointed = engine.question(state)
    assert pointed is not None and pointed.feature.startswith("point:")
    state = engine.answer(state, "no, another one")
    state = engine.answer(state, "start over")
    gone = pointed.feature.partition(":")[2]
    assert gone in state.rejected and gone not in state.remaining
    assert [t.in_force for t in state.turns] == [False, True, False]  # the no stays in force


def test_options_refused_over_other_objects_are_a_new_question() -> None:
    engine, state = start("text")
    asked = engine.question(state)
    assert asked is not None
    spent = recovery.spent([state.turns[0]] if state.turns else [])
    assert not spent
    state = engine.answer(state, "none of those")
    spent = recovery.spent(state.turns)
    fewer = Question(asked.feature, asked.text, tuple(
        Option(o.label, frozenset(sorted(o.members)[:1]), o.meaning) for o in asked.options))
    others = Question(asked.feature, asked.text, tuple(
        Option(o.label, frozenset({"plate-1"}) if i == 0 else o.members, o.meaning)
        for i, o in enumerate(asked.options)))
    assert recovery.is_spent(asked, spent) and recovery.is_spent(fewer, spent)
    assert not recovery.is_spent(others, spent)


def test_answers_about_a_layout_in_doubt_no_longer_count() -> None:
    engine, state = start("text")
    asked = engine.question(state)
    assert asked is not None
    label = max(asked.options, key=lambda o: len(o.members)).label
    assert 1 < len(next(o for o in asked.options if o.label == label).members) < len(CUPS)
    state = engine.answer(state, label)  # answered against the layout as read
    assert len(state.remaining) < len(CUPS) and state.status == "asking"
    again = engine.question(state)
    assert again is not None and again.feature.partition(":")[0] in LAYOUT_KINDS
    state = engine.answer(state, "none of those")  # the layout itself is wrong
    assert state.layout_doubted and state.remaining == CUPS  # what that answer ruled out is back
    assert not state.turns[0].in_force


def test_after_doubt_a_candidate_left_by_elimination_is_asked_about() -> None:
    engine, state = start("text")
    state = engine.answer(state, "none of those")  # the layout is doubted: pointing is left
    while len(state.remaining) > 1 and state.status == "asking":
        state = engine.answer(state, "no, another one")
    assert state.status == "asking" and state.delivered is None and state.confirm == state.remaining[0]
    state = engine.answer(state, "no")  # not that cup either: what grounding left out comes back
    assert state.status == "asking" and state.delivered is None
    assert state.rejected == CUPS and state.remaining == ["plate-1"] and state.confirm == "plate-1"
    assert state.turns[-1].kind == "brought_back" and "(pointing at plate-1)" in state.message


def test_after_the_candidates_are_refused_the_robot_does_not_point_round_the_whole_table() -> None:
    pegs = "".join(f"  - {{id: peg-{i}, category: peg, position: [0.0, 0.4, 0.01]}}\n" for i in range(12))
    head = "name: pegs\ndescription: pegs\nrequests:\n  - {text: x, targets: []}\nobjects:\n"
    many = parse_scene(head + pegs, source="<test>")
    engine = Engine(config=EngineConfig(failures_before_restart_offer=9))
    ids = [f"peg-{i}" for i in range(12)]
    state = engine.start(many, "a peg", ids[:6], held_back=ids[6:])
    state = engine.answer(state, "none of those")  # the candidates are refused: the others come back
    assert state.turns[-1].kind == "brought_back"
    noes = 0
    while state.status == "asking":
        asked = engine.question(state)
        assert asked is not None and asked.feature.startswith("point:")  # look-alikes in a heap
        state = engine.answer(state, "no, another one")
        noes += 1
    assert state.status == "nothing_fits" and noes == EngineConfig().pointing_in_doubt
