"""The session engine: zero questions, nothing fits, occlusion, restarts, never two left."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from whichone.dialogue import Engine, Session
from whichone.errors import RequestError, SessionError
from whichone.scene import Scene


def test_zero_questions_when_the_request_singles_out_one(session_for: Callable[..., Session]) -> None:
    session = session_for("snack-table", 1)  # hand me the toothbrush
    assert session.finished and session.turns == []
    assert [(a.action, a.object) for a in session.actions] == [("deliver", "toothbrush-1")]


def test_nothing_fits_says_so_and_delivers_nothing(session_for: Callable[..., Session]) -> None:
    session = session_for("snack-table", 2)  # bring me a banana
    assert session.state.status == "nothing_fits"
    assert session.actions == [] and "Nothing here fits" in session.message
    with pytest.raises(SessionError):
        session.answer("the apple")


def test_toothbrush_is_moved_before_the_apple(session_for: Callable[..., Session]) -> None:
    session = session_for("snack-table", 0)
    session.answer("the apple")
    assert session.finished
    assert [(a.action, a.object) for a in session.actions] == [
        ("move away", "toothbrush-1"), ("deliver", "apple-1")]
    assert "toothbrush" in session.message.split("apple")[0]  # said before the apple is handed over


def test_book_stack_top_two_moved_top_first(session_for: Callable[..., Session]) -> None:
    session = session_for("book-stack", 0)
    for answer in ("the red one", "red"):
        if session.finished:
            break
        session.answer(answer)
    assert session.finished
    assert [(a.action, a.object) for a in session.actions] == [
        ("move away", "book-blue"), ("move away", "book-green"), ("deliver", "book-red")]


def test_label_answers_follow_the_plan_and_deliver_the_leaf(session_for: Callable[..., Session]) -> None:
    session = session_for("plum-pyramid")
    first = session.question
    assert first is not None
    session.answer(first.options[0].label)
    second = session.question
    assert second is not None and second.candidates == first.options[0].members
    session.answer(second.options[0].label)
    assert session.finished
    delivered = session.actions[-1].object
    assert delivered in second.options[0].members and len(second.options[0].members) == 1


def test_no_delivery_while_two_remain(session_for: Callable[..., Session]) -> None:
    session = session_for("four-cups")
    session.answer("blue")
    assert not session.finished and len(session.state.remaining) == 2
    assert session.actions == []


def test_unknown_candidates_are_refused(scene_named: Callable[[str], Scene]) -> None:
    scene = scene_named("four-cups")
    with pytest.raises(RequestError, match="cup-9"):
        Engine().start(scene, "a cup", ["cup-1", "cup-9"])


def test_restart_offer_after_repeated_dead_ends_needs_a_yes(scene_named: Callable[[str], Scene]) -> None:
    scene = scene_named("four-cups")  # text mode: "none of those" refuses nothing for good there
    session = Session(Engine().start(scene, "bring me a cup", scene.requests[0].targets, mode="text"))
    session.answer("blue")
    session.answer("none of those")  # first it brings back what the earlier answer ruled out
    assert session.turns[-1].kind == "brought_back" and len(session.state.remaining) == 2
    session.answer("none of those")
    session.answer("none of those")
    assert session.state.status == "confirm_restart"
    assert session.turns[-1].kind == "none_of_these"
    session.answer("no")
    assert session.state.status == "asking" and len(session.state.remaining) == 2
    session.answer("none of them")
    session.answer("neither")
    assert session.state.status == "confirm_restart"
    session.answer("yes please")
    assert session.turns[-1].kind == "restart"
    assert session.state.remaining == session.state.initial
    assert not any(t.in_force for t in session.turns)


def test_start_over_on_request_resets_the_candidates(session_for: Callable[..., Session]) -> None:
    session = session_for("plum-pyramid")
    session.answer("front row")
    session.answer("let's start over")
    assert session.state.remaining == session.state.initial and session.turns[-1].kind == "restart"


def test_state_round_trips_through_json(session_for: Callable[..., Session]) -> None:
    session = session_for("plum-pyramid")
    session.answer("the back row")
    restored = Session(type(session.state).model_validate_json(session.state.model_dump_json()), Engine())
    restored.answer("leftmost")
    assert restored.finished and restored.actions[-1].object == "p-b-06"


def test_transcript_records_each_turn(session_for: Callable[..., Session]) -> None:
    session = session_for("four-cups")
    session.answer("the green one")
    session.answer("the bigger one")
    data = session.transcript()
    assert data["questions_asked"] == 2 and data["delivered"] == "cup-2"
    assert [t["candidates_left"] for t in data["turns"]] == [["cup-2", "cup-4"], ["cup-2"]]
    first, second = (t["interpretation"] for t in data["turns"])
    assert data["turns"][0]["feature"] == "ordinal:size"  # asked about size, answered with a colour
    assert first["kind"] == "narrowed" and first["option"] is None
    assert first["constraints"][0]["feature"] == "attr:color"
    assert second["kind"] == "option" and second["option"] == "larger"
    assert data["actions"][-1]["action"] == "deliver"
