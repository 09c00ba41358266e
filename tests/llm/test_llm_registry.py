"""The `--llm` option: parsing, errors that name the value, and the registry of kinds."""

from __future__ import annotations

from pathlib import Path

import pytest

from whichone.errors import BackendConfigError, InputError, UnknownNameError
from whichone.llm import BackendKinds, BackendOptions, ScriptedBackend, backend_from_spec, names
from whichone.llm.backend import SchemaBackend
from whichone.llm.openai_compat import OpenAICompatProvider
from whichone.llm.registry import LlmSpec, parse_spec, split_model_url


@pytest.mark.parametrize("text", ["none", "NONE", " none "])
def test_none_means_no_backend(text: str) -> None:
    assert parse_spec(text) is None
    assert backend_from_spec(text) is None


@pytest.mark.parametrize(
    ("text", "kind", "argument"),
    [
        ("local", "local", None),
        ("local:/models/x.gguf", "local", "/models/x.gguf"),
        (
            "openai:qwen2.5:7b@http://127.0.0.1:11434/v1",
            "openai",
            "qwen2.5:7b@http://127.0.0.1:11434/v1",
        ),
    ],
)
def test_parse(text: str, kind: str, argument: str | None) -> None:
    assert parse_spec(text) == LlmSpec(kind, argument, text)


def test_model_names_may_contain_colons_and_at_splits_last() -> None:
    assert split_model_url("qwen2.5:7b@http://127.0.0.1:11434/v1") == (
        "qwen2.5:7b",
        "http://127.0.0.1:11434/v1",
    )
    assert split_model_url("org/m@v2@https://api.example/v1") == (
        "org/m@v2",
        "https://api.example/v1",
    )


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("", "empty"),
        ("local:", "nothing after 'local:'"),
        ("openai", "openai:MODEL@URL"),
        ("openai:qwen2.5:7b", "no '@'"),
        ("openai:@http://127.0.0.1:1/v1", "model name"),
        ("openai:m@127.0.0.1:11434", "http://"),
        ("bogus:thing", "unknown backend kind 'bogus'"),
        ("gpt4", "unknown backend kind 'gpt4'"),
    ],
)
def test_bad_values_name_the_value(text: str, words: str) -> None:
    with pytest.raises(BackendConfigError) as caught:
        backend_from_spec(text)
    message = str(caught.value)
    assert words in message
    assert isinstance(caught.value, InputError)
    if text:
        assert text.split("@")[0] in message


def test_missing_model_file_names_the_path(tmp_path: Path) -> None:
    missing = tmp_path / "nope.gguf"
    with pytest.raises(BackendConfigError, match="no such model file") as caught:
        backend_from_spec(f"local:{missing}")
    assert str(missing) in str(caught.value)


def test_openai_spec_builds_a_backend_without_network(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("WHICHONE_TEST_KEY", "sk-test-secret")
    options = BackendOptions(api_key_env="WHICHONE_TEST_KEY", timeout_s=5, max_attempts=2)
    backend = backend_from_spec("openai:qwen2.5:7b@http://127.0.0.1:9/v1/", options)
    assert isinstance(backend, SchemaBackend)
    provider = backend.provider
    assert isinstance(provider, OpenAICompatProvider)
    assert (provider.model, provider.url) == (
        "qwen2.5:7b",
        "http://127.0.0.1:9/v1/chat/completions",
    )
    assert (provider.timeout_s, backend.max_attempts) == (5, 2)
    assert provider._client.headers["authorization"] == "Bearer sk-test-secret"
    assert "sk-test-secret" not in repr(provider) + repr(backend) + str(provider.settings())
    backend.close()


def test_key_is_read_when_built_not_later(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("WHICHONE_TEST_KEY", raising=False)
    backend = backend_from_spec(
        "openai:m@http://127.0.0.1:9/v1", BackendOptions(api_key_env="WHICHONE_TEST_KEY")
    )
    monkeypatch.setenv("WHICHONE_TEST_KEY", "sk-late")
    assert isinstance(backend, SchemaBackend)
    assert "authorization" not in backend.provider._client.headers  # type: ignore[attr-defined]


def test_builtin_kinds_are_listed() -> None:
    assert names() == ["local", "openai"]


def test_register_and_make_a_kind() -> None:
    kinds = BackendKinds()
    kinds.register("echo", lambda arg, opts: ScriptedBackend([{"x": arg}]), "echo:TEXT")
    assert kinds.names() == ["echo"] and kinds.usage("echo") == "echo:TEXT"
    backend = backend_from_spec("echo:hello", kinds=kinds)
    assert isinstance(backend, ScriptedBackend)
    assert backend.provider.remaining == 1
    with pytest.raises(BackendConfigError, match="already registered"):
        kinds.register("echo", lambda arg, opts: ScriptedBackend([]), "echo")
    with pytest.raises(BackendConfigError):
        kinds.register("bad:name", lambda arg, opts: ScriptedBackend([]), "x")
    with pytest.raises(UnknownNameError, match="unknown backend 'nope'; known: echo"):
        kinds.make("nope")
