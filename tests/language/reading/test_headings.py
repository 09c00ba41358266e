"""A description's heading (`headings`): the label beside the table's name is no object."""

from __future__ import annotations

from collections import Counter

import pytest
from reading_help import categories, read


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Kitchen table, 10 items. Kettle at the back, toaster beside it.", {"kettle": 1, "toaster": 1}),
        ("Inventory check, kitchen counter. Twelve tins in a row.", {"tin": 12}),
        ("Bedside table, room 12. Lamp at the back, a glass of water.", {"lamp": 1, "glass": 1}),
    ],
)  # fmt: skip
def test_the_label_beside_the_tables_name_is_a_heading(text: str, expected: dict[str, int]) -> None:
    reading = read(text)
    assert categories(reading) == Counter(expected)
    assert any("a heading" in phrase for phrase in reading.unread)


def test_a_list_after_the_tables_name_is_no_heading() -> None:
    reading = read("Workbench, hammer, two screwdrivers.")
    assert categories(reading) == Counter({"hammer": 1, "screwdriver": 2})


def test_a_heading_whose_list_names_other_things_gets_no_objects_of_its_own() -> None:
    reading = read("Desk inventory: 4 highlighters at the front, 3 notebooks stacked at the back - "
                   "bottom 1 red, middle 1 blue, top 1 grey.")
    assert categories(reading) == Counter({"highlighter": 4, "notebook": 3})
