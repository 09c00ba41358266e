"""`whichone chat`: the conversation at a terminal prompt (the I/O edge of the engine)."""

from __future__ import annotations

from typing import TextIO

from whichone.dialogue.embedding import EmbeddingTier
from whichone.dialogue.engine import Engine, EngineConfig, Rephraser
from whichone.dialogue.interpret import AnswerTier, Interpreter
from whichone.dialogue.llm_tier import LlmTier
from whichone.dialogue.session import Session
from whichone.errors import SessionError
from whichone.llm.backend import Backend
from whichone.planners.base import DEFAULT_MAX_CANDIDATES

MAX_TURNS = 200
"""A conversation this long is not going anywhere: stop rather than loop."""


def build_engine(
    backend: Backend | None = None, embeddings: bool = False, *, max_options: int = 3,
    planner: str = "optimal", time_budget: float = 2.0, max_candidates: int = DEFAULT_MAX_CANDIDATES,
) -> Engine:
    """The engine with the tiers asked for: rules, then embeddings, then the model."""
    tiers: list[AnswerTier] = []
    if embeddings:
        tier = EmbeddingTier()
        _ = tier.model  # load now: a missing install is reported before the conversation
        tiers.append(tier)
    rephraser: Rephraser | None = None
    if backend is not None:
        from whichone.dialogue.rephrase import LlmRephraser

        tiers.append(LlmTier(backend))
        rephraser = LlmRephraser(backend)
    config = EngineConfig(max_options=max_options, planner=planner, time_budget=time_budget,
                          max_candidates=max_candidates)
    return Engine(Interpreter(tiers), config, rephraser)


def converse(session: Session, answers: TextIO, out: TextIO, max_turns: int = MAX_TURNS) -> None:
    """Say, read, repeat until the session is over; `SessionError` if the answers run out."""
    print(f"robot: {session.message}", file=out, flush=True)
    for _ in range(max_turns):
        if session.finished:
            break
        print("you: ", end="", file=out, flush=True)
        line = answers.readline()
        if not line:
            print(file=out)
            raise SessionError("the input ended before the robot knew which object you mean")
        session.answer(line.strip())
        print(f"robot: {session.message}", file=out, flush=True)
    else:
        raise SessionError(f"no decision after {max_turns} answers; stopping")
    if session.actions:
        print("actions:", file=out)
        for number, action in enumerate(session.actions, 1):
            print(f"  {number}. {action.action} {action.object}: {action.reason}", file=out)
    else:
        print("actions: none (nothing fits the request)", file=out)
