"""A backend that plays back scripted answers: for tests, examples and offline demos.

It goes through exactly the same validate/re-ask/cache path as a real model
(`SchemaBackend`), so a test can script an invalid answer followed by a valid one and see
the validation error fed back. Every conversation it was sent is recorded. It reports no
token usage (its generations count as ``unmetered``) unless a test scripts some.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from whichone.errors import BackendError
from whichone.llm.backend import DEFAULT_MAX_ATTEMPTS, Message, SchemaBackend, TokenUsage
from whichone.llm.cache import ResponseCache

Scripted = str | Mapping[str, Any]
"""One raw answer: text as a model would send it, or a mapping sent as its JSON."""


class ScriptedProvider:
    """Returns the scripted outputs in order and records what it was asked."""

    kind = "scripted"

    def __init__(
        self,
        outputs: Iterable[Scripted],
        *,
        name: str = "script",
        usage: Iterable[TokenUsage | None] = (),
    ) -> None:
        self._outputs = [o if isinstance(o, str) else json.dumps(dict(o)) for o in outputs]
        self._name = name
        self._usage = list(usage)
        self.received: list[list[Message]] = []
        self.schemas: list[dict[str, Any]] = []
        self.last_usage: TokenUsage | None = None
        """The scripted usage of the latest output (`usage[i]` for output i; None past its end)."""

    @property
    def model(self) -> str:
        return self._name

    @property
    def remaining(self) -> int:
        """Scripted outputs not yet played."""
        return len(self._outputs) - len(self.received)

    def settings(self) -> dict[str, Any]:
        return {}

    def generate(self, messages: Sequence[Message], json_schema: Mapping[str, Any]) -> str:
        used = len(self.received)
        if used >= len(self._outputs):
            raise BackendError(f"scripted backend {self._name!r} ran out after {len(self._outputs)} output(s)")
        self.received.append(list(messages))
        self.schemas.append(dict(json_schema))
        self.last_usage = self._usage[used] if used < len(self._usage) else None
        return self._outputs[used]

    def close(self) -> None:
        """Nothing to release."""


class ScriptedBackend(SchemaBackend):
    """`SchemaBackend` over a `ScriptedProvider`; `received` holds each conversation sent."""

    provider: ScriptedProvider

    def __init__(
        self,
        outputs: Iterable[Scripted],
        *,
        max_attempts: int = DEFAULT_MAX_ATTEMPTS,
        cache: ResponseCache | None = None,
        name: str = "script",
        usage: Iterable[TokenUsage | None] = (),
    ) -> None:
        provider = ScriptedProvider(outputs, name=name, usage=usage)
        super().__init__(provider, max_attempts=max_attempts, cache=cache)

    @property
    def received(self) -> list[list[Message]]:
        """Every message list passed to the model, one per generation, in order."""
        return self.provider.received
