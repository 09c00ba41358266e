"""The robot side of an episode: a session that asks questions and ends with actions.

A session is driven by `turn()` (what the robot does now) and `answer()` (what the
person said). `TreeSession` follows a planned tree; the dialogue engine is another
session that interprets free answers and re-plans.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

from whichone.errors import PlanningError
from whichone.features.question import Meaning, Question
from whichone.planners.tree import Action, Plan, PlanNode


@dataclass(frozen=True)
class Ask:
    question: Question


@dataclass(frozen=True)
class Finish:
    """The end: the actions, whether the robot said nothing fits, and what it had left."""

    actions: tuple[Action, ...]
    nothing_fits: bool
    candidates: tuple[str, ...]


Turn = Ask | Finish


class Session(Protocol):
    def turn(self) -> Turn: ...

    def answer(self, option: int | None, text: str) -> None:
        """The person's answer: the option they meant (options mode) and/or its words."""
        ...


@runtime_checkable
class ReplayableSession(Session, Protocol):
    """A session that reports what it understood, so the judge can replay it on the truth.

    The dialogue engine is one: answers may settle more than was asked or correct earlier
    ones, so the judge replays every constraint still in force from the start rather than
    following the option the user meant."""

    def understood(self) -> list[tuple[Meaning, bool]]:
        """Every constraint still in force, in order, with whether it was negated."""
        ...

    def set_aside(self) -> list[str]:
        """The objects the person said no to when pointed at: out for good."""
        ...


class TreeSession:
    """Walk a plan's tree: every answer picks a branch. Free text is not understood here."""

    def __init__(self, plan: Plan) -> None:
        self.node: PlanNode | None = plan.root

    def turn(self) -> Turn:
        if self.node is None:
            return Finish((), True, ())
        if self.node.question is None:
            return Finish(self.node.actions, False, self.node.candidates)
        return Ask(self.node.question)

    def answer(self, option: int | None, text: str) -> None:
        if self.node is None or self.node.question is None:
            raise PlanningError("an answer came after the session ended")
        if option is None:
            raise PlanningError("a tree session needs the option index of the answer")
        self.node = self.node.children[option]
