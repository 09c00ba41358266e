"""Where sessions come from: text (a reader and a grounder behind small protocols) or objects."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import pytest

from whichone.dialogue import Session, sources
from whichone.errors import NotAvailableError
from whichone.scene import Scene


@dataclass(frozen=True)
class Read:
    scene: Scene
    unread: tuple[str, ...] = ("a lamp somewhere",)
    assumed_features: frozenset[str] = frozenset({"ordinal:size"})


@dataclass(frozen=True)
class Ground:
    candidates: tuple[str, ...]
    reason: str = "cups are cups"


class FakeReader:
    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        self.seen: list[str] = []

    def read(self, description: str) -> Read:
        self.seen.append(description)
        return Read(self.scene)


class FakeGrounder:
    def ground(self, request: str, scene: Scene) -> Ground:
        return Ground(tuple(o.id for o in scene.objects if o.category in request))


def test_text_mode_reads_grounds_and_skips_assumed_features(scene_named: Callable[[str], Scene]) -> None:
    scene = scene_named("four-cups")
    reader = FakeReader(scene)
    session = Session.from_text(scene.description, "bring me a cup", reader=reader, grounder=FakeGrounder())
    assert reader.seen == [scene.description]
    state = session.state
    assert state.mode == "text" and state.initial == ["cup-1", "cup-2", "cup-3", "cup-4"]
    assert state.unread == ["a lamp somewhere"] and state.grounding == "cups are cups"
    assert "ordinal:size" in state.excluded
    question = session.question
    assert question is not None and question.feature != "ordinal:size"  # assumed: not asked


def test_objects_mode_grounds_when_no_candidates_are_given(scene_named: Callable[[str], Scene]) -> None:
    session = Session.from_objects(scene_named("snack-table"), "the toothbrush", grounder=FakeGrounder())
    assert session.finished and session.actions[-1].object == "toothbrush-1"


def test_missing_language_layer_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    import importlib

    real = importlib.import_module

    def without_language(name: str, *args: object) -> object:
        if name.startswith("whichone.language"):
            raise ImportError(f"No module named {name!r}")
        return real(name, *args)  # type: ignore[arg-type]

    monkeypatch.setattr(sources.importlib, "import_module", without_language)
    with pytest.raises(NotAvailableError, match="objects mode"):
        sources.default_reader()


def _language_available() -> bool:
    try:
        sources.default_reader()
        sources.default_grounder()
    except NotAvailableError:
        return False
    return True


@pytest.mark.skipif(not _language_available(), reason="the language layer is not in this build")
def test_text_mode_with_the_real_reader_on_the_pyramid(scene_named: Callable[[str], Scene]) -> None:
    scene = scene_named("plum-pyramid")
    session = Session.from_text(scene.description, "bring me a plum")
    assert len(session.state.initial) == 14
    for _ in range(6):
        if session.finished:
            break
        session.answer("the top one")
    assert session.finished and session.actions[-1].action == "deliver"
    assert len(session.actions) == 1  # the top plum has nothing on it


def test_a_text_mode_session_continues_in_another_engine() -> None:
    """A scene read from text has no requests; a fresh engine (another service worker, or
    after a restart) must still load it from the stored session."""
    from whichone.dialogue.engine import Engine

    found = sources.from_text("There is a red cup and a blue cup on the table.", "a cup",
                              sources.default_reader(), sources.default_grounder())
    state = Engine().start(found.scene, "a cup", found.candidates, mode="text",
                           excluded=sorted(found.assumed_features))
    assert state.status == "asking"
    answered = Engine().answer(state, "the red one")
    assert answered.status == "done" and answered.delivered is not None


def test_a_count_past_the_readers_limit_is_an_input_error_naming_it() -> None:
    from whichone.errors import DescriptionError

    with pytest.raises(DescriptionError, match="100000"):
        sources.from_text("There are 100000 cups in a row.", "a cup", sources.default_reader(),
                          sources.default_grounder())


def test_a_clash_of_numbers_in_the_description_is_said_with_what_was_not_read() -> None:
    """The rules reader keeps every object of a clash and notes it; the session says so."""
    from whichone.language.grounding import make_grounder
    from whichone.language.reading import make_reader

    found = sources.from_text("Three mugs stand in a row. Two of them are red and two are white.", "a red mug",
                              make_reader("rules"), make_grounder("rules"))
    assert len(found.scene.objects) == 4
    assert any(u.startswith("numbers that clash:") and "4 mugs, not 3" in u for u in found.unread)
