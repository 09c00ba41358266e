"""An answer that picks: its constraints narrow the candidates, or say why they cannot.

An answer is applied as the constraints it resolved to. One that fits none of the
candidates left either names a kind that had been set aside (those objects come back) or
is a contradiction, explained with what the person said before. A no to an object
pointed at sets it aside for good; "any of them" picks the easiest to reach.
"""

from __future__ import annotations

from whichone import phrasing
from whichone.dialogue import recovery
from whichone.dialogue.asking import Asking
from whichone.dialogue.corrections import correct, corrects_earlier
from whichone.dialogue.interpret import Interpretation
from whichone.dialogue.loading import Loaded
from whichone.dialogue.state import ConstraintRecord, SessionState, TurnRecord
from whichone.features.question import Question


def narrow(state: SessionState, loaded: Loaded, turn: TurnRecord, reading: Interpretation,
           asked: Question | None, text: str, asking: Asking) -> str:
    """Apply an answer's constraints; returns the reply to say before the next question."""
    resolution = reading.resolution
    before = frozenset(state.remaining)
    corrects = resolution.failed is not None or corrects_earlier(state, resolution)
    if reading.correction and corrects and correct(state, loaded, text, turn, asking):
        return "Understood."
    if resolution.failed is not None:
        named = recovery.named_elsewhere(state, loaded.scene, loaded.vocabulary, text)
        if named is not None:  # a kind the candidates had lost: those objects come back
            turn.kind = "brought_back"
            turn.constraints = [ConstraintRecord.of(s.constraint, s.left, s.snapped) for s in named.steps]
            turn.note = f"{recovery.NAMED_ASIDE}: {', '.join(named.ids)}"
            return recovery.BROUGHT_BACK.format(them="it" if len(named.ids) == 1 else f"these {len(named.ids)}")
        turn.kind = "contradiction"
        turn.note = f"{resolution.failed.phrase!r} fits none of the candidates left"
        state.failures += 1
        earlier = [c.phrase for t in state.turns if t.in_force for c in t.constraints]
        return phrasing.contradiction(resolution.failed.phrase, earlier)
    if not resolution.steps and reading.kind != "any":
        turn.kind = "unclear"
        return phrasing.no_information(list(resolution.skipped))
    turn.constraints = [ConstraintRecord.of(s.constraint, s.left, s.snapped) for s in resolution.steps]
    left = resolution.left(before)
    if asked is not None and asked.feature.startswith("point:"):
        pointed = asked.feature.partition(":")[2]
        if pointed in before and pointed not in left:  # a no to the object pointed at
            state.rejected = sorted({*state.rejected, pointed})
        elif left == {pointed} and state.confirm == pointed:
            state.confirm = None  # confirmed: delivered next
    if not passes_over_one(asked, left, before):  # "not that one" shows no way forward
        state.failures = 0
    turn.kind = "option"
    if asked is not None:
        holding = [o for o in asked.options if left <= o.members]
        if holding:
            turn.option = holding[0].label
            if left != holding[0].members:
                turn.kind = "narrowed"
        else:
            turn.kind = "narrowed"
    reply = ""
    if reading.kind == "any" and len(left) > 1:
        choice = min(left, key=lambda i: (len(loaded.scene.blockers(i)), i))
        turn.kind = "any"
        turn.note = f"any of {len(left)}: chose {choice}, the easiest to reach"
        reply = phrasing.any_chosen(phrasing.describe(loaded.scene, choice, state.initial, loaded.context))
        left = frozenset({choice})
    asking.set_remaining(state, loaded, left)
    return reply


def passes_over_one(asked: Question | None, left: frozenset[str], before: frozenset[str]) -> bool:
    """Whether the answer only said no to the one object pointed at. Such answers do not
    end a run of dead ends: after 'none of those' a robot that points at each object in
    turn is going round the table, and should offer to start over instead."""
    if asked is None or not asked.feature.startswith("point:"):
        return False
    return before - left == {asked.feature.partition(":")[2]}
