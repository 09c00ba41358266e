"""A session for Python callers: one object that holds the state and the engine.

    session = Session.from_objects(scene, "bring me a plum", scene.requests[0].targets)
    while not session.finished:
        session.answer(input(session.message + " "))
    for action in session.actions:
        print(action.action, action.object)
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from whichone.dialogue import sources
from whichone.dialogue.engine import Engine
from whichone.dialogue.state import ActionRecord, SessionState, TurnRecord
from whichone.features.question import Question
from whichone.scene import Scene


class Session:
    """A conversation in progress; `answer()` advances it, `state` is what to store."""

    def __init__(self, state: SessionState, engine: Engine | None = None) -> None:
        self.state = state
        self.engine = engine or Engine()

    @classmethod
    def from_objects(
        cls, scene: Scene, request: str, candidates: Sequence[str] | None = None, *,
        engine: Engine | None = None, grounder: sources.RequestGrounder | None = None,
    ) -> Session:
        """Objects mode: the candidates given, else those the request grounds to."""
        engine = engine or Engine()
        found = sources.ground_objects(scene, request, candidates, grounder)
        return cls(engine.start(found.scene, request, found.candidates, grounding=found.reason,
                                held_back=found.held_back, unsure=found.unsure), engine)

    @classmethod
    def from_text(
        cls, description: str, request: str, *, engine: Engine | None = None,
        reader: sources.SceneReader | None = None, grounder: sources.RequestGrounder | None = None,
    ) -> Session:
        """Text mode: read the description, ground the request, then ask."""
        engine = engine or Engine()
        found = sources.from_text(description, request, reader or sources.default_reader(),
                                  grounder or sources.default_grounder())
        state = engine.start(found.scene, request, found.candidates, mode="text", grounding=found.reason,
                             unread=found.unread, excluded=sorted(found.assumed_features),
                             held_back=found.held_back, unsure=found.unsure)
        return cls(state, engine)

    @property
    def message(self) -> str:
        """What the robot says now (its reply and next question, or its actions)."""
        return self.state.message

    @property
    def question(self) -> Question | None:
        return self.engine.question(self.state)

    @property
    def finished(self) -> bool:
        return self.state.status in ("done", "nothing_fits")

    @property
    def actions(self) -> list[ActionRecord]:
        return list(self.state.actions)

    @property
    def turns(self) -> list[TurnRecord]:
        return list(self.state.turns)

    def answer(self, text: str) -> TurnRecord:
        """Take the person's answer; returns the turn as recorded."""
        self.state = self.engine.answer(self.state, text)
        return self.state.turns[-1]

    def transcript(self) -> dict[str, Any]:
        from whichone.dialogue.transcript import transcript

        return transcript(self.state)
