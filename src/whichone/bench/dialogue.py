"""The dialogue engine as a benchmark session: free answers are interpreted, not indexed.

With `--answers free` the robot hears only words, so it must understand them: this is
the same engine `whichone chat` and the service use, re-planning after every answer.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from whichone.bench.robot import Ask, Finish, Session, Turn
from whichone.dialogue.engine import Engine, EngineConfig
from whichone.dialogue.interpret import Interpreter
from whichone.dialogue.resolve import meaning_from_data
from whichone.errors import PlanningError
from whichone.features.question import Meaning
from whichone.llm.backend import BackendStats, stats_of
from whichone.planners.base import DEFAULT_MAX_CANDIDATES
from whichone.planners.tree import Action

if TYPE_CHECKING:
    from whichone.bench.runner import RobotPlan
    from whichone.bench.scoring import Mode
    from whichone.llm.backend import Backend


class DialogueSession:
    """Adapts `whichone.dialogue.Engine` to the benchmark's turn/answer protocol."""

    RESTARTS = 3  # the simulated user consents to start over at most this often

    def __init__(self, engine: Engine, robot: RobotPlan, mode: Mode, backend: Backend | None) -> None:
        self.engine = engine
        self.backend = backend
        self.restarts = 0
        stats = stats_of(backend)
        self._before: BackendStats | None = stats.snapshot() if stats else None
        self.state = engine.start(robot.view, robot.request, robot.plan.candidates, mode=mode,
                                  excluded=sorted(robot.avoid), held_back=robot.held_back,
                                  unsure=robot.unsure)

    @classmethod
    def start(cls, robot: RobotPlan, max_options: int, mode: Mode,
              backend: Backend | None, max_candidates: int = DEFAULT_MAX_CANDIDATES) -> DialogueSession:
        tiers = []
        if backend is not None:
            from whichone.dialogue.llm_tier import LlmTier

            tiers.append(LlmTier(backend))
        engine = Engine(Interpreter(tiers), EngineConfig(max_options=max_options,
                                                         planner=robot.plan.planner,
                                                         max_candidates=max_candidates))
        return cls(engine, robot, mode, backend)

    def turn(self) -> Turn:
        while self.state.status == "confirm_restart" and self.restarts < self.RESTARTS:
            self.restarts += 1  # the robot offers to start over; the user agrees
            self.state = self.engine.answer(self.state, "yes")
        state = self.state
        if state.status == "confirm_restart":  # it kept failing to understand: it gives up
            return Finish((), False, tuple(state.remaining))
        if state.status == "nothing_fits":
            return Finish((), True, ())
        if state.status == "done":
            actions = tuple(Action(a.action, a.object, a.reason) for a in state.actions)
            return Finish(actions, False, tuple(state.remaining))
        question = self.engine.question(state)
        if question is None:
            raise PlanningError(f"the dialogue stopped in state {state.status!r} without a question")
        return Ask(question)

    def answer(self, option: int | None, text: str) -> None:
        self.state = self.engine.answer(self.state, text)

    def understood(self) -> list[tuple[Meaning, bool]]:
        """Every constraint the robot took from the answers still in force, in order, with
        whether it was negated: what the scorer replays on the ground truth."""
        out: list[tuple[Meaning, bool]] = []
        for turn in self.state.turns:
            if turn.in_force:
                out.extend((meaning_from_data(c.meaning), c.negated) for c in turn.constraints)
        return out

    def set_aside(self) -> list[str]:
        """The objects the person said no to when pointed at: out for good, whatever comes
        back later, so the scorer's replay leaves them out too."""
        return list(self.state.rejected)

    def model_use(self) -> tuple[int, int]:
        stats = stats_of(self.backend)
        if stats is None or self._before is None:
            return 0, 0
        used = stats.since(self._before)
        return used.generations, used.total_tokens


def session_model_use(session: Session) -> tuple[int, int]:
    """Model calls and tokens a session spent talking (0 for a tree walk)."""
    return session.model_use() if isinstance(session, DialogueSession) else (0, 0)
