"""The study's prompts: instructions, templates, the worked example, the scene in words."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from whichone.llm.backend import json_schema_for
from whichone.planners.study import build_root, checked_schema, tree_problems
from whichone.planners.study_prompts import (
    EXAMPLE_CANDIDATES,
    EXAMPLE_PLAN,
    EXAMPLE_REQUEST,
    EXAMPLE_SCENE,
    INSTRUCTIONS,
    ActionPlan,
    object_words,
    scene_words,
    study_messages,
)
from whichone.planners.tree import Plan, check_plan
from whichone.scene_io import load_scene

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
CUPS = load_scene(EXAMPLES / "four-cups.yaml")
SNACKS = load_scene(EXAMPLES / "snack-table.yaml")
CUP_IDS = CUPS.requests[0].targets


def test_the_worked_example_is_a_sound_plan_that_clears_the_apple() -> None:
    assert tree_problems(EXAMPLE_PLAN, EXAMPLE_SCENE, EXAMPLE_CANDIDATES, 2) == []
    root = build_root(EXAMPLE_PLAN, EXAMPLE_SCENE, EXAMPLE_CANDIDATES, 2)
    plan = Plan("example", EXAMPLE_CANDIDATES, 2, root)
    check_plan(plan)
    apple_leaf = next(leaf for leaf, _ in plan.root.leaves() if leaf.candidates == ("apple-7",))  # type: ignore[union-attr]
    moved = tuple(a.object for a in apple_leaf.actions if a.action == "move away")
    assert moved == EXAMPLE_SCENE.blockers("apple-7") == ("toothbrush-7",)
    assert "something to eat" in EXAMPLE_REQUEST
    # a vague request: the candidates are of two kinds, and the toothbrush is not one
    kinds = {EXAMPLE_SCENE.get(c).category for c in EXAMPLE_CANDIDATES}
    assert kinds == {"apple", "chocolate bar"}


def test_few_shot_adds_the_worked_example_and_zero_shot_does_not() -> None:
    zero = study_messages(CUPS, "bring me a cup", CUP_IDS, few_shot=False, max_options=3)
    few = study_messages(CUPS, "bring me a cup", CUP_IDS, few_shot=True, max_options=3)
    assert [m.role for m in zero] == ["system", "user"]
    assert [m.role for m in few] == ["system", "user", "assistant", "user"]
    assert few[0] == zero[0] and few[-1] == zero[-1]
    assert ActionPlan.model_validate_json(few[2].content) == EXAMPLE_PLAN
    assert "toothbrush-7" in few[1].content and EXAMPLE_REQUEST in few[1].content
    everything_zero = "\n".join(m.content for m in zero)
    assert "toothbrush" not in everything_zero and "chocolate" not in everything_zero


def test_instructions_name_the_three_actions_and_both_templates() -> None:
    text = study_messages(CUPS, "bring me a cup", CUP_IDS, few_shot=False, max_options=4)[0].content
    for action in ("<ask> <question>", "<move away> <object>", "<deliver> <object>"):
        assert action in text
    assert "Template 1, the action plan" in text and "Template 2, the decision tree" in text
    assert '{"nodes": [' in text and "2 to 4 answers" in text
    assert "{max_options}" in INSTRUCTIONS and "{max_options}" not in text


def test_the_scene_is_told_in_words_with_relations() -> None:
    apple = object_words(SNACKS.get("apple-1"), SNACKS)
    assert apple.startswith("apple-1: apple; color red; 20 cm left, 40 cm back, 4 cm up")
    assert "on the table" in apple and "under toothbrush-1" in apple
    assert "on apple-1" in object_words(SNACKS.get("toothbrush-1"), SNACKS)
    grapes = object_words(SNACKS.get("grapes-1"), SNACKS)
    assert "inside cup-1" in grapes and "on the table" not in grapes
    assert "3 cm right" in object_words(SNACKS.get("choc-2"), SNACKS)
    text = scene_words(SNACKS, "give me something to eat", ("apple-1", "grapes-1"))
    assert text.count("\n- ") == len(SNACKS.objects)
    assert "Request: 'give me something to eat'" in text
    assert text.endswith("Candidates (the objects that fit the request): apple-1, grapes-1")


def test_the_description_is_told_only_when_there_is_one() -> None:
    with_text = scene_words(CUPS, "bring me a cup", CUP_IDS)
    assert with_text.startswith("Description: Four cups stand in a row on the table.")
    without = scene_words(replace(CUPS, description=""), "bring me a cup", CUP_IDS)
    assert "Description" not in without
    few = study_messages(replace(CUPS, description=""), "a cup", CUP_IDS, few_shot=True, max_options=3)
    assert "Description" not in few[1].content  # the example looks like the real question
    few_text = study_messages(CUPS, "a cup", CUP_IDS, few_shot=True, max_options=3)
    assert few_text[1].content.startswith("Description: A toothbrush lies on top of an apple.")


def test_the_schema_is_flat_and_does_not_depend_on_the_scene() -> None:
    plain = json_schema_for(ActionPlan)  # raises on a recursive schema
    assert set(plain["$defs"]) == {"Node", "MoveAway"}
    assert "parent" in plain["$defs"]["Node"]["properties"]
    for scene, ids in ((CUPS, CUP_IDS), (SNACKS, ("apple-1",))):
        assert json_schema_for(checked_schema(scene, ids, 3)) == plain
    assert plain["title"] == "ActionPlan" and "flat list of nodes" in plain["description"]
