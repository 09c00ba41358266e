"""Shared fixtures (scene files under tmp_path, the example scenes) and the CI skip policy."""

from __future__ import annotations

import os
from collections.abc import Callable, Generator
from pathlib import Path
from typing import Any

import pytest

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


@pytest.fixture
def write_scene(tmp_path: Path) -> Callable[..., Path]:
    """Write text (or raw bytes) to a file under tmp_path and return its path."""

    def write(content: str | bytes, name: str = "scene.yaml") -> Path:
        path = tmp_path / name
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content, encoding="utf-8")
        return path

    return write


@pytest.fixture
def examples_dir() -> Path:
    assert EXAMPLES.is_dir(), f"examples folder not found at {EXAMPLES}"
    return EXAMPLES


# -- CI runs what it claims -----------------------------------------------------------------
# scripts/test.sh installs every dependency a test may skip for (WordNet, Graphviz, the
# local model, the embedding model, the service extra). So under CI a skip means an
# install did not happen, and the run must fail rather than pass with less tested.
# Outside CI a skip stays a skip; either way the summary lists every skipped test.

CI_MAY_SKIP = "ci_may_skip"
"""Marker for a test whose skip is not about a missing dependency (none needs it today)."""


def under_ci() -> bool:
    """CI=true (or 1, yes): the variable CI services set, and .ci/run sets."""
    return os.environ.get("CI", "").strip().lower() in ("true", "1", "yes")


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line("markers", f"{CI_MAY_SKIP}: this test may skip under CI (say why in the mark)")


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item: pytest.Item, call: pytest.CallInfo[None]) -> Generator[None, Any, None]:
    outcome = yield
    report = outcome.get_result()
    if report.skipped and not hasattr(report, "wasxfail"):
        reason = _skip_reason(report.longrepr)
        allowed = item.get_closest_marker(CI_MAY_SKIP) is not None
        _SKIPPED.append((item.nodeid, reason + (" (may skip under CI)" if allowed else "")))
        if under_ci() and not allowed:
            report.outcome = "failed"
            report.longrepr = (f"skipped under CI ({reason}); scripts/test.sh installs what this test "
                               "needs, so an install failed")


@pytest.hookimpl(hookwrapper=True)
def pytest_make_collect_report(collector: pytest.Collector) -> Generator[None, Any, None]:
    outcome = yield
    report = outcome.get_result()
    if report.skipped:  # a whole module skipped at import (pytest.importorskip)
        reason = _skip_reason(report.longrepr)
        _SKIPPED.append((collector.nodeid, reason))
        if under_ci():
            report.outcome = "failed"
            report.longrepr = (f"{collector.nodeid} skipped under CI ({reason}); scripts/test.sh "
                               "installs what it needs, so an install failed")


def pytest_terminal_summary(terminalreporter: Any) -> None:
    """Every skipped test by name (pytest's own -ra summary folds skips that share a reason)."""
    if _SKIPPED:
        failed = " (under CI each is a failure unless marked ci_may_skip)" if under_ci() else ""
        terminalreporter.section(f"skipped tests: {len(_SKIPPED)}{failed}")
        for nodeid, reason in _SKIPPED:
            terminalreporter.line(f"SKIPPED {nodeid}: {reason}")


_SKIPPED: list[tuple[str, str]] = []


def _skip_reason(longrepr: object) -> str:
    if isinstance(longrepr, tuple) and len(longrepr) == 3:
        return str(longrepr[2]).removeprefix("Skipped: ")
    return str(longrepr)
