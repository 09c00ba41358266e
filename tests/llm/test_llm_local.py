"""The in-process llama.cpp backend, and how it fails when llama-cpp-python is missing."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Literal

import pytest
from pydantic import BaseModel, Field

from whichone.errors import BackendConfigError
from whichone.llm import Message, backend_from_spec
from whichone.llm.backend import SchemaBackend
from whichone.llm.local import (
    LlamaCppProvider,
    fold_system_messages,
    import_llama_cpp,
    local_backend,
)


class Colour(BaseModel):
    """The colour that answers the question."""

    answer: Literal["red", "green", "blue"] = Field(description="one of red, green, blue")


SKY = [
    Message("system", "You answer questions about colours with one word."),
    Message("user", "What colour is the sky on a clear day: red, green or blue?"),
]


def test_missing_llama_cpp_names_the_install_command(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setitem(sys.modules, "llama_cpp", None)  # makes `import llama_cpp` fail
    with pytest.raises(BackendConfigError) as caught:
        import_llama_cpp()
    message = str(caught.value)
    assert "pip install 'whichone[local]'" in message and "-DGGML_NATIVE=OFF" in message
    model = tmp_path / "m.gguf"
    model.write_bytes(b"GGUF")
    with pytest.raises(BackendConfigError, match="llama-cpp-python is not installed"):
        LlamaCppProvider(model)


def test_missing_model_file_is_a_config_error(tmp_path: Path) -> None:
    with pytest.raises(BackendConfigError, match="no such model file") as caught:
        LlamaCppProvider(tmp_path / "absent.gguf")
    assert "absent.gguf" in str(caught.value)


def test_system_messages_fold_into_the_first_user_turn() -> None:
    folded = fold_system_messages([Message("system", "S"), Message("assistant", "A"), Message("user", "U")])
    assert folded == [Message("assistant", "A"), Message("user", "S\n\nU")]
    assert fold_system_messages([Message("system", "S")]) == [Message("user", "S")]
    assert fold_system_messages([Message("user", "U")]) == [Message("user", "U")]


@pytest.mark.usefixtures("llama_cpp_installed")
def test_local_backend_returns_a_schema_valid_object(embedded_gguf: Path) -> None:
    backend = local_backend(embedded_gguf, chat_format="chatml", max_tokens=24)
    result = backend.complete(SKY, Colour)
    assert isinstance(result, Colour)
    assert result.answer in {"red", "green", "blue"}
    assert backend.stats.generations >= 1
    backend.close()


@pytest.mark.usefixtures("llama_cpp_installed")
def test_local_spec_is_the_embedded_model(embedded_gguf: Path) -> None:
    backend = backend_from_spec("local")
    assert isinstance(backend, SchemaBackend)
    provider = backend.provider
    assert isinstance(provider, LlamaCppProvider)
    assert provider.model_path == embedded_gguf and provider.chat_format == "chatml"
    assert provider.model == f"{embedded_gguf.name}:{embedded_gguf.stat().st_size}"


@pytest.mark.usefixtures("llama_cpp_installed")
def test_a_file_that_is_not_a_model_is_a_config_error(tmp_path: Path) -> None:
    junk = tmp_path / "junk.gguf"
    junk.write_bytes(b"not a gguf file at all" * 10)
    backend = local_backend(junk)
    with pytest.raises(BackendConfigError, match="cannot load model") as caught:
        backend.complete(SKY, Colour)
    assert str(junk) in str(caught.value)
