"""Sessions in SQLite: a restart of the service loses none, and no update is lost.

Each row holds a session's state as JSON, its owner (a token's fingerprint) and a
version. An update names the version it read and fails when another writer got there
first (`StaleError`), so concurrent requests to one session, in one process or several,
never overwrite each other. WAL journaling with synchronous=NORMAL keeps every committed
write through a crash of the process. The file system's faults (full, read-only,
locked) become `StoreError`s naming the file, which the service answers with 503.
"""

from __future__ import annotations

import os
import sqlite3
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from whichone.dialogue.state import SessionState
from whichone.errors import InputError, StoreError

SCHEMA = """
CREATE TABLE IF NOT EXISTS owned_sessions (
    owner TEXT NOT NULL,
    id TEXT NOT NULL,
    version INTEGER NOT NULL,
    created REAL NOT NULL,
    updated REAL NOT NULL,
    fingerprint TEXT NOT NULL,
    state TEXT NOT NULL,
    PRIMARY KEY (owner, id)
)
"""
INDEX = "CREATE INDEX IF NOT EXISTS owned_sessions_updated ON owned_sessions (updated)"
# Sessions of a database from before owners belong to the tokenless owner "".
MIGRATE = """
INSERT OR IGNORE INTO owned_sessions SELECT '', id, version, created, updated, fingerprint, state
FROM sessions
"""
MIN_FREE_BYTES = 64 * 1024


class StaleError(Exception):
    """Another writer updated the session after it was read."""


@dataclass(frozen=True)
class Stored:
    owner: str
    id: str
    version: int
    created: float
    updated: float
    fingerprint: str
    state: SessionState


@dataclass(frozen=True)
class Page:
    sessions: list[Stored]
    next: str | None  # the cursor of the next page, None on the last


def check_db_path(path: Path) -> None:
    """Refuse at start a --db that cannot be a file: a missing folder, a folder, no access."""
    folder = path.parent if str(path.parent) else Path(".")
    if path.is_dir():
        raise InputError(f"--db {path}: is a folder; give the path of a file")
    if not folder.is_dir():
        raise InputError(f"--db {path}: the folder {folder} does not exist")
    if not path.exists() and not os.access(folder, os.W_OK | os.X_OK):
        raise InputError(f"--db {path}: cannot create the file in {folder} (no write permission)")


class SessionStore:
    """One SQLite file; a fresh connection per operation, so it is safe across threads."""

    def __init__(self, path: str | Path, idle_expiry_s: float = 86_400.0, busy_timeout_s: float = 5.0,
                 *, prepare: bool = True) -> None:
        """`prepare` makes the table (and moves sessions of an older layout); the server does
        it once at start, its workers then skip it."""
        self.path = str(path)
        self.idle_expiry_s = idle_expiry_s
        self.busy_timeout_s = busy_timeout_s
        if prepare:
            self.prepare()

    def prepare(self) -> None:
        with self._connect() as db:
            db.execute("PRAGMA journal_mode=WAL")
            db.execute(SCHEMA)
            db.execute(INDEX)
            old = db.execute("SELECT 1 FROM sqlite_master WHERE type='table' AND name='sessions'").fetchone()
            if old is not None:
                db.execute("BEGIN IMMEDIATE")
                db.execute(MIGRATE)
                db.execute("DROP TABLE sessions")
                db.execute("COMMIT")

    @contextmanager
    def _connect(self) -> Iterator[sqlite3.Connection]:
        try:
            db = sqlite3.connect(self.path, timeout=self.busy_timeout_s, isolation_level=None)
        except sqlite3.Error as error:
            raise self._fault(error) from None
        try:
            db.execute("PRAGMA synchronous=NORMAL")
            db.execute(f"PRAGMA busy_timeout={int(self.busy_timeout_s * 1000)}")
            yield db
        except sqlite3.IntegrityError:
            raise
        except sqlite3.Error as error:
            raise self._fault(error) from None
        finally:
            db.close()

    @contextmanager
    def _read(self) -> Iterator[sqlite3.Connection]:
        """A connection for reading; on a read-only file system, the file opened immutable
        (SQLite cannot open a WAL database there otherwise), so reads go on."""
        db = self._open_for_reading()
        try:
            yield db
        except sqlite3.Error as error:
            raise self._fault(error) from None
        finally:
            db.close()

    def _open_for_reading(self) -> sqlite3.Connection:
        try:
            db = sqlite3.connect(self.path, timeout=self.busy_timeout_s, isolation_level=None)
            try:
                db.execute(f"PRAGMA busy_timeout={int(self.busy_timeout_s * 1000)}")
                db.execute("SELECT 1 FROM sqlite_master LIMIT 1").fetchall()
                return db
            except sqlite3.Error:
                db.close()
                raise
        except sqlite3.Error as error:
            fault = self._fault(error)
            if fault.state not in ("read-only", "full"):
                raise fault from None
        # Last resorts: read-only, then immutable (the write-ahead log is then not read).
        for mode in ("ro", "ro&immutable=1"):
            try:
                db = sqlite3.connect(f"{Path(self.path).resolve().as_uri()}?mode={mode}", uri=True)
            except sqlite3.Error:
                continue
            try:
                db.execute("SELECT 1 FROM sqlite_master LIMIT 1").fetchall()
                return db
            except sqlite3.Error:
                db.close()
        raise fault

    def _free_bytes(self) -> int:
        try:
            stats = os.statvfs(os.path.dirname(os.path.abspath(self.path)))
        except OSError:
            return MIN_FREE_BYTES
        return stats.f_bavail * stats.f_frsize

    def _fs_readonly(self) -> bool:
        try:
            return bool(os.statvfs(os.path.dirname(os.path.abspath(self.path))).f_flag & os.ST_RDONLY)
        except OSError:
            return False

    def _fault(self, error: sqlite3.Error) -> StoreError:
        text = str(error).lower()
        code = getattr(error, "sqlite_errorcode", None)
        if self._fs_readonly():
            return StoreError(self.path, "read-only",
                              "the file system is read-only; sessions cannot be written")
        if self._free_bytes() < MIN_FREE_BYTES:  # SQLite may say only "disk I/O error"
            return StoreError(self.path, "full", "the disk is full; sessions cannot be written")
        if "full" in text or code == 13:  # SQLITE_FULL
            return StoreError(self.path, "full", "the disk is full; sessions cannot be written")
        if "readonly" in text or "read-only" in text or code == 8:  # SQLITE_READONLY
            return StoreError(self.path, "read-only", "the database is read-only; sessions cannot be written")
        if "locked" in text or "busy" in text or code in (5, 6):  # SQLITE_BUSY, SQLITE_LOCKED
            return StoreError(self.path, "locked",
                              f"the database stayed locked for {self.busy_timeout_s:g} s")
        return StoreError(self.path, "unavailable", f"cannot be used ({error})")

    def _fresh_after(self) -> float:
        return time.time() - self.idle_expiry_s

    def create(self, owner: str, session_id: str, fingerprint: str, state: SessionState) -> Stored | None:
        """Insert a new session; returns None when the owner has that id already (nothing changes)."""
        now = time.time()
        with self._connect() as db:
            try:
                db.execute("BEGIN IMMEDIATE")
                # An expired session of that id gives way to the new one.
                db.execute("DELETE FROM owned_sessions WHERE owner = ? AND id = ? AND updated < ?",
                           (owner, session_id, self._fresh_after()))
                db.execute("INSERT INTO owned_sessions VALUES (?, ?, 1, ?, ?, ?, ?)",
                           (owner, session_id, now, now, fingerprint, state.model_dump_json()))
                db.execute("COMMIT")
            except sqlite3.IntegrityError:
                db.execute("ROLLBACK")
                return None
        return Stored(owner, session_id, 1, now, now, fingerprint, state)

    def get(self, owner: str, session_id: str) -> Stored | None:
        with self._read() as db:
            row = db.execute("SELECT owner, id, version, created, updated, fingerprint, state "
                             "FROM owned_sessions WHERE owner = ? AND id = ? AND updated >= ?",
                             (owner, session_id, self._fresh_after())).fetchone()
        return None if row is None else _stored(row)

    def update(self, stored: Stored, state: SessionState) -> Stored:
        """Write `state` over the version `stored` was read at; `StaleError` if it moved on."""
        now = time.time()
        with self._connect() as db:
            cursor = db.execute(
                "UPDATE owned_sessions SET state = ?, version = version + 1, updated = ? "
                "WHERE owner = ? AND id = ? AND version = ?",
                (state.model_dump_json(), now, stored.owner, stored.id, stored.version))
            if cursor.rowcount != 1:
                raise StaleError(stored.id)
        return Stored(stored.owner, stored.id, stored.version + 1, stored.created, now, stored.fingerprint,
                      state)

    def delete(self, owner: str, session_id: str) -> bool:
        with self._connect() as db:
            return db.execute("DELETE FROM owned_sessions WHERE owner = ? AND id = ? AND updated >= ?",
                              (owner, session_id, self._fresh_after())).rowcount == 1

    def list(self, owner: str, limit: int = 100, after: str | None = None) -> Page:
        """The owner's sessions, oldest first, `limit` at a time; `after` is a page's `next`."""
        start = int(after) if after else 0
        with self._read() as db:
            rows = db.execute("SELECT owner, id, version, created, updated, fingerprint, state, rowid "
                              "FROM owned_sessions WHERE owner = ? AND rowid > ? AND updated >= ? "
                              "ORDER BY rowid LIMIT ?",
                              (owner, start, self._fresh_after(), limit + 1)).fetchall()
        more = len(rows) > limit
        rows = rows[:limit]
        return Page([_stored(r) for r in rows], str(rows[-1][7]) if more else None)

    def sweep(self) -> int:
        """Delete the sessions idle for longer than the expiry; how many went."""
        with self._connect() as db:
            return db.execute("DELETE FROM owned_sessions WHERE updated < ?", (self._fresh_after(),)).rowcount

    def health(self) -> str:
        """'ok', or why writes would fail now: 'full', 'read-only', 'locked', 'unavailable'."""
        try:
            with self._read() as db:
                db.execute("SELECT 1 FROM owned_sessions LIMIT 1").fetchall()
        except StoreError as error:
            return error.state
        folder = os.path.dirname(os.path.abspath(self.path))
        if self._fs_readonly() or not os.access(self.path, os.W_OK) or not os.access(folder, os.W_OK):
            return "read-only"
        if self._free_bytes() < MIN_FREE_BYTES:
            return "full"
        return "ok"


def _stored(row: tuple[Any, ...]) -> Stored:
    return Stored(str(row[0]), str(row[1]), int(row[2]), float(row[3]), float(row[4]), str(row[5]),
                  SessionState.model_validate_json(str(row[6])))
