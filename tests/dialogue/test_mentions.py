"""What a free answer mentions, when an option's label is part of a longer name in the scene."""

from __future__ import annotations

from whichone.dialogue import Engine
from whichone.dialogue.mentions import OptionPick, Vocabulary, find_mentions
from whichone.dialogue.words import tokens
from whichone.features.question import Option, Question, ValueIn
from whichone.scene import Scene
from whichone.scene_io import parse_scene

SNACKS: Scene = parse_scene("""
name: snack-shelf
description: a slab of chocolate, two chocolate bars and a can
requests:
  - {text: placeholder, targets: []}
objects:
  - {id: chocolate-1, category: chocolate, position: [0.0, 0.4, 0.02]}
  - {id: chocolate-bar-1, category: chocolate bar, position: [0.1, 0.4, 0.01], brand: kit kat}
  - {id: chocolate-bar-2, category: chocolate bar, position: [0.2, 0.4, 0.01], brand: snickers}
  - {id: can-1, category: can, position: [-0.3, 0.4, 0.06]}
""", source="<test>")
KINDS = Question("category", "Which do you mean: the chocolate, the can or something else?", (
    Option("the chocolate", frozenset({"chocolate-1"}), ValueIn("category", ("chocolate",))),
    Option("the can", frozenset({"can-1"}), ValueIn("category", ("can",))),
    Option("something else", frozenset({"chocolate-bar-1", "chocolate-bar-2"}),
           ValueIn("category", ("chocolate bar",))),
))


def test_a_label_inside_a_longer_name_is_that_name() -> None:
    found = find_mentions(tokens("it's a chocolate bar"), Vocabulary(SNACKS), KINDS)
    assert [(m.feature, m.descriptor) for m in found] == [("category", ValueIn("category", ("chocolate bar",)))]


def test_the_label_alone_is_still_the_label() -> None:
    found = find_mentions(tokens("the chocolate"), Vocabulary(SNACKS), KINDS)
    assert [m.descriptor for m in found] == [OptionPick(0)]


def test_the_chocolate_bar_is_not_delivered_as_the_chocolate() -> None:
    engine = Engine()
    state = engine.start(SNACKS, "something chocolatey", [o.id for o in SNACKS.objects], mode="text")
    state = engine.answer(state, "the chocolate bar, please")
    assert state.delivered is None and state.remaining == ["chocolate-bar-1", "chocolate-bar-2"]
