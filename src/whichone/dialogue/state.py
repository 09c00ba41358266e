"""A session as plain data: everything needed to continue it, in one JSON-able model.

The scene travels as docs/scenes.md data and every constraint as its meaning, so a session
stored by the service (or saved as a transcript) continues exactly after a restart. The
pending question is not stored: it is re-derived from the candidates left and the plan
basis, which are deterministic.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Literal

from pydantic import BaseModel, Field

if TYPE_CHECKING:
    from whichone.dialogue.resolve import Constraint

Status = Literal["asking", "confirm_restart", "done", "nothing_fits"]
Mode = Literal["objects", "text"]


class ConstraintRecord(BaseModel):
    """One thing an answer said, with what it kept."""

    feature: str
    phrase: str
    negated: bool = False
    meaning: dict[str, Any]
    left: list[str] = Field(description="candidate ids left after this constraint")
    snapped: bool = Field(default=False, description="a bare word taken to mean the whole asked option")

    @classmethod
    def of(cls, constraint: Constraint, left: frozenset[str], snapped: bool) -> ConstraintRecord:
        """A resolved constraint as stored, with the candidates it left."""
        data = constraint.to_data()
        return cls(feature=data["feature"], phrase=data["phrase"], negated=data["negated"],
                   meaning=data["meaning"], left=sorted(left), snapped=snapped)


class ActionRecord(BaseModel):
    """`move away` a blocker or `deliver` the target, with the reason and the words said."""

    action: Literal["move away", "deliver"]
    object: str
    reason: str
    said: str = ""


class OptionRecord(BaseModel):
    """One option of a question: the label the person may answer with, and what it keeps."""

    label: str
    members: list[str]


class TurnRecord(BaseModel):
    """One exchange: what was asked, what was answered, how it was read, what was left."""

    number: int
    question: str | None = Field(description="what the robot asked (None on a restart offer)")
    feature: str | None = None
    options: list[OptionRecord] = Field(default_factory=list)
    answer: str
    kind: str = Field(description="how the answer was taken: option, narrowed, any, dont_know, "
                                  "none_of_these, brought_back, contradiction, correction, unclear, "
                                  "restart, declined_restart")
    tier: str = Field(description="which reader interpreted it: rules, embedding or llm")
    confidence: float
    option: str | None = Field(default=None, description="the asked option it picked, if it lies within one")
    constraints: list[ConstraintRecord] = Field(default_factory=list)
    unread: list[str] = Field(default_factory=list)
    note: str = ""
    candidates_left: list[str]
    reply: str = Field(default="", description="what the robot said in return, before its next question")
    in_force: bool = Field(default=True, description="false once a correction or restart undid this turn")


class SessionState(BaseModel):
    """Everything about one conversation."""

    schema_version: int = 1
    mode: Mode
    scene: dict[str, Any] = Field(description="the scene as docs/scenes.md data (the robot's own objects)")
    request: str
    initial: list[str] = Field(description="the candidates the request left before any question")
    held_back: list[str] = Field(default_factory=list,
                                 description="objects grounding left out: brought back on 'none of those'")
    recovered: bool = Field(default=False,
                            description="'none of those' already brought back what earlier answers ruled out")
    layout_doubted: bool = Field(default=False,
                                 description="text mode: 'none of those' about where things are made the robot "
                                             "stop asking about the layout it read")
    grounding: str = ""
    unread: list[str] = Field(default_factory=list, description="what the scene reader could not place")
    max_options: int = 3
    planner: str = "optimal"
    remaining: list[str]
    basis: list[str] = Field(description="the candidates the current plan was made for")
    excluded: list[str] = Field(default_factory=list, description="features the person could not answer")
    avoided: list[str] = Field(default_factory=list,
                               description="features never asked (the reader assumed them): kept on re-plans")
    unsure: list[str] = Field(default_factory=list,
                              description="candidates grounding kept without judging them")
    confirm: str | None = Field(default=None,
                                description="the one candidate the robot asks about before delivering: unsure, "
                                            "brought back alone, or left by elimination after doubt")
    rejected: list[str] = Field(default_factory=list,
                                description="objects the person said no to when pointed at: never brought back")
    restarts: int = Field(default=0, description="how often the session started over")
    status: Status = "asking"
    failures: int = 0
    turns: list[TurnRecord] = Field(default_factory=list)
    actions: list[ActionRecord] = Field(default_factory=list)
    delivered: str | None = None
    message: str = Field(default="", description="what the robot says now: its reply and next question")
