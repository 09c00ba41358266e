"""How the dialogue engine plans, and when it gives up or offers to start over."""

from __future__ import annotations

from dataclasses import dataclass

from whichone.planners.base import DEFAULT_MAX_CANDIDATES


@dataclass(frozen=True)
class EngineConfig:
    """How sessions are planned and when the robot offers to start over."""

    max_options: int = 3
    planner: str = "optimal"
    time_budget: float = 2.0
    failures_before_restart_offer: int = 2
    pointing_in_doubt: int = 5
    """After 'none of those' (about the candidates or the layout), at most this many no's to
    objects pointed at one by one: then the robot says it cannot find the thing rather than
    go round the table."""
    max_candidates: int = DEFAULT_MAX_CANDIDATES
