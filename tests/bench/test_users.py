"""Simulated users read the labels' words, not the options' meanings.

In options mode the bench scores 100% for every planner only because each label is true
of its members; swap the words (left for right, smallest for largest) and the same user
fails, with a failure of its own kind. The free user says true things in its own words.
"""

from __future__ import annotations

import json
import random
from collections.abc import Callable
from pathlib import Path

import pytest

from whichone.bench.episodes import Episode
from whichone.bench.report import to_json
from whichone.bench.robot import TreeSession
from whichone.bench.runner import BenchConfig, run_bench
from whichone.bench.scoring import play
from whichone.bench.users import LABEL_MISFIT, NONE_OF_THOSE, FreeUser, NoAnswer, OptionsUser, UserAnswer
from whichone.features.question import Option, Question
from whichone.features.space import QuestionSpace
from whichone.features.values import FeatureContext
from whichone.generate import LAYOUTS, generate_scene
from whichone.phrasing import labels
from whichone.planners import Problem, make
from whichone.scene_io import load_scene, scene_to_data

ROOT = Path(__file__).resolve().parents[2]
SETS = [ROOT / "benchmarks" / "scenes", ROOT / "examples"]
PLANNERS = ("optimal", "greedy", "enumeration", "attr")
PYRAMID = load_scene(ROOT / "examples" / "plum-pyramid.yaml")


def test_options_answers_succeed_for_every_planner_through_the_words() -> None:
    data = to_json(run_bench(SETS, BenchConfig(planners=PLANNERS, answers="options")))
    for name in PLANNERS:
        assert data["planners"][name]["success_rate"] == 1.0, name
        assert data["planners"][name]["label_misfits"] == 0
    assert data["planners"]["optimal"]["episodes"] > 150


def _mirrored(write: Callable[..., str]) -> Callable[..., str]:
    """A label writer that names the other end: left for right, smallest for largest."""
    def swapped(name: str, first: int, last: int, levels: int, objects: bool) -> str:
        return write(name, levels - 1 - last, levels - 1 - first, levels, objects)
    return swapped


def test_swapped_words_make_the_options_user_fail(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(labels, "axis_run_label", _mirrored(labels.axis_run_label))
    monkeypatch.setattr(labels, "number_run_label", _mirrored(labels.number_run_label))
    data = to_json(run_bench(SETS, BenchConfig(planners=("optimal", "greedy"), answers="options")))
    for name in ("optimal", "greedy"):
        figures = data["planners"][name]
        assert figures["success_rate"] < 0.8
        assert figures["label_misfits"] > 0
    failures = {e["failure"] for e in data["episodes"] if not e["success"]}
    assert LABEL_MISFIT in failures


def _root(scene_questions: QuestionSpace, feature: str, size: int) -> Question:
    return next(scene_questions.question(s) for s in scene_questions.splits(scene_questions.full)
                if s.feature == feature and len(s.parts) == size)


def test_a_label_that_misses_the_target_is_its_own_failure() -> None:
    space = QuestionSpace(PYRAMID, PYRAMID.requests[0].targets, max_options=3)
    question = _root(space, "layer", 3)
    bottom, middle, top = question.options
    wrong = Question(question.feature, question.text, (Option(top.label, bottom.members, bottom.meaning),
                                                       middle, Option(bottom.label, top.members, top.meaning)))
    context = FeatureContext(PYRAMID)
    in_play = [PYRAMID.get(i) for i in sorted(question.candidates)]
    target = PYRAMID.get("p-t-00")
    assert OptionsUser().answer(question, in_play, target, context) == UserAnswer(2, "top layer", 2)
    # The words "bottom layer" now stand on the option holding the top plum: the user
    # reads "top layer" as true of its target and picks it, but that option is the bottom one.
    assert OptionsUser().answer(wrong, in_play, target, context) == UserAnswer(0, "top layer", 0)
    # Labels no words can hold: the user gives up, and says why.
    blank = Question(question.feature, question.text,
                     tuple(Option("second layer from the top", o.members, o.meaning) for o in question.options))
    assert OptionsUser().answer(blank, in_play, target, context) == NoAnswer(LABEL_MISFIT)
    free = FreeUser(seed=3).answer(blank, in_play, target, context)
    assert isinstance(free, UserAnswer) and free.text == NONE_OF_THOSE and free.meant is None
    episode = Episode(PYRAMID, 0, "p-t-00")
    plan = make("optimal").plan(Problem(PYRAMID, PYRAMID.requests[0].targets))
    assert play(episode, TreeSession(plan), OptionsUser(), "objects").success


def test_free_answers_are_the_users_own_true_words() -> None:
    """Every kind of ordered label is answered in the user's words, not by repeating it."""
    context = FeatureContext(PYRAMID)
    space = QuestionSpace(PYRAMID, PYRAMID.requests[0].targets, max_options=3)
    said: set[str] = set()
    for seed in range(6):
        for split in space.splits(space.full):
            if split.feature not in ("layer", "axis:x", "axis:y"):
                continue
            question = space.question(split)
            in_play = [PYRAMID.get(i) for i in sorted(question.candidates)]
            for target in in_play:
                answer = FreeUser(seed=seed).answer(question, in_play, target, context)
                assert isinstance(answer, UserAnswer) and answer.option is None
                assert answer.meant is not None and target.id in question.options[answer.meant].members
                said.add(answer.text)
                assert answer.text not in {o.label for o in question.options}
    assert any("from the" in text for text in said)  # places counted from an end, in its words
    assert any("one of the ones" in text or "middle ones" in text for text in said)  # and groups


def test_free_user_robot_dialogue_reaches_every_target() -> None:
    data = to_json(run_bench(SETS, BenchConfig(planners=("optimal",), answers="free")))
    assert data["planners"]["optimal"]["success_rate"] == 1.0



def test_free_dialogue_reaches_every_target_on_generated_scenes(tmp_path: Path) -> None:
    """Beyond the hand-written sets: every layout, 3-25 objects, attributes or none, so the
    user words ranks the sets above never need ("one of the 2nd smallest size")."""
    for seed in range(36):
        rng = random.Random(seed + 1000)
        scene = generate_scene(seed + 1000, rng.randint(3, 25), LAYOUTS[seed % len(LAYOUTS)],
                               attribute_rate=rng.choice([0.0, 0.5, 1.0]))
        data = scene_to_data(scene)
        data["name"] = f"generated-{seed}"
        (tmp_path / f"generated-{seed}.json").write_text(json.dumps(data), encoding="utf-8")
    result = to_json(run_bench([tmp_path], BenchConfig(planners=("optimal", "greedy"), answers="free")))
    assert result["skipped"] == []
    for name in ("optimal", "greedy"):
        assert result["planners"][name]["episodes"] > 400
        failed = [(e["scene"], e["target"], e["failure"]) for e in result["episodes"]
                  if e["planner"] == name and not e["success"]]
        assert not failed, failed[:5]
