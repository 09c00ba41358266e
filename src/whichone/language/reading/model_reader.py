"""The model scene reader: a language model lists object groups, the shared expander places them.

The model answers with `SceneGroups`, whose validator rejects answers that do not add
up (a relation to an unknown group id, 2 + 2 colours for 3 cups); the backend re-asks with
that error a bounded number of times. If the last answer is still inconsistent but has
the right shape, the parts at fault are dropped and reported in `unread`, so what the
model did read is kept; an answer of the wrong shape ends in the backend's
`BackendRetryError`, never a crash.
"""

from __future__ import annotations

from pydantic import ValidationError

from whichone.errors import BackendRetryError
from whichone.language.reading.expand import expand
from whichone.language.reading.groups import (
    ObjectGroup,
    SceneGroups,
    SceneGroupsData,
    check_groups,
    repair_groups,
)
from whichone.language.reading.prompts import scene_reader_messages
from whichone.language.reading.result import ReadScene
from whichone.llm.backend import Backend, strip_fence
from whichone.scene import Scene

_ARTICLES = ("the ", "a ", "an ")


class ModelReader:
    """Reads descriptions through a `Backend`."""

    name = "model"

    def __init__(self, backend: Backend) -> None:
        self.backend = backend

    def read(self, description: str) -> ReadScene:
        """The objects the model reads in `description`; `BackendError` if it gives none usable."""
        messages = scene_reader_messages(description)
        unread: list[str] = []
        try:
            groups = list(self.backend.complete(messages, SceneGroups).groups)
        except BackendRetryError as error:
            salvaged = _salvage(error.last_output)
            if salvaged is None:
                raise
            problems = check_groups(salvaged)
            unread = [f"the model's answer: {p.message}" for p in problems]
            groups = repair_groups(salvaged, problems)
        groups = [_tidy(g) for g in groups]
        if not groups:
            return ReadScene(Scene("read", description, ()), ("the model found no objects",))
        return expand(groups, description=description, unread=unread)


def _salvage(raw: str) -> list[ObjectGroup] | None:
    """The groups of an answer that has the schema's shape but failed its consistency checks."""
    try:
        return list(SceneGroupsData.model_validate_json(strip_fence(raw)).groups)
    except ValidationError:
        return None


def _tidy(group: ObjectGroup) -> ObjectGroup:
    """Categories as the rules reader writes them: lower case, no article."""
    category = " ".join(group.category.lower().split())
    for article in _ARTICLES:
        if category.startswith(article) and len(category) > len(article):
            category = category[len(article) :]
    return group if category == group.category else group.model_copy(update={"category": category})
