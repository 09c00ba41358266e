"""One interface for every language model: messages in, a validated pydantic object out.

A pydantic model *is* the schema: its docstring and field descriptions are what the model
reads. Providers only turn messages plus a JSON schema into raw text (`Provider.generate`);
`SchemaBackend` does the rest in one place for all of them: build and check the schema,
consult the cache, validate the answer, re-ask with the validation error, give up after
`max_attempts`.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields, replace
from typing import Any, Literal, Protocol, TypeGuard, TypeVar, runtime_checkable

from pydantic import BaseModel, ValidationError

from whichone.errors import BackendConfigError, BackendRetryError
from whichone.llm.cache import ResponseCache, cache_key

Role = Literal["system", "user", "assistant"]
T = TypeVar("T", bound=BaseModel)

DEFAULT_MAX_ATTEMPTS = 3
_FENCE = re.compile(r"\A\s*```(?:json|JSON)?[ \t]*\n?(.*?)\n?[ \t]*```\s*\Z", re.DOTALL)


@dataclass(frozen=True)
class Message:
    """One chat turn."""

    role: Role
    content: str


class Backend(Protocol):
    """Anything that answers chat messages with an instance of a pydantic model."""

    def complete(self, messages: Sequence[Message], schema: type[T]) -> T:
        """Answer `messages` with a `schema` instance, or raise `BackendError`."""
        ...


class Provider(Protocol):
    """The raw part a model server or library supplies; everything else is shared."""

    @property
    def kind(self) -> str:
        """Backend kind for cache keys and messages ('openai', 'local', ...)."""
        ...

    @property
    def model(self) -> str:
        """Model identity for cache keys and messages."""
        ...

    def settings(self) -> Mapping[str, Any]:
        """Generation settings that change the answer (they key the cache)."""
        ...

    def generate(self, messages: Sequence[Message], json_schema: Mapping[str, Any]) -> str:
        """Return the model's raw text for `messages`, constrained to `json_schema` if it can."""
        ...

    def close(self) -> None:
        """Release connections or loaded weights."""
        ...


@dataclass(frozen=True)
class TokenUsage:
    """Tokens one generation used, as the model reported them (OpenAI's `usage` field)."""

    prompt_tokens: int
    completion_tokens: int


def usage_from(data: object) -> TokenUsage | None:
    """`TokenUsage` from an OpenAI-style ``usage`` mapping, or None when absent or malformed.

    OpenAI-compatible servers and llama-cpp-python's completion dict both carry
    ``{"prompt_tokens": N, "completion_tokens": M, ...}``.
    """
    if not isinstance(data, Mapping):
        return None
    prompt, completion = data.get("prompt_tokens"), data.get("completion_tokens")
    if _count(prompt) and _count(completion):
        return TokenUsage(prompt, completion)
    return None


def _count(value: object) -> TypeGuard[int]:
    return isinstance(value, int) and not isinstance(value, bool) and value >= 0


@runtime_checkable
class ReportsUsage(Protocol):
    """A provider that says what its latest `generate` used (None: it did not say)."""

    last_usage: TokenUsage | None


@dataclass
class BackendStats:
    """What a backend has done, so benchmarks can show model use and that reruns were free.

    Field names (read them before and after a piece of work, or use `since`):

    - ``generations``: model calls, i.e. requests that reached the model (re-asks included);
    - ``cache_hits``: answers served from the cache (no model call, no tokens);
    - ``retries``: re-asks after an invalid answer (each is also a generation);
    - ``prompt_tokens`` / ``completion_tokens``: summed over the generations whose provider
      reported usage (OpenAI-compatible ``usage``; llama-cpp-python's completion dict);
    - ``unmetered``: generations whose provider reported no usage (their tokens are unknown,
      not zero: the scripted backend, a server that omits ``usage``).
    """

    generations: int = 0
    cache_hits: int = 0
    retries: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    unmetered: int = 0

    @property
    def total_tokens(self) -> int:
        return self.prompt_tokens + self.completion_tokens

    def snapshot(self) -> BackendStats:
        """A copy, to subtract later with `since`."""
        return replace(self)

    def since(self, earlier: BackendStats) -> BackendStats:
        """What was done after `earlier` (a `snapshot` of these stats)."""
        return BackendStats(**{f.name: getattr(self, f.name) - getattr(earlier, f.name) for f in fields(self)})

    def record(self, usage: TokenUsage | None) -> None:
        """Count one generation's tokens (or that they are unknown)."""
        if usage is None:
            self.unmetered += 1
        else:
            self.prompt_tokens += usage.prompt_tokens
            self.completion_tokens += usage.completion_tokens


def stats_of(backend: object) -> BackendStats | None:
    """The `BackendStats` of a backend that keeps them (every `SchemaBackend`), else None."""
    stats = getattr(backend, "stats", None)
    return stats if isinstance(stats, BackendStats) else None


def json_schema_for(schema: type[BaseModel]) -> dict[str, Any]:
    """The JSON schema sent to the model; recursive models are refused (servers choke)."""
    js = schema.model_json_schema()
    cycle = _ref_cycle(js)
    if cycle:
        raise BackendConfigError(
            schema.__name__,
            "recursive schema (" + " -> ".join(cycle) + "); some servers cannot handle "
            "recursion, send a flat list of nodes with parent ids instead",
        )
    return js


def _refs(node: Any) -> set[str]:
    """Names of every `#/$defs/NAME` reference inside `node`."""
    found: set[str] = set()
    stack = [node]
    while stack:
        item = stack.pop()
        if isinstance(item, dict):
            ref = item.get("$ref")
            if isinstance(ref, str):
                found.add(ref.removeprefix("#/$defs/"))
            stack.extend(v for k, v in item.items() if k != "$defs")
        elif isinstance(item, list):
            stack.extend(item)
    return found


def _ref_cycle(js: Mapping[str, Any]) -> list[str]:
    """A cycle of definitions reachable from the root, as a list of names, or []."""
    defs: Mapping[str, Any] = js.get("$defs", {})
    edges = {name: _refs(body) for name, body in defs.items()}
    if "#" in _refs(js) or any("#" in targets for targets in edges.values()):
        return ["#", "#"]
    # Iterative depth-first search with colours: grey = on the current path.
    colour: dict[str, int] = {}
    for start in sorted(_refs(js)):
        path: list[str] = []
        stack: list[tuple[str, bool]] = [(start, True)]
        while stack:
            name, entering = stack.pop()
            if not entering:
                colour[name] = 2
                path.pop()
                continue
            state = colour.get(name, 0)
            if state == 1:
                return [*path[path.index(name) :], name]
            if state == 2 or name not in edges:
                continue
            colour[name] = 1
            path.append(name)
            stack.append((name, False))
            stack.extend((target, True) for target in sorted(edges[name]))
    return []


def strip_fence(raw: str) -> str:
    """Drop one surrounding ```json fence, which chat models add despite instructions."""
    match = _FENCE.match(raw)
    return match.group(1) if match else raw.strip()


def describe_validation_error(error: ValidationError) -> str:
    """A compact, URL-free description of what was wrong, to feed back to the model."""
    lines = []
    for item in error.errors(include_url=False):
        where = ".".join(str(part) for part in item["loc"]) or "(top level)"
        lines.append(f"{where}: {item['msg']}")
    return "; ".join(lines)


def schema_instruction(json_schema: Mapping[str, Any]) -> str:
    """The text that shows the model the schema when the server cannot enforce it."""
    return (
        "Reply with a single JSON object and nothing else. It must match this JSON schema "
        "(read its descriptions, they are instructions):\n"
        + json.dumps(json_schema, separators=(",", ":"), ensure_ascii=False)
    )


def with_schema_instruction(messages: Sequence[Message], json_schema: Mapping[str, Any]) -> list[Message]:
    """`messages` with the schema appended to the system message (or a new one first)."""
    text = schema_instruction(json_schema)
    out = list(messages)
    if out and out[0].role == "system":
        out[0] = Message("system", out[0].content.rstrip() + "\n\n" + text)
    else:
        out.insert(0, Message("system", text))
    return out


def reask_messages(raw: str, problem: str) -> list[Message]:
    """The two turns appended after an invalid answer: the answer, then what was wrong."""
    return [
        Message("assistant", raw),
        Message(
            "user",
            f"That reply is not valid: {problem}. Reply again with only a JSON object that matches the schema.",
        ),
    ]


class SchemaBackend:
    """The shared validate/re-ask/cache logic around one provider; a `Backend`."""

    def __init__(
        self,
        provider: Provider,
        *,
        max_attempts: int = DEFAULT_MAX_ATTEMPTS,
        cache: ResponseCache | None = None,
    ) -> None:
        if max_attempts < 1:
            raise BackendConfigError(str(max_attempts), "max_attempts must be at least 1")
        self.provider = provider
        self.max_attempts = max_attempts
        self.cache = cache
        self.stats = BackendStats()

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.label!r}, max_attempts={self.max_attempts})"

    @property
    def label(self) -> str:
        """`kind:model`, for messages and listings."""
        return f"{self.provider.kind}:{self.provider.model}"

    def complete(self, messages: Sequence[Message], schema: type[T]) -> T:
        """Ask until the answer validates against `schema`, at most `max_attempts` times."""
        js = json_schema_for(schema)
        key = self._key(messages, js)
        if key is not None and self.cache is not None:
            cached = self.cache.get(key)
            if cached is not None:
                try:
                    result = schema.model_validate_json(strip_fence(cached))
                except ValidationError:
                    pass  # a stale or damaged entry: regenerate and overwrite it
                else:
                    self.stats.cache_hits += 1
                    return result
        conversation = list(messages)
        raw, problem = "", ""
        for attempt in range(1, self.max_attempts + 1):
            if attempt > 1:
                self.stats.retries += 1
                conversation.extend(reask_messages(raw, problem))
            self.stats.generations += 1
            raw = self.provider.generate(conversation, js)
            usage = self.provider.last_usage if isinstance(self.provider, ReportsUsage) else None
            self.stats.record(usage)
            try:
                result = schema.model_validate_json(strip_fence(raw))
            except ValidationError as error:
                problem = describe_validation_error(error)
                continue
            if key is not None and self.cache is not None:
                self.cache.put(key, raw)
            return result
        raise BackendRetryError(self.max_attempts, raw, problem)

    def close(self) -> None:
        """Close the provider (connections, loaded model)."""
        self.provider.close()

    def __enter__(self) -> SchemaBackend:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _key(self, messages: Sequence[Message], js: Mapping[str, Any]) -> str | None:
        if self.cache is None:
            return None
        return cache_key(self.provider.kind, self.provider.model, messages, js, self.provider.settings())
