"""Limits a user can see: too many candidates is exit 2 naming the limit, never a crash."""

from __future__ import annotations

import io
import json
import sys
from pathlib import Path

import pytest

from whichone.cli import main

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
SIX_HUNDRED = "500 marbles, 100 marbles."


def test_plan_over_the_limit_is_exit_2_naming_it(capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["plan", "--description", SIX_HUNDRED, "--request", "a marble", "--max-candidates", "500"])
    err = capsys.readouterr().err
    assert code == 2 and "600 candidates" in err and "limit of 500" in err and "--max-candidates" in err
    code = main(["plan", str(EXAMPLES / "plum-pyramid.yaml"), "--request-index", "0", "--max-candidates", "13"])
    assert code == 2 and "14 candidates" in capsys.readouterr().err


def test_six_hundred_look_alikes_plan_from_the_command_line(capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["plan", "--description", SIX_HUNDRED, "--request", "a marble", "--format", "json",
                 "--time-budget", "1"])
    data = json.loads(capsys.readouterr().out)
    assert code == 0 and len(data["candidates"]) == 600 and data["max_questions"] == 599
    assert data["continued"]  # 599 questions deep: the nesting goes on in `continued`


def test_paracetamol_is_a_plan_or_an_input_error(capsys: pytest.CaptureFixture[str]) -> None:
    """Issue 12's report: `internal error: RecursionError` (exit 1) before."""
    code = main(["plan", "--description", "Paracetamol 500 mg bottle, cough syrup, thermometer.",
                 "--request", "something"])
    err = capsys.readouterr().err
    assert code in (0, 2), err
    assert "internal error" not in err


@pytest.mark.parametrize(("description", "limit"), [
    ("6000 marbles.", "6000 objects in one group is more than the reader takes (at most 500)"),
    ("Cups stand in a 60 by 60 grid.", "3600 objects in one group is more than the reader takes (at most 500)"),
    ("A " + " on a ".join(["cup", "plate", "book", "box", "tray", "bowl", "lid"] * 2) + ".",
     "List should have at most 12 items"),
])
def test_a_description_past_the_readers_limits_is_exit_2_naming_the_limit(
        description: str, limit: str, capsys: pytest.CaptureFixture[str]) -> None:
    """Once a pydantic ValidationError from inside the reader: `internal error`, exit 1."""
    code = main(["plan", "--description", description, "--request", "something"])
    err = capsys.readouterr().err
    assert code == 2 and "description:" in err and limit in err, err


def test_chat_over_the_limit_is_exit_2(capsys: pytest.CaptureFixture[str],
                                       monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(sys, "stdin", io.StringIO("the first one\n"))
    code = main(["chat", "--description", SIX_HUNDRED, "--request", "a marble", "--max-candidates", "100"])
    assert code == 2 and "limit of 100" in capsys.readouterr().err


def test_bench_over_the_limit_fails_those_episodes(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "bench.json"
    code = main(["bench", str(EXAMPLES / "plum-pyramid.yaml"), str(EXAMPLES / "four-cups.yaml"),
                 "--planner", "optimal", "--max-candidates", "5", "--json", str(out)])
    assert code == 0, capsys.readouterr().err
    episodes = json.loads(out.read_text())["episodes"]
    refused = [e for e in episodes if e["scene"] == "plum-pyramid"]
    assert refused and all("limit of 5" in e["failure"] and not e["internal_error"] for e in refused)
    assert all(e["success"] for e in episodes if e["scene"] == "four-cups")


@pytest.mark.parametrize("command", ["plan", "bench", "chat", "serve", "demo"])
def test_every_planning_command_takes_the_flag(command: str, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        main([command, "--help"])
    assert "--max-candidates" in capsys.readouterr().out
