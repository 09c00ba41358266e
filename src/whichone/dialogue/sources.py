"""Where a session's scene and candidates come from: text (read and grounded) or objects.

The engine depends only on the two small protocols here; the real reader and grounder
live in `whichone.language` and are imported when text mode is used, so objects mode
works without them and a build without them says so plainly.
"""

from __future__ import annotations

import importlib
from collections.abc import Collection, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

from pydantic import ValidationError

from whichone.errors import NotAvailableError
from whichone.features.space import placement_features
from whichone.language.reading import ReadScene
from whichone.llm.backend import Backend
from whichone.pipeline import GroundsRequests, ground_read, reader_refusal
from whichone.scene import Scene


class ReadResult(Protocol):
    """What a scene reader made of a description."""

    @property
    def scene(self) -> Scene: ...

    @property
    def unread(self) -> Sequence[str]: ...


class SceneReader(Protocol):
    """Reads a scene description into objects with positions."""

    def read(self, description: str) -> ReadResult: ...


class GroundResult(Protocol):
    """Which objects a request fits, and why."""

    @property
    def candidates(self) -> Sequence[str]: ...

    @property
    def reason(self) -> str: ...


RequestGrounder = GroundsRequests[GroundResult]
"""Finds the objects of a scene that satisfy a request (the pipeline's grounder protocol)."""


@dataclass(frozen=True)
class Grounded:
    """A scene ready for a session: its candidates, how they were found, what was not read."""

    scene: Scene
    candidates: tuple[str, ...]
    reason: str = ""
    unread: tuple[str, ...] = ()
    assumed_features: frozenset[str] = frozenset()
    held_back: tuple[str, ...] = ()
    """Objects grounding left out: "none of those" brings them back."""
    unsure: tuple[str, ...] = ()
    """Candidates grounding kept without judging them: a lone one is asked about."""


def _unsure(found: GroundResult) -> tuple[str, ...]:
    """The candidates a grounder kept unjudged (`whichone.language.grounding.Grounding.unsure`)."""
    return tuple(str(i) for i in getattr(found, "unsure", ()))


def _held_back(found: GroundResult) -> tuple[str, ...]:
    """What a grounder left out, when it says (`whichone.language.grounding.Grounding.excluded`)."""
    return tuple(str(i) for i in getattr(found, "excluded", ()))


def _language(module: str, factory: str) -> Any:
    try:
        found = importlib.import_module(f"whichone.language.{module}")
    except ImportError as error:
        raise NotAvailableError(
            f"text mode needs whichone.language.{module}, which this build does not have ({error}); "
            "give the objects instead (objects mode: --mode objects, or 'objects' in the service)"
        ) from None
    if not hasattr(found, factory):
        raise NotAvailableError(f"whichone.language.{module} has no {factory}(); text mode is unavailable")
    return getattr(found, factory)


def _build(module: str, factory: str, backend: Backend | None) -> Any:
    make = _language(module, factory)
    try:
        return make("model", backend) if backend is not None else make("rules")
    except ImportError as error:
        raise NotAvailableError(
            f"text mode needs whichone.language.{module}, which this build cannot load ({error}); "
            "give the objects instead (objects mode)"
        ) from None


def default_reader(backend: Backend | None = None) -> SceneReader:
    """The language layer's reader: rules by default, the model reader with a backend."""
    reader: SceneReader = _build("reading", "make_reader", backend)
    return reader


def default_grounder(backend: Backend | None = None) -> RequestGrounder:
    """The language layer's grounder: rules by default, the model grounder with a backend."""
    grounder: RequestGrounder = _build("grounding", "make_grounder", backend)
    return grounder


def ground_objects(
    scene: Scene, request: str, candidates: Sequence[str] | None, grounder: RequestGrounder | None
) -> Grounded:
    """`from_objects`, with what grounding left out held back for "none of those"."""
    if candidates is not None:
        return from_objects(scene, request, candidates, grounder)
    found = (grounder or default_grounder()).ground(request, scene)
    return Grounded(scene, tuple(found.candidates), found.reason, held_back=_held_back(found),
                    unsure=_unsure(found))


def from_text(description: str, request: str, reader: SceneReader, grounder: RequestGrounder) -> Grounded:
    """Read the description, then ground the request on what was read."""
    try:
        read = reader.read(description)
    except ValidationError as error:  # a value the reader's own models refuse, e.g. a count
        raise reader_refusal(error) from None
    if isinstance(read, ReadScene):
        found = ground_read(grounder, request, read)
    else:
        found = grounder.ground(request, read.scene)
    assumed: Collection[str] = getattr(read, "assumed_features", frozenset())
    # Positions were laid out from words: features on absolute coordinates mean nothing.
    avoid = frozenset(assumed) | placement_features(read.scene)
    # A clash of numbers was read one way: whoever reads the session's `unread` learns which.
    clashes = tuple(f"numbers that clash: {c}" for c in getattr(read, "conflicts", ()))
    return Grounded(read.scene, tuple(found.candidates), found.reason,
                    tuple(str(u) for u in read.unread) + clashes, avoid, _held_back(found), _unsure(found))


def from_objects(
    scene: Scene, request: str, candidates: Sequence[str] | None, grounder: RequestGrounder | None
) -> Grounded:
    """Objects mode: the caller's candidates, else grounding on the given objects."""
    if candidates is not None:
        return Grounded(scene, tuple(candidates), "the candidates were given")
    if grounder is None:
        grounder = default_grounder()
    found = grounder.ground(request, scene)
    return Grounded(scene, tuple(found.candidates), found.reason)

