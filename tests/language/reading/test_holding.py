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
