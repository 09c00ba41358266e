"""One episode's error is that episode's failure: the run goes on and reports it (issue 12)."""

from __future__ import annotations

import json
import shutil
from collections.abc import Iterator
from pathlib import Path

import pytest

from whichone.bench.report import to_json
from whichone.bench.runner import BenchConfig, run_bench
from whichone.cli import main
from whichone.errors import SceneError
from whichone.planners import Plan, Problem, make
from whichone.planners.base import _REGISTRY, register

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
BROKEN_ON = "plum-pyramid"


class RaisesOnOneScene:
    """Plans as `optimal` does, except on one scene, where it raises what it was given."""

    name = "raises-on-one-scene"

    def __init__(self, error: Exception | None = None) -> None:
        self.error = error or RecursionError("maximum recursion depth exceeded")

    def plan(self, problem: Problem) -> Plan:
        if problem.scene.name == BROKEN_ON:
            raise self.error
        return make("optimal").plan(problem)


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    for name in ("four-cups.yaml", "plum-pyramid.yaml", "snack-table.yaml"):
        shutil.copy(EXAMPLES / name, tmp_path / name)
    return tmp_path


@pytest.fixture
def broken_planner() -> Iterator[str]:
    register(RaisesOnOneScene.name, "a test planner that raises on one scene", RaisesOnOneScene)
    yield RaisesOnOneScene.name
    _REGISTRY.pop(RaisesOnOneScene.name, None)


def test_an_internal_error_fails_its_episodes_and_the_run_goes_on(folder: Path, broken_planner: str) -> None:
    result = run_bench([folder], BenchConfig(planners=(broken_planner, "optimal")))
    assert result.skipped == []
    mine = [r for r in result.records if r.planner == broken_planner]
    broken = [r for r in mine if r.scene == BROKEN_ON]
    assert broken and all(r.internal_error and not r.success for r in broken)
    assert all(r.error == "RecursionError" for r in broken)
    assert all(r.failure == "internal error while planning: RecursionError: maximum recursion depth exceeded"
               for r in broken)
    rest = [r for r in mine if r.scene != BROKEN_ON]
    assert {r.scene for r in rest} == {"four-cups", "snack-table"}
    assert all(r.success and not r.internal_error and r.error is None for r in rest)

    data = to_json(result)
    assert data["planners"][broken_planner]["internal_errors"] == len(broken)
    assert data["planners"][broken_planner]["scenes"][BROKEN_ON]["internal_errors"] == len(broken)
    assert data["planners"][broken_planner]["scenes"]["four-cups"]["success_rate"] == 1.0
    assert data["planners"]["optimal"]["internal_errors"] == 0
    assert data["planners"]["optimal"]["success_rate"] == 1.0


def test_the_command_reports_the_column_and_writes_the_episodes(
    folder: Path, broken_planner: str, tmp_path: Path, capsys: pytest.CaptureFixture[str],
) -> None:
    out = tmp_path / "out" / "bench.json"
    assert main(["bench", str(folder), "--planner", broken_planner, "--json", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "internal errors" in printed and "RecursionError" in printed
    data = json.loads(out.read_text())
    errors = [e for e in data["episodes"] if e["internal_error"]]
    assert errors and {e["scene"] for e in errors} == {BROKEN_ON}
    assert {e["error"] for e in errors} == {"RecursionError"}
    assert data["planners"][broken_planner]["internal_errors"] == len(errors)
    assert data["planners"][broken_planner]["episodes"] > len(errors)


def test_a_planning_error_is_not_reported_as_a_malformed_file(folder: Path) -> None:
    """A scene error raised while planning is that episode's refusal, not a skipped file."""
    name = "refuses-one-scene"
    register(name, "a test planner that refuses one scene",
             lambda: RaisesOnOneScene(SceneError("<planner>", "objects", "cannot plan this")))
    try:
        result = run_bench([folder], BenchConfig(planners=(name,)))
    finally:
        _REGISTRY.pop(name, None)
    assert result.skipped == []
    broken = [r for r in result.records if r.scene == BROKEN_ON]
    assert broken and all(r.failure is not None and r.failure.startswith("planning refused: ")
                          for r in broken)
    assert all(r.error == "SceneError" and not r.internal_error for r in broken)
    assert all(r.success for r in result.records if r.scene != BROKEN_ON)


def test_too_many_candidates_fails_those_episodes_as_input(folder: Path) -> None:
    result = run_bench([folder], BenchConfig(planners=("optimal",), max_candidates=4))
    pyramid = [r for r in result.records if r.scene == BROKEN_ON]
    assert pyramid and all("limit of 4" in (r.failure or "") and r.error == "RequestError"
                           and not r.internal_error for r in pyramid)
    assert all(r.success for r in result.records if r.scene == "four-cups")


def test_a_bug_while_loading_one_file_skips_that_file_and_the_run_goes_on(
        folder: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from whichone.bench import runner

    real = runner.load_scene

    def load(path: str | Path) -> object:
        if Path(path).stem == BROKEN_ON:
            raise OverflowError("int too large to convert to float")
        return real(path)

    monkeypatch.setattr(runner, "load_scene", load)
    result = run_bench([folder], BenchConfig(planners=("optimal",)))
    assert {r.scene for r in result.records} == {"four-cups", "snack-table"}
    assert all(r.success for r in result.records)
    (problem,) = result.skipped
    assert BROKEN_ON in problem and "internal error while loading: OverflowError" in problem
