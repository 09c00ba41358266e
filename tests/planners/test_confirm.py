"""A lone candidate grounding could not judge is asked about in the plan, as in the dialogue."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from whichone.pipeline import PlanSettings, plan_for, plan_from_text
from whichone.planners import Problem, make
from whichone.planners.confirm import asks_first
from whichone.scene_io import parse_scene

KITCHEN_TEXT = """
name: baking
description: a carton of eggs, a whisk and a white bowl
requests:
  - {text: some flour please, targets: []}
objects:
  - {id: eggs-1, category: egg carton, position: [0.0, 0.4, 0.05]}
  - {id: whisk-1, category: whisk, position: [0.1, 0.4, 0.02]}
  - {id: bowl-1, category: bowl, position: [0.2, 0.4, 0.04], color: white}
"""
KITCHEN = parse_scene(KITCHEN_TEXT, source="<test>")


def test_a_lone_unsure_candidate_is_asked_about_and_no_goes_on_over_what_was_left_out() -> None:
    planner = make("optimal")
    problem = Problem(scene=KITCHEN, candidates=("eggs-1",), unsure=frozenset({"eggs-1"}))
    plan = asks_first(planner.plan(problem), problem, ["whisk-1", "bowl-1"], planner)
    assert plan.root is not None and plan.root.question is not None
    assert plan.root.question.feature == "point:eggs-1" and "Is it this one?" in plan.root.question.text
    yes, no = plan.root.children
    assert yes.is_leaf and yes.actions[-1].object == "eggs-1"
    assert set(no.candidates) == {"whisk-1", "bowl-1"} and no.question is not None
    assert plan.candidates == ("eggs-1", "whisk-1", "bowl-1")


def test_one_that_fits_or_nothing_left_out_is_delivered_as_planned() -> None:
    planner = make("optimal")
    fits = Problem(scene=KITCHEN, candidates=("eggs-1",))
    plan = planner.plan(fits)
    assert asks_first(plan, fits, ["whisk-1", "bowl-1"], planner) is plan
    unsure = Problem(scene=KITCHEN, candidates=("eggs-1",), unsure=frozenset({"eggs-1"}))
    plan = planner.plan(unsure)
    assert asks_first(plan, unsure, [], planner) is plan


def test_the_grounded_plan_asks_before_handing_over_what_grounding_could_not_judge() -> None:
    settings = PlanSettings(grounder="rules")
    raw = plan_for(KITCHEN, "some flour please", settings, confirm=False)
    assert raw.grounding.unsure == ("eggs-1",) and raw.plan.root is not None
    assert raw.plan.root.is_leaf  # the plan as grounding gave it (the bench's dialogue asks itself)
    asked = plan_for(KITCHEN, "some flour please", settings)
    assert asked.plan.root is not None and asked.plan.root.question is not None  # the library's default
    assert asked.plan.root.question.feature == "point:eggs-1"


def test_the_text_plan_asks_before_handing_over_what_grounding_could_not_judge() -> None:
    grounded = plan_from_text("A big pot with the lid, inside is soup.", "the soup",
                              PlanSettings(grounder="rules"))
    root = grounded.plan.root
    assert grounded.grounding.unsure and grounded.grounding.candidates == grounded.grounding.unsure
    assert root is not None and root.question is not None and root.question.feature.startswith("point:")


def _plan(path: Path, *more: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "whichone.cli", "plan", str(path), "--request",
                           "some flour please", "--grounding", "rules", *more],
                          capture_output=True, text=True, check=False, timeout=300)


def test_whichone_plan_with_rules_grounding_asks_is_it_this_one(tmp_path: Path) -> None:
    path = tmp_path / "baking.yaml"
    path.write_text(KITCHEN_TEXT)
    done = _plan(path)
    assert done.returncode == 0, done.stderr
    assert "Is it this one? (pointing at eggs-1)" in done.stdout and "this one -> deliver eggs-1" in done.stdout
    data = json.loads(_plan(path, "--format", "json").stdout)
    assert data["expected_questions"] >= 1
