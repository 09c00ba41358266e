"""A client for any OpenAI-compatible chat-completions server (Ollama, vLLM, llama.cpp, hosted).

Only the common subset of the API is used: ``POST {base_url}/chat/completions`` with
``model``, ``messages``, ``temperature``, ``max_tokens``, ``seed`` and ``response_format``.
Servers differ in how they take a schema, so the provider tries, in order, and keeps the
first one the server accepts for the rest of its life:

1. ``{"type": "json_schema", "json_schema": {"name", "schema", "strict": true}}`` (OpenAI, vLLM,
   llama.cpp's own server, recent Ollama);
2. ``{"type": "json_object", "schema": ...}`` (llama-cpp-python's server, which refuses 1);
3. ``{"type": "json_object"}``;
4. no ``response_format``: the schema only in the system message.

A mode counts as refused when the server answers 400 or 422 (or 500 naming
``response_format``, as llama-cpp-python's server does). The API key is read from the
environment variable named `api_key_env` when the provider is built; it is sent as a bearer
token and never appears in messages, reprs or errors. The answer's ``usage`` (prompt and
completion tokens) is kept in `last_usage`, which `SchemaBackend.stats` sums.
"""

from __future__ import annotations

import copy
import json
import os
import re
from collections.abc import Mapping, Sequence
from typing import Any

import httpx

from whichone.errors import BackendConfigError, BackendError, BackendRefusedError, BackendUnreachableError
from whichone.llm.backend import (
    DEFAULT_MAX_ATTEMPTS,
    Message,
    SchemaBackend,
    TokenUsage,
    usage_from,
    with_schema_instruction,
)
from whichone.llm.cache import ResponseCache

DEFAULT_API_KEY_ENV = "OPENAI_API_KEY"
DEFAULT_TIMEOUT_S = 120.0
MODES = ("json_schema", "json_object_schema", "json_object", "prompt")
_REFUSED_STATUS = frozenset({400, 422})
_NAME_CHARS = re.compile(r"[^a-zA-Z0-9_-]")


def strict_schema(json_schema: Mapping[str, Any]) -> dict[str, Any]:
    """A copy fit for OpenAI strict mode: closed objects with every property required."""
    out: dict[str, Any] = copy.deepcopy(dict(json_schema))
    stack: list[Any] = [out]
    while stack:
        node = stack.pop()
        if isinstance(node, dict):
            props = node.get("properties")
            if isinstance(props, dict):
                node.setdefault("additionalProperties", False)
                node["required"] = list(props)
            stack.extend(node.values())
        elif isinstance(node, list):
            stack.extend(node)
    return out


def response_format(mode: str, name: str, json_schema: Mapping[str, Any]) -> dict[str, Any] | None:
    """The `response_format` body field for one of `MODES` (None: send none)."""
    if mode == "json_schema":
        safe = _NAME_CHARS.sub("_", name)[:64] or "answer"
        return {
            "type": "json_schema",
            "json_schema": {"name": safe, "schema": strict_schema(json_schema), "strict": True},
        }
    if mode == "json_object_schema":
        return {"type": "json_object", "schema": dict(json_schema)}
    if mode == "json_object":
        return {"type": "json_object"}
    return None


def _refuses_format(response: httpx.Response) -> bool:
    """Whether the server refused the request's `response_format` (not some other fault).

    400/422 are the standard answers; llama-cpp-python's server reports its request
    validation errors as 500 with the offending field in the body.
    """
    if response.status_code in _REFUSED_STATUS:
        return True
    return response.status_code == 500 and "response_format" in response.text


class OpenAICompatProvider:
    """Raw generation over HTTP; wrap it in `SchemaBackend` (see `openai_backend`)."""

    kind = "openai"

    def __init__(
        self,
        model: str,
        base_url: str,
        *,
        api_key_env: str = DEFAULT_API_KEY_ENV,
        timeout_s: float = DEFAULT_TIMEOUT_S,
        temperature: float = 0.0,
        max_tokens: int = 1024,
        seed: int | None = 0,
        schema_in_prompt: bool = True,
        environ: Mapping[str, str] | None = None,
    ) -> None:
        if not model:
            raise BackendConfigError(f"openai:{model}@{base_url}", "the model name is empty")
        if not base_url.startswith(("http://", "https://")):
            raise BackendConfigError(base_url, "the server URL must start with http:// or https://")
        if timeout_s <= 0:
            raise BackendConfigError(str(timeout_s), "the timeout must be positive")
        self._model = model
        self.base_url = base_url.rstrip("/")
        self.url = self.base_url + "/chat/completions"
        self.api_key_env = api_key_env
        self.timeout_s = timeout_s
        self.temperature = temperature
        self.max_tokens = max_tokens
        self.seed = seed
        self.schema_in_prompt = schema_in_prompt
        env = os.environ if environ is None else environ
        key = env.get(api_key_env, "")
        headers = {"Authorization": f"Bearer {key}"} if key else {}
        self._client = httpx.Client(headers=headers, timeout=httpx.Timeout(timeout_s))
        self._mode = 0
        self.requests_sent = 0
        self.last_usage: TokenUsage | None = None
        """The `usage` the server reported for the latest answer (None: it reported none)."""

    @property
    def model(self) -> str:
        return self._model

    @property
    def mode(self) -> str:
        """The response-format mode that will be tried first (see `MODES`)."""
        return MODES[self._mode]

    def __repr__(self) -> str:
        return f"OpenAICompatProvider(model={self._model!r}, base_url={self.base_url!r})"

    def settings(self) -> dict[str, Any]:
        return {
            "base_url": self.base_url,
            "temperature": self.temperature,
            "max_tokens": self.max_tokens,
            "seed": self.seed,
            "schema_in_prompt": self.schema_in_prompt,
        }

    def generate(self, messages: Sequence[Message], json_schema: Mapping[str, Any]) -> str:
        """POST once per mode until one is accepted; remember it; return the content."""
        name = str(json_schema.get("title", "answer"))
        self.last_usage = None
        for index in range(self._mode, len(MODES)):
            mode = MODES[index]
            response = self._post(self._body(mode, name, messages, json_schema))
            if index + 1 < len(MODES) and _refuses_format(response):
                self._mode = index + 1  # this server refuses that mode: never try it again
                continue
            self._check_status(response)
            return self._content(response)
        raise BackendError(f"{self.url} (model {self._model}) accepted no request format")

    def close(self) -> None:
        self._client.close()

    def _body(
        self, mode: str, name: str, messages: Sequence[Message], json_schema: Mapping[str, Any]
    ) -> dict[str, Any]:
        shown = messages
        if mode != "json_schema" or self.schema_in_prompt:
            shown = with_schema_instruction(messages, json_schema)
        body: dict[str, Any] = {
            "model": self._model,
            "messages": [{"role": m.role, "content": m.content} for m in shown],
            "temperature": self.temperature,
            "max_tokens": self.max_tokens,
            "stream": False,
        }
        if self.seed is not None:
            body["seed"] = self.seed
        fmt = response_format(mode, name, json_schema)
        if fmt is not None:
            body["response_format"] = fmt
        return body

    def _post(self, body: Mapping[str, Any]) -> httpx.Response:
        where = f"{self.url} (model {self._model})"
        self.requests_sent += 1
        try:
            return self._client.post(self.url, json=body)
        except httpx.TimeoutException as error:
            raise BackendUnreachableError(f"{where}: no answer within {self.timeout_s:g} s") from error
        except httpx.ConnectError as error:
            raise BackendUnreachableError(f"{where}: cannot connect ({error})") from error
        except httpx.TransportError as error:
            raise BackendUnreachableError(
                f"{where}: connection failed ({type(error).__name__}: {error})") from error

    def _check_status(self, response: httpx.Response) -> None:
        if response.is_success:
            return
        detail = response.text[:300]
        hint = ""
        if response.status_code in (401, 403):
            hint = f" (is the API key in ${self.api_key_env} right?)"
        raise BackendRefusedError(
            f"{self.url} (model {self._model}): HTTP {response.status_code}{hint}: {detail}")

    def _content(self, response: httpx.Response) -> str:
        where = f"{self.url} (model {self._model})"
        try:
            data = response.json()
        except (json.JSONDecodeError, UnicodeDecodeError) as error:
            raise BackendError(f"{where}: the answer is not JSON: {response.text[:200]!r}") from error
        try:
            content = data["choices"][0]["message"]["content"]
        except (KeyError, IndexError, TypeError) as error:
            raise BackendError(f"{where}: no choices[0].message in {str(data)[:200]}") from error
        self.last_usage = usage_from(data.get("usage"))
        return content if isinstance(content, str) else ""


def openai_backend(
    model: str,
    base_url: str,
    *,
    cache: ResponseCache | None = None,
    max_attempts: int = DEFAULT_MAX_ATTEMPTS,
    **options: Any,
) -> SchemaBackend:
    """A ready `Backend` for an OpenAI-compatible server; `options` go to the provider."""
    provider = OpenAICompatProvider(model, base_url, **options)
    return SchemaBackend(provider, max_attempts=max_attempts, cache=cache)
