"""The disk cache: keying, hits and misses, and that only validated answers are kept."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Literal

import pytest
from pydantic import BaseModel

from whichone.errors import BackendError, BackendRetryError
from whichone.llm import DiskCache, Message, ScriptedBackend, cache_key


class Colour(BaseModel):
    """Which colour."""

    answer: Literal["red", "green", "blue"]


class Size(BaseModel):
    """Which size."""

    answer: Literal["small", "large"]


ASK = [Message("user", "Which colour?")]
BASE = ("openai", "m", ASK, {"type": "object"}, {"temperature": 0})


def test_key_is_stable_and_hex() -> None:
    key = cache_key(*BASE)
    assert key == cache_key(*BASE)
    assert len(key) == 64 and int(key, 16) >= 0


@pytest.mark.parametrize(
    "changed",
    [
        ("local", "m", ASK, {"type": "object"}, {"temperature": 0}),
        ("openai", "m2", ASK, {"type": "object"}, {"temperature": 0}),
        (
            "openai",
            "m",
            [Message("system", "Which colour?")],
            {"type": "object"},
            {"temperature": 0},
        ),
        ("openai", "m", [Message("user", "Which size?")], {"type": "object"}, {"temperature": 0}),
        ("openai", "m", ASK, {"type": "array"}, {"temperature": 0}),
        ("openai", "m", ASK, {"type": "object"}, {"temperature": 0.5}),
        ("openai", "m", ASK, {"type": "object"}, {"temperature": 0, "seed": 1}),
    ],
)
def test_key_changes_with_every_input(changed: tuple[Any, ...]) -> None:
    assert cache_key(*changed) != cache_key(*BASE)


def test_key_ignores_dict_order() -> None:
    a = cache_key("k", "m", ASK, {"a": 1, "b": 2}, {"x": 1, "y": 2})
    b = cache_key("k", "m", ASK, {"b": 2, "a": 1}, {"y": 2, "x": 1})
    assert a == b


def test_default_location_is_under_the_current_directory(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    cache = DiskCache()
    assert cache.path == tmp_path / ".whichone-cache"
    assert not cache.path.exists()  # nothing is created until something is stored
    cache.put("a" * 64, "x")
    assert (tmp_path / ".whichone-cache" / "aa" / ("a" * 64 + ".json")).is_file()


def test_miss_put_get(tmp_path: Path) -> None:
    cache = DiskCache(tmp_path)
    key = "0" * 64
    assert cache.get(key) is None
    cache.put(key, '{"answer": "red"}')
    assert cache.get(key) == '{"answer": "red"}'
    assert len(cache) == 1
    assert list(tmp_path.rglob(".tmp-*")) == []


def test_damaged_entry_is_a_miss(tmp_path: Path) -> None:
    cache = DiskCache(tmp_path)
    key = "1" * 64
    cache.put(key, "x")
    (tmp_path / "11" / f"{key}.json").write_text("{not json", encoding="utf-8")
    assert cache.get(key) is None


def test_key_must_be_a_digest(tmp_path: Path) -> None:
    with pytest.raises(BackendError, match="sha256"):
        DiskCache(tmp_path).get("../../etc/passwd")


def test_unwritable_cache_is_a_backend_error(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("", encoding="utf-8")
    with pytest.raises(BackendError, match="cannot write llm cache entry"):
        DiskCache(blocker).put("2" * 64, "x")


def test_second_run_is_served_from_cache(tmp_path: Path) -> None:
    cache = DiskCache(tmp_path)
    first = ScriptedBackend([{"answer": "red"}], cache=cache)
    assert first.complete(ASK, Colour).answer == "red"
    assert (first.stats.generations, first.stats.cache_hits) == (1, 0)
    rerun = ScriptedBackend([], cache=cache)  # would raise if it were asked to generate
    assert rerun.complete(ASK, Colour).answer == "red"
    assert (rerun.stats.generations, rerun.stats.cache_hits) == (0, 1)


def test_other_schema_or_messages_miss(tmp_path: Path) -> None:
    cache = DiskCache(tmp_path)
    ScriptedBackend([{"answer": "red"}], cache=cache).complete(ASK, Colour)
    other = ScriptedBackend([{"answer": "small"}, {"answer": "blue"}], cache=cache)
    assert other.complete(ASK, Size).answer == "small"
    assert other.complete([Message("user", "And now?")], Colour).answer == "blue"
    assert other.stats.cache_hits == 0 and len(cache) == 3


def test_model_name_keys_the_cache(tmp_path: Path) -> None:
    cache = DiskCache(tmp_path)
    ScriptedBackend([{"answer": "red"}], cache=cache, name="a").complete(ASK, Colour)
    other = ScriptedBackend([{"answer": "green"}], cache=cache, name="b")
    assert other.complete(ASK, Colour).answer == "green"


def test_only_validated_outputs_are_stored(tmp_path: Path) -> None:
    cache = DiskCache(tmp_path)
    backend = ScriptedBackend(['{"answer": "pink"}', '{"answer": "blue"}'], cache=cache)
    backend.complete(ASK, Colour)
    stored = [json.loads(p.read_text(encoding="utf-8"))["output"] for p in tmp_path.rglob("*.json")]
    assert stored == ['{"answer": "blue"}']
    failing = ScriptedBackend(["nope"] * 3, cache=DiskCache(tmp_path / "other"))
    with pytest.raises(BackendRetryError):
        failing.complete(ASK, Colour)
    assert len(DiskCache(tmp_path / "other")) == 0


def test_cached_output_that_no_longer_validates_is_regenerated(tmp_path: Path) -> None:
    cache = DiskCache(tmp_path)
    backend = ScriptedBackend([{"answer": "red"}, {"answer": "green"}], cache=cache)
    backend.complete(ASK, Colour)
    (entry,) = tmp_path.rglob("*.json")
    data = json.loads(entry.read_text(encoding="utf-8"))
    entry.write_text(json.dumps({**data, "output": '{"answer": "pink"}'}), encoding="utf-8")
    assert backend.complete(ASK, Colour).answer == "green"
    assert backend.stats.generations == 2
    assert cache.get(data["key"]) == '{"answer": "green"}'
