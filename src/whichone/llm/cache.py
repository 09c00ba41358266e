"""A disk cache of validated model answers, so benchmark reruns are reproducible and free.

The key is the sha256 of everything that decides an answer: backend kind, model,
messages, JSON schema and generation settings. Entries are small JSON files in a
folder (``.whichone-cache/`` under the current directory unless a path is given),
fanned out by the first two hex digits of the key. Only validated outputs are stored
(`SchemaBackend` decides that), so a cached answer is one that was accepted before.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

from whichone.errors import BackendError

if TYPE_CHECKING:
    from whichone.llm.backend import Message

DEFAULT_CACHE_DIR = ".whichone-cache"
_FORMAT = 1


class ResponseCache(Protocol):
    """Where `SchemaBackend` looks up and stores raw outputs by key."""

    def get(self, key: str) -> str | None:
        """The stored output for `key`, or None."""
        ...

    def put(self, key: str, output: str) -> None:
        """Store a validated output under `key`."""
        ...


def cache_key(
    kind: str,
    model: str,
    messages: Sequence[Message],
    json_schema: Mapping[str, Any],
    settings: Mapping[str, Any],
) -> str:
    """sha256 hex of a canonical JSON of the inputs that decide the answer."""
    material = {
        "format": _FORMAT,
        "kind": kind,
        "model": model,
        "messages": [[m.role, m.content] for m in messages],
        "schema": json_schema,
        "settings": dict(settings),
    }
    text = json.dumps(material, sort_keys=True, separators=(",", ":"), ensure_ascii=False)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


class DiskCache:
    """A folder of JSON files, one per key; safe against torn writes (atomic rename)."""

    def __init__(self, path: str | Path | None = None) -> None:
        self.path = Path(path) if path is not None else Path.cwd() / DEFAULT_CACHE_DIR

    def __repr__(self) -> str:
        return f"DiskCache({str(self.path)!r})"

    def _file(self, key: str) -> Path:
        if len(key) != 64 or any(c not in "0123456789abcdef" for c in key):
            raise BackendError(f"cache key must be a sha256 hex digest, got {key!r}")
        return self.path / key[:2] / f"{key}.json"

    def get(self, key: str) -> str | None:
        """The stored output, or None when absent or unreadable as an entry."""
        file = self._file(key)
        try:
            entry = json.loads(file.read_text(encoding="utf-8"))
        except FileNotFoundError:
            return None
        except (OSError, UnicodeDecodeError, json.JSONDecodeError):
            return None  # a damaged entry is a miss; the next put replaces it
        if not isinstance(entry, dict) or entry.get("format") != _FORMAT:
            return None
        output = entry.get("output")
        return output if isinstance(output, str) else None

    def put(self, key: str, output: str) -> None:
        """Write the entry atomically; failure to write is a `BackendError` naming the path."""
        file = self._file(key)
        entry = json.dumps({"format": _FORMAT, "key": key, "output": output}, ensure_ascii=False)
        try:
            file.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=file.parent, prefix=".tmp-", suffix=".json")
            try:
                with os.fdopen(fd, "w", encoding="utf-8") as handle:
                    handle.write(entry)
                os.replace(tmp, file)
            except BaseException:
                Path(tmp).unlink(missing_ok=True)
                raise
        except OSError as error:
            raise BackendError(f"cannot write llm cache entry {file}: {error}") from error

    def __len__(self) -> int:
        """Number of stored entries (for tests and `whichone cache` listings)."""
        if not self.path.is_dir():
            return 0
        return sum(1 for f in self.path.glob("??/*.json") if not f.name.startswith("."))
