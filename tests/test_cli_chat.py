"""`whichone chat` driven through its standard input and output, as a person at the prompt."""

from __future__ import annotations

import json
import os
import select
import subprocess
import sys
import time
from pathlib import Path

import pytest

from whichone.cli import main
from whichone.dialogue import sources
from whichone.errors import NotAvailableError

ROOT = Path(__file__).resolve().parent.parent
PLUMS = ROOT / "examples" / "plum-pyramid.yaml"
TIMEOUT_S = 60.0
MAX_TURNS = 12


class Prompt:
    """A running `whichone chat`; reads its output up to each 'you: ' prompt."""

    def __init__(self, *args: str) -> None:
        self.process = subprocess.Popen(
            [sys.executable, "-m", "whichone.cli", "chat", *args],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=ROOT,
        )
        self.deadline = time.monotonic() + TIMEOUT_S
        self.seen = ""

    def until_prompt(self) -> str | None:
        """Output up to the next prompt, or None when the program ended first."""
        assert self.process.stdout is not None
        fd = self.process.stdout.fileno()
        start = len(self.seen)
        while "you: " not in self.seen[start:]:
            left = self.deadline - time.monotonic()
            if left <= 0:
                self.process.kill()
                pytest.fail(f"chat did not prompt within {TIMEOUT_S} s; output so far:\n{self.seen}")
            ready, _, _ = select.select([fd], [], [], left)
            if not ready:
                continue
            chunk = os.read(fd, 4096).decode()
            if not chunk:
                return None
            self.seen += chunk
        return self.seen[start:]

    def say(self, text: str) -> None:
        assert self.process.stdin is not None
        self.process.stdin.write((text + "\n").encode())
        self.process.stdin.flush()

    def finish(self) -> tuple[int, str, str]:
        out, err = self.process.communicate(timeout=max(1.0, self.deadline - time.monotonic()))
        self.seen += out.decode()
        return self.process.returncode, self.seen, err.decode()


def answer_for_the_centre_plum(question: str) -> str:
    """A person who wants the plum in the middle of the bottom layer, in their own words."""
    if "layer" in question:
        return "the bottom layer please"
    if "row" in question:
        return "the middle one"
    if "left to right" in question or "column" in question:
        return "the one in the middle"
    return "I don't know"


def test_chat_completes_the_plum_pyramid_conversation(tmp_path: Path) -> None:
    transcript = tmp_path / "talk.json"
    chat = Prompt(str(PLUMS), "--mode", "objects", "--request", "bring me a plum",
                  "--transcript", str(transcript))
    asked = []
    for _ in range(MAX_TURNS):
        shown = chat.until_prompt()
        if shown is None:
            break
        question = shown.rsplit("robot: ", 1)[-1]
        asked.append(question)
        chat.say(answer_for_the_centre_plum(question))
    code, output, err = chat.finish()
    assert code == 0, err
    assert 2 <= len(asked) <= 3, output
    lines = output.splitlines()
    actions = [line.strip() for line in lines[lines.index("actions:") + 1:] if line.strip()]
    assert actions[-1].split(" ", 1)[1].startswith("deliver p-b-04:")
    assert all(" move away " in f" {a} " for a in actions[:-1])
    moved = [a.split()[3].rstrip(":") for a in actions[:-1]]
    assert moved[0] == "p-t-00" and set(moved) == {"p-t-00", "p-m-00", "p-m-01", "p-m-02", "p-m-03"}
    data = json.loads(transcript.read_text())
    assert data["delivered"] == "p-b-04" and data["status"] == "done"
    assert len(data["turns"]) == len(asked)
    assert data["turns"][-1]["candidates_left"] == ["p-b-04"]
    assert all(t["interpretation"]["tier"] == "rules" for t in data["turns"])


def test_chat_that_runs_out_of_input_says_so(capsys: pytest.CaptureFixture[str],
                                             monkeypatch: pytest.MonkeyPatch) -> None:
    import io

    monkeypatch.setattr(sys, "stdin", io.StringIO("front row\n"))
    code = main(["chat", str(PLUMS), "--mode", "objects", "--request", "bring me a plum"])
    captured = capsys.readouterr()
    assert code == 2 and "input ended" in captured.err
    assert "front row" not in captured.err and "Which" in captured.out


def test_chat_needs_a_scene(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["chat", "--request", "a plum"]) == 2
    assert "SCENE_FILE or --description" in capsys.readouterr().err


def _text_mode_available() -> bool:
    try:
        sources.default_reader()
        sources.default_grounder()
    except NotAvailableError:
        return False
    return True


@pytest.mark.skipif(not _text_mode_available(), reason="the language layer (text mode) is not in this build")
def test_chat_from_the_description(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    import io

    monkeypatch.setattr(sys, "stdin", io.StringIO("top\n" * MAX_TURNS))
    code = main(["chat", str(PLUMS), "--request", "bring me a plum"])
    out = capsys.readouterr().out
    assert code == 0 and "actions:" in out and "deliver" in out
