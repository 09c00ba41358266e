"""A container of something uncounted is one object with two names, written either way.

The scene format (docs/scenes.md) lets a file call a jar of honey `category: jar, contents: honey` or
`category: honey, container: jar`, and a pot of soup may hold its soup as an object of its
own. The robot reads "a jar of honey" one way; the text-mode judge and the simulated user
must take "the jar" and "the honey" to mean the same object whichever way the file wrote
it, and the answers that single out the pot single out the soup in it.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from whichone.bench.report import to_json
from whichone.bench.runner import BenchConfig, run_bench
from whichone.bench.users import meant_option
from whichone.features.label_reader import LabelReader, QuestionWords
from whichone.features.question import Option, Question, ValueIn, select
from whichone.features.values import FeatureContext
from whichone.scene_io import parse_scene

DESCRIPTION = "A red can of cola, a white cup of coffee, a green mug of tea and a yellow can of lemonade."

CATEGORY_IS_THE_CONTENTS = f"""
name: drinks-by-contents
description: "{DESCRIPTION}"
requests:
  - {{text: "something to drink", targets: [cola-1, coffee-1, tea-1, lemonade-1]}}
  - {{text: "the cola", targets: [cola-1]}}
objects:
  - {{id: cola-1, category: cola, position: [-0.2, 0.4, 0.06], container: can, color: red}}
  - {{id: coffee-1, category: coffee, position: [-0.1, 0.4, 0.05], container: cup, color: white}}
  - {{id: tea-1, category: tea, position: [0.0, 0.4, 0.05], container: mug, color: green}}
  - {{id: lemonade-1, category: lemonade, position: [0.1, 0.4, 0.06], container: can, color: yellow}}
"""

CATEGORY_IS_THE_CONTAINER = f"""
name: drinks-by-container
description: "{DESCRIPTION}"
requests:
  - {{text: "something to drink", targets: [cola-1, coffee-1, tea-1, lemonade-1]}}
  - {{text: "the cola", targets: [cola-1]}}
objects:
  - {{id: cola-1, category: can, position: [-0.2, 0.4, 0.06], contents: cola, color: red}}
  - {{id: coffee-1, category: cup, position: [-0.1, 0.4, 0.05], contents: coffee, color: white}}
  - {{id: tea-1, category: mug, position: [0.0, 0.4, 0.05], contents: tea, color: green}}
  - {{id: lemonade-1, category: can, position: [0.1, 0.4, 0.06], contents: lemonade, color: yellow}}
"""

CONTENTS_AS_OBJECTS = """
name: pots-with-soup-inside
description: >
  Two pots with lids stand in a row: a red pot of soup on the left and a black pot of rice
  on the right. Each pot has a lid of its own colour.
requests:
  - {text: "something to eat", targets: [soup-1, rice-1]}
  - {text: "the rice", targets: [rice-1]}
objects:
  - {id: pot-1, category: pot, position: [-0.2, 0.4, 0.06], color: red}
  - {id: lid-1, category: lid, position: [-0.2, 0.4, 0.125], rests_on: pot-1, color: red}
  - {id: soup-1, category: soup, position: [-0.2, 0.4, 0.04], in: pot-1}
  - {id: pot-2, category: pot, position: [0.2, 0.4, 0.06], color: black}
  - {id: lid-2, category: lid, position: [0.2, 0.4, 0.125], rests_on: pot-2, color: black}
  - {id: rice-1, category: rice, position: [0.2, 0.4, 0.04], in: pot-2}
"""


@pytest.mark.parametrize("text", [CATEGORY_IS_THE_CONTENTS, CATEGORY_IS_THE_CONTAINER, CONTENTS_AS_OBJECTS])
@pytest.mark.parametrize("answers", ["options", "free"])
def test_text_mode_succeeds_whichever_name_the_file_gives(text: str, answers: str, tmp_path: Path) -> None:
    (tmp_path / "scene.yaml").write_text(text)
    config = BenchConfig(planners=("optimal",), mode="text", answers=answers, grounding="rules")
    data = to_json(run_bench([tmp_path], config))
    failed = [(e["request"], e["target"], e["failure"]) for e in data["episodes"] if not e["success"]]
    assert not failed
    assert len(data["episodes"]) >= 3


def test_a_label_denotes_the_container_by_either_name() -> None:
    scene = parse_scene(CATEGORY_IS_THE_CONTENTS, source="drinks.yaml")
    words = QuestionWords("Which do you mean: can, cup or something else?", ("can", "cup", "something else"))
    reader = LabelReader(scene)
    objects = list(scene.objects)
    assert reader.denoted(words, 0, objects) == {"cola-1", "lemonade-1"}
    assert reader.denoted(words, 1, objects) == {"coffee-1"}
    assert reader.denoted(words, 2, objects) == {"tea-1"}


def test_a_meaning_made_on_another_reading_picks_by_either_name() -> None:
    by_container = parse_scene(CATEGORY_IS_THE_CONTAINER, source="drinks.yaml")
    context = FeatureContext(by_container)
    cola = ValueIn(feature="category", values=("cola",))
    assert select(cola, by_container.objects, context, foreign=True) == {"cola-1"}
    # on the robot's own reading a category is only its category
    assert select(cola, by_container.objects, context) == frozenset()
    by_contents = parse_scene(CATEGORY_IS_THE_CONTENTS, source="drinks.yaml")
    cans = ValueIn(feature="category", values=("can",))
    picked = select(cans, by_contents.objects, FeatureContext(by_contents), foreign=True)
    assert picked == {"cola-1", "lemonade-1"}


def test_the_user_who_wants_the_soup_answers_with_its_pot() -> None:
    scene = parse_scene(CONTENTS_AS_OBJECTS, source="pots.yaml")
    context = FeatureContext(scene)
    question = Question(feature="attr:color", text="Which colour: red or black?", options=tuple(
        Option(label=colour, members=frozenset({pot}), meaning=ValueIn(feature="attr:color", values=(colour,)))
        for colour, pot in (("red", "pot-1"), ("black", "pot-2"))
    ))
    pots = [scene.get("pot-1"), scene.get("pot-2")]
    assert meant_option(question, pots, scene.get("rice-1"), context, foreign=True) == 1
    assert meant_option(question, pots, scene.get("soup-1"), context, foreign=True) == 0
