"""Which phrases are objects and how many: rules found on English written by others, each shown
on a sentence of its own."""

from __future__ import annotations

from collections import Counter

import pytest
from reading_help import categories, read

from whichone.language.reading.spelling import is_closed_compound, suggestion


def test_a_compound_keeps_the_spacing_it_was_written_with() -> None:
    reading = read("Two wine glasses and a pine cone stand on the shelf.")
    assert categories(reading) == Counter({"wine glass": 2, "pine cone": 1})


def test_the_head_of_a_closed_compound_refers_back_to_it() -> None:
    reading = read("A saucer holds two teacups. The cups are white.")
    assert categories(reading) == Counter({"saucer": 1, "teacup": 2})


def test_what_each_one_has_is_one_per_object() -> None:
    reading = read("There are three jars on the shelf, and each jar has a spoon in it.")
    jars = {o.id for o in reading.scene.objects if o.category == "jar"}
    spoons = [o for o in reading.scene.objects if o.category == "spoon"]
    assert len(jars) == 3 and len(spoons) == 3
    assert {s.inside for s in spoons} == jars


def test_a_clause_no_rule_reads_still_gives_its_indefinite_objects() -> None:
    reading = read("Way over by the window sits a green kettle.")
    assert categories(reading) == Counter({"kettle": 1})
    assert reading.unread


@pytest.mark.parametrize(("typo", "meant"), [("chisles", "chisels"), ("speekers", "speakers"),
                                             ("carots", "carrots")])  # fmt: skip
def test_a_typo_is_read_as_the_thing_of_the_commonest_slip(typo: str, meant: str) -> None:
    assert suggestion(typo) == meant


def test_two_nouns_written_as_one_are_no_typo() -> None:
    assert is_closed_compound("teabag") and is_closed_compound("placemats")
    assert not is_closed_compound("chisles")
    reading = read("A teabag lies beside four placemats.")
    assert categories(reading) == Counter({"teabag": 1, "placemat": 4})
    assert not reading.corrections


def test_a_contraction_without_its_apostrophe_is_read() -> None:
    reading = read("theres a ruler and two pencils on my desk")
    assert categories(reading) == Counter({"ruler": 1, "pencil": 2})


def test_a_colon_after_what_a_container_holds_lists_those_things() -> None:
    reading = read("There's a mug with three brushes in it: a red one, a green one and a blue one.")
    brushes = [o for o in reading.scene.objects if o.category == "brush"]
    assert categories(reading) == Counter({"mug": 1, "brush": 3})
    assert sorted(str(b.attributes["color"]) for b in brushes) == ["blue", "green", "red"]


def test_what_each_one_of_a_set_is_made_of() -> None:
    reading = read("Three place settings in a row. Each one: plate, fork on the left, spoon behind plate.")
    assert categories(reading) == Counter({"plate": 3, "fork": 3, "spoon": 3})


def test_a_bare_noun_after_a_relation_refers_back_in_terse_notes() -> None:
    reading = read("Lamp at the back. Cup in front of lamp.")
    assert categories(reading) == Counter({"lamp": 1, "cup": 1})


def test_arrangement_nouns_are_never_things() -> None:
    reading = read("Two towers stand side by side. The left tower is three blocks. A ball lies by the towers.")
    assert categories(reading)["tower"] == 0 and categories(reading)["towers"] == 0
    assert categories(reading)["ball"] == 1


def test_attribute_nouns_are_never_things() -> None:
    reading = read("Three bowls in a line. Colours, left to right: blue, blue, green.")
    assert categories(reading) == Counter({"bowl": 3})


def test_an_uncounted_plural_on_its_own_is_not_one_object() -> None:
    reading = read("Biscuits and a cup on the counter.")
    assert categories(reading) == Counter({"cup": 1})
    assert any("Biscuits" in u for u in reading.unread)


def test_a_plural_that_is_one_thing_stays_one() -> None:
    reading = read("Safety goggles lie beside a pair of headphones.")
    assert categories(reading) == Counter({"safety goggles": 1, "headphones": 1})
    assert not any("how many" in a for a in reading.assumptions)


def test_what_a_row_holds_after_a_colon_is_its_contents() -> None:
    reading = read("Four jars stand in two rows of two. Front row: rice. Back row: lentils.")
    assert categories(reading) == Counter({"jar": 4})
    assert sorted(str(o.attributes.get("contents")) for o in reading.scene.objects) == [
        "lentils", "lentils", "rice", "rice"]  # fmt: skip


def test_a_grid_written_with_x_keeps_the_spans_of_what_follows() -> None:
    reading = read("Six cakes in a 3 x 2 grid, glistening in the sun.")
    assert len(reading.scene.objects) == 6
    assert reading.unread == ("glistening in the sun",)


def test_whose_it_is_is_not_what_it_is() -> None:
    reading = read("Maria's phone lies beside grandpas mug.")
    assert categories(reading) == Counter({"phone": 1, "mug": 1})


def test_its_lid_is_part_of_the_thing_said_before() -> None:
    reading = read("A tin of paint with its lid open stands beside a pot with a lid on it.")
    assert categories(reading) == Counter({"tin": 1, "pot": 1, "lid": 1})


def test_a_definite_plural_that_is_one_thing_is_one() -> None:
    reading = read("My glasses are beside the lamp.")
    assert categories(reading) == Counter({"glasses": 1, "lamp": 1})


def test_two_modifiers_share_a_plural_head() -> None:
    reading = read("Oil and vinegar bottles stand at the back, vinegar on the right.")
    bottles = [o for o in reading.scene.objects if o.category == "bottle"]
    assert sorted(str(b.attributes["kind"]) for b in bottles) == ["oil", "vinegar"]
    assert len(reading.scene.objects) == 2


@pytest.mark.parametrize("noun", ["drill bit", "fabric square", "tape measure"])
def test_a_compound_that_is_a_thing_is_read_whatever_its_head_alone_is(noun: str) -> None:
    from whichone.language.reading.senses import kind_of

    assert kind_of(noun) == "thing"


def test_towers_are_what_each_one_is_said_to_be() -> None:
    reading = read("Two towers stand side by side. The left tower is three blocks. The right one is two cans.")
    blocks = [o for o in reading.scene.objects if o.category == "block"]
    cans = [o for o in reading.scene.objects if o.category == "can"]
    assert len(blocks) == 3 and len(cans) == 2
    assert sum(1 for b in blocks if b.rests_on) == 2  # a stack: each on the one below
    assert max(b.x for b in blocks) < min(c.x for c in cans)


def test_a_stack_of_things_said_later_gets_its_count_once() -> None:
    reading = read("Two stacks of bowls on the shelf. The left stack has three bowls: red, red, blue. "
                   "The right stack has two, all white.")  # fmt: skip
    assert categories(reading) == Counter({"bowl": 5})


def test_a_pile_of_n_described_things_is_those_things() -> None:
    reading = read("Behind the jug is a pile of three folded napkins.")
    assert categories(reading) == Counter({"jug": 1, "napkin": 3})


def test_a_single_thing_is_one() -> None:
    assert categories(read("A single spoon lies beside the jug.")) == Counter({"spoon": 1, "jug": 1})


def test_fewer_of_a_kind_just_counted_are_some_of_them() -> None:
    reading = read("There are five pebbles. Four pebbles are grey and one pebble is white.")
    assert categories(reading) == Counter({"pebble": 5})
    colours = Counter(str(o.attributes.get("color")) for o in reading.scene.objects)
    assert colours == Counter({"grey": 4, "white": 1})


def test_another_one_said_with_an_article_is_more_of_them() -> None:
    reading = read("Two jars of jam at the front, and a jar of honey next to them.")
    assert categories(reading) == Counter({"jar": 3})


def test_the_other_one_is_the_rest() -> None:
    reading = read("Two mugs on a tray. One mug is chipped. The other one is fine.")
    assert categories(reading) == Counter({"mug": 2, "tray": 1})


def test_its_lid_on_is_a_lid_resting_on_it() -> None:
    reading = read("A kettle with its lid on stands beside a jar with its lid open.")
    lids = [o for o in reading.scene.objects if o.category == "lid"]
    kettle = next(o for o in reading.scene.objects if o.category == "kettle")
    assert len(lids) == 1 and lids[0].rests_on == (kettle.id,)


def test_a_pile_said_to_be_a_kind_of_its_things_keeps_the_kind() -> None:
    reading = read("Two piles of towels. The left pile is two beach towels. "
                   "The right one is three hand towels.")  # fmt: skip
    kinds = Counter(str(o.attributes.get("kind")) for o in reading.scene.objects if o.category == "towel")
    assert kinds == Counter({"beach": 2, "hand": 3})


def test_on_top_of_the_right_hand_pile() -> None:
    reading = read("Two piles of plates. The left pile is two plates. The right pile is three plates. "
                   "A cup is sitting on top of the right-hand pile.")  # fmt: skip
    plates = sorted((o for o in reading.scene.objects if o.category == "plate"), key=lambda o: (o.x, o.z))
    cup = next(o for o in reading.scene.objects if o.category == "cup")
    assert cup.rests_on == (plates[-1].id,)
    assert len(reading.scene.objects) == 6


def test_a_dash_between_words_is_a_break() -> None:
    reading = read("Shelf - candle, vase, two bowls.")
    assert categories(reading) == Counter({"candle": 1, "vase": 1, "bowl": 2})


def test_each_one_with_something_on_it_is_one_on_each() -> None:
    reading = read("Three saucers in a row, each one with a cup on it.")
    saucers = {o.id for o in reading.scene.objects if o.category == "saucer"}
    cups = [o for o in reading.scene.objects if o.category == "cup"]
    assert len(cups) == 3 and {c.rests_on[0] for c in cups} == saucers


def test_one_either_side_is_two() -> None:
    reading = read("A clock stands in the middle, with a candle either side of it.")
    assert categories(reading) == Counter({"clock": 1, "candle": 2})


@pytest.mark.parametrize("text", ["We had breakfast in the kitchen; a mug stands on the counter.",
                                  "The sun is shining on a mug by the window.",
                                  "I'm in bed, and a mug is on the bedside table."])  # fmt: skip
def test_rooms_buildings_furniture_and_the_sun_are_no_things_on_the_table(text: str) -> None:
    assert categories(read(text)) == Counter({"mug": 1})


def test_a_toy_of_a_place_is_a_thing() -> None:
    reading = read("A toy garage and a globe stand on the shelf.")
    assert categories(reading) == Counter({"toy garage": 1, "globe": 1})


def test_a_predicate_noun_says_what_the_thing_is() -> None:
    reading = read("A lamp stands on the desk. The lamp is a mushroom.")
    assert categories(reading) == Counter({"lamp": 1})


def test_sheets_of_it_are_the_stuff_said_before() -> None:
    reading = read("There is a pile of paper, three sheets of it.")
    assert categories(reading) == Counter({"paper": 3})


def test_a_thing_with_a_thing_whose_place_is_unclear_is_still_read() -> None:
    reading = read("A stack of books with a pencil lying along the spines.")
    assert categories(reading)["pencil"] == 1


def test_a_container_with_something_uncounted_holds_it() -> None:
    reading = read("A mug with coffee and a tin with nails stand by a glass with marbles in it.")
    by = {o.category: o for o in reading.scene.objects}
    assert by["mug"].attributes["contents"] == "coffee" and by["tin"].attributes["contents"] == "nails"
    assert by["marbles"].inside == by["glass"].id


def test_columns_of_n_count_things_not_counted_before() -> None:
    reading = read("Flower pots on the bench, set out in three columns of two.")
    assert categories(reading) == Counter({"flower pot": 6})


def test_things_first_named_without_a_count_get_it_when_counted() -> None:
    reading = read("I have biscuits and a cup. The biscuits are on a plate. There are four biscuits.")
    assert categories(reading) == Counter({"biscuit": 4, "cup": 1, "plate": 1})


def test_stuff_not_counted_is_it() -> None:
    reading = read("A stapler stands on the left. In the middle is a heap of paper, four sheets of it.")
    assert categories(reading) == Counter({"stapler": 1, "paper": 4})


def test_a_participle_with_its_particle_is_how_things_are() -> None:
    reading = read("A tray holds four rolled-up napkins.")
    assert categories(reading) == Counter({"tray": 1, "napkin": 4})


def test_what_each_person_has_is_one_per_person() -> None:
    reading = read("The table is laid for three guests. Each guest has a plate, and a cup on the right of it.")
    assert categories(reading) == Counter({"plate": 3, "cup": 3})


def test_a_list_of_counted_groups_is_not_some_of_the_first() -> None:
    reading = read("Twelve marbles, five marbles and a cup.")
    assert categories(reading) == Counter({"marble": 17, "cup": 1})


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("A plate and two cups. The milk is in the fridge.", {"plate": 1, "cup": 2}),
        ("A plate and two cups. I put the butter back in the cupboard.", {"plate": 1, "cup": 2}),
        ("A tray with a cup on it. The newspaper is on the bed, not the tray.", {"tray": 1, "cup": 1}),
        ("A pot and a lid. The firewood is still in the shed.", {"pot": 1, "lid": 1}),
    ],
)  # fmt: skip
def test_a_thing_said_to_be_in_another_place_is_no_object(text: str, expected: dict[str, int]) -> None:
    reading = read(text)
    assert categories(reading) == Counter(expected)
    assert any("somewhere else" in phrase for phrase in reading.unread)


def test_a_thing_made_or_seen_elsewhere_stays_an_object() -> None:
    reading = read("A cup of tea I made in the kitchen and a plate.")
    assert categories(reading) == Counter({"cup": 1, "plate": 1})


def test_a_pronoun_said_to_be_elsewhere_is_no_thing_said_before() -> None:
    reading = read("My phone is propped up against the jug. I was going to use the whisk but it's still in "
                   "the dishwasher.")
    assert categories(reading) == Counter({"phone": 1, "jug": 1})


def test_a_sink_or_a_cupboard_is_a_place() -> None:
    reading = read("By the sink there's a stack of four plates, and a cup next to the cupboard.")
    assert categories(reading) == Counter({"plate": 4, "cup": 1})


def test_what_a_fronted_relation_before_a_colon_lists_is_there() -> None:
    reading = read("A cutting board at the front. On board: a knife and 2 onions.")
    assert categories(reading) == Counter({"cutting board": 1, "knife": 1, "onion": 2})
    board = next(o for o in reading.scene.objects if o.category == "cutting board")
    assert all(board.id in o.rests_on for o in reading.scene.objects if o.category in ("knife", "onion"))


def test_a_teddy_is_a_teddy_bear() -> None:
    reading = read("A teddy and a ball. The teddy is brown.")
    assert categories(reading) == Counter({"teddy bear": 1, "ball": 1})
    bear = next(o for o in reading.scene.objects if o.category == "teddy bear")
    assert bear.attributes.get("color") == "brown"


def test_a_picture_of_something_is_a_thing_and_the_list_goes_on() -> None:
    assert categories(read("A picture of a cup, a plate.")) == Counter({"picture": 1, "plate": 1})


def test_a_phrase_that_names_no_thing_leaves_the_rest_of_its_list_read_once() -> None:
    reading = read("A photo of a dog, a plate and a cup.")
    assert categories(reading) == Counter({"photo": 1, "plate": 1, "cup": 1})


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Three shipping labels in a row and a sticker.", {"shipping label": 3, "sticker": 1}),
        ("A jar with a label and a cup.", {"jar": 1, "cup": 1}),
        ("The jar has a label.", {"jar": 1}),
        ("A mug with a picture on it, a plate.", {"mug": 1, "plate": 1}),
    ],
)  # fmt: skip
def test_a_part_that_comes_off_is_a_thing_only_on_its_own(text: str, expected: dict[str, int]) -> None:
    assert categories(read(text)) == Counter(expected)


@pytest.mark.parametrize(
    ("text", "expected", "kinds"),
    [
        ("Workbench. Hammer, two screwdrivers (one flathead, one Phillips), tape measure.",
         {"hammer": 1, "screwdriver": 2, "tape measure": 1}, {"flathead", "phillips"}),
        ("2 magnifying glasses (1 big, 1 small), 4 AA batteries.",
         {"magnifying glass": 2, "battery": 4}, set()),
    ],
)  # fmt: skip
def test_the_ones_that_make_up_a_counted_group_are_its_objects(
    text: str, expected: dict[str, int], kinds: set[str]
) -> None:
    reading = read(text)
    assert categories(reading) == Counter(expected)
    assert {o.attributes.get("kind") for o in reading.scene.objects if o.category == "screwdriver"} >= kinds


def test_ones_that_name_things_of_their_own_are_no_kinds() -> None:
    assert categories(read("Two pieces of fruit: one apple, one pear.")) == Counter({"apple": 1, "pear": 1})


def test_rows_of_things_counted_row_by_row_are_those_things() -> None:
    reading = read("On the bench there are two rows of pots. The front row has five terracotta pots: the "
                   "first three have basil in them and the rest have mint. The back row is four pots.")
    assert categories(reading) == Counter({"pot": 9})
    assert sum(o.attributes.get("material") == "terracotta" for o in reading.scene.objects) == 5


def test_stuff_listed_along_a_row_of_containers_is_what_they_hold() -> None:
    reading = read("There's a row of four spice jars. From left to right: paprika, cumin, cinnamon, oregano. "
                   "In front of them are two spoons.")
    assert categories(reading) == Counter({"jar": 4, "spoon": 2})
    jars = sorted((o for o in reading.scene.objects if o.category == "jar"), key=lambda o: o.position[0])
    assert [o.attributes.get("contents") for o in jars] == ["paprika", "cumin", "cinnamon", "oregano"]


def test_furniture_things_stand_on_is_a_place_not_a_thing() -> None:
    reading = read("Two cups on the trolley, a jug by the windowsill and a lamp on the nightstand.")
    assert categories(reading) == Counter({"cup": 2, "jug": 1, "lamp": 1})
