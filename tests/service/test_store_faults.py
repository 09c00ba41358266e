"""Storage faults are answers: a full disk, a read-only or a locked database gives 503 naming
the store, reads go on, /health says which, and writes work again once the fault is gone.

The full and read-only cases use a real small tmpfs (root only; skipped elsewhere); the
store's own layer is also driven through a wrapper that makes SQLite fail as a full or
read-only disk does, so those mappings are tested on any machine.
"""

from __future__ import annotations

import os
import sqlite3
import subprocess
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest

from whichone.dialogue.state import SessionState
from whichone.errors import StoreError
from whichone.service import store as store_module
from whichone.service.launch import Served
from whichone.service.store import SessionStore

CUPS = [{"id": "c", "category": "cup", "position": [0, 0.4, 0.05], "color": "red"},
        {"id": "d", "category": "cup", "position": [0.2, 0.4, 0.05], "color": "blue"}]


def body(session_id: str) -> dict[str, object]:
    return {"id": session_id, "request": "a cup", "scene": {"objects": CUPS}, "candidates": ["c", "d"]}


def state() -> SessionState:
    return SessionState(mode="objects", scene={}, request="a cup", initial=[], remaining=[], basis=[])


def run(*command: str) -> bool:
    return subprocess.run(command, capture_output=True, timeout=30).returncode == 0


@pytest.fixture
def small_disk(tmp_path: Path) -> Iterator[Path]:
    folder = tmp_path / "disk"
    folder.mkdir()
    if os.geteuid() != 0 or not run("mount", "-t", "tmpfs", "-o", "size=2m", "tmpfs", str(folder)):
        pytest.skip("needs root and mount to make a small tmpfs (the wrapper tests below cover the store)")
    try:
        yield folder
    finally:
        for _ in range(20):
            if run("umount", str(folder)):
                break
            time.sleep(0.25)


def remount(folder: Path, mode: str) -> None:
    for _ in range(40):  # the store keeps no file open between operations; wait out one in flight
        if run("mount", "-o", f"remount,{mode}", str(folder)):
            return
        time.sleep(0.25)
    raise AssertionError(f"could not remount {folder} {mode}")


def fill(folder: Path) -> Path:
    filler = folder / "filler"
    with filler.open("wb", buffering=0) as sink:
        try:
            while True:
                sink.write(b"\0" * 65536)
        except OSError:
            pass
    return filler


def test_a_full_and_a_read_only_filesystem(small_disk: Path, start_service: Callable[..., Served]) -> None:
    served = start_service(db=small_disk / "sessions.db")
    http = served.client()
    assert http.post("/sessions", json=body("before")).status_code == 201
    filler = fill(small_disk)
    full = http.post("/sessions", json=body("while-full"))
    assert full.status_code == 503 and full.headers["retry-after"], full.text
    assert str(small_disk / "sessions.db") in full.json()["detail"] and "full" in full.json()["detail"]
    assert http.get("/sessions/before").status_code == 200  # reads go on
    health = http.get("/health")
    assert health.status_code == 503 and health.json()["store"] == "full"
    filler.unlink()
    assert http.post("/sessions", json=body("after-full")).status_code == 201
    assert http.get("/health").json()["store"] == "ok"

    remount(small_disk, "ro")
    try:
        refused = http.post("/sessions", json=body("while-read-only"))
        assert refused.status_code == 503 and "read-only" in refused.json()["detail"], refused.text
        assert str(small_disk / "sessions.db") in refused.json()["detail"]
        answered = http.post("/sessions/before/answers", json={"text": "red", "turn": 0})
        assert answered.status_code == 503, answered.text
        assert http.get("/sessions/before").status_code == 200
        assert [s["id"] for s in http.get("/sessions").json()["sessions"]] == ["before", "after-full"]
        assert http.get("/health").json()["store"] == "read-only"
    finally:
        remount(small_disk, "rw")
    assert http.post("/sessions", json=body("after-read-only")).status_code == 201
    assert http.get("/health").status_code == 200


def test_a_locked_database_gives_503_and_reads_go_on(
    start_service: Callable[..., Served], tmp_path: Path,
) -> None:
    served = start_service("--request-timeout", "2", db=tmp_path / "locked.db")
    http = served.client()
    assert http.post("/sessions", json=body("before")).status_code == 201
    holder = sqlite3.connect(served.db, isolation_level=None)
    try:
        holder.execute("BEGIN EXCLUSIVE")
        locked = http.post("/sessions", json=body("while-locked"))
        assert locked.status_code == 503 and "locked" in locked.json()["detail"], locked.text
        assert str(served.db) in locked.json()["detail"]
        assert http.get("/sessions/before").status_code == 200
    finally:
        holder.execute("ROLLBACK")
        holder.close()
    assert http.post("/sessions", json=body("after")).status_code == 201


class Failing:
    """A SQLite connection whose writes fail with `message`, as SQLite reports a disk fault."""

    def __init__(self, real: sqlite3.Connection, message: str) -> None:
        self.real = real
        self.message = message

    def execute(self, sql: str, *args: Any) -> Any:
        if sql.lstrip().split()[0].upper() in ("INSERT", "UPDATE", "DELETE"):
            raise sqlite3.OperationalError(self.message)
        return self.real.execute(sql, *args)

    def close(self) -> None:
        self.real.close()


@pytest.mark.parametrize(("message", "kind"), [("database or disk is full", "full"),
                                               ("attempt to write a readonly database", "read-only"),
                                               ("database is locked", "locked")])
def test_the_store_names_each_write_fault(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                          message: str, kind: str) -> None:
    path = tmp_path / "s.db"
    store = SessionStore(path)
    kept = store.create("", "kept", "f", state())
    assert kept is not None
    real_connect = sqlite3.connect
    monkeypatch.setattr(store_module.sqlite3, "connect",
                        lambda *a, **k: Failing(real_connect(*a, **k), message))
    with pytest.raises(StoreError) as raised:
        store.create("", "new", "f", state())
    assert raised.value.state == kind and str(path) in str(raised.value)
    with pytest.raises(StoreError):
        store.update(kept, state())
    assert store.get("", "kept") is not None  # reads go on
    monkeypatch.setattr(store_module.sqlite3, "connect", real_connect)
    assert store.create("", "new", "f", state()) is not None  # and writes, once the fault is gone
