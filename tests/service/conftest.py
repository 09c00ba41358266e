"""Fixtures that start `whichone serve` processes and stop every one at the end of a test."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from whichone.service.launch import NotStarted, Served

pytest.importorskip("fastapi")
pytest.importorskip("uvicorn")

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def start_service(tmp_path: Path) -> Iterator[Callable[..., Served]]:
    """Start `whichone serve` with extra arguments; all are stopped at the end of the test."""
    started: list[Served] = []

    def start(*args: str, token: str | None = None, db: Path | None = None) -> Served:
        name = f"s{len(started)}"
        running = Served(db or tmp_path / f"{name}.db", tmp_path / f"{name}.log", args, token=token, cwd=ROOT)
        started.append(running)
        try:
            running.start()
        except NotStarted as error:
            pytest.fail(str(error))
        return running

    yield start
    for running in started:
        running.stop()


@pytest.fixture
def service(start_service: Callable[..., Served]) -> Served:
    return start_service()


@pytest.fixture(scope="module")
def shared_service(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Served]:
    """One plain server for a module's tests that neither stop it nor depend on its other sessions."""
    folder = tmp_path_factory.mktemp("shared")
    running = Served(folder / "sessions.db", folder / "service.log", cwd=ROOT)
    try:
        running.start()
    except NotStarted as error:
        pytest.fail(str(error))
    yield running
    running.stop()
