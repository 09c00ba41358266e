"""Run every episode of every scene file for every planner; in parallel when asked.

Work is split by (scene file, planner), each part run independently and merged in a
fixed order, so `--jobs N` gives the same figures as `--jobs 1` (wall times aside).
A malformed scene file is reported by file and field and skipped.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field, replace
from pathlib import Path

from whichone.bench.episodes import Episode, episodes, objects_view
from whichone.bench.robot import Session, TreeSession
from whichone.bench.scoring import Mode, play
from whichone.bench.users import FreeUser, OptionsUser, SimulatedUser
from whichone.errors import InputError, SceneError
from whichone.planners import Plan, Problem, make
from whichone.scene import Scene
from whichone.scene_io import load_scene, scene_files


@dataclass(frozen=True)
class BenchConfig:
    """Everything that decides the figures (and nothing that only decides speed)."""

    planners: tuple[str, ...]
    mode: Mode = "objects"
    answers: str = "options"  # "options" | "free"
    max_options: int = 3
    grounding: str = "oracle"  # "oracle" (objects mode only) | "rules" | "model"
    llm: str = "none"
    seed: int = 0
    time_budget: float = 2.0


@dataclass(frozen=True)
class EpisodeRecord:
    """One episode's result, as written to the JSON file."""

    scene: str
    request_index: int
    request: str
    target: str | None
    planner: str
    success: bool
    questions: int
    failure: str | None
    delivered: str | None
    moved: tuple[str, ...]
    seconds: float
    leaf_share: float  # the study's measure: share of candidates that end as their own leaf
    model_calls: int = 0
    tokens: int = 0


@dataclass
class BenchResult:
    config: BenchConfig
    records: list[EpisodeRecord] = field(default_factory=list)
    skipped: list[str] = field(default_factory=list)  # messages naming file and field


@dataclass(frozen=True)
class RobotPlan:
    """What the robot made of one request: its plan and the scene it planned on."""

    plan: Plan
    view: Scene
    seconds: float


def robot_plan(scene: Scene, request_index: int, planner: str, config: BenchConfig) -> RobotPlan:
    """Ground the request and plan, seeing only what SCENES.md allows for the mode."""
    started = time.perf_counter()
    request = scene.requests[request_index]
    if config.mode == "objects":
        view = objects_view(scene)
        candidates = ground(request.text, view, scene, request_index, config)
    else:
        raise InputError("text mode needs the scene reader (whichone.language), not installed yet")
    problem = Problem(view, candidates, max_options=config.max_options, request=request.text,
                      time_budget=config.time_budget)
    plan = make(planner).plan(problem)
    return RobotPlan(plan, view, time.perf_counter() - started)


def ground(text: str, view: Scene, truth: Scene, request_index: int, config: BenchConfig) -> tuple[str, ...]:
    if config.grounding == "oracle":
        if config.mode != "objects":
            raise InputError("--grounding oracle works in objects mode only")
        return truth.requests[request_index].targets
    raise InputError(f"grounding {config.grounding!r} is not available yet")


def make_user(config: BenchConfig, salt: int) -> SimulatedUser:
    return FreeUser(seed=config.seed * 1_000_003 + salt) if config.answers == "free" else OptionsUser()


def make_session(robot: RobotPlan, config: BenchConfig) -> Session:
    return TreeSession(robot.plan)


def run_scene(scene: Scene, planner: str, config: BenchConfig) -> list[EpisodeRecord]:
    """Every episode of one scene for one planner."""
    records: list[EpisodeRecord] = []
    plans: dict[int, RobotPlan] = {}
    for number, episode in enumerate(episodes(scene)):
        started = time.perf_counter()
        robot = plans.get(episode.request_index)
        planning = 0.0
        if robot is None:
            robot = robot_plan(scene, episode.request_index, planner, config)
            plans[episode.request_index] = robot
            planning = robot.seconds
        session = make_session(robot, config)
        outcome = play(episode, session, make_user(config, number), config.mode)
        records.append(EpisodeRecord(
            scene=scene.name, request_index=episode.request_index, request=episode.request,
            target=episode.target, planner=planner, success=outcome.success,
            questions=outcome.questions, failure=outcome.failure, delivered=outcome.delivered,
            moved=outcome.moved, seconds=planning + time.perf_counter() - started,
            leaf_share=leaf_share(robot.plan, episode),
        ))
    return records


def leaf_share(plan: Plan, episode: Episode) -> float:
    """Share of the request's candidates that end as a leaf of their own (1 when none)."""
    wanted = len(episode.targets)
    if wanted == 0:
        return 1.0 if plan.root is None else 0.0
    single = sum(1 for leaf, _ in plan.root.leaves() if len(leaf.candidates) == 1) if plan.root else 0
    return min(1.0, single / wanted)


def _task(args: tuple[str, str, BenchConfig]) -> tuple[list[EpisodeRecord], str | None]:
    path, planner, config = args
    try:
        scene = load_scene(path)
        return run_scene(scene, planner, config), None
    except SceneError as exc:
        return [], str(exc)


def run_bench(paths: Sequence[str | Path], config: BenchConfig, jobs: int = 1,
              progress: Callable[[int, int], None] | None = None) -> BenchResult:
    """Run the benchmark over scene files and folders; malformed files are skipped."""
    files = scene_files(list(paths))
    if not files:
        raise InputError(f"no scene files in {', '.join(map(str, paths))}")
    tasks = [(str(f), p, config) for f in files for p in config.planners]
    result = BenchResult(config=config)
    outputs: list[tuple[list[EpisodeRecord], str | None]] = []
    if jobs <= 1:
        for done, task in enumerate(tasks, 1):
            outputs.append(_task(task))
            if progress:
                progress(done, len(tasks))
    else:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            for done, output in enumerate(pool.map(_task, tasks), 1):
                outputs.append(output)
                if progress:
                    progress(done, len(tasks))
    for records, problem in outputs:
        result.records.extend(records)
        if problem and problem not in result.skipped:
            result.skipped.append(problem)
    return result


def with_planners(config: BenchConfig, planners: Sequence[str]) -> BenchConfig:
    return replace(config, planners=tuple(planners))
