"""The service's request and response bodies (they are its OpenAPI schema)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from whichone.dialogue.state import ActionRecord, OptionRecord, SessionState, TurnRecord

SESSION_ID = r"^[A-Za-z0-9_-]{1,64}$"


class SceneInput(BaseModel):
    """The scene: a description (text mode) or a list of detected objects (objects mode)."""

    model_config = ConfigDict(extra="forbid")

    description: str | None = Field(default=None, min_length=1, max_length=20_000,
                                    description="plain English; read by the language layer (text mode)")
    objects: list[dict[str, Any]] | None = Field(
        default=None, min_length=1, max_length=2_000,
        description="objects in the docs/scenes.md object shape: id, category, position [x, y, z] in metres, "
                    "optional rests_on, in and attributes (objects mode)")
    name: str = Field(default="posted-scene", pattern=r"^[a-z0-9]+(-[a-z0-9]+)*$",
                      description="a kebab-case name for the scene")

    @model_validator(mode="after")
    def one_source(self) -> SceneInput:
        if self.description is None and self.objects is None:
            raise ValueError("give 'objects' (objects mode) or 'description' (text mode)")
        return self


class CreateSession(BaseModel):
    """Start a conversation about one request."""

    model_config = ConfigDict(extra="forbid")

    id: str | None = Field(default=None, pattern=SESSION_ID,
                           description="your own id, to make retries safe; a new one is made if left out")
    request: str = Field(min_length=1, max_length=1_000, description="what the person asked for")
    scene: SceneInput
    candidates: list[str] | None = Field(
        default=None, description="objects mode: the ids that fit the request; left out, they are grounded")
    max_options: int = Field(default=3, ge=2, le=8, description="most options one question may offer")


class Answer(BaseModel):
    """What the person said in reply to the pending question."""

    model_config = ConfigDict(extra="forbid")

    text: str = Field(min_length=1, max_length=1_000, description="the answer, in free English")
    turn: int | None = Field(
        default=None, ge=0,
        description="how many answers the session had when you read its question: a retried or "
                    "concurrent answer to an older question is refused with 409 instead of applied twice")


class QuestionView(BaseModel):
    """The question the session waits on."""

    text: str = Field(description="the robot's words: its reply to the last answer and the question")
    feature: str
    options: list[OptionRecord]


class SessionView(BaseModel):
    """A session as the robot stack sees it."""

    id: str
    status: Literal["asking", "confirm_restart", "done", "nothing_fits"]
    request: str
    mode: Literal["objects", "text"]
    message: str
    question: QuestionView | None
    candidates_left: list[str]
    turn: int = Field(description="answers taken so far (send it back as Answer.turn)")
    last_turn: TurnRecord | None
    actions: list[ActionRecord]
    delivered: str | None
    unread: list[str]


class SessionSummary(BaseModel):
    id: str
    status: str
    request: str
    turns: int
    created: float
    updated: float


class ActionsView(BaseModel):
    status: str
    delivered: str | None
    actions: list[ActionRecord]
    message: str


def view(session_id: str, state: SessionState, question: QuestionView | None) -> SessionView:
    return SessionView(
        id=session_id, status=state.status, request=state.request, mode=state.mode, message=state.message,
        question=question, candidates_left=state.remaining, turn=len(state.turns),
        last_turn=state.turns[-1] if state.turns else None, actions=state.actions, delivered=state.delivered,
        unread=state.unread,
    )
