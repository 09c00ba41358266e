"""The rules reader, construct by construct: counts, distributions, arrangements, relations,
contradictions and what it says it could not read."""

from __future__ import annotations

import pytest
from reading_help import read

from whichone.errors import ContradictionError, DescriptionError
from whichone.features.levels import cluster_levels
from whichone.features.values import FeatureContext
from whichone.language.reading import ReadScene
from whichone.language.reading.rules import RulesReader
from whichone.scene import SceneObject


def of(reading: ReadScene, category: str) -> list[SceneObject]:
    return sorted((o for o in reading.scene.objects if o.category == category), key=lambda o: (o.z, o.y, o.x))


def levels(values: list[float]) -> int:
    return len(set(cluster_levels(values, 0.02)))


# --- counts ----------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "category", "count"),
    [
        ("Fourteen plums lie in a row.", "plum", 14),
        ("14 plums lie in a row.", "plum", 14),
        ("Twenty-one beads lie in a row.", "bead", 21),
        ("A dozen eggs lie in a row.", "egg", 12),
        ("Half a dozen cups stand in a row.", "cup", 6),
        ("Two dozen corks lie in a row.", "cork", 24),
        ("A pair of socks lies on the table.", "sock", 2),
        ("A couple of apples lie on the table.", "apple", 2),
        ("A pair of scissors lies on the table.", "scissors", 1),
        ("One plum lies on the table.", "plum", 1),
        ("An apple lies on the table.", "apple", 1),
    ],
)
def test_counts_in_words_and_digits(text: str, category: str, count: int) -> None:
    reading = read(text)
    assert [o.category for o in reading.scene.objects] == [category] * count
    assert reading.unread == ()


def test_a_bare_plural_is_one_object_and_says_so() -> None:
    reading = read("A bowl with grapes in it stands on the table.")
    assert sorted(o.category for o in reading.scene.objects) == ["bowl", "grapes"]
    assert any("grapes" in a and "one object" in a for a in reading.assumptions)


# --- attributes and distributions -------------------------------------------------------------


def test_adjectives_become_attributes() -> None:
    reading = read("A small wooden striped box lies on the table. A large light blue cup stands next to it. "
                   "A large box stands behind it.")
    box, other = of(reading, "box")
    cup = of(reading, "cup")[0]
    assert dict(box.attributes) == {"size": 2, "material": "wooden", "pattern": "striped"}
    assert dict(other.attributes) == {"size": 4}
    assert dict(cup.attributes) == {"color": "light blue"}  # the only cup: its size sets it apart from nothing


def test_predicate_adjectives_apply_to_the_whole_group() -> None:
    reading = read("Three plums lie in a row. They are purple.")
    assert [o.attributes.get("color") for o in of(reading, "plum")] == ["purple"] * 3


def test_distribution_without_placement_is_assumed() -> None:
    reading = read("Four cups stand in a row. Two of them are blue and two are green.")
    colours = [o.attributes["color"] for o in sorted(reading.scene.objects, key=lambda o: o.x)]
    assert sorted(colours) == ["blue", "blue", "green", "green"]
    assert reading.assumed_features == {"attr:color"}


def test_the_others_take_what_is_left() -> None:
    reading = read("Five cups stand in a row. One of them is red and the others are blue.")
    assert sorted(str(o.attributes["color"]) for o in reading.scene.objects) == ["blue"] * 4 + ["red"]


def test_different_sizes_become_ranks_and_are_assumed() -> None:
    reading = read("Three pens of different sizes lie in a row.")
    assert sorted(float(o.attributes["size"]) for o in reading.scene.objects) == [1, 2, 3]
    assert reading.assumed_features == {"ordinal:size"}


def test_different_colours_not_named_are_unread() -> None:
    reading = read("Three pens of different colours lie in a row.")
    assert all("color" not in o.attributes for o in reading.scene.objects)
    assert any("color" in u for u in reading.unread)


def test_a_list_from_left_to_right_is_placed_not_assumed() -> None:
    reading = read("Three mugs stand in a row from left to right: a red mug, a small white mug and a blue mug.")
    mugs = sorted(reading.scene.objects, key=lambda o: o.x)
    assert [m.attributes["color"] for m in mugs] == ["red", "white", "blue"]
    assert mugs[1].attributes["size"] == 2
    assert reading.assumed_features == frozenset()


def test_a_list_of_ones_borrows_the_category() -> None:
    reading = read("A white bowl holds three apples: a red one, a green one and a yellow one.")
    apples = of(reading, "apple")
    assert sorted(str(a.attributes["color"]) for a in apples) == ["green", "red", "yellow"]
    bowl = of(reading, "bowl")[0]
    assert all(a.inside == bowl.id for a in apples)


# --- arrangements ----------------------------------------------------------------------------


def test_line_and_row() -> None:
    for text in ("Five cups stand in a line.", "Five cups stand in a row.", "Five cups stand side by side."):
        objects = read(text).scene.objects
        assert levels([o.x for o in objects]) == 5 and levels([o.y for o in objects]) == 1, text


def test_column_one_behind_the_other() -> None:
    objects = read("Three boxes stand one behind the other.").scene.objects
    assert levels([o.y for o in objects]) == 3 and levels([o.x for o in objects]) == 1


@pytest.mark.parametrize(
    ("text", "rows", "columns"),
    [
        ("Nine plums lie in a three by three grid.", 3, 3),
        ("Nine plums lie in a 3x3 square.", 3, 3),
        ("Twelve eggs lie in three rows of four.", 3, 4),
        ("An egg carton holds twelve white eggs in two rows of six.", 2, 6),
        ("A tray of 6 cakes, 3 by 2, stands on the table.", 2, 3),
    ],
)
def test_grids(text: str, rows: int, columns: int) -> None:
    reading = read(text)
    objects = [o for o in reading.scene.objects if o.category in ("plum", "egg", "cake")]
    assert len(objects) == rows * columns
    assert levels([o.y for o in objects]) == rows and levels([o.x for o in objects]) == columns


def test_grid_that_does_not_add_up_is_refused_when_strict() -> None:
    with pytest.raises(ContradictionError, match="holds 9"):
        RulesReader(strict=True).read("A three by three square of eight plums lies on the table.")


def test_grid_that_does_not_add_up_keeps_its_count_and_says_so() -> None:
    reading = read("A three by three square of eight plums lies on the table.")
    assert len(reading.scene.objects) == 8
    assert any("holds 9" in c for c in reading.conflicts)


@pytest.mark.parametrize(
    "text",
    [
        "Three plates are stacked on top of each other.",
        "A stack of three plates stands on the table.",
        "Three plates lie in a stack.",
    ],
)
def test_stack(text: str) -> None:
    plates = of(read(text), "plate")
    assert len(plates) == 3
    assert (
        plates[0].rests_on == ()
        and plates[1].rests_on == (plates[0].id,)
        and plates[2].rests_on == (plates[1].id,)
    )


def test_pile_is_a_stack_and_says_so() -> None:
    reading = read("Four plates lie in a pile.")
    context = FeatureContext(reading.scene)
    assert sorted(context.layer(o) for o in reading.scene.objects) == [0, 1, 2, 3]
    assert any("pile" in a for a in reading.assumptions)


def test_pyramid_by_layers() -> None:
    reading = read(
        "Thirty oranges are stacked in a pyramid: sixteen in a four by four square at the bottom, nine in a "
        "three by three square on them, then four in a two by two square, and one orange at the top."
    )
    context = FeatureContext(reading.scene)
    layers = [context.layer(o) for o in reading.scene.objects]
    assert [layers.count(k) for k in range(4)] == [16, 9, 4, 1]
    assert all(len(o.rests_on) == 4 for o in reading.scene.objects if context.layer(o) > 0)


def test_pyramid_by_its_base() -> None:
    reading = read("Fourteen oranges form a pyramid with a three by three base.")
    context = FeatureContext(reading.scene)
    layers = [context.layer(o) for o in reading.scene.objects]
    assert [layers.count(k) for k in range(3)] == [9, 4, 1]
    assert reading.assumptions == ()


def test_pyramid_by_count_alone_is_assumed() -> None:
    square = read("A pyramid of fourteen oranges stands on the table.")
    assert max(FeatureContext(square.scene).layer(o) for o in square.scene.objects) == 2
    flat = read("A pyramid of ten cans stands on the table.")
    context = FeatureContext(flat.scene)
    assert [[context.layer(o) for o in flat.scene.objects].count(k) for k in range(4)] == [4, 3, 2, 1]
    assert all(len(o.rests_on) == 2 for o in flat.scene.objects if context.layer(o) > 0)
    assert square.assumptions and flat.assumptions


def test_pyramid_of_no_pyramid_number_is_unread() -> None:
    reading = read("A pyramid of thirteen oranges stands on the table.")
    assert len(reading.scene.objects) == 13
    assert any("pyramid" in u for u in reading.unread)


def test_pyramid_layers_that_do_not_add_up_are_refused_when_strict() -> None:
    with pytest.raises(ContradictionError, match="layers hold 10"):
        RulesReader(strict=True).read(
            "Twelve plums form a pyramid: nine plums lie at the bottom and one plum sits at the top.")


def test_pyramid_layers_that_hold_fewer_keep_the_count_said_and_ask_nothing_of_their_places() -> None:
    reading = read("Twelve plums form a pyramid: nine plums lie at the bottom and one plum sits at the top.")
    assert len(reading.scene.objects) == 12
    assert any("layers hold 10" in c and "read the 12 said" in c for c in reading.conflicts)
    assert {"axis:x", "axis:y", "layer"} <= reading.assumed_features


def test_pyramid_layers_that_hold_more_are_all_read_and_their_places_assumed() -> None:
    reading = read("Fourteen plums form a pyramid: nine in a three by three square, five on them and one "
                   "on top.")
    assert len(reading.scene.objects) == 15
    assert [c.count("layers hold 15") for c in reading.conflicts] == [1]
    assert {"axis:x", "axis:y"} <= reading.assumed_features


def test_a_square_that_does_not_hold_its_count_keeps_the_count_and_names_the_text() -> None:
    reading = read("A two by two square of five eggs lies on the table.")
    assert len(reading.scene.objects) == 5
    assert reading.conflicts == ("'A two by two square of five eggs': a 2 by 2 square holds 4, not 5; "
                                 "read 5, the square's shape left out",)
    assert {"axis:x", "axis:y"} <= reading.assumed_features


def test_side_by_side_groups_keep_the_listed_order_as_an_assumption() -> None:
    reading = read("A cup and a plate stand side by side.")
    cup, plate = of(reading, "cup")[0], of(reading, "plate")[0]
    assert cup.x < plate.x and abs(cup.y - plate.y) < 0.02
    assert "axis:x" in reading.assumed_features


def test_stacks_described_one_by_one() -> None:
    reading = read(
        "Two stacks of books lie on the table. The left stack has a red book at the bottom and a blue book "
        "on top. The right stack has a green book at the bottom, a white book on it and a black book on top."
    )
    books = reading.scene.objects
    left = sorted((b for b in books if b.x < 0), key=lambda b: b.z)
    right = sorted((b for b in books if b.x > 0), key=lambda b: b.z)
    assert [b.attributes["color"] for b in left] == ["red", "blue"]
    assert [b.attributes["color"] for b in right] == ["green", "white", "black"]
    assert right[2].rests_on == (right[1].id,)


# --- relations -------------------------------------------------------------------------------


def test_on_top_of() -> None:
    reading = read("A cup stands on top of a box.")
    cup, box = of(reading, "cup")[0], of(reading, "box")[0]
    assert cup.rests_on == (box.id,) and cup.z > box.z


def test_on() -> None:
    reading = read("A napkin lies on a sandwich.")
    assert of(reading, "napkin")[0].rests_on == (of(reading, "sandwich")[0].id,)


def test_under() -> None:
    reading = read("A box lies under a cup.")
    assert of(reading, "cup")[0].rests_on == (of(reading, "box")[0].id,)


@pytest.mark.parametrize("text", ["A coin lies inside a box.", "An egg is in a bowl.", "A bowl holds an egg."])
def test_inside_and_in(text: str) -> None:
    reading = read(text)
    inner, outer = sorted(reading.scene.objects, key=lambda o: o.category in ("box", "bowl"))
    assert inner.inside == outer.id and inner.rests_on == ()


def test_next_to_assumes_a_side() -> None:
    reading = read("A fork lies next to a plate.")
    fork, plate = of(reading, "fork")[0], of(reading, "plate")[0]
    assert fork.x != plate.x and abs(fork.y - plate.y) < 0.02
    assert "axis:x" in reading.assumed_features


@pytest.mark.parametrize(
    ("text", "axis", "sign"),
    [
        ("A fork lies to the left of a plate.", 0, -1),
        ("A fork lies left of a plate.", 0, -1),
        ("A knife lies to the right of a plate.", 0, 1),
        ("A vase stands behind a plate.", 1, 1),
        ("A knife lies in front of a plate.", 1, -1),
    ],
)
def test_sides_said(text: str, axis: int, sign: int) -> None:
    reading = read(text)
    plate = of(reading, "plate")[0]
    other = next(o for o in reading.scene.objects if o.category != "plate")
    assert (other.position[axis] - plate.position[axis]) * sign > 0.02
    assert reading.assumed_features == frozenset()


def test_pronouns_and_fronted_relations() -> None:
    reading = read(
        "A toothbrush lies on top of an apple. Next to the apple are two chocolate bars, and beside "
        "them stands a cup with grapes in it."
    )
    cup = of(reading, "cup")[0]
    assert of(reading, "grapes")[0].inside == cup.id
    assert cup.x > max(o.x for o in of(reading, "chocolate bar"))


def test_a_lid_for_each_pot() -> None:
    reading = read(
        "Three pots with lids stand in a row: a red pot on the left, a black pot in the middle and a "
        "blue pot on the right. Each pot has a lid of its own colour."
    )
    pots = {p.id: p for p in of(reading, "pot")}
    lids = of(reading, "lid")
    assert len(lids) == 3
    assert all(pots[lid.rests_on[0]].attributes["color"] == lid.attributes["color"] for lid in lids)


# --- contradictions and what was not read --------------------------------------------------


@pytest.mark.parametrize(
    "text",
    [
        "Three cups: two blue and two green.",
        "Three cups stand in a row. Two of them are blue and two are green.",
        "Three books lie in a stack: a red book at the bottom, a green book on it, a white book on it and a "
        "blue book on top.",
        "Two cups stand in a row. One of them is red and the others are blue. The rest are green.",
    ],
)
def test_contradictions_are_refused_when_strict(text: str) -> None:
    with pytest.raises(ContradictionError) as caught:
        RulesReader(strict=True).read(text)
    assert caught.value.phrase and caught.value.problem


@pytest.mark.parametrize(
    ("text", "cups"),
    [
        ("Three cups stand in a row. Two of them are blue and two are green.", 4),
        ("Three books lie in a stack: a red book at the bottom, a green book on it, a white book on it and a "
         "blue book on top.", 4),
        ("Three cups: two blue and two green.", 4),
        ("Three cups stand in a row: two are blue and the other two are green.", 4),
    ],
)
def test_a_clash_keeps_every_object_listed_and_is_noted_once(text: str, cups: int) -> None:
    """Recall first: a misread number must not cost the target; the note says what was taken."""
    reading = read(text)
    assert len(reading.scene.objects) == cups
    assert len(reading.conflicts) == 1
    assert "not 3" in reading.conflicts[0] or "for 3" in reading.conflicts[0]
    assert f"read the {cups}" in reading.conflicts[0]


def test_contradiction_message_names_the_phrase_and_the_numbers() -> None:
    with pytest.raises(ContradictionError) as caught:
        RulesReader(strict=True).read("Three cups: two blue and two green.")
    assert "Three cups: two blue and two green" in str(caught.value)
    assert "4" in caught.value.problem and "3" in caught.value.problem


def test_values_listed_past_the_count_are_all_read() -> None:
    reading = read("Three cups: two blue and two green.")
    colours = sorted(str(o.attributes.get("color")) for o in reading.scene.objects)
    assert colours == ["blue", "blue", "green", "green"]


def test_unread_words_are_reported() -> None:
    reading = read("Four cups stand in a row, gleaming in the sun.")
    assert len(reading.scene.objects) == 4
    assert reading.unread == ("gleaming in the sun",)


def test_vague_counts_are_unread_not_guessed() -> None:
    reading = read("Several apples lie in a bowl.")
    assert [o.category for o in reading.scene.objects] == ["bowl"]
    assert any("Several apples" in u and "how many" in u for u in reading.unread)


def test_a_sentence_it_cannot_read_is_reported_whole() -> None:
    reading = read("Four cups stand in a row. Quickly now, alternating madly!")
    assert len(reading.scene.objects) == 4
    assert reading.unread and all("cup" not in u for u in reading.unread)


def test_with_something_nowhere_is_unread() -> None:
    reading = read("A cup with a handle stands on the table.")
    assert [o.category for o in reading.scene.objects] == ["cup"]
    assert any("handle" in u for u in reading.unread)


@pytest.mark.parametrize("text", ["   ", "Quickly now, alternating madly!"])
def test_a_description_with_no_object_is_refused(text: str) -> None:
    with pytest.raises(DescriptionError, match="descriptions must be in English"):
        read(text)


# --- lists that give the order ---------------------------------------------------------------


def test_apposition_with_ones_describes_the_group_it_follows() -> None:
    reading = read("Two cups stand on the table. Behind them stand two more cups, a red one and a blue one.")
    cups = of(reading, "cup")
    assert len(cups) == 4
    back = sorted((c for c in cups if c.y > min(o.y for o in cups)), key=lambda o: o.x)
    assert [c.attributes.get("color") for c in back] == ["red", "blue"]
    assert "attr:color" not in reading.assumed_features


def test_apposition_of_chocolate_bars() -> None:
    reading = read("There is an apple. Next to it are two chocolate bars, a purple one and a gold one.")
    bars = sorted(of(reading, "chocolate bar"), key=lambda o: o.x)
    assert [b.attributes.get("color") for b in bars] == ["purple", "gold"]
    assert "attr:color" not in reading.assumed_features


def test_a_list_of_sizes_is_read_in_order() -> None:
    reading = read("There are three mugs: a small one, a big one and a medium one.")
    mugs = sorted(reading.scene.objects, key=lambda o: o.x)
    assert len(mugs) == 3
    small, big, medium = (float(m.attributes["size"]) for m in mugs)
    assert small < medium < big
    assert "ordinal:size" not in reading.assumed_features


def test_a_listed_row_gives_the_order() -> None:
    reading = read("Three cups stand in a row: a red cup, a blue cup and a green cup.")
    cups = sorted(reading.scene.objects, key=lambda o: o.x)
    assert [c.attributes["color"] for c in cups] == ["red", "blue", "green"]
    assert reading.assumed_features == frozenset()
    assert reading.assumptions == ()


def test_alternating_sizes_starting_on_the_left() -> None:
    reading = read(
        "Eight glasses stand in a line, alternating short and tall, starting with a short one on the left."
    )
    glasses = sorted(reading.scene.objects, key=lambda o: o.x)
    sizes = [float(g.attributes["size"]) for g in glasses]
    assert len(sizes) == 8
    short, tall = sizes[0], sizes[1]
    assert short < tall
    assert sizes == [short, tall] * 4
    assert reading.unread == ()
    assert reading.assumed_features == frozenset()


def test_alternating_from_the_right_and_unsaid_start() -> None:
    said = read("Four cups stand in a row, alternating red and blue, starting with a blue one on the right.")
    cups = sorted(said.scene.objects, key=lambda o: o.x)
    assert [c.attributes["color"] for c in cups] == ["red", "blue", "red", "blue"]
    assert said.assumed_features == frozenset()
    unsaid = read("Four cups stand in a row, alternating red and blue.")
    assert sorted(str(c.attributes["color"]) for c in unsaid.scene.objects) == ["blue", "blue", "red", "red"]
    assert "attr:color" in unsaid.assumed_features


def test_the_blue_one_of_a_group_takes_what_is_said_of_it() -> None:
    reading = read("Two lunchboxes lie on the table. The blue one is open. The red one is closed.")
    said = sorted((str(o.attributes.get("color")), str(o.attributes.get("state")))
                  for o in reading.scene.objects)
    assert said == [("blue", "open"), ("red", "closed")]


def test_a_count_larger_than_the_group_is_not_a_part_of_it() -> None:
    reading = read("Three teacups stand in a row, all white. There were six, but the dog got one.")
    assert [o.category for o in reading.scene.objects].count("teacup") == 3


def test_with_things_inside() -> None:
    reading = read("A box with four bolts inside stands on the table.")
    box = of(reading, "box")[0]
    assert [b.inside for b in of(reading, "bolt")] == [box.id] * 4


def test_what_an_uncounted_plural_says_holds_for_the_same_things_counted_later() -> None:
    reading = read("Plastic cups are all over the table. There are two stacks. The left stack is three cups, "
                   "the right stack two cups.")
    cups = [o for o in reading.scene.objects if o.category == "cup"]
    assert len(cups) == 5
    assert all(o.attributes.get("material") == "plastic" for o in cups)


def test_a_listed_thing_said_to_lie_on_another_listed_thing_rests_on_it() -> None:
    """'Dessert: 16 cupcakes sit on a tray': the tray is a blocker's base, never a lone delivery."""
    reading = read("Dessert: 16 cupcakes sit on a tray.")
    tray = [o for o in reading.scene.objects if o.category == "tray"]
    cupcakes = [o for o in reading.scene.objects if o.category == "cupcake"]
    assert len(tray) == 1 and len(cupcakes) == 16
    assert all(c.rests_on == (tray[0].id,) for c in cupcakes)


def test_what_is_in_one_listed_thing_is_in_that_one() -> None:
    reading = read("Tools: a hammer, a saw and a box with nails in it.")
    box = next(o for o in reading.scene.objects if o.category == "box")
    nails = [o for o in reading.scene.objects if o.category.startswith("nail")]
    assert nails and all(n.inside == box.id for n in nails)
