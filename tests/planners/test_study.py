"""The study's planners on a scripted model (logic) and on the embedded SmolLM2 (real path)."""

from __future__ import annotations

import copy
import importlib.util
import json
from pathlib import Path
from typing import Any

import pytest

from whichone.bench.episodes import Episode
from whichone.bench.robot import TreeSession
from whichone.bench.scoring import play
from whichone.bench.users import OptionsUser
from whichone.errors import BackendConfigError, RequestError
from whichone.features.question import IdsIn, select
from whichone.features.values import FeatureContext
from whichone.llm import ScriptedBackend, TokenUsage
from whichone.llm.embedded import embedded_model_path
from whichone.planners import Plan, Problem, make, registered
from whichone.planners.study import FAILED, FEATURE, StudyPlanner, study_score
from whichone.planners.tree import check_plan
from whichone.scene import Request, Scene
from whichone.scene_io import load_scene

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
CUPS = load_scene(EXAMPLES / "four-cups.yaml")
SNACKS = load_scene(EXAMPLES / "snack-table.yaml")
CUP_IDS = CUPS.requests[0].targets


def node(id: int, parent: int | None, answer: str | None, objects: list[str], question: str | None = None,
         deliver: str | None = None, move_away: list[dict[str, str]] | None = None) -> dict[str, Any]:
    return {"id": id, "parent": parent, "answer": answer, "objects": objects, "question": question,
            "reason": "because", "move_away": move_away or [], "deliver": deliver}


def cups_plan() -> dict[str, Any]:
    """The study's zero-shot answer for four cups: the colour, then the size."""
    return {"nodes": [
        node(0, None, None, ["cup-1", "cup-2", "cup-3", "cup-4"], "Blue or green?"),
        node(1, 0, "blue", ["cup-1", "cup-3"], "The smaller or the larger one?"),
        node(2, 0, "green", ["cup-2", "cup-4"], "The smaller or the larger one?"),
        node(3, 1, "smaller", ["cup-1"], deliver="cup-1"),
        node(4, 1, "larger", ["cup-3"], deliver="cup-3"),
        node(5, 2, "smaller", ["cup-4"], deliver="cup-4"),
        node(6, 2, "larger", ["cup-2"], deliver="cup-2"),
    ]}


def plan_cups(backend: ScriptedBackend, name: str = "llm-zeroshot") -> Plan:
    return make(name, backend=backend).plan(Problem(CUPS, CUP_IDS, max_options=3, request="bring me a cup"))


def outcomes(plan: Plan, scene: Scene, request: int = 0) -> dict[str, str | None]:
    """Failure reason (None: success) of every episode of the request, as the benchmark plays it."""
    results = {}
    for target in scene.requests[request].targets:
        episode = Episode(scene, request, target)
        results[target] = play(episode, TreeSession(plan), OptionsUser(), "objects").failure
    return results


def with_node(plan: dict[str, Any], index: int, **changes: Any) -> dict[str, Any]:
    out = copy.deepcopy(plan)
    out["nodes"][index].update(changes)
    return out


def test_both_planners_are_registered_and_need_a_model() -> None:
    specs = {spec.name: spec for spec in registered()}
    assert {"llm-zeroshot", "llm-fewshot"} <= set(specs)
    assert "--llm" in specs["llm-fewshot"].description
    for name in ("llm-zeroshot", "llm-fewshot"):
        with pytest.raises(RequestError, match="--llm"):
            make(name)
    planner = make("llm-fewshot", backend=ScriptedBackend([]))
    assert isinstance(planner, StudyPlanner) and planner.few_shot and planner.name == "llm-fewshot"
    zero = make("llm-zeroshot", backend=ScriptedBackend([]))
    assert isinstance(zero, StudyPlanner) and not zero.few_shot


def test_a_valid_zero_shot_plan_becomes_our_plan_and_the_user_can_answer_it() -> None:
    backend = ScriptedBackend([cups_plan()], usage=[TokenUsage(900, 150)])
    plan = plan_cups(backend)
    check_plan(plan)
    assert FAILED not in plan.extra and plan.notes == ()
    assert sorted(leaf.candidates[0] for leaf, _ in plan.root.leaves()) == list(CUP_IDS)  # type: ignore[union-attr]
    assert plan.expected_questions == 2.0 and plan.max_questions == 2
    root_question = plan.root.question  # type: ignore[union-attr]
    assert root_question is not None and root_question.text == "Blue or green?"
    assert root_question.feature == FEATURE
    assert [o.label for o in root_question.options] == ["blue", "green"]
    assert root_question.options[0].meaning == IdsIn(("cup-1", "cup-3"))
    assert plan.extra["model_calls"] == 1 and plan.extra["tokens"] == 1050
    assert (plan.extra["prompt_tokens"], plan.extra["completion_tokens"]) == (900, 150)
    assert plan.extra["model_plan"] == json.loads(json.dumps(cups_plan()))
    assert outcomes(plan, CUPS) == dict.fromkeys(CUP_IDS)  # every episode succeeds
    score = study_score(plan)
    assert (score.own_leaves, score.leaf_share, score.mean_depth) == (4, 1.0, 2.0)
    (conversation,) = backend.received
    assert [m.role for m in conversation] == ["system", "user"]
    assert "cup-3: cup; color blue; size 3" in conversation[1].content


def test_malformed_output_is_re_asked_then_accepted() -> None:
    backend = ScriptedBackend(['{"nodes": [{"id": 0, "parent": nul', cups_plan()])
    plan = plan_cups(backend)
    check_plan(plan)
    assert FAILED not in plan.extra and plan.extra["model_calls"] == 2
    complaint = backend.received[1][-1]
    assert complaint.role == "user" and "not valid" in complaint.content and "JSON" in complaint.content


def test_a_structural_error_is_fed_back_and_a_corrected_plan_accepted() -> None:
    merged = copy.deepcopy(cups_plan())
    merged["nodes"] = [n for n in merged["nodes"] if n["parent"] != 2]  # green cups left as one leaf
    merged["nodes"][2]["question"] = None
    backend = ScriptedBackend([merged, cups_plan()])
    plan = plan_cups(backend)
    check_plan(plan)
    complaint = backend.received[1][-1].content
    assert "node 2 is a leaf with 2 objects (cup-2, cup-4)" in complaint


STRUCTURAL = {
    "a leaf with two objects": (with_node(cups_plan(), 3, objects=["cup-1", "cup-3"]),
                                "node 3 is a leaf with 2 objects"),
    "a dangling parent id": (with_node(cups_plan(), 6, parent=9), "node 6: parent 9 is not the id of any node"),
    "an unknown object id": (with_node(cups_plan(), 5, objects=["cup-9"], deliver="cup-9"),
                             "node 5: 'cup-9' is not an object id of the scene"),
    "a moved object that does not exist": (
        with_node(cups_plan(), 4, move_away=[{"object": "lid-1", "reason": "on top"}]),
        "node 4: 'lid-1' is not an object id of the scene"),
    "too many answers": ({"nodes": [
        node(0, None, None, list(CUP_IDS), "Which one?"),
        *(node(i, 0, f"cup {i}", [c], deliver=c) for i, c in enumerate(CUP_IDS, 1)),
    ]}, "at most 3 answers"),
    "a candidate left out": (with_node(cups_plan(), 0, objects=["cup-1", "cup-2", "cup-3"]),
                             "leaves out the candidates 'cup-4'"),
}


@pytest.mark.parametrize("case", sorted(STRUCTURAL))
def test_a_tree_that_stays_wrong_is_a_failed_plan_not_an_exception(case: str) -> None:
    wrong, words = STRUCTURAL[case]
    backend = ScriptedBackend([wrong] * 3, max_attempts=3)
    plan = plan_cups(backend)
    assert len(backend.received) == 3  # asked, then re-asked twice
    assert words in backend.received[1][-1].content
    reason = plan.extra[FAILED]
    assert isinstance(reason, str) and "3 attempt(s)" in reason and words in reason
    assert plan.notes == (f"the model's plan failed: {reason}",)
    assert plan.root is not None and plan.candidates == CUP_IDS
    assert study_score(plan).own_leaves < 4
    failures = outcomes(plan, CUPS)
    assert any(failures.values())  # the benchmark scores the broken part as failures


def test_a_merged_group_fails_only_the_episodes_that_reach_it() -> None:
    wrong = with_node(cups_plan(), 3, objects=["cup-1", "cup-3"])  # and cup-3 also under node 4
    plan = plan_cups(ScriptedBackend([wrong] * 3))
    assert FAILED in plan.extra
    failures = outcomes(plan, CUPS)
    assert failures["cup-2"] is None and failures["cup-4"] is None  # the green half is sound
    assert failures["cup-1"] == "delivered nothing"
    score = study_score(plan)
    assert score.own_leaves == 2 and score.leaf_share == 0.5 and score.mean_depth == 2.0


def test_output_that_never_parses_fails_every_episode() -> None:
    backend = ScriptedBackend(["I would ask about the colour."] * 2, max_attempts=2)
    plan = plan_cups(backend)
    assert "2 attempt(s)" in str(plan.extra[FAILED]) and "model_plan" not in plan.extra
    assert plan.root is not None and plan.root.is_leaf and plan.root.candidates == CUP_IDS
    assert plan.root.actions == ()
    assert set(outcomes(plan, CUPS).values()) == {"delivered nothing"}
    assert study_score(plan).own_leaves == 0 and study_score(plan).mean_depth is None


def test_nothing_fits_asks_no_model() -> None:
    backend = ScriptedBackend([])
    plan = make("llm-zeroshot", backend=backend).plan(Problem(SNACKS, (), request="bring me a banana"))
    assert plan.root is None and backend.received == [] and FAILED not in plan.extra


def test_occlusion_the_model_moves_the_toothbrush_first() -> None:
    answer = {"nodes": [node(0, None, None, ["apple-1"], deliver="apple-1",
                             move_away=[{"object": "toothbrush-1", "reason": "it lies on the apple"}])]}
    scene = Scene(SNACKS.name, SNACKS.description, SNACKS.objects, (Request("an apple", ("apple-1",)),))
    plan = make("llm-fewshot", backend=ScriptedBackend([answer])).plan(Problem(scene, ("apple-1",)))
    check_plan(plan)
    actions = plan.root.actions  # type: ignore[union-attr]
    assert [(a.action, a.object) for a in actions] == [("move away", "toothbrush-1"), ("deliver", "apple-1")]
    assert actions[0].reason == "it lies on the apple"
    assert outcomes(plan, scene) == {"apple-1": None}


def test_few_shot_sends_the_example_and_the_description_in_text_mode() -> None:
    backend = ScriptedBackend([cups_plan()])
    plan_cups(backend, "llm-fewshot")
    (conversation,) = backend.received
    assert [m.role for m in conversation] == ["system", "user", "assistant", "user"]
    assert "toothbrush-7" in conversation[2].content
    assert conversation[-1].content.startswith("Description: Four cups stand in a row")


def test_ids_in_picks_the_listed_objects_among_those_in_play() -> None:
    context = FeatureContext(CUPS)
    in_play = [CUPS.get("cup-1"), CUPS.get("cup-2")]
    assert select(IdsIn(("cup-2", "cup-3")), in_play, context) == frozenset({"cup-2"})
    assert select(IdsIn(()), in_play, context) == frozenset()


def test_the_embedded_smollm2_returns_a_plan_without_raising() -> None:
    if importlib.util.find_spec("llama_cpp") is None:
        pytest.skip("llama-cpp-python is not installed; install with scripts/install-local-model.sh")
    try:
        model = embedded_model_path()
    except BackendConfigError as error:
        pytest.skip(f"embedded model package not installed ({error})")
    from whichone.llm.local import local_backend

    two = Scene("two-cups", "", CUPS.objects[:2])
    # one attempt of 32 tokens on one thread: SmolLM2 (135M) is expected to fail, quickly
    backend = local_backend(model, max_tokens=32, n_threads=1, max_attempts=1)
    try:
        plan = make("llm-zeroshot", backend=backend).plan(Problem(two, ("cup-1", "cup-2"), request="a cup"))
    finally:
        backend.close()
    assert isinstance(plan, Plan) and plan.candidates == ("cup-1", "cup-2")
    if FAILED in plan.extra:
        assert isinstance(plan.extra[FAILED], str) and plan.extra[FAILED]
        assert plan.notes[0].startswith("the model's plan failed")
    else:
        check_plan(plan)
    assert plan.extra["model_calls"] == 1
    assert isinstance(plan.extra["prompt_tokens"], int) and plan.extra["prompt_tokens"] > 500
