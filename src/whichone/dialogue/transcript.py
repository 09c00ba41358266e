"""The transcript of a session as JSON: questions, answers, interpretations, what was left, actions."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from whichone.dialogue.state import SessionState


def transcript(state: SessionState) -> dict[str, Any]:
    """The conversation as plain data (the scene is left out; `mode` says where it came from)."""
    return {
        "request": state.request,
        "mode": state.mode,
        "status": state.status,
        "candidates": state.initial,
        "grounding": state.grounding,
        "unread": state.unread,
        "turns": [
            {
                "question": t.question,
                "feature": t.feature,
                "options": [o.label for o in t.options],
                "answer": t.answer,
                "interpretation": {
                    "kind": t.kind, "tier": t.tier, "confidence": t.confidence, "option": t.option,
                    "constraints": [c.model_dump() for c in t.constraints], "unread": t.unread,
                    "note": t.note,
                },
                "candidates_left": t.candidates_left,
                "reply": t.reply,
                "in_force": t.in_force,
            }
            for t in state.turns
        ],
        "questions_asked": sum(1 for t in state.turns if t.question is not None),
        "actions": [a.model_dump() for a in state.actions],
        "delivered": state.delivered,
        "final_message": state.message,
    }


def write_transcript(state: SessionState, path: str | Path) -> None:
    Path(path).write_text(json.dumps(transcript(state), indent=2) + "\n", encoding="utf-8")
