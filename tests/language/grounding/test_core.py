"""Request grounding with the rules grounder: the example scenes' requests, then each kind of request.

Tests that need WordNet skip when it is not installed (apt-get install -y wordnet-base;
pip install nltk); the word-list tests and the WordNet-missing fallback always run.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest
from grounding_help import kept, scene

from whichone.errors import BackendConfigError, UnknownNameError
from whichone.language.grounding import Grounder, Grounding, RulesGrounder, make_grounder
from whichone.language.wordnet import wordnet_installed
from whichone.scene import Scene
from whichone.scene_io import load_scene

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"
EXAMPLE_REQUESTS = [
    pytest.param(path, index, id=f"{path.stem}:{request.text}")
    for path in sorted(EXAMPLES.glob("*.yaml"))
    for index, request in enumerate(load_scene(path).requests)
]
INSTALLED = wordnet_installed()
requires_wordnet = pytest.mark.skipif(
    not INSTALLED, reason="WordNet not installed: apt-get install -y wordnet-base; pip install nltk"
)


@pytest.fixture
def rules(wordnet_cache: Path) -> Grounder:
    """The default grounder, WordNet included (loaded once per process)."""
    if not INSTALLED:
        pytest.skip("WordNet not installed: apt-get install -y wordnet-base; pip install nltk")
    return make_grounder("rules", cache=wordnet_cache)


@pytest.fixture
def words_only() -> Grounder:
    return make_grounder("rules", use_wordnet=False)


@pytest.fixture
def no_wordnet(tmp_path: Path) -> Grounder:
    """The loader pointed at an empty folder: what a machine without wordnet-base sees."""
    (tmp_path / "no-wordnet").mkdir()
    return make_grounder("rules", wordnet_source=tmp_path / "no-wordnet", cache=tmp_path / "cache")


DRINKS = scene("""
name: drinks-test
description: drinks in cans, cups, a mug and a bottle
objects:
  - {id: cola-1, category: cola, position: [-0.3, 0.4, 0.06], container: can, color: red}
  - {id: lemonade-1, category: can of lemonade, position: [-0.2, 0.4, 0.06]}
  - {id: mug-1, category: mug, position: [-0.1, 0.4, 0.05], color: white}
  - {id: coffee-1, category: coffee, position: [-0.1, 0.4, 0.05], in: mug-1}
  - {id: decaf-1, category: coffee, position: [0.0, 0.4, 0.05], kind: decaf}
  - {id: tea-1, category: cup of tea, position: [0.1, 0.4, 0.05]}
  - {id: water-1, category: water bottle, position: [0.2, 0.4, 0.1], material: plastic}
  - {id: herbal-1, category: herbal tea, position: [0.3, 0.4, 0.05]}
  - {id: sponge-1, category: sponge, position: [0.4, 0.4, 0.02], color: yellow}
""")
DESK = scene("""
name: desk-test
description: things on a desk
objects:
  - {id: pen-1, category: pen, position: [-0.3, 0.4, 0.01], color: blue}
  - {id: pencil-1, category: pencil, position: [-0.2, 0.4, 0.01], color: yellow}
  - {id: marker-1, category: marker, position: [-0.1, 0.4, 0.01], color: black}
  - {id: scissors-1, category: scissors, position: [0.0, 0.4, 0.01], color: red}
  - {id: cutter-1, category: box cutter, position: [0.1, 0.4, 0.01], color: orange}
  - {id: knife-1, category: knife, position: [0.2, 0.4, 0.01], material: steel}
  - {id: notebook-1, category: notebook, position: [0.0, 0.6, 0.01], color: green}
  - {id: stapler-1, category: stapler, position: [0.2, 0.6, 0.03], color: black}
""")
BOWLS = scene("""
name: bowls-test
description: grapes in two bowls and on the table
objects:
  - {id: bowl-blue, category: bowl, position: [-0.2, 0.4, 0.04], color: blue}
  - {id: grapes-1, category: grapes, position: [-0.2, 0.4, 0.05], in: bowl-blue, color: green}
  - {id: bowl-white, category: bowl, position: [0.0, 0.4, 0.04], color: white}
  - {id: grapes-2, category: grapes, position: [0.0, 0.4, 0.05], in: bowl-white, color: red}
  - {id: grapes-3, category: grapes, position: [0.2, 0.4, 0.02], color: green}
  - {id: apple-1, category: apple, position: [0.3, 0.4, 0.04], color: red}
""")


def in_scene_order(grounding: Grounding, where: Scene) -> bool:
    order = [o.id for o in where.objects]
    return list(grounding.candidates) == [i for i in order if i in grounding.candidates]


# -- the example scenes ---------------------------------------------------------------------------


@pytest.mark.parametrize(("path", "index"), EXAMPLE_REQUESTS)
def test_example_requests_ground_to_their_targets(rules: Grounder, path: Path, index: int) -> None:
    where = load_scene(path)
    request = where.requests[index]
    found = rules.ground(request.text, where)
    assert set(found.candidates) == set(request.targets), found.reason
    assert in_scene_order(found, where)
    assert found.confident and found.unresolved == (), found.reason
    assert found.request == request.text
    if not request.targets:
        assert found.reason.startswith("nothing fits")


@pytest.mark.parametrize(("path", "index"), EXAMPLE_REQUESTS)
def test_example_requests_ground_to_their_targets_on_the_word_list_alone(
    words_only: Grounder, path: Path, index: int
) -> None:
    where = load_scene(path)
    request = where.requests[index]
    assert set(words_only.ground(request.text, where).candidates) == set(request.targets)


def test_the_issue_reason_for_something_to_eat(rules: Grounder) -> None:
    found = rules.ground("give me something to eat", load_scene(EXAMPLES / "snack-table.yaml"))
    assert found.reason == "apple, chocolate bar and grapes are food"
    assert "cup-1" not in found.candidates  # the grapes are in the cup, the cup is no food


# -- categories ----------------------------------------------------------------------------------


def test_plurals_synonyms_and_multi_word_categories(words_only: Grounder) -> None:
    snack = load_scene(EXAMPLES / "snack-table.yaml")
    assert kept(words_only.ground("bring me the chocolate bars", snack)) == {"choc-1", "choc-2"}
    assert kept(words_only.ground("a candy bar please", snack)) == {"choc-1", "choc-2"}
    assert kept(words_only.ground("grapes", snack)) == {"grapes-1"}
    assert kept(words_only.ground("some grape", snack)) == {"grapes-1"}
    assert kept(words_only.ground("hand me the utility knife", DESK)) == {"cutter-1"}
    assert kept(words_only.ground("the box cutters", DESK)) == {"cutter-1"}
    assert kept(words_only.ground("could you please pass me a pair of scissors", DESK)) == {"scissors-1"}


def test_a_noun_names_a_compound_category_by_its_head(words_only: Grounder) -> None:
    cars = scene("""
name: cars
description: two toy cars
objects:
  - {id: car-1, category: toy car, position: [0, 0.4, 0.02], color: red}
  - {id: car-2, category: toy car, position: [0.1, 0.4, 0.02], color: blue}
""")
    assert kept(words_only.ground("the red car", cars)) == {"car-1"}


def test_attribute_words_narrow_the_set(words_only: Grounder) -> None:
    cups = load_scene(EXAMPLES / "four-cups.yaml")
    assert kept(words_only.ground("a blue cup", cups)) == {"cup-1", "cup-3"}
    assert kept(words_only.ground("the purple chocolate bar", load_scene(EXAMPLES / "snack-table.yaml"))) == {
        "choc-1"
    }
    assert kept(words_only.ground("the steel knife", DESK)) == {"knife-1"}
    assert kept(words_only.ground("a plastic bottle", DRINKS)) == {"water-1"}
    assert kept(words_only.ground("the blue one", cups)) == {"cup-1", "cup-3"}


def test_ordinal_attributes_compare_among_the_candidates_left(words_only: Grounder) -> None:
    cups = load_scene(EXAMPLES / "four-cups.yaml")  # blue 1 and 3, green 4 and 2
    assert words_only.ground("the larger blue cup", cups).candidates == ("cup-3",)
    assert words_only.ground("the smaller green cup", cups).candidates == ("cup-4",)
    assert words_only.ground("the biggest cup", cups).candidates == ("cup-2",)
    assert words_only.ground("the smallest one", cups).candidates == ("cup-1",)
    found = words_only.ground("the taller cup", cups)  # no height: falls back to size
    assert found.candidates == ("cup-2",) and found.confident


def test_an_ordinal_word_the_scene_cannot_compare_is_flagged(words_only: Grounder) -> None:
    found = words_only.ground("the heavier pen", DESK)
    assert found.candidates == ("pen-1",)  # one pen: nothing to compare, nothing dropped
    found = words_only.ground("the larger book", load_scene(EXAMPLES / "book-stack.yaml"))
    assert set(found.candidates) == {"book-red", "book-green", "book-blue"}
    assert not found.confident and "larger" in found.unresolved


def test_position_words_pick_rows_columns_and_layers(words_only: Grounder) -> None:
    plums = load_scene(EXAMPLES / "plum-pyramid.yaml")
    assert kept(words_only.ground("the leftmost plum", plums)) == {"p-b-00", "p-b-03", "p-b-06"}
    assert words_only.ground("the top plum", plums).candidates == ("p-t-00",)
    assert words_only.ground("the plum at the top", plums).candidates == ("p-t-00",)
    assert kept(words_only.ground("a plum in the bottom layer", plums)) == {f"p-b-0{i}" for i in range(9)}
    assert kept(words_only.ground("a plum from the middle layer", plums)) == {f"p-m-0{i}" for i in range(4)}
    assert kept(words_only.ground("the plum closest to me", plums)) == {"p-b-00", "p-b-01", "p-b-02"}
    assert kept(words_only.ground("the second plum from the left", plums)) == {"p-m-00", "p-m-02"}
    books = load_scene(EXAMPLES / "book-stack.yaml")
    assert words_only.ground("the book on top", books).candidates == ("book-blue",)
    assert words_only.ground("the bottom book", books).candidates == ("book-red",)
    assert words_only.ground("the book in the middle", books).candidates == ("book-green",)
    cups = load_scene(EXAMPLES / "four-cups.yaml")
    assert words_only.ground("the third cup from the right", cups).candidates == ("cup-2",)
    assert words_only.ground("the cup on the right", cups).candidates == ("cup-4",)


# -- relations and containers --------------------------------------------------------------------


def test_containers_and_their_contents(words_only: Grounder) -> None:
    assert words_only.ground("the grapes in the blue bowl", BOWLS).candidates == ("grapes-1",)
    assert kept(words_only.ground("the bowl with grapes in it", BOWLS)) == {"bowl-blue", "bowl-white"}
    assert words_only.ground("the grapes that are not in a bowl", BOWLS).candidates == ("grapes-3",)
    assert words_only.ground("the red grapes", BOWLS).candidates == ("grapes-2",)
    books = load_scene(EXAMPLES / "book-stack.yaml")
    assert words_only.ground("the egg in the pot", books).candidates == ("egg-1",)
    assert words_only.ground("the pot with the lid on it", books).candidates == ("pot-1",)
    found = words_only.ground("the grapes in the green bowl", BOWLS)
    assert found.candidates == () and found.reason.startswith("nothing fits") and found.confident


def test_relations_on_under_next_to_and_left_of(words_only: Grounder) -> None:
    snack = load_scene(EXAMPLES / "snack-table.yaml")
    assert words_only.ground("the apple under the toothbrush", snack).candidates == ("apple-1",)
    assert words_only.ground("the thing on the apple", snack).candidates == ("toothbrush-1",)
    assert words_only.ground("the chocolate bar next to the apple", snack).candidates == ("choc-1",)
    books = load_scene(EXAMPLES / "book-stack.yaml")
    assert words_only.ground("the book under the blue book", books).candidates == ("book-green",)
    cups = load_scene(EXAMPLES / "four-cups.yaml")
    assert words_only.ground("the cup left of cup-2", cups).candidates == ("cup-1",)


# -- vague requests ------------------------------------------------------------------------------


def test_vague_requests_through_wordnet_and_the_word_list(rules: Grounder) -> None:
    assert kept(rules.ground("something I can write with", DESK)) == {"pen-1", "pencil-1", "marker-1"}
    assert kept(rules.ground("something to cut with", DESK)) == {"scissors-1", "cutter-1", "knife-1"}
    assert kept(rules.ground("a writing implement", DESK)) == {"pen-1", "pencil-1", "marker-1"}
    drinks = {"cola-1", "lemonade-1", "coffee-1", "decaf-1", "tea-1", "water-1", "herbal-1"}
    found = rules.ground("bring me something to drink", DRINKS)
    assert kept(found) == drinks and found.confident, found.reason  # not the mug: its coffee is its own object
    assert kept(rules.ground("that caffeinated drink", DRINKS)) == {"cola-1", "coffee-1", "tea-1"}
    assert kept(rules.ground("a canned drink", DRINKS)) == {"cola-1", "lemonade-1"}
    assert kept(rules.ground("the decaffeinated coffee", DRINKS)) == {"decaf-1"}
    assert kept(rules.ground("a drink without caffeine", DRINKS)) == {
        "lemonade-1",
        "decaf-1",
        "water-1",
        "herbal-1",
    }
    assert kept(rules.ground("some fruit", BOWLS)) == {"grapes-1", "grapes-2", "grapes-3", "apple-1"}
    assert kept(rules.ground("a container", BOWLS)) == {"bowl-blue", "bowl-white"}


def test_wordnet_decides_what_the_word_list_does_not_hold(rules: Grounder, words_only: Grounder) -> None:
    odd = scene("""
name: odd
description: a pastry, a screwdriver and a cup
objects:
  - {id: strudel-1, category: strudel, position: [0, 0.4, 0.02]}
  - {id: driver-1, category: screwdriver, position: [0.1, 0.4, 0.02]}
  - {id: cup-1, category: cup, position: [0.2, 0.4, 0.05]}
""")
    found = rules.ground("something to eat", odd)
    assert found.candidates == ("strudel-1",) and found.confident  # and not the cup (a sense meaning punch)
    assert kept(rules.ground("a tool", odd)) == {"driver-1"}
    guessed = words_only.ground("something to eat", odd)
    # Without WordNet the strudel cannot be judged: it stays, marked unsure; the others are known.
    assert guessed.candidates == guessed.unsure == ("strudel-1",) and not guessed.confident
    assert set(guessed.excluded) == {"driver-1", "cup-1"}
    assert "strudel" in guessed.reason


def test_negation_a_drink_that_does_not_come_in_a_can(rules: Grounder) -> None:
    found = rules.ground("a drink that doesn't come in a can", DRINKS)
    assert kept(found) == {"coffee-1", "decaf-1", "tea-1", "water-1", "herbal-1"}
    assert found.confident
    assert kept(rules.ground("a drink that is not in a can", DRINKS)) == kept(found)
    assert kept(rules.ground("a drink that comes in a can", DRINKS)) == {"cola-1", "lemonade-1"}


def test_exclusions(words_only: Grounder) -> None:
    snack = load_scene(EXAMPLES / "snack-table.yaml")
    assert kept(words_only.ground("something to eat but not the apple", snack)) == {
        "choc-1",
        "choc-2",
        "grapes-1",
    }
    assert kept(words_only.ground("something to eat except the chocolate bars", snack)) == {
        "apple-1",
        "grapes-1",
    }
    assert kept(words_only.ground("something to eat that is not the apple", snack)) == {
        "choc-1",
        "choc-2",
        "grapes-1",
    }
    cups = load_scene(EXAMPLES / "four-cups.yaml")
    assert kept(words_only.ground("a cup that is not blue", cups)) == {"cup-2", "cup-4"}


def test_alternatives_are_united(words_only: Grounder) -> None:
    snack = load_scene(EXAMPLES / "snack-table.yaml")
    assert kept(words_only.ground("an apple or a chocolate bar", snack)) == {"apple-1", "choc-1", "choc-2"}
    assert kept(words_only.ground("an apple or a banana", snack)) == {"apple-1"}


# -- nothing fits, ambiguity, what cannot be read ------------------------------------------------


def test_nothing_fits_says_so(words_only: Grounder) -> None:
    cups = load_scene(EXAMPLES / "four-cups.yaml")
    found = words_only.ground("the red cup", cups)
    assert found.candidates == () and found.confident
    assert found.reason == "nothing fits: no cup here is red"
    found = words_only.ground("bring me a banana", load_scene(EXAMPLES / "snack-table.yaml"))
    assert found.candidates == () and found.reason == "nothing fits: nothing here is a banana"
    assert words_only.ground("the fifth cup from the left", cups).candidates == ()
    found = words_only.ground("something to drink", BOWLS)
    assert found.reason.startswith("nothing fits: nothing here is a drink; WordNet is switched off")


def test_uninterpretable_requests_list_what_was_not_understood(rules: Grounder) -> None:
    cups = load_scene(EXAMPLES / "four-cups.yaml")
    found = rules.ground("xyzzy plugh", cups)
    assert not found.confident
    assert set(found.unresolved) == {"xyzzy", "plugh"}
    assert "could not interpret" in found.reason
    # Recall first: words it cannot read leave every object a candidate it is unsure of.
    assert found.candidates == tuple(o.id for o in cups.objects) == found.unsure
    assert all("plugh" in v.reason for v in found.verdicts)


def test_words_it_cannot_use_are_flagged_but_the_rest_still_counts(words_only: Grounder) -> None:
    cups = load_scene(EXAMPLES / "four-cups.yaml")
    found = words_only.ground("the shiny blue cup", cups)
    assert kept(found) == {"cup-1", "cup-3"} and found.unresolved == ("shiny",) and not found.confident
    found = words_only.ground("the other cup", cups)
    assert "other" in found.unresolved and not found.confident
    found = words_only.ground("the wooden cup", cups)  # a known kind of word the scene says nothing about
    assert len(found.candidates) == 4 and not found.confident and "material" in found.reason


def test_ambiguous_requests_are_not_confident(words_only: Grounder) -> None:
    cups = load_scene(EXAMPLES / "four-cups.yaml")
    found = words_only.ground("bring me something", cups)
    assert len(found.candidates) == 4 and not found.confident
    assert "names nothing in particular" in found.reason
    found = words_only.ground("", cups)
    assert len(found.candidates) == 4 and not found.confident
    found = words_only.ground("the second cup", cups)  # second from which side?
    assert not found.confident and "second" in found.unresolved


# -- WordNet missing -----------------------------------------------------------------------------


def test_without_wordnet_the_word_list_answers_and_says_so(no_wordnet: Grounder) -> None:
    snack = load_scene(EXAMPLES / "snack-table.yaml")
    found = no_wordnet.ground("give me something to eat", snack)
    assert kept(found) == {"apple-1", "choc-1", "choc-2", "grapes-1"}
    assert not found.confident
    assert "apt-get install" in found.reason and "wordnet-base" in found.reason and "word list" in found.reason
    assert no_wordnet.ground(
        "bring me a cup", load_scene(EXAMPLES / "four-cups.yaml")
    ).confident  # no WordNet needed
    found = no_wordnet.ground("give me the eraser", DESK)  # the household file knows erasers
    assert found.candidates == () and found.excluded == tuple(o.id for o in DESK.objects)
    assert all("(household)" in v.reason for v in found.verdicts)
    found = no_wordnet.ground("give me the strudel", DESK)
    assert "strudel" in found.unresolved and not found.confident and found.unsure == found.candidates


def test_with_wordnet_an_unlisted_noun_is_known(rules: Grounder) -> None:
    found = rules.ground("give me the eraser", DESK)
    assert (
        found.candidates == () and found.confident and found.reason == "nothing fits: nothing here is an eraser"
    )


# -- the factory ----------------------------------------------------------------------------------


def test_make_grounder_names() -> None:
    assert isinstance(make_grounder(), RulesGrounder)
    assert make_grounder("rules").name == "rules"
    with pytest.raises(UnknownNameError, match="unknown grounder 'magic'"):
        make_grounder("magic")
    with pytest.raises(BackendConfigError, match="needs a language model"):
        make_grounder("model")


def test_groundings_are_values(words_only: Grounder) -> None:
    cups = load_scene(EXAMPLES / "four-cups.yaml")
    ground: Callable[[str, Scene], Grounding] = words_only.ground
    assert ground("a blue cup", cups) == ground("a blue cup", cups)
    with pytest.raises(AttributeError):
        ground("a blue cup", cups).candidates = ()  # type: ignore[misc]
