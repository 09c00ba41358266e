"""Which question the robot asks next: the plan's, unless its answer is already spent.

While the answers follow the plan the engine follows it, so a person answering with the
option labels gets exactly the planned questions; when what is left no longer lies on the
plan, it re-plans from the candidates left. A question answered in a way that asking again
cannot change (`recovery.spent`) gives way to one about another feature; when none is
left, the robot ends saying it cannot find what is meant.
"""

from __future__ import annotations

from collections.abc import Sequence

from whichone import phrasing
from whichone.dialogue import recovery
from whichone.dialogue.config import EngineConfig
from whichone.dialogue.loading import Loaded
from whichone.dialogue.planning import FilteredSpace, PlanCache, node_for
from whichone.dialogue.state import SessionState
from whichone.errors import RequestError
from whichone.features.question import Question


class Rephraser:
    """Rewrites a templated question; the base class keeps it as it is."""

    def rephrase(self, text: str, question: Question) -> str:
        return text


class Asking:
    """The questions of a session, planned over its candidates (plans cached)."""

    def __init__(self, config: EngineConfig, plans: PlanCache, rephraser: Rephraser) -> None:
        self.config = config
        self.plans = plans
        self.rephraser = rephraser

    def question(self, state: SessionState, loaded: Loaded) -> Question | None:
        """The next question: the plan's, unless it was already answered in a way that asking
        again cannot change; then one about another feature. None when none is left."""
        spent = recovery.spent(state.turns)
        confirm = recovery.confirmation(state, loaded.scene, loaded.context)
        if confirm is not None and not recovery.is_spent(confirm, spent) \
                and confirm.feature not in state.excluded:
            return confirm
        excluded = list(state.excluded)
        if recovery.asks_what_first(state, loaded.scene):  # back from what was left out
            excluded = sorted({*excluded, *recovery.place_features(loaded.scene)})
        question = self._planned(state, loaded, state.basis, excluded)
        while question is not None and recovery.is_spent(question, spent):
            if question.feature in excluded:  # the planner has nothing else (pointing stays)
                return None
            excluded.append(question.feature)
            try:
                question = self._planned(state, loaded, state.remaining, excluded)
            except RequestError:  # no question of the features left separates them
                return None
        return question

    def _planned(self, state: SessionState, loaded: Loaded, basis: Sequence[str],
                 excluded: Sequence[str]) -> Question | None:
        plan = self.plans.plan(loaded.scene, loaded.key, basis, excluded, state.max_options,
                               state.planner, self.config.time_budget, self.config.max_candidates,
                               state.unsure)
        node = node_for(plan, state.remaining)
        if (node is None or node.question is None) and list(basis) != state.remaining:
            state.basis = list(state.remaining)  # the basis no longer holds what is left
            return self._planned(state, loaded, state.remaining, excluded)
        return None if node is None else node.question

    def ask(self, state: SessionState, loaded: Loaded, reply: str) -> str:
        """What the robot says next: `reply`, then the next question (or, when every question
        is spent, that it cannot find what is meant: an honest end, not a loop)."""
        question = self.question(state, loaded)
        if question is None:
            state.status = "nothing_fits"
            return f"{reply} {phrasing.cannot_find(len(state.remaining))}".strip()
        text = phrasing.question_text(question, loaded.scene, state.remaining, loaded.context)
        text = self.rephraser.rephrase(text, question)
        return f"{reply} {text}".strip()

    def set_remaining(self, state: SessionState, loaded: Loaded, left: frozenset[str]) -> None:
        """`left` are the candidates now; the plan is followed while it still holds them."""
        state.remaining = [i for i in state.initial if i in left]
        if len(state.remaining) > 1:
            plan = self.plans.plan(loaded.scene, loaded.key, state.basis, state.excluded,
                                   state.max_options, state.planner, self.config.time_budget,
                                   self.config.max_candidates, state.unsure)
            if node_for(plan, state.remaining) is None:
                state.basis = list(state.remaining)


def exclude(state: SessionState, loaded: Loaded, *features: str) -> None:
    """Stop asking about `features` (unless nothing else would separate what is left)."""
    excluded = frozenset([*state.excluded, *features])
    space = FilteredSpace(loaded.scene, state.remaining, state.max_options, context=loaded.context,
                          excluded=excluded)
    state.excluded = sorted(excluded) if space.splits(space.full) else []
    state.basis = list(state.remaining)
