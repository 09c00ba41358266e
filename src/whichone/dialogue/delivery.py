"""The last candidate: asked about first when nothing the person said picked it, then delivered.

A candidate brought back alone, or left only because the others were ruled out once the
person has said the candidates or the layout were wrong, may not be the thing either:
the robot points at it ("Is it this one?") before handing it over. A yes delivers it; a
no sets it aside for good and brings back what else could be meant.
"""

from __future__ import annotations

from whichone import phrasing
from whichone.dialogue import recovery
from whichone.dialogue.asking import Asking
from whichone.dialogue.interpret import Interpretation
from whichone.dialogue.loading import Loaded
from whichone.dialogue.resolve import Constraint
from whichone.dialogue.state import ActionRecord, ConstraintRecord, SessionState, TurnRecord
from whichone.features.question import Question
from whichone.planners.tree import leaf_actions


def finish(state: SessionState, loaded: Loaded, target: str, reply: str) -> None:
    """Move away what rests on `target`, topmost first, and deliver it."""
    actions = leaf_actions(loaded.scene, target)
    said = [phrasing.action_text(loaded.scene, a, state.initial, loaded.context, first=i == 0)
            for i, a in enumerate(actions)]
    state.actions = [ActionRecord(action=a.action, object=a.object, reason=a.reason, said=s)
                     for a, s in zip(actions, said, strict=True)]
    state.remaining = [target]
    state.delivered = target
    state.status = "done"
    state.message = " ".join(part for part in (reply, *said) if part)


def confirm_first(state: SessionState, turn: TurnRecord, asked: Question | None) -> bool:
    """Whether the one candidate left is asked about before it is delivered: it came back
    alone after 'none of those', or, once the person has said the candidates or the layout
    were wrong, only the others were ruled out (nothing they said picked it)."""
    left = state.remaining[0]
    if state.confirm == left:
        return True
    if turn.kind == "brought_back" and turn.note.startswith(recovery.NAMED_ASIDE):
        return False  # the person named it ("the apple"): nothing to confirm
    eliminated = any(c.negated for c in turn.constraints) or (
        asked is not None and asked.feature.startswith("point:") and asked.feature != f"point:{left}")
    if turn.constraints and eliminated and recovery.in_doubt(state):
        state.confirm = left
        return True
    return False


def declines(reading: Interpretation) -> bool:
    """Whether an answer to 'Is it this one?' says no: a no, 'none of those', or a pick
    that leaves nothing."""
    return reading.kind == "none_of_these" or reading.affirm is False or reading.resolution.failed is not None


def accepted_alone(state: SessionState, loaded: Loaded, turn: TurnRecord, asked: Question,
                   text: str) -> SessionState:
    """Yes to 'Is it this one?' about the one candidate left: it is delivered, and the
    gesture is recorded as what the answer said."""
    this = asked.options[0]
    turn.kind, turn.option = "option", this.label
    turn.constraints = [ConstraintRecord.of(Constraint(asked.feature, text.strip(), this.meaning),
                                            this.members, False)]
    turn.candidates_left = list(state.remaining)
    state.confirm = None
    state.turns.append(turn)
    finish(state, loaded, state.remaining[0], "")
    turn.reply = state.message
    return state


def declined_alone(state: SessionState, loaded: Loaded, turn: TurnRecord, asking: Asking) -> SessionState:
    """No to 'Is it this one?' about the one candidate left: it is set aside for good, and
    what else could be meant comes back; when nothing can, the robot says it cannot find it."""
    pointed = state.remaining[0]
    state.rejected = sorted({*state.rejected, pointed})
    state.confirm = None
    turn.kind = "none_of_these"
    state.remaining = []
    if brought := recovery.bring_back(state, loaded.scene):
        turn.kind = "brought_back"
        turn.note = f"not {pointed}; brought back {', '.join(state.remaining)}"
        reply = recovery.BROUGHT_BACK.format(them="it" if len(brought) == 1 else f"these {len(brought)}")
        turn.candidates_left = list(state.remaining)
        state.turns.append(turn)
        state.message = asking.ask(state, loaded, reply)
    else:
        turn.note = f"not {pointed}, and nothing else is left"
        turn.candidates_left = []
        state.turns.append(turn)
        state.status = "nothing_fits"
        state.message = phrasing.cannot_find(1)
    turn.reply = state.message
    return state
