"""Options answers with rules grounding: the robot asks before handing over what it could not judge."""

from __future__ import annotations

from whichone.bench.episodes import Episode
from whichone.bench.runner import BenchConfig, RobotPlan, make_session
from whichone.bench.scoring import play
from whichone.bench.users import OptionsUser
from whichone.planners import Problem, make
from whichone.scene_io import parse_scene

DESK = """
name: desk
description: a roll of tape, a stapler and a ruler
requests: [{text: something to hold these pages together, targets: [stapler-1]}]
objects:
  - {id: tape-1, category: tape, position: [-0.2, 0.4, 0.03]}
  - {id: stapler-1, category: stapler, position: [0.0, 0.4, 0.04]}
  - {id: ruler-1, category: ruler, position: [0.2, 0.4, 0.01]}
"""


def _robot(unsure: tuple[str, ...]) -> RobotPlan:
    scene = parse_scene(DESK)
    plan = make("optimal").plan(Problem(scene=scene, candidates=("tape-1",)))
    return RobotPlan(plan, scene, scene.requests[0].text, 0.0, held_back=("stapler-1", "ruler-1"),
                     unsure=unsure, grounding="could not tell whether a tape holds pages")


def test_a_lone_unsure_candidate_is_asked_about_and_a_no_brings_back_what_was_left_out() -> None:
    """The one candidate grounding kept without judging it is not handed over unasked: the
    person picks "another one", and the stapler grounding had left out is found."""
    robot = _robot(unsure=("tape-1",))
    config = BenchConfig(planners=("optimal",), grounding="rules", answers="options")
    scene = parse_scene(DESK)
    outcome = play(Episode(scene, 0, "stapler-1"), make_session(robot, config), OptionsUser(), "objects")
    assert outcome.success, outcome
    assert outcome.dialogue[0][0].startswith("Is it this one?")
    assert outcome.delivered == "stapler-1"

