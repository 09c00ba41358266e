"""The last candidate: asked about before it is delivered when only no's to pointing left it."""

from __future__ import annotations

from whichone.dialogue import Engine
from whichone.dialogue.recovery import POINTED_NOES_IN_DOUBT
from whichone.scene import Scene
from whichone.scene_io import parse_scene


def heap(n: int) -> Scene:
    """`n` look-alike pegs in one heap: nothing but pointing tells them apart."""
    pegs = "".join(f"  - {{id: peg-{i}, category: peg, position: [0.0, 0.4, 0.01]}}\n" for i in range(n))
    return parse_scene("name: pegs\ndescription: pegs\nrequests:\n  - {text: x, targets: []}\nobjects:\n"
                       + pegs, source="<test>")


PEGS = [f"peg-{i}" for i in range(POINTED_NOES_IN_DOUBT + 1)]


def test_after_a_run_of_no_to_objects_pointed_at_the_last_one_is_asked_about() -> None:
    engine = Engine()
    state = engine.start(heap(len(PEGS)), "a peg", PEGS, mode="text")
    for pointed in PEGS[:-1]:
        asked = engine.question(state)
        assert asked is not None and asked.feature == f"point:{pointed}"
        state = engine.answer(state, "no, another one")
    assert state.status == "asking" and state.delivered is None
    assert state.remaining == PEGS[-1:] and state.confirm == PEGS[-1]
    assert f"(pointing at {PEGS[-1]})" in state.message
    state = engine.answer(state, "no")  # not that one either: nothing the robot read is the thing
    assert state.status == "nothing_fits" and state.delivered is None and state.rejected == PEGS


def test_yes_to_the_last_one_delivers_it() -> None:
    engine = Engine()
    state = engine.start(heap(len(PEGS)), "a peg", PEGS, mode="text")
    for _ in PEGS[:-1]:
        state = engine.answer(state, "no")
    state = engine.answer(state, "yes, that one")
    assert state.status == "done" and state.delivered == PEGS[-1]


def test_a_short_run_of_no_delivers_the_last_at_once() -> None:
    engine = Engine()
    few = PEGS[:POINTED_NOES_IN_DOUBT]  # one no fewer than puts them in doubt
    state = engine.start(heap(len(few)), "a peg", few, mode="text")
    for _ in few[:-1]:
        state = engine.answer(state, "no, another one")
    assert state.status == "done" and state.delivered == few[-1]
