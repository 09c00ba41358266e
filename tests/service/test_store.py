"""The session store on its own: owners, paging, expiry, and databases of the older layout."""

from __future__ import annotations

import sqlite3
import time
from pathlib import Path

import pytest

from whichone.dialogue.state import SessionState
from whichone.errors import InputError
from whichone.service.config import ServiceConfig
from whichone.service.store import SessionStore, check_db_path


def state(request: str = "a cup") -> SessionState:
    return SessionState(mode="objects", scene={}, request=request, initial=[], remaining=[], basis=[])


def test_owners_do_not_share_ids_and_pages_follow_the_cursor(tmp_path: Path) -> None:
    store = SessionStore(tmp_path / "s.db")
    assert store.create("a", "x", "f", state("mine")) is not None
    assert store.create("a", "x", "f", state()) is None  # taken for this owner
    assert store.create("b", "x", "g", state("theirs")) is not None  # free for another
    assert store.get("a", "x").state.request == "mine"  # type: ignore[union-attr]
    assert store.get("b", "x").state.request == "theirs"  # type: ignore[union-attr]
    assert not store.delete("c", "x") and store.get("a", "x") is not None
    for i in range(5):
        store.create("a", f"p{i}", "f", state())
    seen, after = [], None
    for _ in range(10):
        page = store.list("a", 2, after)
        seen.append([s.id for s in page.sessions])
        if page.next is None:
            break
        after = page.next
    assert seen == [["x", "p0"], ["p1", "p2"], ["p3", "p4"]]


def test_idle_sessions_are_gone_and_swept(tmp_path: Path) -> None:
    store = SessionStore(tmp_path / "s.db", idle_expiry_s=0.2)
    kept = store.create("", "old", "f", state())
    assert kept is not None and store.get("", "old") is not None
    time.sleep(0.3)
    assert store.get("", "old") is None and store.list("").sessions == []
    assert store.create("", "old", "f", state()) is not None  # an expired id can be used again
    time.sleep(0.3)
    assert store.sweep() == 1


def test_a_database_of_the_older_layout_keeps_its_sessions(tmp_path: Path) -> None:
    path = tmp_path / "old.db"
    with sqlite3.connect(path) as db:
        db.execute("CREATE TABLE sessions (id TEXT PRIMARY KEY, version INTEGER NOT NULL, created REAL NOT "
                   "NULL, updated REAL NOT NULL, fingerprint TEXT NOT NULL, state TEXT NOT NULL)")
        now = time.time()
        db.execute("INSERT INTO sessions VALUES ('s1', 3, ?, ?, 'f', ?)", (now, now, state().model_dump_json()))
    store = SessionStore(path)
    moved = store.get("", "s1")
    assert moved is not None and moved.version == 3


def test_bad_db_paths_are_named(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="does not exist"):
        check_db_path(tmp_path / "missing" / "s.db")
    with pytest.raises(InputError, match="is a folder"):
        check_db_path(tmp_path)
    check_db_path(tmp_path / "fine.db")


@pytest.mark.parametrize(("bound", "host", "allowed"), [
    ("127.0.0.1", "127.0.0.1:8000", True), ("127.0.0.1", "localhost", True), ("127.0.0.1", "[::1]:80", True),
    ("127.0.0.1", "evil.example", False), ("0.0.0.0", "anything.lan", True),
    ("10.0.0.5", "10.0.0.5:8000", True), ("10.0.0.5", "localhost", False),
])
def test_host_header_check(bound: str, host: str, allowed: bool) -> None:
    assert ServiceConfig(db="x", host=bound).host_allowed(host) is allowed
    assert ServiceConfig(db="x", host=bound, allowed_hosts=("robot.lan",)).host_allowed("robot.lan:1")
