"""Fuzzing the reader: random English, shuffled words, other languages and binary garbage.

Whatever comes in, the reader either reads objects or refuses with an `InputError`; it
never fails inside. No object is read from a measure, a place or surface, a part of
something, a person or an adjective; a brand or a title in an object's slot is a thing.
"""

from __future__ import annotations

import random

import pytest

from whichone.errors import InputError
from whichone.language.reading import ReadScene, make_reader
from whichone.language.reading.senses import kind_of

SEED = 8
SUBJECTS = ["three cups", "a red apple", "two blue bowls", "a stack of four plates", "bowl", "a jar of honey",
            "the pen", "five candles", "a Coke", "a copy of Middlemarch", "a dozen eggs"]
NOT_THINGS = ["the table", "the edge", "thirty centimetres", "the spine", "my sister", "the morning",
              "the left side", "the corner"]
NOT_THING_WORDS = {"table", "edge", "centimetre", "centimetres", "spine", "sister", "morning", "side", "corner"}
PLACES = ["on the table", "next to it", "in a row", "behind the cups", "on the left", "near the edge",
          "about ten centimetres apart", "in the morning"]
VERBS = ["stand", "lies", "are", "sits", "rest"]
ADJECTIVES = ["thick", "deep", "lovely", "heavy", "shiny", "old"]
FOREIGN = ["deux pommes rouges et une poire verte", "zwei Tassen und ein Teller stehen auf dem Tisch",
           "tres manzanas y una pera sobre la mesa", "una tazza rossa e due piatti bianchi"]


def sentence(rng: random.Random) -> str:
    subject = rng.choice(SUBJECTS + NOT_THINGS)
    words = [subject, rng.choice(VERBS), rng.choice(PLACES)]
    if rng.random() < 0.3:
        words.insert(1, f"and {rng.choice(SUBJECTS)}")
    if rng.random() < 0.3:
        words.append(f"and is {rng.choice(ADJECTIVES)}")
    return " ".join(words).capitalize() + "."


def texts() -> list[str]:
    rng = random.Random(SEED)
    out = [" ".join(sentence(rng) for _ in range(rng.randint(1, 4))) for _ in range(40)]
    for text in out[:15]:
        words = text.split()
        rng.shuffle(words)
        out.append(" ".join(words))
    out.extend(FOREIGN)
    for _ in range(10):
        out.append(bytes(rng.randrange(256) for _ in range(rng.randint(1, 80))).decode("latin-1"))
    return out


def read_or_refuse(text: str) -> ReadScene | None:
    try:
        return make_reader("rules").read(text)
    except InputError:
        return None


@pytest.mark.parametrize("text", texts())
def test_no_internal_error_and_no_object_from_what_is_not_a_thing(text: str) -> None:
    reading = read_or_refuse(text)
    if reading is None:
        return
    for obj in reading.scene.objects:
        assert kind_of(obj.category) == "thing", (text, obj.category)
        last = obj.category.rsplit(" ", 1)[-1]
        assert last not in ADJECTIVES and last not in NOT_THING_WORDS, (text, obj.category)


@pytest.mark.parametrize("text", FOREIGN)
def test_other_languages_are_refused(text: str) -> None:
    assert read_or_refuse(text) is None


@pytest.mark.parametrize(("text", "category"), [("A Coke stands on the table.", "can"),
                                                ("A copy of Middlemarch lies on the table.", "book")])
def test_a_brand_or_a_title_in_an_objects_slot_is_a_thing(text: str, category: str) -> None:
    reading = make_reader("rules").read(text)
    assert [o.category for o in reading.scene.objects] == [category]
