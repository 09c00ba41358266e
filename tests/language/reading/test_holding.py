"""The 'with' and 'holds' rules (`holding`): what a thing carries, and how."""

from __future__ import annotations

import pytest
from reading_help import read


def test_an_arrangement_after_the_things_a_tray_has_is_theirs() -> None:
    """'a tray with nine scones in three rows of three': the scones' rows (and their flavours by
    row), not the tray's; on the tray, since nothing says otherwise."""
    reading = read("A wooden tray with nine scones in three rows of three. The back row is cheese, "
                   "the middle row plain and the front row fruit.")
    scones = [o for o in reading.scene.objects if o.category == "scone"]
    tray = next(o for o in reading.scene.objects if o.category == "tray")
    assert len(scones) == 9 and len({round(o.position[1], 3) for o in scones}) == 3
    assert all(o.rests_on == (tray.id,) for o in scones)
    assert "plain" not in tray.attributes.values()


def test_a_plate_with_things_has_them_on_it_unless_a_place_is_said() -> None:
    reading = read("A plate with two pears. Beside it, a board with a knife on the left.")
    plate = next(o for o in reading.scene.objects if o.category == "plate")
    pears = [o for o in reading.scene.objects if o.category == "pear"]
    knife = next(o for o in reading.scene.objects if o.category == "knife")
    assert [o.rests_on for o in pears] == [(plate.id,), (plate.id,)]
    assert knife.rests_on == ()


@pytest.mark.parametrize(
    ("text", "owner", "held"),
    [
        ("There's a tea towel with four mugs upside down on it.", "tea towel", "mug"),
        ("A tray with two glasses upside down on it, and a jug.", "tray", "glass"),
    ],
)  # fmt: skip
def test_adjectives_after_the_things_with_the_owner_are_theirs(text: str, owner: str, held: str) -> None:
    reading = read(text)
    holder = next(o for o in reading.scene.objects if o.category == owner)
    things = [o for o in reading.scene.objects if o.category == held]
    assert "state" not in holder.attributes
    assert things and all(o.attributes.get("state") == "upside down" for o in things)
    assert all(o.rests_on == (holder.id,) for o in things)


def _where(text: str, category: str) -> tuple[set[tuple[str, ...]], set[str | None]]:
    """What the objects of `category` rest on and are in, by the category of each."""
    reading = read(text)
    kind = {o.id: o.category for o in reading.scene.objects}
    things = [o for o in reading.scene.objects if o.category == category]
    assert things, f"no {category} read from {text!r}"
    return ({tuple(kind[t] for t in o.rests_on) for o in things},
            {kind[o.inside] if o.inside else None for o in things})  # fmt: skip


@pytest.mark.parametrize(
    ("text", "held", "holder"),
    [
        ("A shoe box with four candles, and a lighter.", "candle", "shoe box"),
        ("A pencil case with three crayons and a ruler.", "crayon", "pencil case"),
    ],
)  # fmt: skip
def test_a_compound_container_holds_what_it_is_with(text: str, held: str, holder: str) -> None:
    """'A shoe box with four candles': a box, though its name has two words; its candles are in it.
    A container with other containers is a set ('a teapot with four cups'): they stand with it."""
    on, inside = _where(text, held)
    assert inside == {holder}
    on, inside = _where(f"A teapot with four cups. {text}", "cup")
    assert inside == {None} and on == {()}


@pytest.mark.parametrize(
    ("text", "held", "holder", "kind"),
    [
        ("A big basket, six eggs inside.", "egg", "basket", "in"),
        ("A wooden crate; inside, no wait, there are three pears inside.", "pear", "crate", "in"),
        ("A big book, and a small red notebook on top.", "notebook", "book", "on"),
        ("A stack of four trays and a jug perched on top.", "jug", "tray", "on"),
        ("A green box with a yellow one on top.", "box", "box", "on"),
    ],
)  # fmt: skip
def test_inside_or_on_top_said_alone_is_in_or_on_the_thing_before(
    text: str, held: str, holder: str, kind: str
) -> None:
    """'six buttons inside', 'a notebook on top': in or on the thing said just before."""
    on, inside = _where(text, held)
    assert (holder in inside) if kind == "in" else ((holder,) in on)


def test_things_said_inside_a_thing_that_is_in_a_box_are_in_the_box() -> None:
    """'The lunchbox has a sandwich and an apple inside': the apple is in the lunchbox, not the
    sandwich, which holds nothing."""
    _on, inside = _where("There is a lunchbox on the bench. It is open and has a sandwich and an apple "
                        "inside.", "apple")  # fmt: skip
    assert inside == {"lunchbox"}


def test_what_a_thing_has_is_every_thing_listed() -> None:
    """'The bowl has three plums and a pear in it': three plums and a pear, all in the bowl."""
    reading = read("The bowl has three plums and a pear in it.")
    kinds = sorted(o.category for o in reading.scene.objects)
    assert kinds == ["bowl", "pear", "plum", "plum", "plum"]
    bowl = next(o for o in reading.scene.objects if o.category == "bowl")
    assert all(o.inside == bowl.id for o in reading.scene.objects if o is not bowl)


def test_a_heading_lists_things_and_where_each_is() -> None:
    """'Sewing kit: five pins in a tin, a pair of scissors': each listed thing is one of its own,
    and what is said to be in another listed thing is in it."""
    reading = read("Sewing kit: five pins in a small tin, a pair of scissors.")
    kind = {o.id: o.category for o in reading.scene.objects}
    pins = [o for o in reading.scene.objects if o.category == "pin"]
    assert len(pins) == 5 and {kind.get(o.inside or "") for o in pins} == {"tin"}
    assert sorted(set(kind.values())) == ["pin", "scissors", "tin"]


def test_in_a_lid_is_in_what_the_lid_covers() -> None:
    """'a casserole with its lid on, and inside it are three dumplings': 'it' is the lid, and what
    is inside is in the casserole; nothing is inside a thing that holds nothing ('a fork, two
    grapes inside')."""
    _on, inside = _where("A casserole with its lid on, and inside it are three dumplings.", "dumpling")
    assert inside == {"casserole"}
    _on, inside = _where("A frying pan with its lid on. Two sausages inside.", "sausage")
    assert inside == {"frying pan"}
    _on, inside = _where("A fork. Two grapes inside.", "grape")
    assert inside == {None}
