"""Every kind of free answer, with the interpretation recorded for it."""

from __future__ import annotations

from collections.abc import Callable

from whichone.dialogue import Session

BACK_ROW = ["p-b-06", "p-b-07", "p-b-08"]


def test_option_label(session_for: Callable[..., Session]) -> None:
    turn = session_for("plum-pyramid").answer("front row")
    assert (turn.kind, turn.tier, turn.confidence, turn.option) == ("option", "rules", 1.0, "front row")
    assert turn.candidates_left == ["p-b-00", "p-b-01", "p-b-02"]


def test_paraphrase_furthest_from_me_is_the_back_row(session_for: Callable[..., Session]) -> None:
    turn = session_for("plum-pyramid").answer("the one furthest from me")
    assert (turn.kind, turn.option) == ("option", "back row")
    assert turn.candidates_left == BACK_ROW
    assert turn.constraints[0].snapped and turn.confidence < 1.0


def test_paraphrase_the_big_one(session_for: Callable[..., Session]) -> None:
    session = session_for("four-cups")
    session.answer("green")  # size question answered with a colour: the green cups are left
    question = session.question
    assert question is not None and [o.label for o in question.options] == ["smaller", "larger"]
    turn = session.answer("the big one")
    assert (turn.kind, turn.option, turn.candidates_left) == ("option", "larger", ["cup-2"])
    assert session.actions[-1].object == "cup-2"


def test_paraphrase_top_settles_the_pyramid_at_once(session_for: Callable[..., Session]) -> None:
    session = session_for("plum-pyramid")
    turn = session.answer("top")
    assert turn.kind == "narrowed" and turn.option == "the middle 3 rows"
    assert [c.feature for c in turn.constraints] == ["layer"]
    assert session.finished and session.actions[-1].object == "p-t-00"


def test_the_blue_one_please(session_for: Callable[..., Session]) -> None:
    turn = session_for("four-cups").answer("the blue one please")
    assert turn.kind == "narrowed" and turn.candidates_left == ["cup-1", "cup-3"]
    assert [(c.feature, c.phrase) for c in turn.constraints] == [("attr:color", "blue")]


def test_answer_that_settles_two_questions(session_for: Callable[..., Session]) -> None:
    session = session_for("plum-pyramid")
    turn = session.answer("the left one on the bottom layer")
    assert [c.feature for c in turn.constraints] == ["layer", "axis:x"]
    assert turn.candidates_left == ["p-b-00", "p-b-03", "p-b-06"]  # the left column of the bottom layer
    turn = session.answer("the one at the back")
    assert session.finished and session.actions[-1].object == "p-b-06"


def test_any_delivers_one_of_those_left(session_for: Callable[..., Session]) -> None:
    session = session_for("plum-pyramid")
    session.answer("back row")
    turn = session.answer("I don't mind")
    assert turn.kind == "any" and turn.candidates_left[0] in BACK_ROW and len(turn.candidates_left) == 1
    assert session.finished and session.actions[-1].object == turn.candidates_left[0]


def test_any_of_a_kind(session_for: Callable[..., Session]) -> None:
    session = session_for("four-cups")
    turn = session.answer("any of the green ones")
    assert turn.kind == "any" and turn.candidates_left[0] in ("cup-2", "cup-4")
    assert session.finished


def test_dont_know_asks_about_another_feature(session_for: Callable[..., Session]) -> None:
    session = session_for("plum-pyramid")
    asked = session.question
    turn = session.answer("I don't know")
    assert turn.kind == "dont_know" and turn.candidates_left == session.state.initial
    assert asked is not None and session.question is not None
    assert session.question.feature != asked.feature
    assert asked.feature in session.state.excluded


def test_none_of_those_is_said_and_another_question_asked(session_for: Callable[..., Session]) -> None:
    session = session_for("plum-pyramid")
    before = session.question
    assert before is not None
    turn = session.answer("none of those")
    assert turn.kind == "none_of_these" and turn.candidates_left == session.state.initial
    after = session.question
    assert "only ones" in turn.reply and after is not None and after.feature != before.feature


def test_contradiction_is_said_and_asked_again(session_for: Callable[..., Session]) -> None:
    session = session_for("four-cups")
    session.answer("green")
    before = session.question
    turn = session.answer("the blue one")
    assert turn.kind == "contradiction" and turn.candidates_left == ["cup-2", "cup-4"]
    assert "None of the ones left" in turn.reply and "'green'" in turn.reply
    assert session.question == before and not session.finished


def test_correction_replaces_the_earlier_answer(session_for: Callable[..., Session]) -> None:
    session = session_for("four-cups")
    session.answer("blue")
    turn = session.answer("sorry, I meant the green one")
    assert turn.kind == "correction" and turn.candidates_left == ["cup-2", "cup-4"]
    assert not session.turns[0].in_force and "turn 1" in turn.note


def test_unreadable_answer_is_asked_again_never_forced(session_for: Callable[..., Session]) -> None:
    session = session_for("plum-pyramid")
    before = session.question
    turn = session.answer("banana bread")
    assert (turn.kind, turn.confidence) == ("unclear", 0.0)
    assert turn.unread == ["banana", "bread"] and turn.candidates_left == session.state.initial
    assert session.question == before and "didn't understand" in turn.reply


def test_a_colour_nothing_has(session_for: Callable[..., Session]) -> None:
    turn = session_for("four-cups").answer("the purple one")
    assert turn.kind == "contradiction" and turn.candidates_left == ["cup-1", "cup-2", "cup-3", "cup-4"]


def test_negation(session_for: Callable[..., Session]) -> None:
    turn = session_for("four-cups").answer("not the blue one")
    assert turn.candidates_left == ["cup-2", "cup-4"] and turn.constraints[0].negated


def test_ordinal_position(session_for: Callable[..., Session]) -> None:
    session = session_for("four-cups")
    turn = session.answer("the second from the left")
    assert turn.candidates_left == ["cup-2"] and session.finished


def test_category_and_colour(session_for: Callable[..., Session]) -> None:
    session = session_for("snack-table")
    turn = session.answer("a chocolate bar")
    assert turn.option == "chocolate bar" and turn.candidates_left == ["choc-1", "choc-2"]
    turn = session.answer("the gold one")
    assert session.finished and session.actions[-1].object == "choc-2"


def test_grapes_in_the_cup_are_delivered_in_it(session_for: Callable[..., Session]) -> None:
    session = session_for("snack-table")
    session.answer("the grapes please")
    assert session.finished and [a.object for a in session.actions] == ["grapes-1"]
