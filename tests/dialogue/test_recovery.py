"""'None of those' recovers: what grounding left out comes back, and the robot re-plans.

The person wants something the grounder left out (a grounder that knew less, or a request
read too narrowly). At any question, "none of those", "something else" or "no, I meant
..." brings those objects back; it never ends in failure while an object could be meant.
"""

from __future__ import annotations

from whichone.dialogue import Engine, Session
from whichone.dialogue.state import SessionState
from whichone.language.grounding import make_grounder
from whichone.scene import Scene
from whichone.scene_io import parse_scene

SCENE_TEXT = """
name: recovery
description: drinks and snacks
requests:
  - {text: placeholder, targets: []}
objects:
  - {id: pepsi-1, category: can, brand: pepsi, position: [-0.3, 0.4, 0.06], color: blue}
  - {id: fanta-1, category: can, brand: fanta, position: [-0.2, 0.4, 0.06], color: orange}
  - {id: redbull-1, category: can, brand: red bull, position: [-0.1, 0.4, 0.06], color: silver}
  - {id: water-1, category: bottle, contents: water, position: [0.0, 0.4, 0.1], color: clear}
  - {id: apple-1, category: apple, position: [0.1, 0.4, 0.04], color: red}
  - {id: pear-1, category: pear, position: [0.2, 0.4, 0.04], color: green}
"""
SCENE: Scene = parse_scene(SCENE_TEXT, source="<test>")


def start(candidates: list[str], held_back: list[str]) -> tuple[Engine, SessionState]:
    engine = Engine()
    return engine, engine.start(SCENE, "something with caffeine", candidates, held_back=held_back)


def finish(engine: Engine, state: SessionState, target: str) -> SessionState:
    """Answer each question with the target's colour until the robot acts."""
    colour = str(SCENE.get(target).attributes["color"])
    for _ in range(6):
        if state.status != "asking":
            break
        state = engine.answer(state, f"the {colour} one")
    return state


def test_none_of_those_brings_back_what_grounding_left_out() -> None:
    engine, state = start(["pepsi-1", "redbull-1"], ["fanta-1", "water-1", "apple-1", "pear-1"])
    assert state.status == "asking" and state.held_back == ["fanta-1", "water-1", "apple-1", "pear-1"]
    state = engine.answer(state, "none of those")
    assert state.turns[-1].kind == "brought_back" and state.status == "asking"
    assert state.remaining == ["fanta-1", "water-1", "apple-1", "pear-1"] and state.held_back == []
    assert "left out" in state.message
    state = finish(engine, state, "water-1")
    assert state.status == "done" and state.delivered == "water-1"


def test_something_else_and_no_i_meant_recover_too() -> None:
    for answer in ("something else", "no, I meant a drink"):
        engine, state = start(["pepsi-1", "redbull-1"], ["fanta-1", "water-1"])
        state = engine.answer(state, answer)
        assert state.turns[-1].kind == "brought_back", answer
        assert state.remaining == ["fanta-1", "water-1"]


def test_a_single_object_brought_back_is_asked_about_before_it_is_delivered() -> None:
    engine, state = start(["pepsi-1", "redbull-1"], ["water-1"])
    state = engine.answer(state, "none of those")
    assert state.status == "asking" and state.remaining == ["water-1"] and state.delivered is None
    assert "Is it this one" in state.message and "(pointing at water-1)" in state.message
    state = engine.answer(state, "yes")
    assert state.status == "done" and state.delivered == "water-1"


def _only(*ids: str) -> Scene:
    """The scene with only `ids` on the table."""
    lines = [line for line in SCENE_TEXT.splitlines() if "{id:" not in line or line.split(",")[0][9:] in ids]
    return parse_scene("\n".join(lines), source="<test>")


def test_no_to_the_one_brought_back_when_the_rest_was_refused_says_it_is_not_here() -> None:
    """The cans were refused ("none of those" to which brand) and the water pointed at and
    refused: everything on the table has had a no, so nothing comes back again."""
    engine = Engine()
    scene = _only("pepsi-1", "redbull-1", "water-1")
    state = engine.start(scene, "something with caffeine", ["pepsi-1", "redbull-1"], held_back=["water-1"])
    assert engine.question(state) is not None and not engine.question(state).feature.startswith("axis")
    state = engine.answer(state, "none of those")
    assert state.remaining == ["water-1"] and "pointing at water-1" in state.message
    state = engine.answer(state, "no")
    assert state.status == "nothing_fits" and state.delivered is None and "water-1" in state.rejected


def test_no_to_the_one_brought_back_brings_back_what_answers_ruled_out() -> None:
    engine, state = start(["pepsi-1", "fanta-1", "redbull-1"], ["water-1"])
    state = engine.answer(state, "not the blue one")  # an answer that rules out, not a refusal
    state = engine.answer(state, "none of those")
    assert state.turns[-1].kind == "brought_back"
    state = engine.answer(state, "no")  # not the others, nor the water: the pepsi comes back
    assert state.status == "asking" and state.remaining == ["pepsi-1"] and state.delivered is None


def test_a_no_to_an_object_pointed_at_is_never_undone_by_none_of_those() -> None:
    engine = Engine()  # grounding kept one object, unsure of it
    state = engine.start(SCENE, "something with caffeine", ["pepsi-1"], held_back=["apple-1", "pear-1"],
                         unsure=["pepsi-1"])
    assert state.confirm == "pepsi-1" and "pointing at pepsi-1" in state.message
    state = engine.answer(state, "no, another one")
    assert "pepsi-1" in state.rejected and "pepsi-1" not in state.remaining
    assert state.status == "asking" and state.remaining == ["apple-1", "pear-1"]
    for _ in range(2):  # the pepsi it said no to does not come back: it offers to start over
        state = engine.answer(state, "none of those")
        assert state.remaining == ["apple-1", "pear-1"] and state.turns[-1].kind == "none_of_these"
    assert state.status == "confirm_restart" and state.delivered is None


def test_then_what_earlier_answers_ruled_out_comes_back_once() -> None:
    engine, state = start(["pepsi-1", "fanta-1", "redbull-1", "water-1"], [])
    state = engine.answer(state, "not the blue one")  # misread, or misremembered
    assert state.status == "asking" and "pepsi-1" not in state.remaining
    state = engine.answer(state, "none of those")
    assert state.turns[-1].kind == "brought_back"
    assert not any(t.in_force for t in state.turns[:-1])  # the earlier answer no longer counts
    assert state.remaining == ["pepsi-1"] and "pointing at pepsi-1" in state.message
    state = engine.answer(state, "yes, that one")
    assert state.status == "done" and state.delivered == "pepsi-1"


def test_nothing_to_bring_back_says_so_without_failing() -> None:
    engine, state = start(["pepsi-1", "redbull-1"], [])
    state = engine.answer(state, "none of those")  # the candidates it started with are all there is
    state = engine.answer(state, "none of those")
    assert state.turns[-1].kind == "none_of_these" and state.status != "done"


def test_sessions_from_grounding_hold_back_what_it_excluded() -> None:
    grounder = make_grounder("rules", use_wordnet=False)
    session = Session.from_objects(SCENE, "something with caffeine", grounder=grounder)
    assert set(session.state.initial) == {"pepsi-1", "redbull-1"}
    assert set(session.state.held_back) == {"fanta-1", "water-1", "apple-1", "pear-1"}
    session.answer("none of those")
    assert set(session.state.remaining) == {"fanta-1", "water-1", "apple-1", "pear-1"}


def test_naming_a_set_aside_kind_at_is_it_this_one_brings_that_kind_back() -> None:
    """"It's a pear" to "Is it this one?" (the water, alone) is the pear, not a plain no that
    brings back the cans the person already refused."""
    engine, state = start(["pepsi-1", "redbull-1"], ["water-1"])
    state = engine.answer(state, "none of those")
    assert state.remaining == ["water-1"] and state.status == "asking"
    state = engine.answer(state, "it's a pear")
    assert state.turns[-1].kind == "brought_back"
    assert state.status == "done" and state.delivered == "pear-1"


def test_a_kind_the_person_named_is_not_asked_about_again() -> None:
    engine = Engine()
    state = engine.start(SCENE, "something with caffeine", ["pepsi-1"], held_back=["water-1"],
                         unsure=["pepsi-1"])
    assert state.status == "asking"
    state = engine.answer(state, "the apple")
    assert state.status == "done" and state.delivered == "apple-1"
    assert sum(1 for t in state.turns if t.kind != "brought_back") == 0


ROWS: Scene = parse_scene("""
name: rows-of-cups
description: six cups in three rows
requests:
  - {text: placeholder, targets: []}
objects:
  - {id: cup-1, category: cup, position: [-0.1, 0.2, 0.05], color: red}
  - {id: cup-2, category: cup, position: [0.1, 0.2, 0.05], color: red}
  - {id: cup-3, category: cup, position: [-0.1, 0.4, 0.05], color: red}
  - {id: cup-4, category: cup, position: [0.1, 0.4, 0.05], color: red}
  - {id: cup-5, category: cup, position: [-0.1, 0.6, 0.05], color: red}
  - {id: cup-6, category: cup, position: [0.1, 0.6, 0.05], color: blue}
""", source="<test>")


def test_none_of_those_about_places_asks_what_it_is_then_says_it_is_not_here() -> None:
    """Rows may be counted otherwise, so a 'none of those' to 'which row?' turns the robot to
    what the thing is (its colour), not another place; a no to every colour it sees is a no
    to every object on the table, and the robot says so instead of asking on."""
    engine = Engine()
    state = engine.start(ROWS, "a cup", [o.id for o in ROWS.objects])
    asked = engine.question(state)
    assert asked is not None and asked.feature.startswith("axis:")
    state = engine.answer(state, "none of those")
    asked = engine.question(state)
    assert state.status == "asking" and asked is not None and asked.feature == "attr:color"
    state = engine.answer(state, "none of those")
    assert state.status == "nothing_fits" and state.delivered is None and len(state.turns) == 2
    assert "no to everything" in state.message


SHELF: Scene = parse_scene("""
name: shelf
description: two cans, and behind them jars, a mug and a bowl in three rows
requests:
  - {text: placeholder, targets: []}
objects:
  - {id: cola-1, category: can, brand: cola, position: [-0.1, 0.1, 0.06]}
  - {id: lemonade-1, category: can, brand: lemonade, position: [0.1, 0.1, 0.06]}
  - {id: jar-1, category: jar, position: [-0.1, 0.3, 0.05]}
  - {id: jar-2, category: jar, position: [0.1, 0.3, 0.05]}
  - {id: jar-3, category: jar, position: [-0.1, 0.5, 0.05]}
  - {id: jar-4, category: jar, position: [0.1, 0.5, 0.05]}
  - {id: mug-1, category: mug, position: [-0.1, 0.7, 0.05]}
  - {id: bowl-1, category: bowl, position: [0.1, 0.7, 0.03]}
""", source="<test>")
LEFT_OUT = ["jar-1", "jar-2", "jar-3", "jar-4", "mug-1", "bowl-1"]


def test_over_what_was_left_out_it_first_asks_what_the_thing_is() -> None:
    """Rows would split what came back as well, but a 'none of those' to a row proves
    nothing; to 'which do you mean' it says the thing is not on the table."""
    engine = Engine()
    state = engine.start(SHELF, "a fizzy drink", ["cola-1", "lemonade-1"], held_back=LEFT_OUT)
    state = engine.answer(state, "none of those")
    assert state.remaining == LEFT_OUT and state.turns[-1].kind == "brought_back"
    asked = engine.question(state)
    assert asked is not None and asked.feature == "category"
    state = engine.answer(state, "none of those")
    assert state.status == "nothing_fits" and len(state.turns) == 2


def test_the_kind_asked_first_still_finds_what_was_left_out() -> None:
    engine = Engine()
    state = engine.start(SHELF, "a fizzy drink", ["cola-1", "lemonade-1"], held_back=LEFT_OUT)
    state = engine.answer(state, "none of those")
    state = engine.answer(state, "the jar")
    for answer in ("the front row", "the one on the left"):
        if state.status == "asking":
            state = engine.answer(state, answer)
    assert state.status == "done" and state.delivered == "jar-1"
