"""CI runs what it claims: under CI a skipped test fails, and missing system packages are
an error; outside CI they skip, and the summary names every skipped test."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

SAMPLE = '''
import pytest

def test_runs():
    assert True

@pytest.mark.skipif(True, reason="Graphviz 'dot' is not installed")
def test_needs_dot():
    pass

def test_needs_wordnet():
    pytest.skip("WordNet not installed")

@pytest.mark.ci_may_skip
def test_allowed():
    pytest.skip("not about a dependency")
'''


def run_pytest(folder: Path, ci: str | None) -> subprocess.CompletedProcess[str]:
    """pytest on `folder`, with the project's own tests/conftest.py copied in."""
    shutil.copy(ROOT / "tests" / "conftest.py", folder / "conftest.py")
    env = {k: v for k, v in os.environ.items() if k != "CI"}
    if ci is not None:
        env["CI"] = ci
    return subprocess.run([sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "-q", "-ra", str(folder)],
                          capture_output=True, text=True, cwd=folder, env=env, timeout=120, check=False)


def test_outside_ci_skips_pass_and_every_one_is_named(tmp_path: Path) -> None:
    (tmp_path / "test_sample.py").write_text(SAMPLE, encoding="utf-8")
    run = run_pytest(tmp_path, None)
    assert run.returncode == 0, run.stdout
    for name in ("test_needs_dot: Graphviz 'dot' is not installed", "test_needs_wordnet: WordNet not installed",
                 "test_allowed: not about a dependency"):
        assert f"SKIPPED test_sample.py::{name}" in run.stdout
    assert "1 passed, 3 skipped" in run.stdout


def test_under_ci_a_skip_fails_unless_marked(tmp_path: Path) -> None:
    (tmp_path / "test_sample.py").write_text(SAMPLE, encoding="utf-8")
    run = run_pytest(tmp_path, "true")
    assert run.returncode == 1, run.stdout
    assert "skipped under CI (Graphviz 'dot' is not installed)" in run.stdout
    assert "skipped under CI (WordNet not installed)" in run.stdout
    assert "test_allowed" in run.stdout and "1 passed, 1 skipped" in run.stdout


def test_under_ci_a_module_skipped_at_import_fails(tmp_path: Path) -> None:
    (tmp_path / "test_module.py").write_text(
        "import pytest\npytest.importorskip('no_such_module_for_this_test')\n\ndef test_x():\n    pass\n",
        encoding="utf-8")
    (tmp_path / "test_other.py").write_text("def test_y():\n    assert True\n", encoding="utf-8")
    assert run_pytest(tmp_path, None).returncode == 0
    run = run_pytest(tmp_path, "true")
    assert run.returncode != 0 and "skipped under CI" in run.stdout


def check_deps(ci: str | None, path: str) -> subprocess.CompletedProcess[str]:
    env = {"PATH": path, **({"CI": ci} if ci is not None else {})}
    bash = shutil.which("bash") or "/bin/bash"
    return subprocess.run([bash, str(ROOT / "scripts" / "check-system-deps.sh")], capture_output=True,
                          text=True, env=env, timeout=60, check=False)


def test_missing_graphviz_is_an_error_under_ci_and_a_note_outside() -> None:
    nowhere = "/nonexistent-h10b"  # no `dot` on this PATH
    strict = check_deps("true", nowhere)
    assert strict.returncode == 1 and "error: CI is set" in strict.stderr and "graphviz" in strict.stderr
    relaxed = check_deps(None, nowhere)
    assert relaxed.returncode == 0 and "note: not installed" in relaxed.stderr and "graphviz" in relaxed.stderr


def test_the_test_command_checks_system_deps_and_ci_sets_ci() -> None:
    script = (ROOT / "scripts" / "test.sh").read_text(encoding="utf-8")
    assert "bash scripts/check-system-deps.sh" in script
    assert script.index("check-system-deps.sh") < script.index(".venv/bin/pytest")
    assert 'export CI="${CI:-true}"' in (ROOT / ".ci" / "run").read_text(encoding="utf-8")
