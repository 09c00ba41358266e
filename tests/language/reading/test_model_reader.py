"""The model reader: scripted answers for the logic, and once the real embedded model."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path
from typing import Any

import pytest

from whichone.errors import BackendError, BackendRetryError
from whichone.features.values import FeatureContext
from whichone.language.reading import ReadScene, make_reader
from whichone.language.reading.groups import SceneGroups
from whichone.llm import ScriptedBackend
from whichone.llm.backend import json_schema_for

PYRAMID = {
    "groups": [
        {
            "id": "g1",
            "category": "plum",
            "count": 14,
            "arrangement": "pyramid",
            "layers": [{"rows": 3, "columns": 3}, {"rows": 2, "columns": 2}, {"rows": 1, "columns": 1}],
            "attributes": [{"name": "color", "values": ["purple"]}],
        }
    ]
}
BOOKS_AND_POT = {
    "groups": [
        {
            "id": "g1",
            "category": "book",
            "count": 3,
            "arrangement": "stack",
            "attributes": [{"name": "color", "values": ["red", "green", "blue"]}],
        },
        {"id": "g2", "category": "pot", "count": 1, "relations": [{"kind": "right_of", "target": "g1"}]},
        {"id": "g3", "category": "lid", "count": 1, "relations": [{"kind": "on", "target": "g2"}]},
        {"id": "g4", "category": "egg", "count": 1, "relations": [{"kind": "in", "target": "g2"}]},
    ]
}
UNKNOWN_TARGET = {
    "groups": [
        {"id": "g1", "category": "cup", "count": 2, "arrangement": "row"},
        {"id": "g2", "category": "saucer", "count": 1, "relations": [{"kind": "under", "target": "g7"}]},
    ]
}
THREE_CUPS_FOUR_COLOURS = {
    "groups": [
        {
            "id": "g1",
            "category": "cup",
            "count": 3,
            "arrangement": "row",
            "attributes": [{"name": "color", "values": ["blue", "green"], "counts": [2, 2], "in_order": False}],
        },
    ]
}


def model_read(
    outputs: list[Any], text: str = "a description", attempts: int = 3
) -> tuple[ReadScene, ScriptedBackend]:
    backend = ScriptedBackend(outputs, max_attempts=attempts)
    return make_reader("model", backend).read(text), backend


def test_valid_groups_expand_like_the_rules_reader() -> None:
    reading, backend = model_read([PYRAMID])
    scene = reading.scene
    context = FeatureContext(scene)
    assert [[context.layer(o) for o in scene.objects].count(k) for k in range(3)] == [9, 4, 1]
    assert {o.attributes["color"] for o in scene.objects} == {"purple"}
    assert backend.stats.generations == 1 and reading.unread == ()


def test_the_conversation_carries_the_description_and_a_worked_example() -> None:
    _, backend = model_read([BOOKS_AND_POT], text="Three books lie in a stack.")
    sent = backend.received[0]
    assert sent[0].role == "system" and "groups" in sent[0].content
    assert sent[-1].content.endswith("Three books lie in a stack.")
    assert any(m.role == "assistant" for m in sent)  # the worked example's answer


def test_relations_place_objects() -> None:
    reading, _ = model_read([BOOKS_AND_POT])
    by = {o.category: o for o in reading.scene.objects}
    books = sorted((o for o in reading.scene.objects if o.category == "book"), key=lambda o: o.z)
    assert [b.attributes["color"] for b in books] == ["red", "green", "blue"]
    assert by["lid"].rests_on == (by["pot"].id,) and by["egg"].inside == by["pot"].id
    assert by["pot"].x > books[0].x


def test_invalid_groups_are_asked_again_with_the_error() -> None:
    not_json = "the plums are in a pyramid"
    wrong_type = {"groups": [{"id": "g1", "category": "plum", "count": "many"}]}
    reading, backend = model_read([not_json, wrong_type, PYRAMID])
    assert len(reading.scene.objects) == 14
    assert backend.stats.generations == 3 and backend.stats.retries == 2
    assert "count" in backend.received[2][-1].content  # the validation error was fed back


def test_unknown_group_id_is_asked_again_then_reported() -> None:
    fixed = {"groups": [UNKNOWN_TARGET["groups"][0], {"id": "g2", "category": "saucer", "count": 1}]}
    reading, backend = model_read([UNKNOWN_TARGET, fixed])
    assert "unknown group 'g7'" in backend.received[1][-1].content
    assert reading.unread == ()
    reading, backend = model_read([UNKNOWN_TARGET] * 3)
    assert sorted(o.category for o in reading.scene.objects) == ["cup", "cup", "saucer"]
    assert any("unknown group 'g7'" in u for u in reading.unread)


def test_contradicting_counts_are_asked_again_then_dropped_and_reported() -> None:
    reading, backend = model_read([THREE_CUPS_FOUR_COLOURS] * 2, attempts=2)
    assert backend.stats.generations == 2
    assert len(reading.scene.objects) == 3 and all("color" not in o.attributes for o in reading.scene.objects)
    assert any("4 objects" in u for u in reading.unread)


def test_a_wrong_shape_to_the_end_is_a_typed_error() -> None:
    with pytest.raises(BackendRetryError) as caught:
        model_read(["no", "still no"], attempts=2)
    assert caught.value.attempts == 2


def test_no_groups_is_an_empty_scene_that_says_so() -> None:
    reading, _ = model_read([{"groups": []}])
    assert reading.scene.objects == () and reading.unread == ("the model found no objects",)


def test_categories_are_tidied() -> None:
    answer = {"groups": [{"id": "g1", "category": "The Plum", "count": 1}]}
    reading, _ = model_read([answer])
    assert reading.scene.objects[0].category == "plum"


def test_schema_is_flat() -> None:
    schema = json_schema_for(SceneGroups)  # raises on a recursive schema
    assert "groups" in schema["properties"]
    assert "ObjectGroup" in json.dumps(schema)


@pytest.fixture(scope="module")
def embedded_gguf() -> Path:
    """The embedded SmolLM2 model and llama-cpp-python; skips when either is not installed."""
    from whichone.errors import BackendConfigError
    from whichone.llm.embedded import embedded_model_path

    if importlib.util.find_spec("llama_cpp") is None:
        pytest.skip("llama-cpp-python is not installed; install with scripts/install-local-model.sh")
    try:
        return embedded_model_path()
    except BackendConfigError as error:
        pytest.skip(f"embedded model not installed ({error}); install with scripts/install-local-model.sh")


def test_the_embedded_model_returns_a_reading_or_a_typed_error(embedded_gguf: Path) -> None:
    from whichone.llm.local import local_backend

    backend = local_backend(embedded_gguf, chat_format="chatml", max_tokens=200, max_attempts=2)
    try:
        reading = make_reader("model", backend).read("Two blue cups stand in a row on the table.")
    except BackendError as error:  # a typed error is an allowed outcome for a 135M model
        assert str(error)
    else:
        assert isinstance(reading, ReadScene)
        assert all(o.category and o.id for o in reading.scene.objects)
    finally:
        backend.close()
    assert backend.stats.generations >= 1
