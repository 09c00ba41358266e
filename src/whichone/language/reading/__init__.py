"""Scene readers: a description in plain English in, objects with positions out.

Two readers share one interface and one expander (`whichone.language.reading.expand`): the
deterministic rules reader (`rules`, the default: no model) and the model reader
(`model`: a language model emits object groups). Both say what they could not read
(`unread`) and what they assumed (`assumptions`, `assumed_features`) rather than
guessing silently. Where a description contradicts itself ("three cups: two blue and two
green") the reading keeps every object listed and says so in `conflicts`; the rules reader
made with `strict=True` raises `ContradictionError` instead.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol

from whichone.errors import BackendConfigError, UnknownNameError
from whichone.language.reading.result import ReadScene

if TYPE_CHECKING:
    from whichone.llm.backend import Backend

READERS = ("rules", "model")
__all__ = ["READERS", "ReadScene", "SceneReader", "make_reader"]


class SceneReader(Protocol):
    """Reads a description into objects."""

    name: str

    def read(self, description: str) -> ReadScene:
        """The objects the description gives; `DescriptionError` or `BackendError` when none."""
        ...


def make_reader(name: str = "rules", backend: Backend | None = None, strict: bool = False) -> SceneReader:
    """The reader called `name`: 'rules' (no model) or 'model' (needs `backend`).

    `strict`: the rules reader refuses a description whose numbers clash."""
    if name == "rules":
        from whichone.language.reading.rules import RulesReader

        return RulesReader(strict=strict)
    if name == "model":
        if backend is None:
            raise BackendConfigError(
                "none", "the model reader needs a language model: pass --llm local or --llm openai:MODEL@URL"
            )
        from whichone.language.reading.model_reader import ModelReader

        return ModelReader(backend)
    raise UnknownNameError("reader", name, list(READERS))
