"""What objects are called and when a phrase names an object said before: rules of English,
each shown on a sentence of its own."""

from __future__ import annotations

from collections import Counter

from reading_help import categories, read

from whichone.language.reading import make_reader
from whichone.language.reading.compounds import name_compound
from whichone.language.reading.spelling import suggestion


def test_a_group_counted_after_it_was_named_in_the_plural_is_named_in_the_singular() -> None:
    reading = read("There are lots of pebbles, I counted them, there are three. grey and white and black.")
    assert categories(reading) == Counter({"pebble": 3})


def test_a_made_up_compound_for_a_food_is_named_by_its_head_with_its_kind() -> None:
    reading = read("Two rye loaves lie next to a glue gun.")
    assert categories(reading) == Counter({"loaf": 2, "glue gun": 1})
    loaf = next(o for o in reading.scene.objects if o.category == "loaf")
    assert loaf.attributes.get("kind") == "rye"


def test_a_container_sized_by_a_measure_is_the_container() -> None:
    reading = read("A litre jug stands next to a sewing machine.")
    assert categories(reading) == Counter({"jug": 1, "sewing machine": 1})


def test_a_made_up_compound_for_a_container_is_the_container_of_that_kind() -> None:
    reading = read("A biscuit tin, two spice jars, a shampoo bottle and a glue gun.")
    assert categories(reading) == Counter({"tin": 1, "jar": 2, "bottle": 1, "glue gun": 1})
    tin = next(o for o in reading.scene.objects if o.category == "tin")
    assert tin.attributes.get("kind") == "biscuit"


def test_a_compound_english_has_as_one_word_keeps_its_head_and_its_modifier() -> None:
    reading = read("A watering can, a wine glass, a test tube and a toy car.")
    assert categories(reading) == Counter({"watering can": 1, "wine glass": 1, "test tube": 1, "toy car": 1})


def test_a_vessel_english_names_for_the_food_it_holds_is_called_by_its_head() -> None:
    reading = read("A soup bowl, two coffee cups, a jam jar and a ketchup bottle on the side.")
    assert categories(reading) == Counter({"bowl": 1, "cup": 2, "jar": 1, "bottle": 1})
    assert {o.category: o.attributes.get("kind") for o in reading.scene.objects}["cup"] == "coffee"
    # a glass is first a material, a dish also a meal; WordNet files an egg cup as crockery
    reading = read("A wine glass, a butter dish, an egg cup and a sugar bowl.")
    assert categories(reading) == Counter({"wine glass": 1, "butter dish": 1, "egg cup": 1, "sugar bowl": 1})


def test_a_brand_before_a_compound_is_the_brand_of_the_thing_it_names() -> None:
    reading = read("A Brita water bottle, the Xbox controller and an Oral-B electric toothbrush.")
    assert categories(reading) == Counter({"water bottle": 1, "controller": 1, "toothbrush": 1})
    assert {o.attributes.get("brand") for o in reading.scene.objects} == {"brita", "xbox", "oral-b"}


def test_a_brand_said_for_the_thing_is_what_it_comes_in() -> None:
    reading = read("A Red Bull, a Listerine, two bars of Dove and my Moleskine.")
    assert categories(reading) == Counter({"can": 1, "bottle": 1, "soap": 2, "notebook": 1})
    brands = {o.attributes.get("brand") for o in reading.scene.objects}
    assert brands == {"red bull", "listerine", "dove", "moleskine"}


def test_a_copy_of_a_title_is_a_book_and_a_binding_names_a_book() -> None:
    reading = read("A copy of Thinking, Fast and Slow, two paperbacks and a hardback.")
    assert categories(reading) == Counter({"book": 4})
    titles = {o.attributes.get("title") for o in reading.scene.objects}
    assert "thinking, fast and slow" in titles
    formats = Counter(o.attributes.get("kind") for o in reading.scene.objects)
    assert formats == Counter({"paperback": 2, "hardback": 1, None: 1})


def test_a_compound_english_has_as_one_word_keeps_its_name() -> None:
    assert name_compound(["tape", "measure"]).head == ["tape", "measure"]
    assert name_compound(["toy", "lorry"]).head == ["toy", "lorry"]
    assert name_compound(["rye", "loaf"]).head == ["loaf"]


def test_a_bare_plural_naming_things_already_counted_is_those_things() -> None:
    reading = read("Ruler, three chisels, a mallet. Ruler at the back, chisels left of the mallet.")
    assert categories(reading) == Counter({"ruler": 1, "chisel": 3, "mallet": 1})
    assert not any("how many" in said for said in reading.unread)


def test_a_thing_said_again_by_its_brand_or_contents_is_the_same_thing() -> None:
    reading = read("A carton of Tropicana and a mug of cocoa. The Tropicana is behind the cocoa.")
    assert categories(reading) == Counter({"carton": 1, "mug": 1})
    carton = next(o for o in reading.scene.objects if o.category == "carton")
    mug = next(o for o in reading.scene.objects if o.category == "mug")
    assert carton.position[1] > mug.position[1]


def test_the_first_word_of_a_compound_names_the_thing_again() -> None:
    reading = read("a pepper grinder, a teapot. pepper at the back, teapot in front.")
    assert categories(reading) == Counter({"pepper grinder": 1, "teapot": 1})


def test_a_letter_left_out_of_a_double_is_the_commonest_slip() -> None:
    assert suggestion("choping") == "chopping"
    assert suggestion("stiring") == "stirring"


def test_a_typo_of_a_word_that_is_no_noun_is_corrected_to_that_word() -> None:
    assert suggestion("turnd") == "turned"


def test_a_short_unknown_word_is_only_corrected_by_a_swap_or_a_letter_added() -> None:
    assert suggestion("usb") is None
    assert suggestion("teh") == "the" and suggestion("blu") == "blue"
    reading = read("two usb sticks lie by the laptop")
    assert categories(reading) == Counter({"usb stick": 2, "laptop": 1})


def test_a_standard_in_capitals_is_part_of_the_name_and_no_brand() -> None:
    reading = read("A couple of USB sticks, an HDMI cable and an HP printer.")
    assert categories(reading) == Counter({"usb stick": 2, "hdmi cable": 1, "printer": 1})
    assert [o.attributes.get("brand") for o in reading.scene.objects] == [None, None, None, "hp"]


def test_a_definite_phrase_after_there_is_brings_in_a_thing_not_said_before() -> None:
    reading = read("On the left there's the toaster. In the middle is the fruit bowl, and behind it "
                   "the kettle.")
    assert categories(reading) == Counter({"toaster": 1, "bowl": 1, "kettle": 1})


def test_a_definite_phrase_in_a_clause_about_something_else_brings_in_nothing() -> None:
    reading = read("A kettle stands on the left. My cousin drove here on the motorway.")
    assert categories(reading) == Counter({"kettle": 1})


def test_the_subject_of_a_past_action_is_no_thing_on_the_table() -> None:
    reading = read("A jug stood by the toaster. The neighbour's dog barked all morning, and a kettle is on "
                   "the left.")
    assert categories(reading) == Counter({"jug": 1, "toaster": 1, "kettle": 1})
    assert any("what happened" in said for said in reading.unread)


def test_an_adverb_that_looks_like_a_number_is_no_count() -> None:
    reading = read("Once the oven pinged I set the muffins on the table in a grid, two rows of three.")
    assert categories(reading) == Counter({"muffin": 6})


def test_a_definite_plural_in_piles_of_so_many_is_counted_by_its_arrangement() -> None:
    reading = read("The saucers are in three piles of two.")
    assert categories(reading) == Counter({"saucer": 6})


def test_a_brand_said_for_the_thing_is_that_thing_of_the_brand() -> None:
    reading = read("A Sharpie, two Twixes and my MacBook.")
    assert categories(reading) == Counter({"marker": 1, "chocolate bar": 2, "laptop": 1})
    laptop = next(o for o in reading.scene.objects if o.category == "laptop")
    assert laptop.attributes.get("brand") == "macbook"


def test_a_brand_of_two_words_is_one_brand() -> None:
    reading = read("Three Milky Ways lie by a cup.")
    assert categories(reading) == Counter({"chocolate bar": 3, "cup": 1})


def test_a_thing_a_colon_listed_is_the_same_thing_when_named_again() -> None:
    reading = read("Garden tools: a trowel and a rake. The trowel is on the left, the rake on the right.")
    assert categories(reading) == Counter({"trowel": 1, "rake": 1})


def test_a_case_is_a_thing_unless_it_is_a_thing_s_own() -> None:
    reading = read("My tablet lies in its grey case. A watch is inside the case, and the case is red.")
    assert categories(reading) == Counter({"tablet": 1, "watch": 1, "case": 1})


def test_a_consonant_left_undoubled_before_ing_is_a_typo() -> None:
    reading = read("A shoping bag and a wraped parcel.")
    assert categories(reading) == Counter({"shopping bag": 1, "parcel": 1})
    assert "'shoping' read as 'shopping'" in reading.corrections


def test_a_verb_with_its_e_dropped_before_ing_is_no_typo() -> None:
    reading = read("A baking tray is hoping for cookies.")
    assert not any("hoping" in note for note in reading.corrections)


def test_a_number_is_never_a_thing() -> None:
    reading = read("Six mugs stand in two rows of three. In the back row the first two are blue.")
    assert categories(reading) == Counter({"mug": 6})


def test_a_number_word_after_a_bare_noun_is_its_count() -> None:
    reading = read("On the shelf I have: candle three, one is red and two are white, and a kettle.")
    assert categories(reading) == Counter({"candle": 3, "kettle": 1})


def test_a_noun_the_tagger_took_for_a_comparative_is_a_noun() -> None:
    reading = read("A Zippo lighter is on the left and an ashtray on the right.")
    assert categories(reading) == Counter({"lighter": 1, "ashtray": 1})
    reading = read("The cup is lighter than the jug.")
    assert categories(reading) == Counter({"cup": 1, "jug": 1})


def test_the_subject_of_a_verb_with_a_past_auxiliary_tells_a_story() -> None:
    reading = read("A teapot is on the left, and my phone didn't ring all day.")
    assert categories(reading) == Counter({"teapot": 1})


def test_a_cover_said_where_it_is_is_an_object() -> None:
    reading = read("A biscuit jar with its lid resting on top, and a teapot.")
    assert categories(reading) == Counter({"jar": 1, "lid": 1, "teapot": 1})


def test_a_number_with_a_unit_is_how_much_not_how_many() -> None:
    reading = read("A 250 g block of butter, three 100 ml beakers and a 2 litre jug.")
    assert categories(reading) == Counter({"butter": 1, "beaker": 3, "jug": 1})


def test_a_cover_said_with_how_it_is_is_a_state_of_its_thing() -> None:
    reading = read("My laptop with the lid up, and a pot. The lid sits beside the pot.")
    assert categories(reading) == Counter({"laptop": 1, "pot": 1, "lid": 1})


def test_what_a_picture_shows_and_a_pet_are_not_on_the_table() -> None:
    reading = read("A framed photo of his dog, a mug, and a drawing of our cat. Our dog chewed the mug.")
    assert categories(reading) == Counter({"photo": 1, "mug": 1, "drawing": 1})


def test_a_big_appliance_is_where_things_are_not_a_thing() -> None:
    reading = read("By the dishwasher there is a stack of four plates, and a cup next to the fridge.")
    assert categories(reading) == Counter({"plate": 4, "cup": 1})


def test_a_bare_noun_said_again_with_another_value_is_another_thing() -> None:
    reading = read("Cutting board, big knife, small knife. Red cup, blue cup, green cup.")
    assert categories(reading) == Counter({"cutting board": 1, "knife": 2, "cup": 3})
    colors = sorted(str(o.attributes.get("color")) for o in reading.scene.objects if o.category == "cup")
    assert colors == ["blue", "green", "red"]


def test_a_possessive_or_reciprocal_pronoun_is_no_thing() -> None:
    reading = read("My brothers bowl is blue and mine is purple. Two books on top of eachother.")
    assert categories(reading) == Counter({"bowl": 1, "book": 2})


def test_a_thing_named_for_what_it_is_used_for_keeps_its_name() -> None:
    reading = read("My reading glasses, a measuring jug, a sewing box and a steaming mug.")
    assert categories(reading) == Counter({"reading glasses": 1, "measuring jug": 1, "sewing box": 1, "mug": 1})


def test_a_word_of_a_compound_english_has_is_no_typo() -> None:
    reading = read("Three petri dishes and a spon.")
    assert categories(reading) == Counter({"petri dish": 3, "spoon": 1})
    assert reading.corrections == ("'spon' read as 'spoon'",)


def test_things_said_to_be_numbered_or_labelled_are_still_on_the_table() -> None:
    reading = read("Five bottles, single line; numbered 1-5 from the left. A funnel.")
    assert categories(reading) == Counter({"bottle": 5, "funnel": 1})


def test_a_computer_mouse_is_no_pet_and_a_brand_that_is_a_word_needs_its_capital() -> None:
    """Audit of round 4: 'my mouse' on a desk was dropped as a pet (and a second mug read in its
    place); 'a white dove ornament' became an ornament of the brand Dove."""
    reader = make_reader("rules")
    desk = reader.read("A keyboard, my mouse and a mug.")
    assert sorted(o.category for o in desk.scene.objects) == ["keyboard", "mouse", "mug"]
    (ornament, _cup) = reader.read("A white dove ornament and a cup.").scene.objects
    assert "brand" not in ornament.attributes
    (soap, _) = reader.read("A Dove soap and a cup.").scene.objects
    assert (soap.category, soap.attributes.get("brand")) == ("soap", "dove")


def test_a_made_up_compound_whose_modifier_is_a_place_or_a_person_is_named_by_its_head() -> None:
    reading = read("A lab notebook, a library book, baby scissors and a glue gun.")
    assert categories(reading) == Counter({"notebook": 1, "book": 1, "scissors": 1, "glue gun": 1})
    kinds = {o.category: o.attributes.get("kind") for o in reading.scene.objects}
    assert kinds["notebook"] == "lab" and kinds["book"] == "library" and kinds["scissors"] == "baby"
    assert name_compound(["party", "hat"]).head == ["party", "hat"]  # a party is an occasion, no place


def test_a_strand_wound_into_a_ball_a_skein_or_a_coil_is_the_strand() -> None:
    reading = read("She left a skein of green wool and a coil of rope beside two balls of string.")
    assert categories(reading) == Counter({"wool": 1, "rope": 1, "string": 2})
    wool = next(o for o in reading.scene.objects if o.category == "wool")
    assert wool.attributes.get("color") == "green"


def test_a_plural_is_read_by_its_regular_singular_where_that_names_a_thing() -> None:
    reading = read("The nurse put four syringes and two leaves on the tray.")
    assert categories(reading) == Counter({"syringe": 4, "leaf": 2, "tray": 1})


def test_a_portion_of_a_plural_is_one_object_named_by_the_plural() -> None:
    reading = read("Mum put a bunch of red grapes and a roll of bin bags on the counter.")
    assert categories(reading) == Counter({"grapes": 1, "bin bags": 1})


def test_an_adjective_before_its_head_says_the_kind_even_where_wordnet_lists_the_pair() -> None:
    reading = read("An electric toothbrush stands beside a graduated cylinder and a petri dish.")
    assert categories(reading) == Counter({"toothbrush": 1, "graduated cylinder": 1, "petri dish": 1})
    brush = next(o for o in reading.scene.objects if o.category == "toothbrush")
    assert brush.attributes.get("kind") == "electric"


def test_a_written_work_wordnet_files_as_a_book_is_a_thing_on_the_table() -> None:
    reading = read("A dictionary and a cookbook lie beside a mug.")
    assert categories(reading) == Counter({"dictionary": 1, "cookbook": 1, "mug": 1})


def test_an_agent_noun_after_a_made_thing_names_a_device_not_a_person() -> None:
    reading = read("A card reader sits next to a seam ripper and a mug.")
    assert categories(reading) == Counter({"card reader": 1, "seam ripper": 1, "mug": 1})


def test_a_container_named_by_a_word_english_uses_mostly_as_a_verb_keeps_its_name() -> None:
    reading = read("A wash bottle and a weigh boat stand by a water bottle and a spice jar.")
    assert categories(reading) == Counter({"wash bottle": 1, "weigh boat": 1, "water bottle": 1, "jar": 1})


def test_a_bic_is_a_pen_but_a_bic_razor_is_a_razor() -> None:
    reading = read("A red Bic and a Bic razor lie by the mug.")
    assert categories(reading) == Counter({"pen": 1, "razor": 1, "mug": 1})
    assert all(o.attributes.get("brand") == "bic" for o in reading.scene.objects if o.category != "mug")
