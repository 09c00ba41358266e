"""Sessions in SQLite: a restart of the service loses none, and no update is lost.

Each row holds a session's state as JSON and a version. An update names the version it
read and fails when another writer got there first (`StaleError`), so concurrent
requests to one session, in one process or several, never overwrite each other. WAL
journaling with synchronous=NORMAL keeps every committed write through a crash of the
process.
"""

from __future__ import annotations

import sqlite3
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from whichone.dialogue.state import SessionState

SCHEMA = """
CREATE TABLE IF NOT EXISTS sessions (
    id TEXT PRIMARY KEY,
    version INTEGER NOT NULL,
    created REAL NOT NULL,
    updated REAL NOT NULL,
    fingerprint TEXT NOT NULL,
    state TEXT NOT NULL
)
"""


class StaleError(Exception):
    """Another writer updated the session after it was read."""


@dataclass(frozen=True)
class Stored:
    id: str
    version: int
    created: float
    updated: float
    fingerprint: str
    state: SessionState


class SessionStore:
    """One SQLite file; a fresh connection per operation, so it is safe across threads."""

    def __init__(self, path: str | Path) -> None:
        self.path = str(path)
        with self._connect() as db:
            db.execute("PRAGMA journal_mode=WAL")
            db.execute(SCHEMA)

    @contextmanager
    def _connect(self) -> Iterator[sqlite3.Connection]:
        db = sqlite3.connect(self.path, timeout=30.0, isolation_level=None)
        try:
            db.execute("PRAGMA synchronous=NORMAL")
            db.execute("PRAGMA busy_timeout=30000")
            yield db
        finally:
            db.close()

    def create(self, session_id: str, fingerprint: str, state: SessionState) -> Stored | None:
        """Insert a new session; returns None when the id is taken (nothing is changed)."""
        now = time.time()
        with self._connect() as db:
            try:
                db.execute("INSERT INTO sessions VALUES (?, 1, ?, ?, ?, ?)",
                           (session_id, now, now, fingerprint, state.model_dump_json()))
            except sqlite3.IntegrityError:
                return None
        return Stored(session_id, 1, now, now, fingerprint, state)

    def get(self, session_id: str) -> Stored | None:
        with self._connect() as db:
            row = db.execute("SELECT id, version, created, updated, fingerprint, state FROM sessions "
                             "WHERE id = ?", (session_id,)).fetchone()
        if row is None:
            return None
        return Stored(row[0], row[1], row[2], row[3], row[4], SessionState.model_validate_json(row[5]))

    def update(self, stored: Stored, state: SessionState) -> Stored:
        """Write `state` over the version `stored` was read at; `StaleError` if it moved on."""
        now = time.time()
        with self._connect() as db:
            cursor = db.execute(
                "UPDATE sessions SET state = ?, version = version + 1, updated = ? "
                "WHERE id = ? AND version = ?",
                (state.model_dump_json(), now, stored.id, stored.version))
            if cursor.rowcount != 1:
                raise StaleError(stored.id)
        return Stored(stored.id, stored.version + 1, stored.created, now, stored.fingerprint, state)

    def delete(self, session_id: str) -> bool:
        with self._connect() as db:
            return db.execute("DELETE FROM sessions WHERE id = ?", (session_id,)).rowcount == 1

    def list(self, limit: int = 1000) -> list[Stored]:
        with self._connect() as db:
            rows = db.execute("SELECT id, version, created, updated, fingerprint, state FROM sessions "
                              "ORDER BY created LIMIT ?", (limit,)).fetchall()
        return [Stored(r[0], r[1], r[2], r[3], r[4], SessionState.model_validate_json(r[5])) for r in rows]
