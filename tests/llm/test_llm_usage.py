"""Model-use counters: calls and tokens in `BackendStats`, read before and after a piece of work."""

from __future__ import annotations

from pathlib import Path
from typing import Literal

import pytest
from pydantic import BaseModel, Field

from whichone.errors import BackendRetryError
from whichone.llm import DiskCache, Message, ScriptedBackend, TokenUsage, stats_of
from whichone.llm.backend import BackendStats, usage_from
from whichone.llm.local import local_backend


class Colour(BaseModel):
    """Which colour the person means."""

    answer: Literal["red", "green", "blue"] = Field(description="the colour named")


ASK = [Message("user", "Which colour?")]


@pytest.mark.parametrize(
    ("data", "expected"),
    [
        ({"prompt_tokens": 12, "completion_tokens": 3, "total_tokens": 15}, TokenUsage(12, 3)),
        ({"prompt_tokens": 0, "completion_tokens": 0}, TokenUsage(0, 0)),
        ({"prompt_tokens": 12}, None),
        ({"prompt_tokens": -1, "completion_tokens": 3}, None),
        ({"prompt_tokens": True, "completion_tokens": 3}, None),
        ({"prompt_tokens": "12", "completion_tokens": 3}, None),
        (None, None),
        ([12, 3], None),
    ],
)
def test_usage_from_reads_only_well_formed_counts(data: object, expected: TokenUsage | None) -> None:
    assert usage_from(data) == expected


def test_tokens_of_every_attempt_are_summed() -> None:
    backend = ScriptedBackend(['{"answer": "pink"}', '{"answer": "red"}'],
                              usage=[TokenUsage(100, 7), TokenUsage(130, 5)])
    backend.complete(ASK, Colour)
    stats = backend.stats
    assert (stats.generations, stats.retries, stats.prompt_tokens, stats.completion_tokens) == (2, 1, 230, 12)
    assert stats.total_tokens == 242 and stats.unmetered == 0


def test_unreported_usage_is_counted_as_unmetered_not_as_zero_tokens() -> None:
    backend = ScriptedBackend(['{"answer": "red"}', '{"answer": "blue"}'], usage=[TokenUsage(9, 2)])
    backend.complete(ASK, Colour)
    backend.complete([Message("user", "And now?")], Colour)
    assert (backend.stats.generations, backend.stats.unmetered, backend.stats.total_tokens) == (2, 1, 11)


def test_since_gives_the_use_of_one_piece_of_work() -> None:
    backend = ScriptedBackend(['{"answer": "red"}', "nope", '{"answer": "green"}'],
                              usage=[TokenUsage(10, 1), TokenUsage(20, 2), TokenUsage(30, 3)])
    backend.complete(ASK, Colour)
    before = backend.stats.snapshot()
    backend.complete([Message("user", "Again?")], Colour)
    used = backend.stats.since(before)
    assert used == BackendStats(generations=2, retries=1, prompt_tokens=50, completion_tokens=5)
    assert before.generations == 1  # the snapshot did not move with the stats
    assert stats_of(backend) is backend.stats and stats_of(object()) is None


def test_failed_attempts_still_count_their_tokens() -> None:
    backend = ScriptedBackend(["no", "still no"], max_attempts=2, usage=[TokenUsage(5, 1), TokenUsage(6, 1)])
    with pytest.raises(BackendRetryError):
        backend.complete(ASK, Colour)
    assert (backend.stats.generations, backend.stats.total_tokens) == (2, 13)


def test_cache_hits_use_no_tokens(tmp_path: Path) -> None:
    cache = DiskCache(tmp_path)
    ScriptedBackend(['{"answer": "red"}'], cache=cache, usage=[TokenUsage(8, 2)]).complete(ASK, Colour)
    rerun = ScriptedBackend([], cache=cache)
    assert rerun.complete(ASK, Colour).answer == "red"
    assert (rerun.stats.cache_hits, rerun.stats.generations, rerun.stats.total_tokens) == (1, 0, 0)


@pytest.mark.usefixtures("llama_cpp_installed")
def test_the_local_model_reports_its_tokens(embedded_gguf: Path) -> None:
    backend = local_backend(embedded_gguf, chat_format="chatml", max_tokens=16, n_threads=1)
    backend.complete([Message("user", "What colour is the sky: red, green or blue?")], Colour)
    stats = backend.stats
    assert stats.unmetered == 0
    # the prompt holds the schema (hundreds of characters), so it is far longer than 20 tokens
    assert stats.prompt_tokens > 20 and 1 <= stats.completion_tokens <= 16 * stats.generations
    backend.close()
