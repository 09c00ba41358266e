"""Interactive disambiguation: the conversation a robot holds to find out which object is meant.

    session = Session.from_objects(scene, "bring me a plum", candidates)
    while not session.finished:
        session.answer(input(session.message + " "))
    print(session.actions)
"""

from whichone.dialogue.engine import Engine, EngineConfig, Rephraser
from whichone.dialogue.interpret import Interpretation, Interpreter, TierChoice
from whichone.dialogue.session import Session
from whichone.dialogue.state import ActionRecord, SessionState, TurnRecord

__all__ = [
    "ActionRecord", "Engine", "EngineConfig", "Interpretation", "Interpreter", "Rephraser", "Session",
    "SessionState", "TierChoice", "TurnRecord",
]
