"""The service's request and response bodies (they are its OpenAPI schema)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from whichone.dialogue.state import ActionRecord, OptionRecord, SessionState, TurnRecord

SESSION_ID = r"^[A-Za-z0-9_-]{1,64}$"


class SceneInput(BaseModel):
    """The scene: a description (text mode) or a list of detected objects (objects mode)."""

    model_config = ConfigDict(extra="forbid")

    description: str | None = Field(
        default=None, min_length=1,
        description="plain English; read by the language layer (text mode). At most --max-description "
                    "characters (default 20000), and it may read as at most --max-objects objects")
    objects: list[dict[str, Any]] | None = Field(
        default=None, min_length=1,
        description="objects in the docs/scenes.md object shape: id, category, position [x, y, z] in metres "
                    "(each within ±1e6), optional rests_on, in and attributes (objects mode). At most "
                    "--max-objects objects (default 1000); ids, categories and attribute values at most "
                    "--max-string characters (default 128)")
    name: str = Field(default="posted-scene", max_length=64, pattern=r"^[a-z0-9]+(-[a-z0-9]+)*$",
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
    request: str = Field(min_length=1, description="what the person asked for (at most --max-text "
                                                   "characters, default 1000)")
    scene: SceneInput
    candidates: list[str] | None = Field(
        default=None, description="objects mode: the ids that fit the request; left out, they are grounded "
                                  "(each at most --max-string characters)")
    max_options: int = Field(default=3, ge=2, le=8, description="most options one question may offer")


class Answer(BaseModel):
    """What the person said in reply to the pending question."""

    model_config = ConfigDict(extra="forbid")

    text: str = Field(min_length=1, description="the answer, in free English (at most --max-text characters)")
    turn: int = Field(
        ge=0, le=1_000_000,
        description="the turn this answers: the session's `turn` when you read its question. A retry "
                    "of the same answer to that turn is applied once and gets the same reply; another "
                    "answer to a turn that has passed gets 409")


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
    """One line of `GET /sessions`."""

    id: str
    status: str
    request: str
    turns: int
    created: float
    updated: float


class SessionList(BaseModel):
    """A page of the caller's own sessions, oldest first."""

    sessions: list[SessionSummary]
    next: str | None = Field(description="pass as `after` for the next page; null on the last page")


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
