"""Round 5 of the object side: judgments knowledge can make, and the disputed entries.

Each test states the grounding expected of a request on a scene written here: what fits,
what stays unsure (the file or WordNet cannot say), and what is left out for a reason.
"""

from __future__ import annotations

import pytest
from grounding_help import by_status, scene, status

from whichone.language.grounding import Grounder
from whichone.language.grounding.concepts import ADJECTIVE_CONCEPTS
from whichone.language.grounding.household import household
from whichone.language.grounding.value_filters import STATE_OPPOSITES
from whichone.language.reading.wordlists import lines, pairs


def test_state_opposites_are_the_readers_antonyms_both_ways() -> None:
    """One data source: every pair of the reader's antonyms rules each other out, both ways."""
    for line in lines("antonyms"):
        first, second = line.split()
        assert second in STATE_OPPOSITES[first] and first in STATE_OPPOSITES[second]
    assert STATE_OPPOSITES["cold"] == frozenset({"hot", "warm"})
    assert pairs("antonyms")["cold"] == "hot"  # the reader keeps a word's first pair


CAFE = scene("""
name: cafe
description: a cafe table
objects:
  - {id: mug-1, category: mug, contents: cocoa, state: warm, position: [0.0, 0.2, 0.05]}
  - {id: mug-2, category: mug, contents: milk, position: [0.1, 0.2, 0.05]}
  - {id: jar-1, category: jar, contents: jam, state: sealed, position: [0.2, 0.2, 0.05]}
  - {id: jar-2, category: jar, contents: honey, position: [0.3, 0.2, 0.05]}
  - {id: bottle-1, category: bottle, brand: frank's redhot, contents: hot sauce, position: [0.4, 0.2, 0.1]}
  - {id: tub-1, category: tub, contents: butter, position: [0.5, 0.2, 0.03]}
  - {id: jar-3, category: jar, brand: nutella, contents: chocolate spread, position: [0.6, 0.2, 0.05]}
""")


def test_a_state_rules_out_each_of_its_opposites(grounder: Grounder) -> None:
    """'open' is ruled out by closed and by sealed (the antonyms list pairs sealed with open);
    a jar not said to be either may be open."""
    found = grounder.ground("the open jar", CAFE)
    assert status(found)["jar-1"] == "excluded" and status(found)["jar-2"] == "unsure"
    assert {v.id: v.reason for v in found.verdicts}["jar-1"] == "it is sealed"


def test_a_brand_the_file_lacks_does_not_hide_what_the_bottle_holds(grounder: Grounder) -> None:
    """Frank's RedHot names the maker; hot sauce is not sweet whoever made it."""
    found = grounder.ground("something sweet", CAFE)
    assert status(found)["bottle-1"] == "excluded"
    assert {"jar-1", "jar-2", "jar-3"} <= by_status(found, "fits")
    assert status(found)["tub-1"] == "excluded"  # butter is not sweet


def test_spreads_are_a_kind(grounder: Grounder) -> None:
    found = grounder.ground("a spread that isn't chocolate", CAFE)
    assert by_status(found, "fits") == {"jar-1", "jar-2", "tub-1"}
    assert status(found)["jar-3"] == "excluded"


CRAFT = scene("""
name: craft
description: a craft and office table
objects:
  - {id: pencil-1, category: pencil, position: [0.0, 0.1, 0.01]}
  - {id: tape-1, category: tape roll, brand: scotch, position: [0.1, 0.1, 0.02]}
  - {id: velcro-1, category: velcro, position: [0.2, 0.1, 0.01]}
  - {id: labels-1, category: labels, position: [0.3, 0.1, 0.01]}
  - {id: gadget-1, category: doohickey, position: [0.4, 0.1, 0.01]}
  - {id: brush-1, category: paintbrush, position: [0.5, 0.1, 0.01]}
  - {id: pads-1, category: bag, contents: cotton pads, position: [0.6, 0.1, 0.03]}
  - {id: thermometer-1, category: thermometer, position: [0.7, 0.1, 0.01]}
  - {id: sponge-1, category: sponge, position: [0.8, 0.1, 0.02]}
  - {id: ruler-1, category: ruler, position: [0.9, 0.1, 0.01]}
  - {id: candle-1, category: scented candle, position: [1.0, 0.1, 0.05]}
""")


def test_the_file_lists_what_is_sticky(grounder: Grounder) -> None:
    """Sticky is a closed list: a pencil is known and not on it; a thing the file does not
    know stays unsure; a Scotch tape roll is tape, whatever else the brand names."""
    found = grounder.ground("anything sticky?", CRAFT)
    assert by_status(found, "fits") == {"tape-1", "labels-1"}
    assert by_status(found, "unsure") == {"gadget-1"}
    assert status(found)["velcro-1"] == "excluded"  # hooks and loops fasten without adhesive


def test_what_is_no_thing_to_clean_with(grounder: Grounder) -> None:
    found = grounder.ground("something to clean with", CRAFT)
    assert {"pads-1", "sponge-1"} <= by_status(found, "fits")
    assert {"brush-1", "thermometer-1", "pencil-1", "ruler-1"} <= by_status(found, "excluded")


def test_tools_do_not_smell(grounder: Grounder) -> None:
    found = grounder.ground("something that smells nice", CRAFT)
    assert by_status(found, "fits") == {"candle-1"}
    assert "ruler-1" in by_status(found, "excluded")


def test_smelly_is_not_fragrant() -> None:
    """'the smelly one' asks for a strong smell, not a pleasant one."""
    assert "smelly" not in ADJECTIVE_CONCEPTS


@pytest.mark.parametrize(
    ("name", "prop", "value"),
    [
        ("velcro", "sticky", None),  # no adhesive: the closed list leaves it out
        ("disinfectant", "cleaning", True),
        ("gravy", "hot", None),  # hot or cold: a state the scene gives
        ("stove", "hot", True),
        ("tea", "sweet", None),  # sweetened or not: the scene says
        ("milk", "sweet", False),
        ("butter", "sweet", False),
    ],
)
def test_disputed_entries(name: str, prop: str, value: bool | None) -> None:
    assert household().has(name, prop) is value


def test_disinfectant_is_no_antiseptic() -> None:
    """A disinfectant is for surfaces, an antiseptic for skin."""
    assert "antiseptic" not in household().kinds("disinfectant")
    assert "cream" not in household().entries  # dairy or skin cream: the word alone does not say


BOXES = scene("""
name: boxes
description: a shelf
objects:
  - {id: shoebox-1, category: shoebox, position: [0.0, 0.3, 0.05]}
  - {id: lunchbox-1, category: lunchbox, position: [0.2, 0.3, 0.05]}
  - {id: mug-1, category: mug, position: [0.4, 0.3, 0.05]}
  - {id: hourglass-1, category: hourglass, position: [0.6, 0.3, 0.05]}
  - {id: glass-1, category: glass, position: [0.8, 0.3, 0.05]}
  - {id: hairbrush-1, category: hairbrush, position: [1.2, 0.3, 0.01]}
""")


def test_a_shoebox_is_a_box(grounder: Grounder) -> None:
    found = grounder.ground("a box", BOXES)
    assert by_status(found, "fits") == {"shoebox-1", "lunchbox-1"}
    assert status(found)["mug-1"] == "excluded"  # without WordNet an hourglass or a trowel stays unsure


def test_a_closed_compound_is_judged_by_wordnet(wordnet_grounder: Grounder) -> None:
    """'hairbrush' ends in 'brush' and WordNet files it under brushes; an hourglass is no glass."""
    assert by_status(wordnet_grounder.ground("a brush", BOXES), "fits") == {"hairbrush-1"}
    assert set(wordnet_grounder.ground("a glass", BOXES).candidates) == {"glass-1"}


GARAGE = scene("""
name: garage
description: a workbench
objects:
  - {id: tape-1, category: tape roll, kind: duct, position: [0.0, 0.2, 0.02]}
  - {id: pack-1, category: pack, contents: gauze pads, position: [0.2, 0.2, 0.02]}
  - {id: tube-1, category: tube, contents: hand cream, position: [0.4, 0.2, 0.02]}
  - {id: mug-1, category: mug, contents: coffee, position: [0.6, 0.2, 0.05]}
  - {id: mug-2, category: mug, contents: tea, position: [0.8, 0.2, 0.05]}
  - {id: wrench-1, category: wrench, position: [1.0, 0.2, 0.01]}
""")


def test_a_kind_value_names_the_thing_with_the_category_words(grounder: Grounder) -> None:
    """A tape roll of kind duct is duct tape."""
    assert by_status(grounder.ground("the duct tape", GARAGE), "fits") == {"tape-1"}


def test_an_exception_that_names_a_kind_is_meant(grounder: Grounder) -> None:
    """All the tape is duct tape: 'some tape, but not the duct tape' asks for none of it."""
    assert grounder.ground("some tape, but not the duct tape", GARAGE).candidates == ()


def test_hand_cream_is_a_lotion(grounder: Grounder) -> None:
    assert by_status(grounder.ground("some lotion", GARAGE), "fits") == {"tube-1"}


def test_the_file_speaks_where_wordnet_files_a_thing_elsewhere(wordnet_grounder: Grounder) -> None:
    """WordNet files gauze under fabrics; the file says it is a bandage, which is a dressing."""
    found = wordnet_grounder.ground("a dressing", GARAGE)
    assert status(found)["pack-1"] == "fits" and status(found)["wrench-1"] == "excluded"


def test_what_a_mug_holds_may_be_the_kind_asked_for(wordnet_grounder: Grounder) -> None:
    """Coffee is above black coffee in WordNet: the mug of coffee may hold it; tea does not."""
    found = wordnet_grounder.ground("the black coffee", GARAGE)
    assert status(found)["mug-1"] == "unsure" and status(found)["mug-2"] == "excluded"


BASIN = scene("""
name: basin
description: a basin shelf
objects:
  - {id: tube-1, category: tube, contents: cleanser, position: [0.0, 0.2, 0.05]}
  - {id: tube-2, category: tube, contents: floss, position: [0.1, 0.2, 0.05]}
  - {id: towel-1, category: towel, position: [0.2, 0.2, 0.05]}
  - {id: comb-1, category: comb, position: [0.3, 0.2, 0.05]}
""")


def test_a_toiletry_is_not_thereby_no_thing_to_clean_with(wordnet_grounder: Grounder) -> None:
    """A face cleanser is a toiletry and cleans: the class says nothing of cleaning, and a comb does not."""
    grounding = wordnet_grounder.ground("something to clean my face", BASIN)
    assert "tube-1" in grounding.candidates and "towel-1" in grounding.candidates
    assert status(grounding)["comb-1"] == "excluded"
