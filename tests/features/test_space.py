"""The question space: every split is valid, meanings agree with masks, labels read well."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from whichone.errors import RequestError
from whichone.features.question import select
from whichone.features.space import QuestionSpace, bits
from whichone.generate import LAYOUTS, generate_scene
from whichone.scene_io import load_scene, parse_scene

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def test_every_split_partitions_the_set_into_two_to_k_parts() -> None:
    scene = load_scene(EXAMPLES / "plum-pyramid.yaml")
    space = QuestionSpace(scene, scene.requests[0].targets, max_options=3)
    for split in space.splits(space.full):
        assert 2 <= len(split.parts) <= 3
        assert all(part for part in split.parts)
        union = 0
        for part in split.parts:
            assert union & part == 0
            union |= part
        assert union == space.full


def test_no_split_for_one_candidate() -> None:
    scene = load_scene(EXAMPLES / "four-cups.yaml")
    space = QuestionSpace(scene, ("cup-1",))
    assert space.splits(space.full) == []


def test_cups_questions_have_person_labels() -> None:
    scene = load_scene(EXAMPLES / "four-cups.yaml")
    space = QuestionSpace(scene, scene.requests[0].targets, max_options=3)
    texts = {space.question(s).text for s in space.splits(space.full)}
    assert "Which colour: blue or green?" in texts
    assert "Which one by size: smaller or larger?" not in texts  # four sizes, not two
    labels = {tuple(o.label for o in space.question(s).options) for s in space.splits(space.full)
              if s.feature == "axis:x" and len(s.parts) == 3}
    # (leftmost, second, the 2 on the right) splits as (smallest, the middle 2, largest) does:
    # the size question is kept, being more natural; the mirror image has no twin.
    assert labels == {("one of the 2 on the left", "second from the right", "rightmost")}


def test_pyramid_layer_question() -> None:
    scene = load_scene(EXAMPLES / "plum-pyramid.yaml")
    space = QuestionSpace(scene, scene.requests[0].targets, max_options=3)
    layer = [space.question(s) for s in space.splits(space.full)
             if s.feature == "layer" and len(s.parts) == 3]
    assert len(layer) == 1
    assert [o.label for o in layer[0].options] == ["bottom layer", "middle layer", "top layer"]
    assert [len(o.members) for o in layer[0].options] == [9, 4, 1]


TWO_APPLES = """
name: two-apples
description: Two apples; a toothbrush lies on one of them, a plate is next to the other.
requests: [{text: an apple, targets: [a1, a2]}]
objects:
  - {id: a1, category: apple, position: [0.0, 0.4, 0.04]}
  - {id: a2, category: apple, position: [0.3, 0.4, 0.04], in: bowl}
  - {id: brush, category: toothbrush, position: [0.0, 0.4, 0.09], rests_on: a1}
  - {id: bowl, category: bowl, position: [0.3, 0.4, 0.03], color: blue}
  - {id: plate, category: plate, position: [0.42, 0.4, 0.01]}
"""


def test_relations_name_the_other_object() -> None:
    scene = parse_scene(TWO_APPLES)
    space = QuestionSpace(scene, ("a1", "a2"), max_options=3, families={"relation"})
    # For two candidates all three split alike: only the most natural is kept ...
    assert [s.feature for s in space.splits(space.full)] == ["support"]
    # ... but each can be asked.
    every = space.splits(space.full, distinct=False)
    questions = {s.feature: space.question(s) for s in every}
    assert questions["under:brush"].text == "Is it the one under the toothbrush?"
    assert [o.label for o in questions["under:brush"].options] == [
        "under the toothbrush", "not under the toothbrush"]
    assert {o.label for o in questions["support"].options} == {"on the table", "in the bowl"}
    assert questions["next_to:plate"].options[0].label == "next to the plate"


def test_bad_arguments_are_refused() -> None:
    scene = load_scene(EXAMPLES / "four-cups.yaml")
    with pytest.raises(RequestError, match="max_options"):
        QuestionSpace(scene, ("cup-1", "cup-2"), max_options=1)
    with pytest.raises(RequestError, match="cup-9"):
        QuestionSpace(scene, ("cup-1", "cup-9"))
    with pytest.raises(RequestError, match="families"):
        QuestionSpace(scene, ("cup-1", "cup-2"), families={"telepathy"})


def test_pruned_generation_keeps_exactly_the_cheap_splits() -> None:
    scene = generate_scene(3, 25, "grid")
    space = QuestionSpace(scene, scene.requests[0].targets, max_options=3)
    costs = list(range(space.n + 1))  # any cost table will do for the filter
    everything = space.splits(space.full)
    n = space.n
    for below in (n + 20, n + 24, n + 30):
        pruned = space.splits(space.full, costs, below)
        expected = {frozenset(s.parts) for s in everything
                    if n + sum(costs[p.bit_count()] for p in s.parts) < below}
        assert {frozenset(s.parts) for s in pruned} == expected


@settings(max_examples=40, deadline=None)
@given(
    seed=st.integers(0, 10_000),
    n=st.integers(2, 18),
    layout=st.sampled_from(LAYOUTS),
    k=st.integers(2, 4),
    subset_seed=st.integers(0, 1000),
)
def test_option_meanings_select_exactly_the_option_members(
    seed: int, n: int, layout: str, k: int, subset_seed: int
) -> None:
    """Meaning-as-data agrees with the planner's masks, relative to the set in play."""
    scene = generate_scene(seed, n, layout)
    space = QuestionSpace(scene, scene.requests[0].targets, max_options=k)
    import random

    rng = random.Random(subset_seed)
    mask = space.full
    if n > 3:
        mask = sum(1 << i for i in rng.sample(range(n), rng.randint(2, n)))
    in_play = [space.objects[i] for i in bits(mask)]
    for split in space.splits(mask):
        question = space.question(split)
        assert len(question.options) == len(split.parts) <= k
        for option in question.options:
            assert option.label
            assert select(option.meaning, in_play, space.context) == option.members


def test_assumed_colours_are_not_asked_as_basic_colours_either() -> None:
    """Text mode: the reader assumed which cup is blue, so neither the colour nor the
    attr baseline's basic colour (computed from it) may be asked; the size still may."""
    scene = load_scene(EXAMPLES / "four-cups.yaml")
    families = {"attribute", "basic_color", "ordinal"}
    asked = QuestionSpace(scene, scene.requests[0].targets, families=families)
    assert {"attr:color", "basic_color"} <= {s.feature for s in asked.splits(asked.full, distinct=False)}
    space = QuestionSpace(scene, scene.requests[0].targets, families=families, avoid=iter(["attr:color"]))
    features = {s.feature for s in space.splits(space.full, distinct=False)}
    assert features and not features & {"attr:color", "basic_color"}


DRINKS = """
name: gym-drinks
description: A bottle, a water bottle, a can and a tube of gel.
requests: [{text: a drink, targets: [bottle-1, bottle-2, can-1, tube-1]}]
objects:
  - {id: bottle-1, category: bottle, position: [0.0, 0.4, 0.1]}
  - {id: bottle-2, category: water bottle, position: [0.2, 0.4, 0.1]}
  - {id: can-1, category: can, position: [0.4, 0.4, 0.06]}
  - {id: tube-1, category: tube, position: [0.6, 0.4, 0.02]}
"""


def test_a_head_noun_is_not_offered_while_its_compound_is_left_to_something_else() -> None:
    """'Bottle, can or something else?' is true of the water bottle twice over: a person
    wanting it says 'bottle'. The head is named only with every kind it names."""
    scene = parse_scene(DRINKS)
    space = QuestionSpace(scene, scene.requests[0].targets, max_options=3, families={"category"})
    options = [tuple(o.label for o in space.question(s).options)
               for s in space.splits(space.full, distinct=False)]
    assert options  # the category is still asked
    for labels in options:
        if "something else" in labels:
            assert "bottle" not in labels or "water bottle" in labels, labels
