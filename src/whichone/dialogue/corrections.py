"""Earlier answers that no longer hold: a correction replaces one, a doubted layout voids some.

"No, I meant the blue one" replaces the earlier answer it corrects, and the answers after
it are replayed over what that leaves. Answers about a part of the layout the person said
the robot misread no longer count either: what they ruled out comes back.
"""

from __future__ import annotations

from collections.abc import Sequence

from whichone.dialogue.asking import Asking
from whichone.dialogue.interpret import Interpretation, read_rules
from whichone.dialogue.loading import Loaded
from whichone.dialogue.resolve import Constraint, Resolution
from whichone.dialogue.state import ConstraintRecord, SessionState, TurnRecord

LAYOUT_ANSWER_UNDONE = "its answer about the doubted layout no longer counts"


def corrects_earlier(state: SessionState, resolution: Resolution) -> bool:
    """Whether the answer is about a feature an earlier answer still in force settled."""
    features = {s.constraint.feature for s in resolution.steps}
    return any(c.feature in features for t in state.turns if t.in_force for c in t.constraints)


def correct(state: SessionState, loaded: Loaded, text: str, turn: TurnRecord, asking: Asking) -> bool:
    """Replace the earlier answer that `text` corrects, replaying the later ones; whether done."""
    answered = [t for t in state.turns if t.in_force and t.constraints]
    if not answered:
        return False
    prefixes = [frozenset(state.initial)]
    for earlier in answered:
        prefixes.append(replay(loaded, prefixes[-1], earlier.constraints) or prefixes[-1])
    trials: list[tuple[int, Interpretation]] = []
    for j in range(len(answered) - 1, -1, -1):
        reading = read_rules(text, None, loaded.objects(prefixes[j]), loaded.vocabulary)
        if reading.resolution.steps and reading.resolution.failed is None:
            trials.append((j, reading))
    if not trials:
        return False
    mine = {s.constraint.feature for _, r in trials for s in r.resolution.steps}
    matching = [(j, r) for j, r in trials if any(c.feature in mine for c in answered[j].constraints)]
    j, reading = (matching or trials)[0]
    answered[j].in_force = False
    current = reading.resolution.left(prefixes[j])
    turn.constraints = [ConstraintRecord.of(s.constraint, s.left, s.snapped) for s in reading.resolution.steps]
    for later in answered[j + 1:]:
        kept = replay(loaded, current, later.constraints)
        if kept:
            current = kept
        else:
            later.in_force = False
    turn.kind = "correction"
    turn.note = f"replaces turn {answered[j].number} ({answered[j].answer!r})"
    state.failures = 0
    state.basis = [i for i in state.initial if i in current]
    asking.set_remaining(state, loaded, current)
    return True


def replay(loaded: Loaded, start: frozenset[str], records: Sequence[ConstraintRecord]) -> frozenset[str]:
    """What `records` leave of `start`, in order; empty when one leaves nothing."""
    current = start
    for item in records:
        constraint = Constraint.from_data(item.model_dump())
        left = constraint.apply(loaded.objects(current), loaded.context)
        if not left:
            return frozenset()
        current = left
    return current


def undo_layout_answers(state: SessionState, loaded: Loaded, features: frozenset[str]) -> None:
    """Earlier answers about the part of the layout now in doubt no longer count: they were
    given against a layout the robot misread, so what they ruled out comes back (what else
    those answers said still holds)."""
    changed = False
    for turn in state.turns:
        if not turn.in_force or not turn.constraints:
            continue
        kept = [c for c in turn.constraints if c.feature not in features]
        if len(kept) == len(turn.constraints):
            continue
        changed = True
        turn.note = "; ".join(filter(None, (turn.note, LAYOUT_ANSWER_UNDONE)))
        if kept:
            turn.constraints = kept
        else:
            turn.in_force = False
    if not changed:
        return
    current = frozenset(state.initial) - set(state.rejected)
    for turn in state.turns:
        if turn.in_force and turn.constraints:
            current = replay(loaded, current, turn.constraints) or current
    state.remaining = [i for i in state.initial if i in current]
