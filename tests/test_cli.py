"""The command line, run as a user runs it: a subprocess, exit codes, output."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from whichone.scene_io import load_scene

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"


def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "whichone.cli", *args], capture_output=True,
                          text=True, cwd=ROOT, timeout=120, check=False)


def test_plan_json_fields() -> None:
    result = run("plan", str(EXAMPLES / "plum-pyramid.yaml"), "--request", "bring me a plum",
                 "--planner", "optimal", "--max-options", "3", "--format", "json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    assert {"planner", "candidates", "expected_questions", "max_questions", "lower_bound",
            "proven_optimal", "action_plan", "decision_tree", "nodes"} <= set(data)
    assert data["planner"] == "optimal" and len(data["candidates"]) == 14
    assert abs(data["expected_questions"] - 36 / 14) < 1e-6
    for node in data["nodes"]:
        assert {"id", "parent", "label", "question", "candidates"} <= set(node)
        if node["question"] is None:
            assert node["actions"][-1]["action"] == "deliver"


def test_plan_text_by_index_with_two_options() -> None:
    result = run("plan", str(EXAMPLES / "four-cups.yaml"), "--request-index", "0",
                 "--max-options", "2")
    assert result.returncode == 0, result.stderr
    assert "2.000 expected questions, 2 at most" in result.stdout


def test_planners_lists_every_planner() -> None:
    result = run("planners")
    assert result.returncode == 0
    names = [line.split()[0] for line in result.stdout.splitlines()]
    assert {"optimal", "greedy", "enumeration", "attr"} <= set(names)


def test_demo_plans_every_example_from_text() -> None:
    result = run("demo", str(EXAMPLES))
    assert result.returncode == 0, result.stderr
    scenes = [load_scene(p) for p in sorted(EXAMPLES.glob("*.yaml"))]
    assert result.stdout.count("== ") == len(scenes)
    assert result.stdout.count("Request: ") == sum(len(s.requests) for s in scenes)
    assert result.stdout.count("Description: ") == len(scenes)


def test_demo_objects_mode() -> None:
    result = run("demo", str(EXAMPLES / "plum-pyramid.yaml"), "--mode", "objects")
    assert result.returncode == 0, result.stderr
    assert "2.571 expected questions" in result.stdout


def test_plan_text_mode_json_adds_scene_and_unread() -> None:
    result = run("plan", "--description", "Three red apples lie in a row on the table.",
                 "--request", "give me an apple", "--format", "json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    assert len(data["scene"]) == 3 and {o["category"] for o in data["scene"]} == {"apple"}
    assert isinstance(data["unread"], list)
    assert sorted(data["candidates"]) == sorted(o["id"] for o in data["scene"])
    assert data["expected_questions"] > 0


def test_plan_scene_file_in_text_mode_reads_only_the_words() -> None:
    result = run("plan", str(EXAMPLES / "plum-pyramid.yaml"), "--mode", "text", "--request-index",
                 "0", "--show-scene")
    assert result.returncode == 0, result.stderr
    assert "Read 14 objects" in result.stdout
    assert "p-b-00" not in result.stdout  # the file's own ids are ground truth: never read


def test_bad_inputs_exit_2_with_a_message(tmp_path: Path) -> None:
    broken = tmp_path / "broken.yaml"
    broken.write_text("name: x\ndescription: d\nrequests: []\nobjects: []\n")
    cases = [
        (["plan", str(broken), "--request-index", "0"], "broken.yaml: objects"),
        (["plan", str(tmp_path / "missing.yaml"), "--request-index", "0"], "no such file"),
        (["plan", str(EXAMPLES / "four-cups.yaml"), "--request", "a pony"], "no request 'a pony'"),
        (["plan", str(EXAMPLES / "four-cups.yaml"), "--request-index", "9"], "out of range"),
        (["plan", str(EXAMPLES / "four-cups.yaml"), "--request-index", "0", "--planner", "x"],
         "unknown planner 'x'"),
        (["plan", str(EXAMPLES / "four-cups.yaml"), "--request-index", "0", "--max-options", "1"],
         "at least 2 options"),
        (["plan", str(EXAMPLES / "four-cups.yaml")], "--request"),
        (["plan", "--description", "two cups"], "--description needs --request"),
        (["plan"], "SCENE_FILE or --description"),
        (["plan", "--description", " ", "--request", "a cup"], "--description is empty"),
        (["plan", "--description", "two cups", "--request", ""], "--request is empty"),
        (["bench", str(tmp_path / "nowhere")], "no episode ran"),
        (["plan", "--description", "There are 100000 cups in a row.", "--request", "a cup"], "100000"),
    ]
    for args, message in cases:
        result = run(*args)
        assert result.returncode == 2, (args, result.stderr)
        assert message in result.stderr, (args, result.stderr)
        assert "Traceback" not in result.stderr


def test_dot_export(tmp_path: Path) -> None:
    out = tmp_path / "tree.dot"
    result = run("plan", str(EXAMPLES / "snack-table.yaml"), "--request-index", "0", "--dot", str(out))
    assert result.returncode == 0, result.stderr
    assert "toothbrush-1" in out.read_text()


def test_text_json_carries_a_reading_summary() -> None:
    result = run("plan", "--description", "two forks and a spon on teh plate, gleaming in the sun",
                 "--request", "the spoon", "--format", "json")
    assert result.returncode == 0, result.stderr
    reading = json.loads(result.stdout)["reading"]
    assert reading["objects"] == 4
    assert "'spon' read as 'spoon'" in reading["corrections"]
    assert any("gleaming" in u for u in reading["unread"])
    assert isinstance(reading["assumptions"], list)


def test_objects_mode_with_grounding_grounds_a_request_the_file_does_not_hold() -> None:
    """A robot stack passes perceived objects and what the person said: no targets."""
    result = run("plan", str(EXAMPLES / "snack-table.yaml"), "--request", "something to eat",
                 "--grounding", "rules", "--format", "json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    statuses = {o["id"]: o["status"] for o in data["grounding"]["objects"]}
    assert statuses["toothbrush-1"] == "excluded" and statuses["apple-1"] == "fits"
    assert data["grounding"]["backend_error"] is None
    assert "toothbrush-1" not in data["candidates"] and "apple-1" in data["candidates"]
    refused = run("plan", str(EXAMPLES / "snack-table.yaml"), "--request", "something to eat")
    assert refused.returncode == 2 and "--grounding rules" in refused.stderr


def test_a_description_whose_numbers_clash_is_planned_and_the_clash_reported() -> None:
    result = run("plan", "--description", "Three mugs stand in a row. Two of them are red and two are white.",
                 "--request", "a red mug", "--format", "json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    assert data["reading"]["objects"] == 4
    assert any("4 mugs, not 3" in c for c in data["reading"]["conflicts"])


def test_a_description_not_in_english_is_refused_with_exit_code_2() -> None:
    result = run("plan", "--description", "deux pommes rouges et une poire verte", "--request", "une pomme")
    assert result.returncode == 2
    assert "descriptions must be in English" in result.stderr + result.stdout
    assert "Traceback" not in result.stderr


def test_a_count_past_the_limit_is_an_input_error_naming_it() -> None:
    result = run("plan", "--description", "Seven hundred cups stand in a row.", "--request", "a cup")
    assert result.returncode == 2
    assert "700" in result.stderr + result.stdout and "Traceback" not in result.stderr
