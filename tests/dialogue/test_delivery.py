"""The last candidate: asked about before it is delivered when only no's to pointing left it."""

from __future__ import annotations

from whichone.dialogue import Engine
from whichone.scene import Scene
from whichone.scene_io import parse_scene


def heap(n: int) -> Scene:
    """`n` look-alike pegs in one heap: nothing but pointing tells them apart."""
    pegs = "".join(f"  - {{id: peg-{i}, category: peg, position: [0.0, 0.4, 0.01]}}\n" for i in range(n))
    return parse_scene("name: pegs\ndescription: pegs\nrequests:\n  - {text: x, targets: []}\nobjects:\n"
                       + pegs, source="<test>")


def test_after_no_to_each_object_pointed_at_the_last_one_is_asked_about() -> None:
    engine = Engine()
    state = engine.start(heap(3), "a peg", ["peg-0", "peg-1", "peg-2"], mode="text")
    for pointed in ("peg-0", "peg-1"):
        asked = engine.question(state)
        assert asked is not None and asked.feature == f"point:{pointed}"
        state = engine.answer(state, "no, another one")
    assert state.status == "asking" and state.delivered is None
    assert state.remaining == ["peg-2"] and state.confirm == "peg-2" and "(pointing at peg-2)" in state.message
    state = engine.answer(state, "no")  # not that one either: nothing the robot read is the thing
    assert state.status == "nothing_fits" and state.delivered is None
    assert state.rejected == ["peg-0", "peg-1", "peg-2"]


def test_yes_to_the_last_one_delivers_it() -> None:
    engine = Engine()
    state = engine.start(heap(3), "a peg", ["peg-0", "peg-1", "peg-2"], mode="text")
    state = engine.answer(state, "no")
    state = engine.answer(state, "no")
    state = engine.answer(state, "yes, that one")
    assert state.status == "done" and state.delivered == "peg-2"


def test_one_no_between_two_delivers_the_other_at_once() -> None:
    engine = Engine()
    state = engine.start(heap(2), "a peg", ["peg-0", "peg-1"], mode="text")
    state = engine.answer(state, "no, another one")
    assert state.status == "done" and state.delivered == "peg-1"
