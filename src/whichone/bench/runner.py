"""Run every episode of every scene file for every planner; in parallel when asked.

Work is split by (scene file, planner), each part run independently and merged in a
fixed order, so `--jobs N` gives the same figures as `--jobs 1` (wall times aside).
A malformed scene file is reported by file and field and skipped (a bug while loading one
is reported with its kind and message and skips that file alike). An error while reading,
planning or playing one episode is that episode's failure, with the error's kind and
message: an input error (the planner refused the problem, e.g. too many candidates) or an
internal error (a bug), which the report counts in a column of its own. The run goes on.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field, replace
from pathlib import Path

from whichone.bench.dialogue import DialogueSession, session_model_use
from whichone.bench.episodes import Episode, episodes, objects_view
from whichone.bench.language_scores import LanguageScores, language_scores
from whichone.bench.mapping import TruthMap, map_objects
from whichone.bench.robot import Session, TreeSession
from whichone.bench.scoring import Mode, Outcome, play
from whichone.bench.users import FreeUser, OptionsUser, SimulatedUser
from whichone.errors import BackendError, InputError, SceneError
from whichone.features.space import placement_features
from whichone.language.grounding import make_grounder
from whichone.language.reading import ReadScene
from whichone.llm.backend import Backend, stats_of
from whichone.pipeline import PlanSettings, plan_for, plan_targets, read_scene
from whichone.planners import Plan
from whichone.planners.base import DEFAULT_MAX_CANDIDATES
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
    reader: str = "rules"  # text mode: "rules" | "model"
    llm: str = "none"
    seed: int = 0
    time_budget: float = 2.0
    max_candidates: int = DEFAULT_MAX_CANDIDATES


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
    error: str | None = None  # the exception's kind when reading, planning or playing raised
    internal_error: bool = False  # that exception was a bug, not refused input nor a model failure
    dialogue: tuple[tuple[str, str], ...] = ()  # each (question, the simulated user's answer)


@dataclass
class BenchResult:
    config: BenchConfig
    records: list[EpisodeRecord] = field(default_factory=list)
    skipped: list[str] = field(default_factory=list)  # messages naming file and field
    language: dict[str, LanguageScores] = field(default_factory=dict)  # text mode, per scene


@dataclass(frozen=True)
class RobotPlan:
    """What the robot made of one request: its plan, the scene it planned on, model use."""

    plan: Plan
    view: Scene
    request: str
    seconds: float
    model_calls: int = 0
    tokens: int = 0
    held_back: tuple[str, ...] = ()  # what grounding left out ("none of those" brings it back)
    unsure: tuple[str, ...] = ()  # candidates grounding kept without judging them
    grounding: str = ""  # why grounding chose what it chose
    avoid: frozenset[str] = frozenset()
    truth_start: tuple[str, ...] | None = None  # text mode: the true objects its candidates stand for
    to_truth: TruthMap | None = None  # text mode: its objects mapped onto the true ones


_BACKENDS: dict[str, Backend | None] = {}


def backend_for(config: BenchConfig) -> Backend | None:
    """One backend per process and spec, with the disk cache, so reruns are free."""
    if config.llm not in _BACKENDS:
        from whichone.llm.cache import DiskCache
        from whichone.llm.registry import BackendOptions, backend_from_spec

        _BACKENDS[config.llm] = backend_from_spec(config.llm, BackendOptions(cache=DiskCache()))
    return _BACKENDS[config.llm]


def settings_for(planner: str, config: BenchConfig) -> PlanSettings:
    return PlanSettings(planner=planner, max_options=config.max_options,
                        time_budget=config.time_budget, reader=config.reader,
                        grounder=config.grounding, max_candidates=config.max_candidates)


def robot_plan(scene: Scene, request_index: int, planner: str, config: BenchConfig,
               read: ReadScene | None = None) -> RobotPlan:
    """Ground the request and plan, seeing only what docs/scenes.md allows for the mode."""
    started = time.perf_counter()
    request = scene.requests[request_index]
    backend = backend_for(config)
    stats = stats_of(backend)
    before = stats.snapshot() if stats else None
    held_back: tuple[str, ...] = ()
    unsure: tuple[str, ...] = ()
    reason = ""
    if config.mode == "objects" and config.grounding == "oracle":
        view = objects_view(scene)
        plan = plan_targets(view, request, settings_for(planner, config), backend)
    elif config.grounding == "oracle":
        raise InputError("--grounding oracle works in objects mode only")
    else:
        view = objects_view(scene) if read is None else read.scene
        grounded = plan_for(view, request.text, settings_for(planner, config), backend, read, confirm=False)
        plan, reason = grounded.plan, grounded.grounding.reason
        held_back = tuple(getattr(grounded.grounding, "excluded", ()))
        unsure = tuple(getattr(grounded.grounding, "unsure", ()))
    used = stats.since(before) if stats and before else None
    truth_start = to_truth = None
    if read is not None:  # map the robot's objects onto the true ones, for replay and judge
        to_truth = map_objects(read.scene, scene, read.assumed_features)
        truth_start = tuple(dict.fromkeys(t for c in plan.candidates if (t := to_truth.truth(c)) is not None))
    return RobotPlan(plan, view, request.text, time.perf_counter() - started,
                     model_calls=used.generations if used else 0, held_back=held_back, unsure=unsure,
                     grounding=reason,
                     tokens=used.total_tokens if used else 0,
                     avoid=read.assumed_features | placement_features(read.scene) if read else frozenset(),
                     truth_start=truth_start, to_truth=to_truth)


def make_user(config: BenchConfig, salt: int, sees: TruthMap | None = None) -> SimulatedUser:
    """The simulated user; `sees` (text mode) is which true object each robot object is,
    so that a gesture at one is seen for what it points at."""
    if config.answers == "free":
        return FreeUser(seed=config.seed * 1_000_003 + salt, sees=sees)
    return OptionsUser(sees=sees)


GROUNDING_LEFT_OUT = "grounding left the target out"


def failure_of(outcome: Outcome, episode: Episode, robot: RobotPlan, config: BenchConfig) -> str | None:
    """Why the episode failed; in options mode, an episode whose target grounding left out
    fails as that, with grounding's reason: the bench shows where recall was lost, not the
    question that could not find it."""
    if outcome.success or config.answers != "options" or config.grounding == "oracle" or not episode.target:
        return outcome.failure
    start = robot.plan.candidates if robot.truth_start is None else robot.truth_start
    if set(episode.scene.holders(episode.target)) & set(start):
        return outcome.failure
    return f"{GROUNDING_LEFT_OUT} ({robot.grounding})"


def make_session(robot: RobotPlan, config: BenchConfig) -> Session:
    """Free answers, and options answers where grounding judged the objects (objects mode),
    go through the dialogue engine, the robot that chat and the service run: with option
    labels for answers it asks exactly the planned questions, and it also asks about a lone
    candidate grounding could not judge ("Is it this one?") before handing it over, which
    the tree alone delivers unasked. Options answers to the oracle's candidates (and in
    text mode) follow the tree."""
    if config.answers == "options" and (config.grounding == "oracle" or config.mode == "text"):
        return TreeSession(robot.plan)
    return DialogueSession.start(robot, config.max_options, config.mode, backend_for(config),
                                 config.max_candidates)


def run_scene(scene: Scene, planner: str, config: BenchConfig) -> list[EpisodeRecord]:
    """Every episode of one scene for one planner."""
    return _run_scene(scene, planner, config)[0]


def _run_scene(scene: Scene, planner: str, config: BenchConfig) -> tuple[list[EpisodeRecord], ReadScene | None]:
    """The episodes, and in text mode what the robot read (scored once per scene)."""
    records: list[EpisodeRecord] = []
    plans: dict[int, RobotPlan] = {}
    read = None
    if config.mode == "text":
        try:
            read = read_scene(scene.description, settings_for(planner, config), backend_for(config))
        except (InputError, BackendError) as exc:  # the robot could not read: every episode fails
            return [_unread_record(scene, episode, planner, f"could not read the description: {exc}",
                                   exc) for episode in episodes(scene)], None
        except Exception as exc:  # a bug in the reader: these episodes fail, the run goes on
            return [_error_record(scene, episode, planner, "reading", exc)
                    for episode in episodes(scene)], None
    for number, episode in enumerate(episodes(scene)):
        started = time.perf_counter()
        robot = plans.get(episode.request_index)
        planning, calls, tokens = 0.0, 0, 0
        if robot is None:
            try:
                robot = robot_plan(scene, episode.request_index, planner, config, read)
            except BackendError as exc:  # the model server failed: these episodes fail
                records.append(_unread_record(scene, episode, planner, f"model error: {exc}", exc))
                continue
            except InputError as exc:  # the planner refused this problem (too many candidates...)
                records.append(_unread_record(scene, episode, planner, f"planning refused: {exc}", exc))
                continue
            except Exception as exc:  # a bug while planning: this episode fails, the run goes on
                records.append(_error_record(scene, episode, planner, "planning", exc))
                continue
            plans[episode.request_index] = robot
            planning, calls, tokens = robot.seconds, robot.model_calls, robot.tokens
        said: list[tuple[str, str]] = []
        try:
            session = make_session(robot, config)
            outcome = play(episode, session, make_user(config, number, robot.to_truth), config.mode,
                           robot.truth_start, robot.to_truth, said)
        except BackendError as exc:
            records.append(_unread_record(scene, episode, planner, f"model error: {exc}", exc, said=said))
            continue
        except InputError as exc:  # the dialogue refused this problem
            records.append(_unread_record(scene, episode, planner, f"dialogue refused: {exc}", exc, said=said))
            continue
        except Exception as exc:  # a bug in the dialogue or the judge: this episode fails
            records.append(_error_record(scene, episode, planner, "playing", exc, said))
            continue
        calls_in_talk, tokens_in_talk = session_model_use(session)
        records.append(EpisodeRecord(
            scene=scene.name, request_index=episode.request_index, request=episode.request,
            target=episode.target, planner=planner, success=outcome.success,
            questions=outcome.questions, failure=failure_of(outcome, episode, robot, config),
            delivered=outcome.delivered,
            moved=outcome.moved, seconds=planning + time.perf_counter() - started,
            leaf_share=leaf_share(robot.plan, episode),
            model_calls=calls + calls_in_talk, tokens=tokens + tokens_in_talk, dialogue=outcome.dialogue,
        ))
    return records, read


def _unread_record(scene: Scene, episode: Episode, planner: str, problem: str,
                   error: Exception | None = None, internal: bool = False,
                   said: Sequence[tuple[str, str]] = ()) -> EpisodeRecord:
    """An episode that ended without a judged outcome, with the questions asked before it did."""
    return EpisodeRecord(
        scene=scene.name, request_index=episode.request_index, request=episode.request,
        target=episode.target, planner=planner, success=False, questions=len(said),
        failure=problem, delivered=None, moved=(),
        seconds=0.0, leaf_share=0.0,
        error=None if error is None else type(error).__name__, internal_error=internal,
        dialogue=tuple(said))


def _error_record(scene: Scene, episode: Episode, planner: str, stage: str,
                  error: Exception, said: Sequence[tuple[str, str]] = ()) -> EpisodeRecord:
    """An episode that a bug ended: its failure names the stage, the error's kind and message."""
    message = f"internal error while {stage}: {type(error).__name__}: {error}"
    return _unread_record(scene, episode, planner, message, error, internal=True, said=said)


def leaf_share(plan: Plan, episode: Episode) -> float:
    """The study's score: the share of the request's candidates that end as a leaf of their
    own, one that delivers that very candidate (1 when nothing fits and nothing is planned)."""
    wanted = len(episode.targets)
    if wanted == 0:
        return 1.0 if plan.root is None else 0.0
    if plan.root is None:
        return 0.0
    own = sum(1 for leaf, _ in plan.root.leaves()
              if len(leaf.candidates) == 1 and leaf.actions
              and leaf.actions[-1].action == "deliver" and leaf.actions[-1].object == leaf.candidates[0])
    return min(1.0, own / wanted)


TaskOutput = tuple[list[EpisodeRecord], str | None, LanguageScores | None]


def _task(args: tuple[str, str, BenchConfig]) -> TaskOutput:
    path, planner, config = args
    try:
        scene = load_scene(path)
    except SceneError as exc:  # only the file itself: errors in its episodes are theirs
        return [], str(exc), None
    except Exception as exc:  # a bug in the loader: this file is skipped, the run goes on
        return [], f"{path}: internal error while loading: {type(exc).__name__}: {exc}", None
    records, read = _run_scene(scene, planner, config)
    scores, problem = None, None
    if read is not None and planner == config.planners[0]:  # once per scene
        try:
            scores = _language(scene, read, planner, config)
        except Exception as exc:  # a bug in the scoring: no reading figures for this scene
            problem = f"{path}: reading scores: internal error: {type(exc).__name__}: {exc}"
    return records, problem, scores


def _language(scene: Scene, read: ReadScene, planner: str, config: BenchConfig) -> LanguageScores | None:
    settings = settings_for(planner, config)
    try:
        return language_scores(scene, read, make_grounder(settings.grounder, backend_for(config)))
    except (InputError, BackendError):
        return None  # grounding failed: its episodes already say why


def run_bench(paths: Sequence[str | Path], config: BenchConfig, jobs: int = 1,
              progress: Callable[[int, int], None] | None = None) -> BenchResult:
    """Run the benchmark over scene files and folders; malformed files are skipped."""
    if config.grounding == "oracle" and config.mode != "objects":  # before any episode
        raise InputError("--grounding oracle works in objects mode only")
    files = scene_files(list(paths))
    if not files:
        raise InputError(f"no scene files in {', '.join(map(str, paths))}")
    tasks = [(str(f), p, config) for f in files for p in config.planners]
    result = BenchResult(config=config)
    outputs: list[TaskOutput] = []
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
    for records, problem, scores in outputs:
        result.records.extend(records)
        if problem and problem not in result.skipped:
            result.skipped.append(problem)
        if scores is not None and records:
            result.language[records[0].scene] = scores
    return result


def with_planners(config: BenchConfig, planners: Sequence[str]) -> BenchConfig:
    return replace(config, planners=tuple(planners))
