"""Every label of every planned question denotes exactly its option's members.

The label reader reads only the words (question text and labels) and the scene, so this
checks the words of the plans, not the planners' own bookkeeping. A seeded loop over 500
generated scenes per layout (1-60 candidates, 2-4 options) keeps it deterministic.
"""

from __future__ import annotations

import random
from dataclasses import replace

import pytest

from whichone.features.label_reader import LabelReader, QuestionWords, topic
from whichone.features.question import Question
from whichone.features.space import QuestionSpace
from whichone.features.values import FeatureContext
from whichone.generate import generate_scene
from whichone.planners import Plan, Problem, make
from whichone.planners.tree import PlanNode
from whichone.scene import Scene
from whichone.scene_io import parse_scene

SCENES_PER_LAYOUT = 500
PLANNERS = ("optimal", "greedy", "enumeration", "attr")
LAYOUTS = {  # name -> (generator layout, attribute rate)
    "line": ("line", 0.5), "grid": ("grid", 0.5), "pyramid": ("pyramid", 0.5),
    "stacks": ("stacks", 0.5), "scatter": ("scatter", 0.5), "attribute-rich": ("mixed", 1.0),
}


def questions(plan: Plan) -> list[PlanNode]:
    """Every node of the plan that asks a question."""
    out: list[PlanNode] = []
    stack = [plan.root] if plan.root is not None else []
    while stack:
        node = stack.pop()
        if node.question is not None:
            out.append(node)
            stack.extend(node.children)
    return out


def mislabelled(scene: Scene, plan: Plan, reader: LabelReader) -> list[str]:
    """Each label whose words do not denote exactly its option's members."""
    problems = []
    for node in questions(plan):
        question = node.question
        assert question is not None
        in_play = [scene.get(i) for i in node.candidates]
        words = QuestionWords.of(question)
        for index, option in enumerate(question.options):
            denoted = reader.denoted(words, index, in_play)
            if denoted != option.members:
                problems.append(f"{scene.name}, {plan.planner}: {question.text!r}: {option.label!r} holds "
                                f"{len(option.members)}, its words denote "
                                f"{'nothing definite' if denoted is None else len(denoted)}")
    return problems


@pytest.mark.parametrize("layout", list(LAYOUTS))
def test_every_label_of_every_planner_denotes_its_members(layout: str) -> None:
    generator, rate = LAYOUTS[layout]
    problems: list[str] = []
    asked = 0
    sizes: set[int] = set()
    for seed in range(SCENES_PER_LAYOUT):
        rng = random.Random(seed)
        n, k = rng.randint(1, 60), rng.randint(2, 4)
        sizes.add(n)
        scene = generate_scene(seed, n, generator, attribute_rate=rate)
        reader = LabelReader(scene, FeatureContext(scene))
        for name in PLANNERS:
            plan = make(name).plan(Problem(scene, scene.requests[0].targets, max_options=k, time_budget=0.1))
            asked += len(questions(plan))
            problems.extend(mislabelled(scene, plan, reader))
    assert not problems, "\n".join(problems[:20])
    assert asked > SCENES_PER_LAYOUT  # the plans did ask: the check ran on real questions
    assert min(sizes) <= 3 and max(sizes) >= 58


def _swap(plan: Plan, first: int, second: int) -> Plan:
    """The plan with two options of its root question trading labels."""
    assert plan.root is not None and plan.root.question is not None
    question = plan.root.question
    options = list(question.options)
    a, b = options[first], options[second]
    options[first], options[second] = replace(a, label=b.label), replace(b, label=a.label)
    swapped = Question(question.feature, question.text, tuple(options))
    return replace(plan, root=replace(plan.root, question=swapped))


@pytest.mark.parametrize("layout", ["line", "pyramid", "grid", "stacks"])
def test_a_swapped_label_is_caught(layout: str) -> None:
    scene = generate_scene(7, 12, layout)
    plan = make("optimal").plan(Problem(scene, scene.requests[0].targets, max_options=3))
    reader = LabelReader(scene)
    assert mislabelled(scene, plan, reader) == []
    assert plan.root is not None and plan.root.question is not None
    options = plan.root.question.options
    second = next(i for i, o in enumerate(options) if o.label != options[0].label)
    problems = mislabelled(scene, _swap(plan, 0, second), reader)
    assert len(problems) >= 2 and options[0].label in "".join(problems)


def test_the_audits_scenes_count_objects() -> None:
    """The issue's cases: numeric runs counted in objects; one unit per left-right question."""
    for scene, k in ((generate_scene(99382, 23, "line"), 3), (generate_scene(1, 7, "mixed"), 3),
                     (generate_scene(21, 8, "scatter", categories=["cup"], attribute_rate=0), 3)):
        reader = LabelReader(scene)
        for name in PLANNERS:
            plan = make(name).plan(Problem(scene, scene.requests[0].targets, max_options=k))
            assert mislabelled(scene, plan, reader) == []
            for node in questions(plan):
                assert node.question is not None
                if node.question.feature == "axis:x":
                    said = [set(o.label.split()) & {"column", "columns"} for o in node.question.options]
                    assert all(said) or not any(said), node.question.text  # columns or objects, not both


def test_words_not_meanings_decide() -> None:
    """The reader reads the words it is given: the same words denote the same objects
    whichever option data stands behind them."""
    scene = generate_scene(3, 5, "line", categories=["cup"], attribute_rate=0)
    reader = LabelReader(scene)
    in_play = list(scene.objects)
    words = QuestionWords("Which one from left to right: leftmost, second or third from the left or "
                          "one of the 2 on the right?",
                          ("leftmost", "second or third from the left", "one of the 2 on the right"))
    ordered = sorted(scene.objects, key=lambda o: o.x)
    assert reader.denoted(words, 0, in_play) == {ordered[0].id}
    assert reader.denoted(words, 1, in_play) == {ordered[1].id, ordered[2].id}
    assert reader.denoted(words, 2, in_play) == {ordered[3].id, ordered[4].id}
    columns = QuestionWords("Which column: the 2 left columns or the 3 right columns?",
                            ("the 2 left columns", "the 3 right columns"))
    assert reader.denoted(columns, 0, in_play) == {ordered[0].id, ordered[1].id}
    assert topic("Which row: front or back?", in_play) is not None
    assert topic("Which flavour: sweet or sour?", in_play) is None  # no object has a flavour


TIED = """
name: tied
description: Two cups side by side at the left end, one further right.
requests: [{text: a cup, targets: [a, b, c]}]
objects:
  - {id: a, category: cup, position: [0.0, 0.3, 0.05], size: 1}
  - {id: b, category: cup, position: [0.0, 0.4, 0.05], size: 1}
  - {id: c, category: cup, position: [0.3, 0.3, 0.05], size: 2}
"""


def test_words_that_count_objects_across_a_tie_denote_nothing() -> None:
    scene = parse_scene(TIED)
    reader = LabelReader(scene)
    in_play = list(scene.objects)
    words = QuestionWords("Which one from left to right: leftmost or rightmost?", ("leftmost", "rightmost"))
    assert reader.denoted(words, 0, in_play) is None  # a and b share the leftmost column
    assert reader.denoted(words, 1, in_play) == {"c"}
    columns = QuestionWords("Which column: left column or right column?", ("left column", "right column"))
    assert reader.denoted(columns, 0, in_play) == {"a", "b"}
    sizes = QuestionWords("Which one by size: the smaller size or the larger size?",
                          ("the smaller size", "the larger size"))
    assert reader.denoted(sizes, 0, in_play) == {"a", "b"}
    objects = QuestionWords("Which one by size: one of the 2 smallest or largest?",
                            ("one of the 2 smallest", "largest"))
    assert reader.denoted(objects, 0, in_play) == {"a", "b"}
    assert reader.denoted(QuestionWords("Which one by size: smallest or largest?", ("smallest", "largest")),
                          0, in_play) is None


HUES = """
name: hues
description: A blue cup, a navy cup and a red cup in a row.
requests: [{text: a cup, targets: [b, n, r]}]
objects:
  - {id: b, category: cup, position: [0.0, 0.3, 0.05], color: blue}
  - {id: n, category: cup, position: [0.1, 0.3, 0.05], color: navy}
  - {id: r, category: cup, position: [0.2, 0.3, 0.05], color: red}
"""


def test_blue_is_not_asked_while_navy_hides_in_another_colour() -> None:
    scene = parse_scene(HUES)
    space = QuestionSpace(scene, ("b", "n", "r"), max_options=2, families={"attribute"})
    splits = space.splits(space.full, distinct=False)
    asked = {tuple(o.label for o in space.question(s).options) for s in splits}
    assert ("blue", "another colour") not in asked  # a person wanting the navy cup would say blue
    assert ("navy", "another colour") in asked and ("red", "another colour") in asked
    reader = LabelReader(scene)
    in_play = list(scene.objects)
    hue = QuestionWords("Which colour: blue or red?", ("blue", "red"))  # the attr baseline's basic colours
    assert reader.denoted(hue, 0, in_play) == {"b", "n"}
    exact = QuestionWords("Which colour: blue, navy or red?", ("blue", "navy", "red"))
    assert reader.denoted(exact, 0, in_play) == {"b"}


DRINKS = """
name: drinks
description: A carton of orange juice, a mug of tea and a cup, with a tea cup beside it.
requests: [{text: a drink, targets: [j, t]}]
objects:
  - {id: j, category: orange juice, position: [0.0, 0.3, 0.05]}
  - {id: t, category: tea, position: [0.1, 0.3, 0.05], color: green}
  - {id: c, category: cup, position: [0.2, 0.3, 0.05]}
  - {id: tc, category: tea cup, position: [0.3, 0.3, 0.05]}
"""


def test_a_category_said_in_other_words_denotes_its_kind_unless_an_option_names_it() -> None:
    """A robot that read "juice" asks "tea or juice?": a person wanting the orange juice
    says juice. "Green tea" is the tea whose colour is green. But "cup or something else?"
    is no question to ask of a cup and a tea cup: "cup" would hold both."""
    scene = parse_scene(DRINKS)
    reader = LabelReader(scene)
    drinks = [scene.get("j"), scene.get("t")]
    asked = QuestionWords("Which do you mean: tea or juice?", ("tea", "juice"))
    assert reader.denoted(asked, 1, drinks) == {"j"} and reader.denoted(asked, 0, drinks) == {"t"}
    green = QuestionWords("Which do you mean: green tea or orange juice?", ("green tea", "orange juice"))
    assert reader.denoted(green, 0, drinks) == {"t"} and reader.denoted(green, 1, drinks) == {"j"}
    cups = [scene.get("c"), scene.get("tc")]
    vague = QuestionWords("Which do you mean: cup or something else?", ("cup", "something else"))
    assert reader.denoted(vague, 0, cups) == {"c", "tc"}
    exact = QuestionWords("Which do you mean: cup or tea cup?", ("cup", "tea cup"))
    assert reader.denoted(exact, 0, cups) == {"c"} and reader.denoted(exact, 1, cups) == {"tc"}
