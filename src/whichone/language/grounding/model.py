"""Grounding through a language model: for every object, a forced choice of yes or no.

The schema is built per scene: one required field per object, named by its id, whose only
allowed values are "yes" and "no". A grammar that forces a choice among enumerated options
is the one use where even the tiny embedded SmolLM2 gives sensible answers, and with a
capable model the same schema works unchanged. The backend layer validates and re-asks;
when the model still fails, the rules grounder answers instead and the grounding says so
(`confident` False). This module holds the grounding prompt (the only one).
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, create_model

from whichone.errors import BackendConfigError, BackendError, BackendRetryError
from whichone.language.grounding.core import Grounder, Grounding, ObjectVerdict
from whichone.language.grounding.outcome import join_words
from whichone.llm.backend import Backend, Message
from whichone.scene import Scene, SceneObject

SYSTEM_PROMPT = (
    "You help a household robot at a table. A person asked for something. For every object on the "
    "table, decide whether it satisfies the request: answer yes or no for each object id. Something "
    "inside a container counts as itself, not as the container. Answer no for every object if nothing fits."
)
SCHEMA_DOC = (
    "For every object id on the table: yes if that object satisfies the person's request, no if it does not."
)


def describe_object(obj: SceneObject) -> str:
    """One line about an object: category, attributes, what it is in or on."""
    parts = [obj.category]
    parts.extend(f"{key} {value}" for key, value in obj.attributes.items())
    if obj.inside:
        parts.append(f"inside {obj.inside}")
    if obj.rests_on:
        parts.append("on " + " and ".join(obj.rests_on))
    return ", ".join(str(p) for p in parts)


def choice_schema(scene: Scene) -> type[BaseModel]:
    """A flat model with one yes/no field per object, the field named by the object's id."""
    fields: dict[str, Any] = {
        f"object_{n}": (
            Literal["yes", "no"],
            Field(alias=obj.id, description=f"yes if {obj.id} ({obj.category}) satisfies the request"),
        )
        for n, obj in enumerate(scene.objects)
    }
    model: type[BaseModel] = create_model(
        "ObjectChoice", __config__=ConfigDict(extra="forbid"), __doc__=SCHEMA_DOC, **fields
    )
    return model


def grounding_messages(request: str, scene: Scene) -> list[Message]:
    """The conversation sent to the model."""
    listing = "\n".join(f"- {obj.id}: {describe_object(obj)}" for obj in scene.objects)
    user = f"Objects on the table:\n{listing}\n\nThe person says: {request!r}\nWhich objects satisfy it?"
    return [Message("system", SYSTEM_PROMPT), Message("user", user)]


class ModelGrounder:
    """Asks a model; `fallback` (the rules grounder) answers when the model fails.

    With `only_when_unsure` the rules answer first and the model is asked only when the
    rules are not confident (a vague request without WordNet, words they could not read):
    the model adds nothing to "bring me a plum", and a small model may get it wrong.
    """

    def __init__(
        self, backend: Backend, fallback: Grounder | None = None, *, only_when_unsure: bool = False
    ) -> None:
        if only_when_unsure and fallback is None:
            raise BackendConfigError("model", "only_when_unsure needs a rules grounder to ask first")
        self.backend = backend
        self.fallback = fallback
        self.only_when_unsure = only_when_unsure

    @property
    def name(self) -> str:
        return "model" if self.only_when_unsure else "model-only"

    def __repr__(self) -> str:
        return f"ModelGrounder({self.backend!r}, only_when_unsure={self.only_when_unsure})"

    def ground(self, request: str, scene: Scene) -> Grounding:
        if not scene.objects:
            return Grounding(request, (), "nothing fits: the scene holds no objects", (), True)
        ruled: Grounding | None = None
        if self.only_when_unsure and self.fallback is not None:
            ruled = self.fallback.ground(request, scene)
            if ruled.confident:
                return ruled
        try:
            answer = self.backend.complete(grounding_messages(request, scene), choice_schema(scene))
        except BackendError as error:
            if self.fallback is None:
                raise
            ruled = ruled or self.fallback.ground(request, scene)
            # The error's message names the server (for the log); the reason says only its kind.
            reason = (f"the model could not be used ({failure_kind(error)}); "
                      f"by the rules instead: {ruled.reason}")
            return Grounding(request, ruled.candidates, reason, ruled.unresolved, False, ruled.verdicts,
                             backend_error=type(error).__name__)
        said = answer.model_dump(by_alias=True)
        chosen = tuple(obj.id for obj in scene.objects if said.get(obj.id) == "yes")
        verdicts = tuple(
            ObjectVerdict(obj.id, "fits", "the model said it fits") if obj.id in chosen
            else ObjectVerdict(obj.id, "excluded", "the model said it does not fit")
            for obj in scene.objects
        )
        if chosen:
            cats = join_words(list(dict.fromkeys(scene.get(i).category for i in chosen)))
            reason = f"the model chose {join_words(list(chosen))} ({cats})"
        else:
            reason = "nothing fits: the model said no to every object"
        unresolved: tuple[str, ...] = ()
        if ruled is not None:
            reason += f"; the rules alone were not sure: {ruled.reason}"
            unresolved = ruled.unresolved
        return Grounding(request, chosen, reason, unresolved, not unresolved, verdicts)


def failure_kind(error: BackendError) -> str:
    """What may be said of a failed model call: its category, or the retry count; never the
    server's address, the request body or the model's raw output."""
    if isinstance(error, BackendRetryError):
        return f"no valid answer after {error.attempts} attempt(s)"
    return error.category
