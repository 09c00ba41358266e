"""The OpenAI-compatible client against a real llama.cpp server running the embedded model.

No mocks: a `python -m llama_cpp.server` process on 127.0.0.1 serves SmolLM2-135M. The
schema is an enum choice so that even this tiny model answers validly and fast.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Literal

import pytest
from pydantic import BaseModel, Field

from whichone.errors import BackendError
from whichone.llm import DiskCache, Message
from whichone.llm.openai_compat import OpenAICompatProvider, openai_backend

if TYPE_CHECKING:  # annotations only: conftest is not imported by tests
    from conftest import LlamaServer


class Colour(BaseModel):
    """The colour that answers the question."""

    answer: Literal["red", "green", "blue"] = Field(description="one of red, green, blue")


SKY = [
    Message("system", "You answer questions about colours with one word."),
    Message("user", "What colour is the sky on a clear day: red, green or blue?"),
]
GRASS = [Message("user", "What colour is fresh grass: red, green or blue?")]
SETTINGS = {"max_tokens": 24, "timeout_s": 60.0}
QUICK = {**SETTINGS, "schema_in_prompt": False}  # a short prompt where the answer hardly matters


def provider_of(backend: object) -> OpenAICompatProvider:
    provider = getattr(backend, "provider", None)
    assert isinstance(provider, OpenAICompatProvider)
    return provider


def test_schema_valid_answer(llama_server: LlamaServer) -> None:
    backend = openai_backend("smollm2", llama_server.base_url, **SETTINGS)
    result = backend.complete(SKY, Colour)
    assert isinstance(result, Colour)
    assert result.answer in {"red", "green", "blue"}
    provider = provider_of(backend)
    # llama-cpp-python's server refuses json_schema (422) and takes json_object + schema.
    assert provider.mode == "json_object_schema"
    backend.complete(GRASS, Colour)
    assert provider.requests_sent == 3  # the refused mode was not tried again
    assert backend.stats.unmetered == 0 and backend.stats.prompt_tokens > 0  # the server reports usage
    assert backend.stats.completion_tokens > 0
    backend.close()


def test_cache_makes_the_second_call_free(llama_server: LlamaServer, tmp_path: Path) -> None:
    cache = DiskCache(tmp_path / "cache")
    backend = openai_backend("smollm2", llama_server.base_url, cache=cache, **SETTINGS)
    first = backend.complete(GRASS, Colour)
    sent = provider_of(backend).requests_sent
    assert sent >= 1 and len(cache) == 1
    started = time.perf_counter()
    again = backend.complete(GRASS, Colour)
    elapsed = time.perf_counter() - started
    assert again == first
    assert provider_of(backend).requests_sent == sent
    assert backend.stats.cache_hits == 1
    assert elapsed < 0.5
    rerun = openai_backend("smollm2", llama_server.base_url, cache=cache, **SETTINGS)
    assert rerun.complete(GRASS, Colour) == first
    assert provider_of(rerun).requests_sent == 0
    backend.close()
    rerun.close()


def test_tiny_timeout_is_a_backend_error(llama_server: LlamaServer) -> None:
    backend = openai_backend("smollm2", llama_server.base_url, max_tokens=24, timeout_s=0.01)
    with pytest.raises(BackendError, match=r"no answer within 0\.01 s") as caught:
        backend.complete(SKY, Colour)
    assert llama_server.base_url in str(caught.value) and "smollm2" in str(caught.value)
    backend.close()


def test_refused_connection_is_a_backend_error(closed_port_url: str) -> None:
    url = closed_port_url
    backend = openai_backend("smollm2", url, **SETTINGS)
    with pytest.raises(BackendError, match="cannot connect") as caught:
        backend.complete(SKY, Colour)
    assert url in str(caught.value)


def test_server_killed_mid_run(own_llama_server: Callable[[], LlamaServer]) -> None:
    server = own_llama_server()
    backend = openai_backend("smollm2", server.base_url, **QUICK)
    assert backend.complete(SKY, Colour).answer in {"red", "green", "blue"}
    server.kill()
    with pytest.raises(BackendError) as caught:
        backend.complete(GRASS, Colour)
    assert server.base_url in str(caught.value) and "smollm2" in str(caught.value)
    backend.close()


def test_server_killed_during_a_request(own_llama_server: Callable[[], LlamaServer]) -> None:
    server = own_llama_server()
    backend = openai_backend("smollm2", server.base_url, **QUICK)
    killer = threading.Timer(0.05, server.kill)  # long before the prompt is even read
    killer.start()
    try:
        with pytest.raises(BackendError) as caught:
            backend.complete(SKY, Colour)
    finally:
        killer.join()
    assert server.base_url in str(caught.value)
    assert server.process.returncode is not None
    backend.close()
