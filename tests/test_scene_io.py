"""Loading scene files (docs/scenes.md): every malformed input is refused with a clear message."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml

from whichone.errors import InputError, SceneError
from whichone.scene import Request, Scene, SceneObject
from whichone.scene_io import (
    load_scene,
    object_to_data,
    parse_scene,
    scene_files,
    scene_from_data,
    scene_to_data,
)

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"

HEAD = "name: test-scene\ndescription: a test scene\n"
REQUESTS = "requests:\n  - {text: give me a thing, targets: [a]}\n"
A = "{id: a, category: cup, position: [0, 0, 0.05]}"
B = "{id: b, category: cup, position: [0.1, 0, 0.05]}"


def bw(extra: str) -> str:
    """Object b (a cup) with extra keys, as a YAML flow mapping."""
    return f"{{id: b, category: cup, position: [0, 0, 0], {extra}}}"


def scene_yaml(*objects: str, requests: str = REQUESTS, head: str = HEAD) -> str:
    """A YAML scene with the given objects (flow mappings, one per line)."""
    return head + requests + "objects:\n" + "".join(f"  - {o}\n" for o in objects)


def valid_data() -> dict[str, Any]:
    return {
        "name": "test-scene",
        "description": "a test scene",
        "requests": [{"text": "give me a thing", "targets": ["a"]}],
        "objects": [
            {"id": "a", "category": "cup", "position": [0, 0, 0.05]},
            {"id": "b", "category": "cup", "position": [0.1, 0, 0.05]},
        ],
    }


def load_error(path: Path) -> SceneError:
    with pytest.raises(SceneError) as info:
        load_scene(path)
    return info.value


def check_error(err: SceneError, path: Path, field: str, *problem: str) -> None:
    """The message names the file, the field path and what is wrong."""
    message = str(err)
    assert err.source == str(path)
    assert message.startswith(f"{path}: "), message
    assert field in err.field, (field, err.field)
    assert field in message, (field, message)
    for words in problem:
        assert words in err.problem, (words, message)
        assert words in message
    assert "Traceback" not in message


# --- malformed YAML: (yaml text, field path fragment, words of the problem) -----------------

YAML_CASES: list[tuple[str, str, str, tuple[str, ...]]] = [
    # The document as a whole
    ("top-level-list", "- a\n- b\n", "", ("top level", "found a list")),
    ("top-level-string", "just some words\n", "", ("top level", "found the text")),
    ("top-level-number", "42\n", "", ("top level", "found the number 42")),
    ("non-string-top-key", scene_yaml(A) + "yes: 1\n", "", ("key True is not text", "quote")),
    ("integer-top-key", scene_yaml(A) + "3: x\n", "", ("key 3 is not text",)),
    # name / description
    ("missing-name", scene_yaml(A, head="description: d\n"), "name", ("missing",)),
    ("missing-description", scene_yaml(A, head="name: test-scene\n"), "description",
     ("missing",)),
    ("name-spaces", scene_yaml(A, head="name: Plum Pyramid\ndescription: d\n"), "name",
     ("'Plum Pyramid'", "kebab-case")),
    ("name-underscore", scene_yaml(A, head="name: plum_pyramid\ndescription: d\n"), "name",
     ("kebab-case",)),
    ("name-trailing-dash", scene_yaml(A, head="name: plum-\ndescription: d\n"), "name",
     ("kebab-case",)),
    ("name-double-dash", scene_yaml(A, head="name: plum--pyramid\ndescription: d\n"), "name",
     ("kebab-case",)),
    ("name-number", scene_yaml(A, head="name: 12\ndescription: d\n"), "name",
     ("expected text", "number 12")),
    ("name-list", scene_yaml(A, head="name: [a, b]\ndescription: d\n"), "name",
     ("expected text", "a list")),
    ("name-boolean", scene_yaml(A, head="name: yes\ndescription: d\n"), "name",
     ("expected text", "boolean", "quote")),
    ("name-empty", scene_yaml(A, head="name: ''\ndescription: d\n"), "name", ("empty",)),
    ("description-empty", scene_yaml(A, head="name: test-scene\ndescription: '  '\n"),
     "description", ("empty",)),
    ("description-mapping", scene_yaml(A, head="name: test-scene\ndescription: {a: 1}\n"),
     "description", ("expected text", "a mapping")),
    # objects
    ("missing-objects", HEAD + REQUESTS, "objects", ("missing",)),
    ("objects-mapping", HEAD + REQUESTS + "objects: {id: a}\n", "objects",
     ("expected a list", "a mapping")),
    ("objects-string", HEAD + REQUESTS + "objects: a cup\n", "objects",
     ("expected a list", "the text 'a cup'")),
    ("objects-null", HEAD + REQUESTS + "objects:\n", "objects", ("expected a list", "null")),
    ("objects-empty", HEAD + REQUESTS + "objects: []\n", "objects", ("empty",)),
    ("object-string", scene_yaml(A, "just-a-string"), "objects[1]",
     ("expected a mapping", "the text 'just-a-string'")),
    ("object-list", scene_yaml(A, "[1, 2]"), "objects[1]", ("expected a mapping", "a list")),
    ("object-null", scene_yaml(A, "null"), "objects[1]", ("expected a mapping", "null")),
    ("object-boolean-key", scene_yaml(A, "{id: b, category: c, position: [0, 0, 0], on: 1}"),
     "objects[1]", ("key True is not text", "quote")),
    ("object-integer-key", scene_yaml(A, "{id: b, category: c, position: [0, 0, 0], 1: x}"),
     "objects[1]", ("key 1 is not text",)),
    ("object-null-key", scene_yaml(A, "{id: b, category: c, position: [0, 0, 0], ~: x}"),
     "objects[1]", ("key None is not text",)),
    # id
    ("missing-id", scene_yaml(A, "{category: cup, position: [0, 0, 0]}"), "objects[1].id",
     ("missing",)),
    ("id-integer", scene_yaml(A, "{id: 7, category: cup, position: [0, 0, 0]}"),
     "objects[1].id", ("expected text", "the number 7")),
    ("id-float", scene_yaml(A, "{id: 1.5, category: cup, position: [0, 0, 0]}"),
     "objects[1].id", ("expected text", "the number 1.5")),
    ("id-boolean-yes", scene_yaml(A, "{id: yes, category: cup, position: [0, 0, 0]}"),
     "objects[1].id", ("expected text", "boolean (true)", "quote")),
    ("id-boolean-off", scene_yaml(A, "{id: off, category: cup, position: [0, 0, 0]}"),
     "objects[1].id", ("expected text", "boolean (false)", "quote")),
    ("id-null", scene_yaml(A, "{id: ~, category: cup, position: [0, 0, 0]}"),
     "objects[1].id", ("expected text", "null")),
    ("id-empty", scene_yaml(A, "{id: '', category: cup, position: [0, 0, 0]}"),
     "objects[1].id", ("empty",)),
    ("id-table", scene_yaml(A, "{id: table, category: table, position: [0, 0, 0]}"),
     "objects[1].id", ("'table'", "reserved")),
    ("duplicate-id", scene_yaml(A, B, "{id: a, category: plate, position: [0, 0, 0]}"),
     "objects[2].id", ("duplicate id 'a'", "objects[0]")),
    ("duplicate-id-after-strip", scene_yaml(A, "{id: ' a ', category: cup, position: [0, 0, 0]}"),
     "objects[1].id", ("duplicate id 'a'",)),
    # category
    ("missing-category", scene_yaml(A, "{id: b, position: [0, 0, 0]}"),
     "objects[1] (id 'b').category", ("missing",)),
    ("category-number", scene_yaml(A, "{id: b, category: 3, position: [0, 0, 0]}"),
     "objects[1] (id 'b').category", ("expected text", "the number 3")),
    # position
    ("missing-position", scene_yaml(A, "{id: b, category: cup}"),
     "objects[1] (id 'b').position", ("missing", "[x, y, z]")),
    ("position-two", scene_yaml(A, "{id: b, category: cup, position: [0, 0]}"),
     "objects[1] (id 'b').position", ("expected 3 numbers", "found 2")),
    ("position-four", scene_yaml(A, "{id: b, category: cup, position: [0, 0, 0, 0]}"),
     "objects[1] (id 'b').position", ("expected 3 numbers", "found 4")),
    ("position-empty", scene_yaml(A, "{id: b, category: cup, position: []}"),
     "objects[1] (id 'b').position", ("expected 3 numbers", "found 0")),
    ("position-text-item", scene_yaml(A, "{id: b, category: cup, position: [0, left, 0]}"),
     "objects[1] (id 'b').position", ("y must be a number", "the text 'left'")),
    ("position-exponent-no-dot", scene_yaml(A, "{id: b, category: cup, position: [0, 0, 1e3]}"),
     "objects[1] (id 'b').position", ("z must be a number", "the text '1e3'")),
    ("position-boolean", scene_yaml(A, "{id: b, category: cup, position: [0, 0, true]}"),
     "objects[1] (id 'b').position", ("z must be a number", "boolean")),
    ("position-null-item", scene_yaml(A, "{id: b, category: cup, position: [~, 0, 0]}"),
     "objects[1] (id 'b').position", ("x must be a number", "null")),
    ("position-nan", scene_yaml(A, "{id: b, category: cup, position: [0, .nan, 0]}"),
     "objects[1] (id 'b').position", ("y must be a finite number", "nan")),
    ("position-inf", scene_yaml(A, "{id: b, category: cup, position: [.inf, 0, 0]}"),
     "objects[1] (id 'b').position", ("x must be a finite number", "inf")),
    ("position-minus-inf", scene_yaml(A, "{id: b, category: cup, position: [0, 0, -.inf]}"),
     "objects[1] (id 'b').position", ("z must be a finite number", "-inf")),
    ("position-huge-integer", scene_yaml(A, "{id: b, category: cup, position: [0, %s, 0]}" % ("9" * 400)),
     "objects[1] (id 'b').position", ("y must be within ±1e+06 m", "integer of 400 digits")),
    ("position-far", scene_yaml(A, "{id: b, category: cup, position: [0, 0, -2000000.5]}"),
     "objects[1] (id 'b').position", ("z must be within ±1e+06 m", "-2000000.5")),
    ("position-string", scene_yaml(A, "{id: b, category: cup, position: '0, 0, 0'}"),
     "objects[1] (id 'b').position", ("expected a list", "the text '0, 0, 0'")),
    ("position-mapping", scene_yaml(A, "{id: b, category: cup, position: {x: 0, y: 0, z: 0}}"),
     "objects[1] (id 'b').position", ("expected a list", "a mapping")),
    ("position-number", scene_yaml(A, "{id: b, category: cup, position: 0}"),
     "objects[1] (id 'b').position", ("expected a list", "the number 0")),
    ("position-null", scene_yaml(A, "{id: b, category: cup, position: ~}"),
     "objects[1] (id 'b').position", ("expected a list", "null")),
    # rests_on
    ("rests-on-dangling", scene_yaml(A, bw("rests_on: zz")),
     "objects[1] (id 'b').rests_on", ("unknown object id 'zz'",)),
    ("rests-on-dangling-in-list",
     scene_yaml(A, bw("rests_on: [a, zz]")),
     "objects[1] (id 'b').rests_on", ("unknown object id 'zz'",)),
    ("rests-on-empty-list", scene_yaml(A, bw("rests_on: []")),
     "objects[1] (id 'b').rests_on", ("empty list",)),
    ("rests-on-table-and-id",
     scene_yaml(A, bw("rests_on: [table, a]")),
     "objects[1] (id 'b').rests_on", ("mixes 'table' with object ids",)),
    ("rests-on-id-and-table",
     scene_yaml(A, bw("rests_on: [a, table]")),
     "objects[1] (id 'b').rests_on", ("mixes 'table' with object ids",)),
    ("rests-on-itself", scene_yaml(A, bw("rests_on: b")),
     "objects[1] (id 'b').rests_on", ("cannot rest on itself",)),
    ("rests-on-itself-in-list",
     scene_yaml(A, bw("rests_on: [a, b]")),
     "objects[1] (id 'b').rests_on", ("cannot rest on itself",)),
    ("rests-on-twice", scene_yaml(A, bw("rests_on: [a, a]")),
     "objects[1] (id 'b').rests_on", ("names 'a' twice",)),
    ("rests-on-table-twice",
     scene_yaml(A, bw("rests_on: [table, table]")),
     "objects[1] (id 'b').rests_on", ("names 'table' twice",)),
    ("rests-on-number", scene_yaml(A, bw("rests_on: 3")),
     "objects[1] (id 'b').rests_on", ("expected an id or a list of ids", "the number 3")),
    ("rests-on-boolean", scene_yaml(A, bw("rests_on: no")),
     "objects[1] (id 'b').rests_on", ("expected an id", "boolean", "quote")),
    ("rests-on-null", scene_yaml(A, bw("rests_on: ~")),
     "objects[1] (id 'b').rests_on", ("expected an id", "null")),
    ("rests-on-mapping", scene_yaml(A, bw("rests_on: {a: 1}")),
     "objects[1] (id 'b').rests_on", ("expected an id", "a mapping")),
    ("rests-on-blank", scene_yaml(A, bw("rests_on: ' '")),
     "objects[1] (id 'b').rests_on", ("expected an id",)),
    # in
    ("in-dangling", scene_yaml(A, "{id: b, category: egg, position: [0, 0, 0], in: pot-9}"),
     "objects[1] (id 'b').in", ("unknown object id 'pot-9'",)),
    ("in-itself", scene_yaml(A, "{id: b, category: egg, position: [0, 0, 0], in: b}"),
     "objects[1] (id 'b').in", ("cannot be inside itself",)),
    ("in-with-rests-on-table",
     scene_yaml(A, "{id: b, category: egg, position: [0, 0, 0], in: a, rests_on: table}"),
     "objects[1] (id 'b').rests_on", ("says 'table'", "in 'a'")),
    ("in-list", scene_yaml(A, "{id: b, category: egg, position: [0, 0, 0], in: [a]}"),
     "objects[1] (id 'b').in", ("expected text", "a list")),
    ("in-number", scene_yaml(A, "{id: b, category: egg, position: [0, 0, 0], in: 4}"),
     "objects[1] (id 'b').in", ("expected text", "the number 4")),
    ("in-table", scene_yaml(A, "{id: b, category: egg, position: [0, 0, 0], in: table}"),
     "objects[1] (id 'b').in", ("unknown object id 'table'",)),
    # cycles
    ("cycle-two",
     scene_yaml("{id: a, category: book, position: [0, 0, 0], rests_on: b}",
                "{id: b, category: book, position: [0, 0, 0.1], rests_on: a}"),
     "objects[0] (id 'a').rests_on/in", ("cycle", "a -> b -> a")),
    ("cycle-three",
     scene_yaml("{id: a, category: book, position: [0, 0, 0], rests_on: c}",
                "{id: b, category: book, position: [0, 0, 0.1], rests_on: a}",
                "{id: c, category: book, position: [0, 0, 0.2], rests_on: b}"),
     "objects[0] (id 'a').rests_on/in", ("cycle", "a -> c -> b -> a")),
    ("cycle-three-in-list",
     scene_yaml(A,
                "{id: b, category: book, position: [0, 0, 0.1], rests_on: [a, d]}",
                "{id: c, category: book, position: [0, 0, 0.2], rests_on: b}",
                "{id: d, category: book, position: [0, 0, 0.2], rests_on: c}"),
     "rests_on/in", ("cycle", "b -> d -> c -> b")),
    ("cycle-through-in",
     scene_yaml("{id: a, category: egg, position: [0, 0, 0], in: b}",
                "{id: b, category: pot, position: [0, 0, 0.1], rests_on: a}"),
     "objects[0] (id 'a').rests_on/in", ("cycle", "a -> b -> a")),
    ("cycle-of-containers",
     scene_yaml("{id: a, category: box, position: [0, 0, 0], in: b}",
                "{id: b, category: box, position: [0, 0, 0.1], in: a}"),
     "objects[0] (id 'a').rests_on/in", ("cycle", "a -> b -> a")),
    # attributes
    *[
        (f"attribute-unquoted-{word}",
         scene_yaml(A, f"{{id: b, category: cup, position: [0, 0, 0], color: {word}}}"),
         "objects[1] (id 'b').color", ("booleans are not allowed", "quote"))
        for word in ("yes", "no", "on", "off", "true", "false", "Yes", "ON")
    ],
    ("attribute-list", scene_yaml(A, bw("color: [red, blue]")),
     "objects[1] (id 'b').color", ("text (categorical) or a number (ordinal)", "a list")),
    ("attribute-mapping", scene_yaml(A, bw("color: {a: b}")),
     "objects[1] (id 'b').color", ("text (categorical) or a number (ordinal)", "a mapping")),
    ("attribute-null", scene_yaml(A, bw("color: ~")),
     "objects[1] (id 'b').color", ("text (categorical) or a number (ordinal)", "null")),
    ("attribute-no-value", scene_yaml(A, bw("color: ")),
     "objects[1] (id 'b').color", ("null",)),
    ("attribute-empty", scene_yaml(A, bw("color: ''")),
     "objects[1] (id 'b').color", ("empty text",)),
    ("attribute-blank", scene_yaml(A, bw("color: '   '")),
     "objects[1] (id 'b').color", ("empty text",)),
    ("attribute-date", scene_yaml(A, bw("made: 2020-01-01")),
     "objects[1] (id 'b').made", ("text (categorical) or a number (ordinal)", "date")),
    ("attribute-nan", scene_yaml(A, bw("size: .nan")),
     "objects[1] (id 'b').size", ("finite number", "nan")),
    ("attribute-huge", scene_yaml(A, bw("size: 1%s" % ("0" * 30))),
     "objects[1] (id 'b').size", ("within ±1e+06", "integer of 31 digits")),
    ("attribute-inf", scene_yaml(A, bw("size: .inf")),
     "objects[1] (id 'b').size", ("finite number", "inf")),
    # requests
    ("missing-requests", HEAD + "objects:\n  - " + A + "\n", "requests", ("missing",)),
    ("requests-string", scene_yaml(A, requests="requests: give me a cup\n"), "requests",
     ("expected a list", "the text 'give me a cup'")),
    ("requests-mapping", scene_yaml(A, requests="requests: {text: t, targets: [a]}\n"),
     "requests", ("expected a list", "a mapping")),
    ("requests-null", scene_yaml(A, requests="requests:\n"), "requests",
     ("expected a list", "null")),
    ("requests-empty", scene_yaml(A, requests="requests: []\n"), "requests", ("empty",)),
    ("request-string", scene_yaml(A, requests="requests: [give me a cup]\n"), "requests[0]",
     ("expected a mapping", "the text 'give me a cup'")),
    ("request-boolean-key", scene_yaml(A, requests="requests: [{text: t, targets: [], on: 1}]\n"),
     "requests[0]", ("key True is not text", "quote")),
    ("request-missing-text", scene_yaml(A, requests="requests: [{targets: [a]}]\n"),
     "requests[0].text", ("missing",)),
    ("request-text-number", scene_yaml(A, requests="requests: [{text: 5, targets: [a]}]\n"),
     "requests[0].text", ("expected text", "the number 5")),
    ("request-text-empty", scene_yaml(A, requests="requests: [{text: '', targets: [a]}]\n"),
     "requests[0].text", ("empty",)),
    ("request-missing-targets", scene_yaml(A, requests="requests: [{text: give me a cup}]\n"),
     "requests[0].targets", ("missing", "[]")),
    ("targets-string", scene_yaml(A, requests="requests: [{text: t, targets: a}]\n"),
     "requests[0].targets", ("expected a list", "the text 'a'")),
    ("targets-null", scene_yaml(A, requests="requests: [{text: t, targets: ~}]\n"),
     "requests[0].targets", ("expected a list", "null")),
    ("targets-mapping", scene_yaml(A, requests="requests: [{text: t, targets: {a: 1}}]\n"),
     "requests[0].targets", ("expected a list", "a mapping")),
    ("target-dangling", scene_yaml(A, requests="requests: [{text: t, targets: [a, zz]}]\n"),
     "requests[0].targets", ("unknown object id 'zz'",)),
    ("target-duplicate", scene_yaml(A, requests="requests: [{text: t, targets: [a, a]}]\n"),
     "requests[0].targets", ("names 'a' twice",)),
    ("target-number", scene_yaml(A, requests="requests: [{text: t, targets: [1]}]\n"),
     "requests[0].targets", ("expected object ids", "the number 1")),
    ("target-in-second-request",
     scene_yaml(A, requests="requests:\n  - {text: t, targets: [a]}\n"
                           "  - {text: u, targets: [b]}\n"),
     "requests[1].targets", ("unknown object id 'b'",)),
]


@pytest.mark.parametrize(
    ("text", "field", "problem"),
    [pytest.param(text, field, problem, id=case) for case, text, field, problem in YAML_CASES],
)
def test_malformed_yaml_is_refused_naming_file_and_field(
    write_scene: Callable[..., Path], text: str, field: str, problem: tuple[str, ...]
) -> None:
    path = write_scene(text)
    check_error(load_error(path), path, field, *problem)


def test_cases_differ_from_a_valid_scene_only_where_intended(
    write_scene: Callable[..., Path],
) -> None:
    """The building blocks of YAML_CASES make a valid scene, so each case fails for its reason."""
    scene = load_scene(write_scene(scene_yaml(A, B)))
    assert [o.id for o in scene.objects] == ["a", "b"]
    assert scene.requests == (Request("give me a thing", ("a",)),)


def test_cases_have_unique_names() -> None:
    names = [case[0] for case in YAML_CASES]
    assert len(names) == len(set(names))


# --- the file itself: empty, comments, syntax, encoding, missing, folder --------------------

@pytest.mark.parametrize(
    ("content", "problem"),
    [
        pytest.param("", "the file is empty", id="empty"),
        pytest.param("  \n\n\t\n", "the file is empty", id="whitespace"),
        pytest.param("# only a comment\n# and another\n", "holds no scene", id="only-comments"),
        pytest.param("---\n# nothing\n...\n", "holds no scene", id="empty-document"),
        pytest.param("~\n", "holds no scene", id="null-document"),
        pytest.param("name: [unclosed\n", "not valid YAML (line 2", id="unclosed-flow"),
        pytest.param("name: a\n  b: c\n", "not valid YAML (line 2, column 4", id="bad-indent"),
        pytest.param('name: "open\n', "not valid YAML", id="unclosed-quote"),
        pytest.param("name: a\n\tdescription: b\n", "not valid YAML", id="tab-indent"),
        pytest.param("name: @x\n", "not valid YAML (line 1", id="reserved-indicator"),
        pytest.param("name: *nowhere\n", "not valid YAML", id="unknown-alias"),
        pytest.param("name: !!python/object:os.system x\n", "not valid YAML",
                     id="python-tag"),
        pytest.param("[a]: 1\n", "unhashable key", id="unhashable-key"),
    ],
)
def test_unreadable_yaml_is_refused_naming_the_file(
    write_scene: Callable[..., Path], content: str, problem: str
) -> None:
    path = write_scene(content)
    check_error(load_error(path), path, "", problem)


@pytest.mark.parametrize(
    ("content", "key", "line"),
    [
        pytest.param("name: a\nname: b\n", "'name'", "line 1", id="top-level"),
        pytest.param(
            scene_yaml(A, bw("color: red, color: blue")),
            "'color'", "line 7", id="on-an-object",
        ),
        pytest.param(
            scene_yaml(A, requests="requests:\n  - text: a\n    targets: [a]\n    text: b\n"),
            "'text'", "line 4", id="on-a-request",
        ),
        pytest.param(
            scene_yaml("{id: a, category: cup, position: [0, 0, 0], 1: x, 1: y}"),
            "1", "line 6", id="non-string-key",
        ),
    ],
)
def test_duplicate_yaml_keys_are_refused(
    write_scene: Callable[..., Path], content: str, key: str, line: str
) -> None:
    path = write_scene(content)
    err = load_error(path)
    check_error(err, path, "", "not valid YAML", f"duplicate key {key}", f"first on {line}")


def test_non_utf8_file_is_refused(write_scene: Callable[..., Path]) -> None:
    path = write_scene(scene_yaml(A).encode("utf-8") + b"# caf\xe9 au lait\n")
    check_error(load_error(path), path, "", "not UTF-8")


def test_utf16_file_is_refused(write_scene: Callable[..., Path]) -> None:
    path = write_scene(scene_yaml(A).encode("utf-16"))
    check_error(load_error(path), path, "", "not UTF-8")


def test_missing_file_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "nowhere" / "scene.yaml"
    check_error(load_error(path), path, "", "no such file")


def test_folder_is_refused(tmp_path: Path) -> None:
    folder = tmp_path / "scenes.yaml"
    folder.mkdir()
    check_error(load_error(folder), folder, "", "is a folder")


def test_unreadable_file_is_refused(
    write_scene: Callable[..., Path], monkeypatch: pytest.MonkeyPatch
) -> None:
    path = write_scene(scene_yaml(A))

    def refuse(self: Path, *args: Any, **kwargs: Any) -> str:
        raise PermissionError(13, "Permission denied", str(self))

    monkeypatch.setattr(Path, "read_text", refuse)
    check_error(load_error(path), path, "", "cannot read: Permission denied")


def test_scene_error_is_an_input_error(write_scene: Callable[..., Path]) -> None:
    """The CLI catches InputError; a scene problem must be one, not a bare exception."""
    path = write_scene("")
    with pytest.raises(InputError):
        load_scene(path)


def test_path_given_as_string(write_scene: Callable[..., Path]) -> None:
    path = write_scene("")
    with pytest.raises(SceneError) as info:
        load_scene(str(path))
    assert info.value.source == str(path)


# --- JSON ---------------------------------------------------------------------------------

@pytest.mark.parametrize(
    ("content", "field", "problem"),
    [
        pytest.param("", "", ("the file is empty",), id="empty"),
        pytest.param("null", "", ("holds no scene",), id="null"),
        pytest.param(scene_yaml(A), "", ("not valid JSON (line 1, column 1",), id="yaml-in-json"),
        pytest.param('{"name": "a",}', "", ("not valid JSON (line 1",), id="trailing-comma"),
        pytest.param("{'name': 'a'}", "", ("not valid JSON",), id="single-quotes"),
        pytest.param('{"name": "a"', "", ("not valid JSON",), id="unclosed"),
        pytest.param("[1, 2]", "", ("top level", "found a list"), id="top-level-list"),
        pytest.param('"a scene"', "", ("top level", "the text 'a scene'"), id="top-level-string"),
        pytest.param('{"name": "a", "name": "b"}', "", ("not valid JSON", "duplicate key 'name'"),
                     id="duplicate-top-key"),
        pytest.param(
            json.dumps(valid_data())[:-1] + ', "description": "again"}', "",
            ("duplicate key 'description'",), id="duplicate-key-at-end",
        ),
        pytest.param(
            json.dumps(valid_data()).replace('"category": "cup", "position": [0, 0, 0.05]',
                                             '"category": "cup", "category": "mug", '
                                             '"position": [0, 0, 0.05]'),
            "", ("duplicate key 'category'",), id="duplicate-object-key",
        ),
        pytest.param(
            json.dumps(valid_data()).replace("[0, 0, 0.05]", "[NaN, 0, 0.05]", 1),
            "objects[0] (id 'a').position", ("x must be a finite number", "nan"), id="nan",
        ),
        pytest.param(
            json.dumps(valid_data()).replace("[0.1, 0, 0.05]", "[0.1, -Infinity, 0.05]", 1),
            "objects[1] (id 'b').position", ("y must be a finite number", "-inf"), id="infinity",
        ),
        pytest.param(
            json.dumps(valid_data()).replace("[0, 0, 0.05]", "[0, 0, true]", 1),
            "objects[0] (id 'a').position", ("z must be a number", "boolean"), id="boolean",
        ),
        pytest.param(
            json.dumps(valid_data()).replace('"targets": ["a"]', '"targets": ["a", "zz"]'),
            "requests[0].targets", ("unknown object id 'zz'",), id="dangling-target",
        ),
    ],
)
def test_malformed_json_is_refused(
    write_scene: Callable[..., Path], content: str, field: str, problem: tuple[str, ...]
) -> None:
    path = write_scene(content, "scene.json")
    check_error(load_error(path), path, field, *problem)


def test_json_boolean_attribute_names_the_field(write_scene: Callable[..., Path]) -> None:
    data = valid_data()
    data["objects"][1]["fragile"] = True
    path = write_scene(json.dumps(data), "scene.json")
    check_error(load_error(path), path, "objects[1] (id 'b').fragile", "booleans are not allowed")


def test_json_suffix_is_case_insensitive(write_scene: Callable[..., Path]) -> None:
    path = write_scene(json.dumps(valid_data()), "SCENE.JSON")
    assert load_scene(path).name == "test-scene"
    # ... and a .JSON file is parsed as JSON, not as YAML (which would accept this).
    path = write_scene("name: test-scene\n", "OTHER.JSON")
    check_error(load_error(path), path, "", "not valid JSON")


# --- parse_scene and scene_from_data report their source ----------------------------------

def test_parse_scene_default_source() -> None:
    with pytest.raises(SceneError) as info:
        parse_scene("- a\n")
    assert info.value.source == "<data>"
    assert str(info.value).startswith("<data>: ")


def test_scene_from_data_names_the_source_and_field() -> None:
    data = valid_data()
    data["objects"][1]["rests_on"] = "zz"
    with pytest.raises(SceneError) as info:
        scene_from_data(data, source="made-up.yaml")
    assert str(info.value) == "made-up.yaml: objects[1] (id 'b').rests_on: unknown object id 'zz'"
    assert info.value.field == "objects[1] (id 'b').rests_on"
    assert info.value.problem == "unknown object id 'zz'"


@pytest.mark.parametrize("value", [(0, 0, 0), "abc", 3, None, {1, 2}])
def test_scene_from_data_refuses_non_yaml_values(value: Any) -> None:
    """Plain-data callers may pass tuples or sets: refused cleanly, not with a traceback."""
    data = valid_data()
    data["objects"][0]["position"] = value
    with pytest.raises(SceneError) as info:
        scene_from_data(data)
    assert info.value.field == "objects[0] (id 'a').position"
    assert "expected a list" in info.value.problem


# --- valid files ------------------------------------------------------------------------

EXAMPLE_FILES = sorted(EXAMPLES.glob("*.yaml"))


def test_examples_are_present() -> None:
    assert len(EXAMPLE_FILES) >= 5


@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=[p.stem for p in EXAMPLE_FILES])
def test_every_example_loads(path: Path) -> None:
    scene = load_scene(path)
    assert scene.name == path.stem
    assert scene.description
    assert scene.objects and scene.requests
    ids = [o.id for o in scene.objects]
    assert len(ids) == len(set(ids))
    for request in scene.requests:
        assert request.text
        assert set(request.targets) <= set(ids)
    for obj in scene.objects:
        assert set(obj.rests_on) <= set(ids)
        assert obj.inside is None or obj.inside in ids
        assert all(isinstance(v, float) for v in obj.position)


@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=[p.stem for p in EXAMPLE_FILES])
def test_every_example_round_trips(path: Path, write_scene: Callable[..., Path]) -> None:
    scene = load_scene(path)
    assert scene_from_data(scene_to_data(scene)) == scene
    as_json = write_scene(json.dumps(scene_to_data(scene)), f"{path.stem}.json")
    assert load_scene(as_json) == scene
    as_yaml = write_scene(yaml.safe_dump(scene_to_data(scene)), f"{path.stem}.yml")
    assert load_scene(as_yaml) == scene


def test_book_stack_fields() -> None:
    scene = load_scene(EXAMPLES / "book-stack.yaml")
    assert scene.get("book-red").rests_on == ()
    assert scene.get("book-green").rests_on == ("book-red",)
    assert scene.get("egg-1").inside == "pot-1"
    assert scene.get("egg-1").rests_on == ()
    assert scene.get("lid-1").attributes == {"material": "steel"}
    assert scene.requests[1] == Request("give me the egg", ("egg-1",))
    assert scene.description.startswith("Three books lie in a stack")


def test_empty_targets_is_allowed() -> None:
    scene = load_scene(EXAMPLES / "snack-table.yaml")
    assert scene.requests[2] == Request("bring me a banana", ())


def test_unknown_keys_are_ignored(write_scene: Callable[..., Path]) -> None:
    text = scene_yaml(
        A,
        requests=(
            "requests:\n"
            "  - {text: give me a thing, targets: [a], difficulty: 3, why: [x, y], ok: {a: 1}}\n"
        ),
        head="name: test-scene\ndescription: d\nversion: 2\nsource: {by: me}\nflags: [1, 2]\n"
             "enabled: yes\n",
    )
    scene = load_scene(write_scene(text))
    assert scene == Scene(
        name="test-scene",
        description="d",
        objects=(SceneObject("a", "cup", (0.0, 0.0, 0.05)),),
        requests=(Request("give me a thing", ("a",)),),
    )


@pytest.mark.parametrize(
    "key", ["note", "notes", "comment", "comments", "source", "provenance", "_foo", "_", "x-src",
            "x-"]
)
def test_note_keys_are_not_attributes(write_scene: Callable[..., Path], key: str) -> None:
    # Note values are not validated: even a boolean, a list or null is fine there.
    for value in ("made by hand", "yes", "[1, 2]", "~", "{a: b}"):
        text = scene_yaml(f"{{id: a, category: cup, position: [0, 0, 0], color: red, "
                          f"'{key}': {value}}}")
        obj = load_scene(write_scene(text)).get("a")
        assert obj.attributes == {"color": "red"}, (key, value)


def test_note_like_keys_are_attributes(write_scene: Callable[..., Path]) -> None:
    """Only the note keys themselves and _/x- prefixes are notes."""
    text = scene_yaml("{id: a, category: cup, position: [0, 0, 0], notebook: blue, "
                      "xsrc: red, sources: 2, y-x: z}")
    obj = load_scene(write_scene(text)).get("a")
    assert obj.attributes == {"notebook": "blue", "xsrc": "red", "sources": 2, "y-x": "z"}


def test_attributes_categorical_and_ordinal(write_scene: Callable[..., Path]) -> None:
    text = scene_yaml(
        "{id: a, category: cup, position: [0, 0, 0], color: blue, size: 3, weight: 0.25, "
        "rank: -2, label: '7', material: '  steel  '}"
    )
    obj = load_scene(write_scene(text)).get("a")
    assert obj.attributes == {
        "color": "blue", "size": 3, "weight": 0.25, "rank": -2, "label": "7", "material": "steel",
    }
    assert obj.categorical() == {"color": "blue", "label": "7", "material": "steel"}
    assert obj.ordinal() == {"size": 3.0, "weight": 0.25, "rank": -2.0}
    assert all(type(v) is float for v in obj.ordinal().values())
    # reserved keys never become attributes
    assert not {"id", "category", "position", "rests_on", "in"} & set(obj.attributes)


@pytest.mark.parametrize("word", ["yes", "no", "on", "off", "true", "false", "null"])
@pytest.mark.parametrize("quote", ["'", '"'])
def test_quoted_boolean_words_are_strings(
    write_scene: Callable[..., Path], word: str, quote: str
) -> None:
    text = scene_yaml(f"{{id: a, category: cup, position: [0, 0, 0], state: {quote}{word}{quote}}}")
    obj = load_scene(write_scene(text)).get("a")
    assert obj.attributes == {"state": word}
    assert obj.categorical() == {"state": word}


def test_quoted_boolean_words_are_valid_ids(write_scene: Callable[..., Path]) -> None:
    text = scene_yaml("{id: 'yes', category: cup, position: [0, 0, 0]}",
                      "{id: 'on', category: lid, position: [0, 0, 0.1], rests_on: 'yes'}",
                      requests="requests: [{text: t, targets: ['on']}]\n")
    scene = load_scene(write_scene(text))
    assert scene.get("on").rests_on == ("yes",)
    assert scene.requests[0].targets == ("on",)


@pytest.mark.parametrize(
    ("rests_on", "expected"),
    [
        pytest.param("", (), id="absent"),
        pytest.param(", rests_on: table", (), id="table"),
        pytest.param(", rests_on: [table]", (), id="table-in-list"),
        pytest.param(", rests_on: a", ("a",), id="single-id"),
        pytest.param(", rests_on: [a]", ("a",), id="list-of-one"),
        pytest.param(", rests_on: [b, a]", ("b", "a"), id="list-keeps-order"),
        pytest.param(", rests_on: ' a '", ("a",), id="stripped"),
    ],
)
def test_rests_on_forms(
    write_scene: Callable[..., Path], rests_on: str, expected: tuple[str, ...]
) -> None:
    text = scene_yaml(A, B, f"{{id: c, category: lid, position: [0, 0, 0.1]{rests_on}}}")
    obj = load_scene(write_scene(text)).get("c")
    assert obj.rests_on == expected
    assert obj.inside is None


def test_in_without_rests_on(write_scene: Callable[..., Path]) -> None:
    text = scene_yaml("{id: a, category: pot, position: [0, 0, 0.06]}",
                      "{id: b, category: egg, position: [0, 0, 0.03], in: a}",
                      "{id: c, category: egg, position: [0, 0, 0.05], in: a, rests_on: b}")
    scene = load_scene(write_scene(text))
    assert scene.get("b").inside == "a"
    assert scene.get("b").rests_on == ()
    assert scene.get("c").inside == "a"
    assert scene.get("c").rests_on == ("b",)
    assert scene.get("a").inside is None


def test_position_numbers_become_floats(write_scene: Callable[..., Path]) -> None:
    text = scene_yaml("{id: a, category: cup, position: [1, -2, 3.5e-1]}")
    obj = load_scene(write_scene(text)).get("a")
    assert obj.position == (1.0, -2.0, 0.35)
    assert all(type(v) is float for v in obj.position)
    assert (obj.x, obj.y, obj.z) == (1.0, -2.0, 0.35)


def test_text_fields_are_stripped_and_folded(write_scene: Callable[..., Path]) -> None:
    text = (
        "name: ' test-scene '\n"
        "description: >\n  two lines\n  of text\n"
        "requests: [{text: '  give me a cup  ', targets: [a]}]\n"
        "objects:\n  - {id: ' a ', category: ' cup ', position: [0, 0, 0]}\n"
    )
    scene = load_scene(write_scene(text))
    assert scene.name == "test-scene"
    assert scene.description == "two lines of text"
    assert scene.requests[0].text == "give me a cup"
    assert scene.objects[0].id == "a"
    assert scene.objects[0].category == "cup"


def test_objects_keep_file_order(write_scene: Callable[..., Path]) -> None:
    text = scene_yaml(B, "{id: c, category: cup, position: [0, 0, 0.1], rests_on: b}", A)
    assert [o.id for o in load_scene(write_scene(text)).objects] == ["b", "c", "a"]


def test_yaml_anchors_and_aliases_work(write_scene: Callable[..., Path]) -> None:
    text = (
        HEAD + REQUESTS + "objects:\n"
        "  - {id: a, category: cup, position: &p [0, 0, 0.05]}\n"
        "  - {id: b, category: cup, position: *p}\n"
    )
    scene = load_scene(write_scene(text))
    assert scene.get("b").position == scene.get("a").position == (0.0, 0.0, 0.05)


def test_json_and_yaml_give_the_same_scene(write_scene: Callable[..., Path]) -> None:
    data = valid_data()
    data["objects"].append(
        {"id": "c", "category": "lid", "position": [0.05, 0, 0.11], "rests_on": ["a", "b"],
         "color": "red", "size": 2, "note": "spans both cups"}
    )
    data["objects"].append({"id": "d", "category": "egg", "position": [0, 0, 0.02], "in": "a"})
    data["requests"].append({"text": "nothing", "targets": []})
    data["extra"] = {"ignored": True}
    from_yaml = load_scene(write_scene(yaml.safe_dump(data, sort_keys=False), "s.yaml"))
    from_json = load_scene(write_scene(json.dumps(data, indent=2), "s.json"))
    assert from_yaml == from_json
    assert from_yaml == scene_from_data(data)
    assert from_yaml.get("c").rests_on == ("a", "b")
    assert from_yaml.get("c").attributes == {"color": "red", "size": 2}
    assert from_yaml.get("d").inside == "a"


def test_hand_written_yaml_equals_json(write_scene: Callable[..., Path]) -> None:
    yaml_text = """\
name: pot-scene
description: A pot with a lid and an egg.
requests:
  - text: give me the egg
    targets: [egg-1]
objects:
  - id: pot-1
    category: pot
    position: [0.15, 0.40, 0.06]
    material: steel
  - {id: lid-1, category: lid, position: [0.15, 0.40, 0.125], rests_on: pot-1}
  - {id: egg-1, category: egg, position: [0.15, 0.40, 0.03], in: pot-1, size: 2}
"""
    json_text = json.dumps({
        "name": "pot-scene",
        "description": "A pot with a lid and an egg.",
        "requests": [{"text": "give me the egg", "targets": ["egg-1"]}],
        "objects": [
            {"id": "pot-1", "category": "pot", "position": [0.15, 0.40, 0.06],
             "material": "steel"},
            {"id": "lid-1", "category": "lid", "position": [0.15, 0.40, 0.125],
             "rests_on": "pot-1"},
            {"id": "egg-1", "category": "egg", "position": [0.15, 0.40, 0.03], "in": "pot-1",
             "size": 2},
        ],
    })
    from_yaml = load_scene(write_scene(yaml_text, "a.yaml"))
    assert from_yaml == load_scene(write_scene(json_text, "a.json"))
    assert from_yaml.get("egg-1").ordinal() == {"size": 2.0}


def test_scene_to_data_shape() -> None:
    scene = load_scene(EXAMPLES / "book-stack.yaml")
    data = scene_to_data(scene)
    assert list(data) == ["name", "description", "requests", "objects"]
    assert data["requests"][0] == {"text": "give me a book",
                                   "targets": ["book-red", "book-green", "book-blue"]}
    assert object_to_data(scene.get("book-red")) == {
        "id": "book-red", "category": "book", "position": [-0.10, 0.40, 0.015], "color": "red",
    }
    assert object_to_data(scene.get("book-green"))["rests_on"] == "book-red"
    assert object_to_data(scene.get("egg-1"))["in"] == "pot-1"
    assert "rests_on" not in object_to_data(scene.get("egg-1"))
    plums = load_scene(EXAMPLES / "plum-pyramid.yaml")
    assert object_to_data(plums.get("p-t-00"))["rests_on"] == [
        "p-m-00", "p-m-01", "p-m-02", "p-m-03"
    ]


def test_round_trip_keeps_quoted_boolean_words(write_scene: Callable[..., Path]) -> None:
    text = scene_yaml("{id: a, category: cup, position: [0, 0, 0], state: 'on', size: 2}")
    scene = load_scene(write_scene(text))
    dumped = yaml.safe_dump(scene_to_data(scene))
    assert load_scene(write_scene(dumped, "again.yaml")) == scene


# --- scene_files ------------------------------------------------------------------------

def test_scene_files_expands_folders(tmp_path: Path) -> None:
    (tmp_path / "sub" / "deeper").mkdir(parents=True)
    for name in ["b.yaml", "a.yml", "sub/c.json", "sub/deeper/d.yaml", "readme.md", "sub/e.txt"]:
        (tmp_path / name).write_text("x", encoding="utf-8")
    explicit = tmp_path / "readme.md"
    found = scene_files([tmp_path, explicit])
    assert found == [
        tmp_path / "a.yml", tmp_path / "b.yaml", tmp_path / "sub" / "c.json",
        tmp_path / "sub" / "deeper" / "d.yaml", explicit,
    ]


def test_scene_files_on_examples() -> None:
    assert scene_files([EXAMPLES]) == EXAMPLE_FILES


def test_a_folder_yields_scene_files_whatever_the_case_of_their_suffix(tmp_path: Path) -> None:
    """`load_scene` reads `X.JSON` as JSON; a folder search must not pass it by in silence."""
    for name in ("a.yaml", "b.YML", "c.Json", "notes.txt"):
        (tmp_path / name).write_text("", encoding="utf-8")
    assert [p.name for p in scene_files([tmp_path])] == ["a.yaml", "b.YML", "c.Json"]
