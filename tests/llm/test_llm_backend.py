"""The shared validate/re-ask logic, driven by the scripted backend."""

from __future__ import annotations

import dataclasses
from typing import Literal

import pytest
from pydantic import BaseModel, Field

from whichone.errors import BackendConfigError, BackendError, BackendRetryError, InputError
from whichone.llm import Message, ScriptedBackend, json_schema_for
from whichone.llm.backend import strip_fence, with_schema_instruction


class Colour(BaseModel):
    """Which colour the person means."""

    answer: Literal["red", "green", "blue"] = Field(description="the colour named")


class Node(BaseModel):
    """A recursive tree: refused."""

    name: str
    children: list[Node] = []


class Leaf(BaseModel):
    kind: Literal["leaf"] = "leaf"
    owner: Branch | None = None


class Branch(BaseModel):
    leaves: list[Leaf]


class Item(BaseModel):
    label: str


class Flat(BaseModel):
    """A flat node list with parent ids: the shape callers must send instead of recursion."""

    first: Item
    items: list[Item]
    parent: list[int | None]


QUESTION = [Message("system", "You read scenes."), Message("user", "Which colour?")]


def test_valid_first_time() -> None:
    backend = ScriptedBackend([{"answer": "red"}])
    assert backend.complete(QUESTION, Colour) == Colour(answer="red")
    assert backend.received == [QUESTION]
    assert (backend.stats.generations, backend.stats.retries) == (1, 0)


def test_invalid_then_valid_feeds_the_error_back() -> None:
    backend = ScriptedBackend(['{"answer": "purple"}', '```json\n{"answer": "blue"}\n```'])
    assert backend.complete(QUESTION, Colour).answer == "blue"
    assert len(backend.received) == 2
    second = backend.received[1]
    assert second[: len(QUESTION)] == QUESTION
    bad, complaint = second[len(QUESTION) :]
    assert bad == Message("assistant", '{"answer": "purple"}')
    assert complaint.role == "user"
    assert "answer:" in complaint.content and "'red', 'green' or 'blue'" in complaint.content
    assert "errors.pydantic.dev" not in complaint.content
    assert backend.stats.retries == 1


def test_always_invalid_raises_retry_error_with_attempts_and_last_output() -> None:
    outputs = ["I think red", '{"answer": 3}', '{"colour": "red"}']
    backend = ScriptedBackend(outputs)
    with pytest.raises(BackendRetryError) as caught:
        backend.complete(QUESTION, Colour)
    error = caught.value
    assert error.attempts == 3
    assert error.last_output == '{"colour": "red"}'
    assert "answer" in error.last_error and "Field required" in error.last_error
    assert isinstance(error, BackendError)
    assert len(backend.received) == 3
    # Each re-ask carries every earlier bad answer, in order.
    assert [m.content for m in backend.received[2] if m.role == "assistant"] == outputs[:2]
    assert "Invalid JSON" in backend.received[1][-1].content


def test_max_attempts_bounds_the_calls() -> None:
    backend = ScriptedBackend(["no", "no", "no", "no"], max_attempts=2)
    with pytest.raises(BackendRetryError) as caught:
        backend.complete(QUESTION, Colour)
    assert caught.value.attempts == 2
    assert backend.provider.remaining == 2


def test_max_attempts_must_be_positive() -> None:
    with pytest.raises(BackendConfigError, match="max_attempts"):
        ScriptedBackend([], max_attempts=0)


def test_running_out_of_script_is_a_backend_error() -> None:
    backend = ScriptedBackend(["{}"])
    with pytest.raises(BackendError, match="ran out after 1"):
        backend.complete(QUESTION, Colour)


def test_recursive_schema_is_refused_before_generating() -> None:
    backend = ScriptedBackend([{"name": "x"}])
    with pytest.raises(BackendConfigError, match="recursive schema") as caught:
        backend.complete(QUESTION, Node)
    assert "Node" in str(caught.value) and "parent ids" in str(caught.value)
    assert isinstance(caught.value, InputError)
    assert backend.received == []


def test_mutually_recursive_schema_is_refused() -> None:
    with pytest.raises(BackendConfigError, match=r"recursive schema \(.*Branch.*Leaf"):
        json_schema_for(Branch)


def test_shared_definitions_are_not_recursion() -> None:
    schema = json_schema_for(Flat)
    assert set(schema["$defs"]) == {"Item"}
    backend = ScriptedBackend([{"first": {"label": "a"}, "items": [], "parent": []}])
    assert backend.complete(QUESTION, Flat).first.label == "a"


def test_schema_sent_is_the_pydantic_schema_with_docs() -> None:
    backend = ScriptedBackend([{"answer": "green"}])
    backend.complete(QUESTION, Colour)
    sent = backend.provider.schemas[0]
    assert sent == Colour.model_json_schema()
    assert sent["description"] == "Which colour the person means."
    assert sent["properties"]["answer"]["description"] == "the colour named"


@pytest.mark.parametrize(
    ("raw", "expected"),
    [
        ('```json\n{"a": 1}\n```', '{"a": 1}'),
        ('```\n{"a": 1}```', '{"a": 1}'),
        ('  {"a": 1}  ', '{"a": 1}'),
        ('text ```json\n{"a": 1}\n```', 'text ```json\n{"a": 1}\n```'),
    ],
)
def test_strip_fence(raw: str, expected: str) -> None:
    assert strip_fence(raw) == expected


def test_schema_instruction_joins_the_system_message_or_comes_first() -> None:
    schema = {"type": "object"}
    joined = with_schema_instruction(QUESTION, schema)
    assert len(joined) == 2
    assert joined[0].content.startswith("You read scenes.") and '{"type":"object"}' in joined[0].content
    added = with_schema_instruction([Message("user", "hi")], schema)
    assert [m.role for m in added] == ["system", "user"]


def test_message_is_frozen() -> None:
    message = Message("user", "hi")
    with pytest.raises(dataclasses.FrozenInstanceError):
        message.content = "changed"  # type: ignore[misc]
