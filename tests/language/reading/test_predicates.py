"""Predicate rules (`predicates`, `phrasal`, `ordinals`): adjectives after the thing they
describe, states said in several words, and values given by place in the order."""

from __future__ import annotations

import pytest
from reading_help import read

from whichone.language.reading import ReadScene
from whichone.language.wordnet import wordnet_installed
from whichone.scene import SceneObject

needs_wordnet = pytest.mark.skipif(not wordnet_installed(), reason="WordNet (wordnet-base) is not installed")


def along(reading: ReadScene, category: str) -> list[SceneObject]:
    return sorted((o for o in reading.scene.objects if o.category == category), key=lambda o: o.position[0])


def states(reading: ReadScene, category: str, key: str = "state") -> list[object]:
    return [o.attributes.get(key) for o in along(reading, category)]


def test_a_clause_of_only_adjectives_describes_the_thing_before_it() -> None:
    reading = read("A teapot at the back, empty. Two saucers in front of it, both dirty.")
    assert states(reading, "teapot") == ["empty"]
    assert states(reading, "saucer") == ["dirty", "dirty"]
    assert not reading.unread


def test_all_of_them_with_an_adjective_describes_the_group() -> None:
    reading = read("Four pegs on the line, all of them yellow.")
    assert states(reading, "peg", "color") == ["yellow"] * 4


def test_a_trailing_adjective_after_a_list_is_said_of_its_last_item() -> None:
    reading = read("On the shelf: a vase, a jar (not lit), a clock.")
    assert states(reading, "vase") == [None]
    assert states(reading, "clock") == [None]


@pytest.mark.parametrize(
    ("text", "category", "state"),
    [
        ("A carafe stands on the left, half full.", "carafe", "half full"),
        ("A bottle of ink, nearly empty.", "bottle", "nearly empty"),
        ("Four tiles lie face down in a row.", "tile", "face down"),
        ("A torch lies on the right and it is switched on.", "torch", "on"),
        ("A lantern (not lit) stands at the back.", "lantern", "unlit"),
    ],
)
def test_states_said_in_several_words_are_one_state(text: str, category: str, state: str) -> None:
    reading = read(text)
    assert set(states(reading, category)) == {state}


@pytest.mark.parametrize(
    ("text", "category", "state"),
    [
        ("Three onions are not used.", "onion", "not used"),
        ("A pen that is not working lies on the left.", "pen", "not working"),
        ("A lantern (not yet lit) stands at the back.", "lantern", "unlit"),
        ("A candle that is not lit and a lamp.", "candle", "not lit"),
        ("A lamp on the left. The lamp is not switched on.", "lamp", "not on"),
    ],
)
def test_a_negated_state_is_never_the_state_itself(text: str, category: str, state: str) -> None:
    reading = read(text)
    assert set(states(reading, category)) == {state}
    assert "not" not in reading.unread


def test_a_negated_predicate_gives_the_negated_state_to_its_subject_only() -> None:
    reading = read(
        "Two candles: one is lit, one is not lit. Four pencils. Three are sharp and one is not sharp."
    )
    assert sorted(map(str, states(reading, "candle"))) == ["lit", "not lit"]
    assert sorted(map(str, states(reading, "pencil"))) == ["not sharp", "sharp", "sharp", "sharp"]
    assert "not" not in reading.unread


def test_a_negated_colour_says_nothing_of_the_colour() -> None:
    reading = read("A mug that is not red, and a plate.")
    assert states(reading, "mug", "color") == [None]


def test_a_lid_on_a_pot_stays_an_object() -> None:
    reading = read("A pot with a lid on it.")
    assert sorted(o.category for o in reading.scene.objects) == ["lid", "pot"]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("Six jars in a row; the first three are red, the rest green.",
         ["red", "red", "red", "green", "green", "green"]),
        ("Four jars in a row; the last two are red, the others are green.", ["green", "green", "red", "red"]),
        ("Four jars in a row. All of them are green except the third, which is red.",
         ["green", "green", "red", "green"]),
        ("Four jars in a row, all green except the first one from the right, which is red.",
         ["green", "green", "green", "red"]),
        ("Three jars in a line. #1 and #3 red, #2 green.", ["red", "green", "red"]),
    ],
)  # fmt: skip
def test_values_by_place_in_the_order(text: str, expected: list[str]) -> None:
    reading = read(text)
    assert states(reading, "jar", "color") == expected
    assert not reading.unread


def test_an_ordinal_noun_predicate_names_one_object() -> None:
    reading = read("Five chisels lie in a line. The fourth chisel in the line is blunt.")
    assert states(reading, "chisel") == [None, None, None, "blunt", None]


def test_an_ordinal_before_an_adjective_and_a_noun_is_not_a_predicate() -> None:
    reading = read("Three cups in a row. The second red cup is chipped.")
    assert "color" not in {k for o in reading.scene.objects for k in o.attributes}


def test_the_x_with_an_attribute_is_one_of_a_plural_group() -> None:
    reading = read("Two boxes on the desk. The red box on the left has two pens in it. The blue box is empty.")
    boxes = along(reading, "box")
    assert [(b.attributes.get("color"), b.attributes.get("state")) for b in boxes] == [
        ("red", None), ("blue", "empty")]
    assert {o.inside for o in reading.scene.objects if o.category == "pen"} == {boxes[0].id}


@pytest.mark.parametrize(
    ("text", "brand"),
    [
        ("A Tip-Ex pen lies on the desk.", "tip-ex"),
        ("A jar of Hellmann's mayonnaise stands on the shelf.", "hellmann's"),
        ("A bottle of Marks & Spencer water.", "marks & spencer"),
    ],
)
def test_a_brand_is_spelt_as_written(text: str, brand: str) -> None:
    reading = read(text)
    assert {o.attributes.get("brand") for o in reading.scene.objects} == {brand}


def test_a_season_before_a_noun_is_not_a_brand() -> None:
    reading = read("Three Christmas candles lie in a row.")
    assert all("brand" not in o.attributes for o in reading.scene.objects)
    assert [o.category for o in reading.scene.objects] == ["candle"] * 3


@pytest.mark.parametrize(
    ("text", "category", "material"),
    [
        ("Three bowls from glass stand in a row.", "bowl", "glass"),
        ("A beam of wood lies on the bench.", "beam", "wood"),
        ("A jug made of steel stands on the left.", "jug", "steel"),
    ],
)
def test_a_material_after_its_noun_is_the_nouns_material(text: str, category: str, material: str) -> None:
    reading = read(text)
    assert {o.category for o in reading.scene.objects} == {category}
    assert {o.attributes.get("material") for o in reading.scene.objects} == {material}


@needs_wordnet
def test_a_compound_that_is_made_of_its_material_is_the_thing_with_that_material() -> None:
    reading = read("A wicker basket, a paper bag and a box of paper clips.")
    kinds = {(o.category, o.attributes.get("material")) for o in reading.scene.objects}
    assert ("basket", "wicker") in kinds and ("bag", "paper") in kinds
    assert any(o.attributes.get("contents") == "paper clips" for o in reading.scene.objects)


def test_a_container_with_something_uncounted_holds_it() -> None:
    reading = read("A mug with cocoa stands on the left. A tin with nails, and a bowl with two pears in it.")
    kinds = {o.category: o.attributes.get("contents") for o in reading.scene.objects}
    assert kinds["mug"] == "cocoa" and kinds["tin"] == "nails"
    assert sorted(o.category for o in reading.scene.objects) == ["bowl", "mug", "pear", "pear", "tin"]


def test_described_or_placed_things_with_a_container_are_objects() -> None:
    reading = read("A jar with red beads in it.")
    jar = next(o for o in reading.scene.objects if o.category == "jar")
    assert "contents" not in jar.attributes
    assert [o.attributes.get("color") for o in reading.scene.objects if o.inside == jar.id] == ["red"]


def test_a_participle_is_part_of_what_a_container_holds() -> None:
    reading = read("Two jars of pickled onions stand side by side.")
    assert {o.attributes.get("contents") for o in reading.scene.objects} == {"pickled onions"}


def test_lying_flat_is_how_a_thing_lies_not_its_shape() -> None:
    reading = read("A ruler is lying flat on the bench. A notebook with the lid shut.")
    assert all(o.attributes.get("shape") is None for o in reading.scene.objects)


def test_a_makers_possessive_splits_brand_and_product() -> None:
    reading = read("A box of Jacob's Cream Crackers stands on the shelf.")
    box = reading.scene.objects[0]
    assert (box.attributes.get("brand"), box.attributes.get("contents")) == ("jacob's", "cream crackers")


def test_a_lid_on_with_no_target_is_on_its_owner_and_in_it_means_under_the_lid() -> None:
    reading = read("A crate with its lid on, and three jars inside it.")
    by_category = {o.category: o for o in reading.scene.objects}
    crate, lid = by_category["crate"], by_category["lid"]
    assert lid.rests_on == (crate.id,)
    assert {o.inside for o in reading.scene.objects if o.category == "jar"} == {crate.id}


def test_adjectives_after_what_a_thing_holds_describe_what_it_holds() -> None:
    reading = read("A board with five scones on it, still warm. A crate with two jugs in it, both sealed.")
    assert states(reading, "scone") == ["warm"] * 5
    assert states(reading, "jug") == ["sealed", "sealed"]
    assert states(reading, "board") == [None]
    assert states(reading, "crate") == [None]


@pytest.mark.parametrize(
    ("text", "category", "state"),
    [
        ("The kettle is unplugged.", "kettle", "unplugged"),
        ("A lamp, plugged in.", "lamp", "plugged in"),
        ("A jar of olives, already opened.", "jar", "open"),
        ("A parcel, taped shut.", "parcel", "taped shut"),
        ("A pot of tea that has gone cold.", "pot", "cold"),
    ],
)  # fmt: skip
def test_common_states_after_the_noun(text: str, category: str, state: str) -> None:
    assert states(read(text), category) == [state]


def test_a_verb_in_the_past_is_an_action_not_a_state() -> None:
    reading = read("A carton that my brother opened yesterday, half empty.")
    assert states(reading, "carton") == ["half empty"]


def supports(reading: ReadScene) -> dict[str, tuple[tuple[str, ...], str | None]]:
    return {o.id: (o.rests_on, o.inside) for o in reading.scene.objects}


def test_a_list_after_with_shares_the_relation_that_ends_it() -> None:
    reading = read("A crate with a kettle and two teapots in it. A board with a loaf and a knife on it.")
    held = supports(reading)
    assert [held[f"{x}"][1] for x in ("kettle-1", "teapot-1", "teapot-2")] == ["crate-1"] * 3
    assert [held[f"{x}"][0] for x in ("loaf-1", "knife-1")] == [("board-1",)] * 2


def test_a_list_after_with_ends_with_a_bare_inside() -> None:
    reading = read("A basket with three pears and a melon inside.")
    assert {o.inside for o in reading.scene.objects if o.category in ("pear", "melon")} == {"basket-1"}
    assert not reading.unread


def test_a_fronted_relation_to_it_takes_the_whole_list() -> None:
    reading = read("A hamper, and inside it two jars of jam and a tin of biscuits.")
    assert {o.inside for o in reading.scene.objects if o.category in ("jar", "tin")} == {"hamper-1"}


@pytest.mark.parametrize(
    ("text", "category", "material"),
    [
        ("Two enamel plates.", "plate", "enamel"),
        ("A brass lamp.", "lamp", "brass"),
        ("An oak tray.", "tray", "oak"),
        ("A linen napkin.", "napkin", "linen"),
    ],
)  # fmt: skip
def test_common_materials(text: str, category: str, material: str) -> None:
    assert set(states(read(text), category, "material")) == {material}


def test_hanging_on_is_resting_on() -> None:
    reading = read("A towel hanging on a rail.")
    assert supports(reading)["towel-1"][0] == ("rail-1",)
    assert not reading.unread  # 'hanging' is read, not left over


def test_an_adjective_set_off_by_a_comma_after_a_list_is_said_of_its_last_item() -> None:
    reading = read("laptop, stapler, a mug, empty, phone charger, ruler")
    assert states(reading, "mug") == ["empty"]
    assert states(reading, "laptop") == [None] and states(reading, "stapler") == [None]
    reading = read("A cup and a bowl, both empty.")
    assert states(reading, "cup") == ["empty"] and states(reading, "bowl") == ["empty"]


@pytest.mark.parametrize(
    ("text", "category", "colour"),
    [
        ("A mouse, black colour.", "mouse", "black"),
        ("The machine is on the left, it is white colour.", "machine", "white"),
        ("Three cream-coloured saucers.", "saucer", "cream"),
        ("A cup, green in colour.", "cup", "green"),
    ],
)
def test_a_colour_said_with_the_word_colour_is_the_colour(text: str, category: str, colour: str) -> None:
    reading = read(text)
    assert set(states(reading, category, "color")) == {colour}
    assert not any("colour" in u for u in reading.unread)


def test_the_size_of_an_arrangement_is_not_the_size_of_its_members() -> None:
    reading = read("A little pyramid of six blocks, and a tall stack of three plates.")
    assert states(reading, "block", "size") == [None] * 6
    assert states(reading, "plate", "size") == [None] * 3


def test_the_x_at_a_place_is_one_member_of_the_group() -> None:
    reading = read(
        "Three candles in a row. The candle on the left is not lit. Two mugs. The mug on the right is chipped."
    )
    assert states(reading, "candle") == ["not lit", None, None]
    assert states(reading, "mug") == [None, "chipped"]


def test_ones_after_a_counted_group_in_a_list_are_that_group() -> None:
    reading = read(
        "Two paintbrushes, a thin one and a fat one, and a jar. Two Sharpies, a black one and a red one."
    )
    kinds = sorted(o.category for o in reading.scene.objects)
    assert kinds == ["jar", "marker", "marker", "paintbrush", "paintbrush"]
    assert sorted(str(c) for c in states(reading, "marker", "color")) == ["black", "red"]
    assert states(reading, "jar", "size") == [None]


@pytest.mark.parametrize("state", ["chipped", "frayed", "charging", "dripping", "upright", "unopened"])
def test_common_states_of_household_things_are_read(state: str) -> None:
    reading = read(f"There are three mugs on the table. Two of them are {state}.")
    assert sorted(map(str, states(reading, "mug"))) == ["None", state, state]


def test_the_others_are_not_gives_the_rest_the_state_negated() -> None:
    reading = read("Three mugs. One is chipped, the others are not. Five candles stand in a line. "
                   "Two are lit, the others are not.")
    assert sorted(map(str, states(reading, "mug"))) == ["chipped", "not chipped", "not chipped"]
    assert sorted(map(str, states(reading, "candle"))) == ["lit", "lit", "unlit", "unlit", "unlit"]
    assert "not" not in reading.unread


def test_the_x_in_the_middle_is_never_put_on_an_end() -> None:
    reading = read("Three candles in a row. The candle in the middle is red.")
    colours = states(reading, "candle", "color")
    assert colours[0] is None or colours[0] == colours[2]


def test_a_with_phrase_after_a_lists_last_item_is_said_of_that_item() -> None:
    reading = read(
        "mug, two spoons, bowl with three lemons, tea towel. "
        "A spoon, a glass with water and three pots with lids."
    )
    bowl = next(o for o in reading.scene.objects if o.category == "bowl")
    assert [o.inside for o in reading.scene.objects if o.category == "lemon"] == [bowl.id] * 3
    glass = next(o for o in reading.scene.objects if o.category == "glass")
    assert glass.attributes.get("contents") == "water"
    assert not any(o.category == "water" for o in reading.scene.objects)
    pots = {o.id for o in reading.scene.objects if o.category == "pot"}
    assert sorted(t for o in reading.scene.objects if o.category == "lid" for t in o.rests_on) == sorted(pots)
    assert not reading.unread


def test_a_group_in_several_stacks_of_n_is_that_many_stacks_side_by_side() -> None:
    reading = read("Eight plates in two piles of four. The left pile is all white.")
    plates = reading.scene.objects
    bottoms = [o for o in plates if not o.rests_on]
    assert len(plates) == 8 and len(bottoms) == 2
    left, right = sorted(bottoms, key=lambda o: o.position[0])
    assert left.position[0] < right.position[0]
    assert sorted(str(o.attributes.get("color")) for o in plates) == ["None"] * 4 + ["white"] * 4
    assert all(o.attributes.get("color") == "white" for o in plates if o.position[0] == left.position[0])


def test_an_adjective_right_after_a_lists_last_item_is_that_items() -> None:
    """'a jar of jam that's nearly empty', 'a teapot gone cold': no verb of the list's own, so
    the state is the last item's; 'are' or 'both' make it the whole list's."""
    reading = read("On the bench: a kettle, a jar of jam that's nearly empty, and a sponge.")
    assert states(reading, "jar") == ["nearly empty"]
    assert states(reading, "kettle") == [None]
    reading = read("A saucer, a teapot gone cold and a spoon.")
    assert states(reading, "teapot") == ["cold"]
    assert states(reading, "saucer") == [None]
    reading = read("The saucer and the teapot are cold.")
    assert states(reading, "saucer") == ["cold"]
    assert states(reading, "teapot") == ["cold"]


def test_full_of_something_says_what_it_holds_not_a_state() -> None:
    """'a crate full of apples' is a crate of apples; 'half full of water' still says how full."""
    reading = read("A crate full of onions sits on the left. On the right, a jug half full of milk.")
    crate = next(o for o in reading.scene.objects if o.category == "crate")
    jug = next(o for o in reading.scene.objects if o.category == "jug")
    assert dict(crate.attributes) == {"contents": "onions"}
    assert jug.attributes.get("state") == "half full" and jug.attributes.get("contents") == "milk"


@pytest.mark.parametrize(
    "text",
    [
        "A small crate. Next to it, a bottle lying on its side.",
        "A cushion, and a thick book lying on its back.",
    ],
)  # fmt: skip
def test_lying_on_its_side_is_how_it_lies_not_on_what(text: str) -> None:
    """'lying on its side': how the thing lies; it rests on nothing said before."""
    reading = read(text)
    mover = reading.scene.objects[-1]
    assert mover.category in ("bottle", "book")
    assert mover.rests_on == () and mover.inside is None


def test_a_place_right_after_the_last_of_a_comma_list_is_its_own() -> None:
    """'a ruler, two erasers, a stapler and ten pins in a tin': only the pins are in the tin;
    with a verb ('... are on the tray') or without commas ('pens and pencils in a mug'), all are."""
    reading = read("A ruler, two erasers, a stapler and ten pins in a tin.")
    kind = {o.id: o.category for o in reading.scene.objects}
    inside = {o.category: kind.get(o.inside or "") for o in reading.scene.objects}
    assert inside == {"ruler": None, "eraser": None, "stapler": None, "pin": "tin", "tin": None}
    reading = read("A cup, a bowl and a jug are on the tray.")
    tray = next(o.id for o in reading.scene.objects if o.category == "tray")
    assert all(o.rests_on == (tray,) for o in reading.scene.objects if o.category != "tray")
