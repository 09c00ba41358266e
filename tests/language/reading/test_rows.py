"""Row and column predicates of a grid (`rows`): values by row or column, counted rows,
the rest, noun phrases as contents, and rows the grid does not have."""

from __future__ import annotations

from reading_help import read

from whichone.language.reading import ReadScene
from whichone.scene import SceneObject


def grid(reading: ReadScene, category: str) -> list[list[SceneObject]]:
    """The objects of `category` row by row, front row first, each left to right."""
    objects = [o for o in reading.scene.objects if o.category == category]
    ys = sorted({round(o.position[1], 2) for o in objects})
    return [sorted((o for o in objects if round(o.position[1], 2) == y), key=lambda o: o.position[0])
            for y in ys]


def test_each_row_named_by_its_place_gets_its_value() -> None:
    reading = read("Eight muffins in a grid, four rows of two. Front row lemon, second row banana, third row "
                   "vanilla, and the back row chocolate.")
    rows = grid(reading, "muffin")
    assert [{o.attributes.get("flavor") for o in row} for row in rows] == [
        {"lemon"}, {"banana"}, {"vanilla"}, {"chocolate"}]


def test_counted_rows_a_column_and_the_others() -> None:
    reading = read("Nine tumblers in a three by three grid. The front two rows are filled with juice, the back "
                   "row is empty. The tumblers in the rightmost column are green; the others are clear.")
    rows = grid(reading, "tumbler")
    assert [o.attributes.get("contents") for o in rows[0] + rows[1]] == ["juice"] * 6
    assert [o.attributes.get("state") for o in rows[2]] == ["empty"] * 3
    assert [[o.attributes.get("color") for o in row] for row in rows] == [["clear", "clear", "green"]] * 3


def test_a_noun_phrase_is_what_the_row_holds_and_an_adjective_on_it_names_the_key() -> None:
    reading = read("Six jars in two rows of three. Front row: pickled onions. Back row: red lids.")
    front, back = grid(reading, "jar")
    assert {o.attributes.get("contents") for o in front} == {"pickled onions"}
    assert {o.attributes.get("lid") for o in back} == {"red"}


def test_a_row_the_grid_does_not_have_is_reported() -> None:
    reading = read("Four cups in two rows of two. The middle row is blue.")
    assert all("color" not in o.attributes for o in reading.scene.objects)
    assert any("middle row" in u for u in reading.unread)


def test_a_grid_counted_by_its_rows_and_columns_alone() -> None:
    reading = read("The tarts sit in a grid, two rows of three. The front row is apricot, the back row cherry.")
    rows = grid(reading, "tart")
    assert [[o.attributes.get("flavor") for o in row] for row in rows] == [["apricot"] * 3, ["cherry"] * 3]
    assert not reading.unread


def test_a_row_named_with_its_objects_noun() -> None:
    reading = read("Four bins in two rows of two. The front row bins are green, the back row are grey.")
    rows = grid(reading, "bin")
    assert [[o.attributes.get("color") for o in row] for row in rows] == [["green", "green"], ["grey", "grey"]]


def test_a_row_value_stops_before_with() -> None:
    reading = read("Four buns in two rows of two. The front row are toffee with a cherry, the back row mocha.")
    rows = grid(reading, "bun")
    assert [[o.attributes.get("flavor") for o in row] for row in rows] == [["toffee"] * 2, ["mocha"] * 2]


def test_a_flavour_said_of_a_row_of_containers_is_what_they_hold() -> None:
    reading = read("Four tins in two rows of two. The front row is ginger, the back row is all cinnamon.")
    rows = grid(reading, "tin")
    assert [[o.attributes.get("contents") for o in row] for row in rows] == [["ginger"] * 2, ["cinnamon"] * 2]
    assert all("flavor" not in o.attributes for o in reading.scene.objects)


def test_places_counted_along_one_row() -> None:
    reading = read("Six tins in two rows of three. In the back row the first one is rice and the others are "
                   "empty. In the front row, the last one is red.")
    rows = grid(reading, "tin")
    assert [o.attributes.get("contents") for o in rows[1]] == ["rice", None, None]
    assert [o.attributes.get("state") for o in rows[1]] == [None, "empty", "empty"]
    assert [o.attributes.get("color") for o in rows[0]] == [None, None, "red"]
    assert not reading.unread


def test_a_flavour_before_a_food_names_what_the_row_holds() -> None:
    reading = read("Six tins in two rows of three. Front row: chopped tomatoes. Back row: coconut milk.")
    held = {o.attributes.get("contents") for o in reading.scene.objects}
    assert held == {"chopped tomatoes", "coconut milk"}
    assert not any("flavor" in o.attributes for o in reading.scene.objects)


def test_values_listed_along_a_named_row_go_to_that_rows_objects_in_order() -> None:
    reading = read("Eight tins in two rows of four. Front row: red, red, blue, white. "
                   "The back row, from right to left: green, green, yellow, black.")
    rows = grid(reading, "tin")
    assert [o.attributes.get("color") for o in rows[0]] == ["red", "red", "blue", "white"]
    assert [o.attributes.get("color") for o in rows[1]] == ["black", "yellow", "green", "green"]
    assert not reading.unread


def test_an_adverb_in_a_row_value_says_nothing_of_it() -> None:
    """'the back row jars are still empty': empty, the back row only, not every jar."""
    reading = read("Six jars in two rows of three. The front row is honey, "
                   "and the back row jars are still empty.")
    rows = grid(reading, "jar")
    assert [o.attributes.get("state") for o in rows[1]] == ["empty"] * 3
    assert [o.attributes.get("state") for o in rows[0]] == [None] * 3


def test_a_column_that_has_coloured_lids_and_the_columns_after_it_in_short() -> None:
    """'the left column has green lids, the middle column white': lids of each colour (a value
    given without its noun takes the noun said just before); a participle is a state."""
    reading = read("Six pots in two rows of three. The left column has green lids, the middle column "
                   "white and the right column black. The back row are watered.")
    rows = grid(reading, "pot")
    assert [o.attributes.get("lid") for o in rows[0]] == ["green", "white", "black"]
    assert [o.attributes.get("state") for o in rows[1]] == ["watered"] * 3
    assert all("contents" not in o.attributes for row in rows for o in row)
