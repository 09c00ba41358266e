"""Answers that count ("the second one", "number three", "the last one"), and replies that
quote only what the person typed."""

from __future__ import annotations

import io
import re
import sys

import pytest

from whichone.cli import main
from whichone.dialogue import Session, words
from whichone.dialogue.interpret import read_rules
from whichone.dialogue.mentions import OptionPick, Vocabulary
from whichone.features.question import Option, Question, RankRange, ValueIn
from whichone.scene import Scene, SceneObject

ROW = "Three cups stand in a row on the table."


def cups(*colors: str) -> Scene:
    """Cups in a row, left to right, 10 cm apart."""
    objects = tuple(SceneObject(f"cup-{i + 1}", "cup", (0.1 * i, 0.4, 0.05), attributes={"color": c})
                    for i, c in enumerate(colors))
    return Scene("row", "", objects)


THREE = cups("white", "white", "white")


def talk(scene: Scene, *answers: str) -> Session:
    session = Session.from_objects(scene, "bring me a cup", [o.id for o in scene.objects])
    for answer in answers:
        session.answer(answer)
    return session


def delivered(session: Session) -> str | None:
    return session.actions[-1].object if session.finished and session.actions else None


@pytest.mark.parametrize(("answer", "cup"), [
    ("the second one", "cup-2"), ("the 2nd", "cup-2"), ("second", "cup-2"), ("the second cup", "cup-2"),
    ("number three", "cup-3"), ("number 3", "cup-3"), ("the last one", "cup-3"), ("the first", "cup-1"),
    ("the 1st one", "cup-1"), ("third from the left", "cup-3"), ("the second one from the right", "cup-2"),
    ("the third cup from the right", "cup-1"), ("the second to last", "cup-2"), ("option 2", "cup-2"),
    ("Second one, please", "cup-2"),
])
def test_three_cups_in_a_row_understand_counts(answer: str, cup: str) -> None:
    session = talk(THREE, answer)
    assert "left to right" in Session.from_objects(THREE, "a cup", ["cup-1", "cup-2", "cup-3"]).message
    assert delivered(session) == cup, session.message


def test_a_count_past_the_end_is_not_guessed() -> None:
    for answer in ("the fourth one", "the fifth cup from the left", "number 7"):
        session = talk(THREE, answer)
        assert not session.finished, (answer, session.message)


def test_not_the_first_one_keeps_the_other_two() -> None:
    session = talk(THREE, "not the first one")
    assert not session.finished and "cup-1" not in session.state.remaining


def test_in_text_mode_the_second_one_is_the_middle_cup() -> None:
    session = Session.from_text(ROW, "bring me a cup")
    asked = session.message
    session.answer("the second one")
    assert session.finished, session.message
    scene = session.engine.load(session.state).scene
    xs = sorted(o.x for o in scene.objects)
    assert "left to right" in asked and scene.get(delivered(session) or "").x == xs[1]


def test_chat_understands_the_second_one_and_never_says_2nd(monkeypatch: pytest.MonkeyPatch,
                                                           capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(sys, "stdin", io.StringIO("the second one\n"))
    code = main(["chat", "--description", ROW, "--request", "bring me a cup"])
    out = capsys.readouterr().out
    assert code == 0 and "deliver" in out, out
    assert "Sorry" not in out and "2nd" not in out


def position_question(scene: Scene, parts: list[tuple[str, int, int]]) -> Question:
    """An axis:x question whose options are runs of cups (first, last: 0-based levels)."""
    levels = len(scene.objects)
    options = tuple(Option(label, frozenset(f"cup-{i + 1}" for i in range(a, b + 1)),
                           RankRange("axis:x", a, b, levels)) for label, a, b in parts)
    return Question("axis:x", "Which cup, from left to right?", options)


def read(text: str, scene: Scene, asked: Question) -> tuple[int | None, str]:
    reading = read_rules(text, asked, scene.objects, Vocabulary(scene))
    picks = [s.constraint for s in reading.resolution.steps]
    if reading.kind != "constraints" or len(picks) != 1:
        return None, reading.note
    index = next((i for i, o in enumerate(asked.options) if o.meaning == picks[0].meaning), None)
    return index, reading.note


def test_a_count_picks_an_option_only_where_both_readings_agree() -> None:
    five = cups(*["white"] * 5)
    asked = position_question(five, [("one of the 2 on the left", 0, 1), ("middle", 2, 2),
                                     ("one of the 2 on the right", 3, 4)])
    assert read("the first one", five, asked)[0] == 0  # first listed, and the first from the left
    assert read("the last one", five, asked)[0] == 2
    index, note = read("the second one", five, asked)  # second listed (middle) or 2nd from the left?
    assert index is None
    assert "'second one' could be 'middle' as listed or 'one of the 2 on the left'" in note
    assert read("the third one", five, asked)[0] is None  # third listed; the third along is the middle


def test_where_a_colour_is_asked_a_count_is_the_option_as_listed() -> None:
    scene = cups("blue", "green", "red")
    asked = Question("attr:color", "Which color: blue, green or red?", tuple(
        Option(c, frozenset({f"cup-{i + 1}"}), ValueIn("attr:color", (c,)))
        for i, c in enumerate(("blue", "green", "red"))))
    assert read("the second one", scene, asked)[0] == 1
    assert read("the last one", scene, asked)[0] == 2
    reading = read_rules("option 2", asked, scene.objects, Vocabulary(scene))
    assert [s.constraint.meaning for s in reading.resolution.steps] == [asked.options[1].meaning]
    assert isinstance(OptionPick(1), OptionPick)


QUOTED = re.compile(r"(?<![A-Za-z])'([^']+)'")


@pytest.mark.parametrize("answer", [
    "the second fluffy thing", "gimme the Second wibble", "number three-ish", "the twentieth one",
    "hmm the third, no idea", "the seventh from the left", "zeroth", "Second", "2nd", "the 2nd, um, thingy",
])
def test_replies_quote_only_words_the_person_typed(answer: str) -> None:
    session = talk(cups("white", "white", "white", "white"))
    typed = {w.lower() for _, w in words.typed_tokens(answer)}
    session.answer(answer)
    quoted = [w for q in QUOTED.findall(session.message) for w in q.split()]
    if session.message.startswith("Sorry"):
        assert quoted, session.message  # it says what it did not understand
    assert all(w.lower() in typed for w in quoted), session.message


@pytest.mark.parametrize("text", ["Don't you SEE the Second one?", "the third, please", "colour GREY",
                                  "a_b c-d", "twenty-first", "21ST from the left", "café naïve"])
def test_typed_tokens_line_up_with_tokens(text: str) -> None:
    typed = words.typed_tokens(text)
    assert [t for t, _ in typed] == words.tokens(text)
    assert all(word in text.replace("’", "'") for _, word in typed)


@pytest.mark.parametrize("answer", ["first of all, the green one", "on second thought, the green one",
                                    "at last, the green one", "second thoughts: the green one"])
def test_idioms_with_count_words_count_nothing(answer: str) -> None:
    session = talk(cups("white", "white", "green"), answer)
    assert delivered(session) == "cup-3", session.message


def test_the_second_smallest_size_is_not_the_label_the_smallest_size_inside_it() -> None:
    """Asked "the smallest size, one of the middle 2 sizes or the largest size?", the answer
    "the 2nd smallest size" once read as its last two words, the first option."""
    objects = tuple(SceneObject(f"cup-{i + 1}", "cup", (0.1 * i, 0.4, 0.05), attributes={"size": size})
                    for i, size in enumerate((1, 2, 3, 4, 4)))
    scene = Scene("sizes", "", objects)
    asked = Question("ordinal:size", "Which one by size?", (
        Option("the smallest size", frozenset({"cup-1"}), RankRange("ordinal:size", 0, 0, 4)),
        Option("one of the middle 2 sizes", frozenset({"cup-2", "cup-3"}), RankRange("ordinal:size", 1, 2, 4)),
        Option("the largest size", frozenset({"cup-4", "cup-5"}), RankRange("ordinal:size", 3, 3, 4))))
    for answer in ("the second smallest size", "one of the 2nd smallest sizes", "the second largest size"):
        reading = read_rules(answer, asked, scene.objects, Vocabulary(scene))
        (step,) = reading.resolution.steps
        expected = 1 if "smallest" in answer else 2
        assert step.constraint.meaning == RankRange("ordinal:size", expected, expected, 4), answer
    assert read("the smallest size", scene, asked)[0] == 0  # the label itself still picks its option
