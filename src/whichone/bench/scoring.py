"""Run one episode and judge it (docs/scenes.md, "How requests and targets are scored").

The robot's objects are mapped onto the ground truth's (objects mode: the same ids; text
mode: `whichone.bench.mapping`, the objects it read paired explicitly with the true ones).
An episode succeeds when the robot, with one candidate left, delivers an object that
maps to the target (or to a container holding it), after moving away objects that map
to the target's blockers, all of them, each once, topmost first. A delivered or moved
object that maps to nothing is a failure named as such. In text mode the answered
questions are also replayed on the ground truth and must single out the target; a gesture
is replayed on the true object the pointed one maps to, the one the simulated user saw.
A `targets: []` request succeeds when the robot says nothing fits and delivers nothing.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Literal

from whichone.bench.episodes import Episode
from whichone.bench.mapping import TruthMap
from whichone.bench.robot import Finish, ReplayableSession, Session
from whichone.bench.users import NoAnswer, SimulatedUser, UserAnswer
from whichone.features.question import IsObject, Meaning, select
from whichone.features.values import FeatureContext
from whichone.scene import Scene, SceneObject

Mode = Literal["objects", "text"]
MAX_TURNS = 60


@dataclass(frozen=True)
class Outcome:
    """What happened in one episode."""

    success: bool
    questions: int
    failure: str | None
    delivered: str | None
    moved: tuple[str, ...]
    dialogue: tuple[tuple[str, str], ...] = ()  # (question, answer) as said, for reading failures


def play(episode: Episode, session: Session, user: SimulatedUser, mode: Mode,
         truth_start: Sequence[str] | None = None, to_truth: TruthMap | None = None,
         said: list[tuple[str, str]] | None = None) -> Outcome:
    """Let the simulated user answer the robot until it finishes, then judge.

    Text mode replays each answer on the ground truth, starting from `truth_start`: the
    true objects that the robot's own candidates stand for (default: the targets), widened
    by those that candidates it brings back later stand for ("none of those"), and
    judges the actions through `to_truth` (no map: no robot object maps to anything).
    `said` collects each (question, answer) as it is said, so that a caller keeps the
    dialogue even when the robot raises midway.
    """
    said = [] if said is None else said
    outcome = _play(episode, session, user, mode, truth_start, to_truth, said)
    return replace(outcome, dialogue=tuple(said))


def _play(episode: Episode, session: Session, user: SimulatedUser, mode: Mode,
          truth_start: Sequence[str] | None, to_truth: TruthMap | None,
          said: list[tuple[str, str]]) -> Outcome:
    scene = episode.scene
    context = FeatureContext(scene)
    target = scene.get(episode.target) if episode.target else None
    start = list(episode.targets if truth_start is None else truth_start)
    truth_in_play = list(start)
    questions = 0
    for _ in range(MAX_TURNS):
        turn = session.turn()
        if mode == "text":
            robot_candidates = turn.candidates if isinstance(turn, Finish) else turn.question.candidates
            added = _widen(start, robot_candidates, to_truth)
            if added and not isinstance(session, ReplayableSession):
                truth_in_play = truth_in_play + added
            elif added:
                truth_in_play = _replay(session, None, truth_in_play, start, context, to_truth)
        if isinstance(turn, Finish):
            return judge(episode, turn, questions, mode, truth_in_play, to_truth)
        questions += 1
        if target is None:  # a person asked anyway says that none of it is what they want
            refusal = user.answer_nothing(turn.question)
            if isinstance(refusal, NoAnswer):
                said.append((turn.question.text, "(nothing fits: the user has no answer)"))
                return Outcome(False, questions, refusal.reason, None, ())
            said.append((turn.question.text, refusal.text))
            session.answer(None, refusal.text)
            continue
        if mode == "objects":
            in_play = [scene.get(i) for i in sorted(turn.question.candidates) if i in scene.by_id]
        else:
            in_play = [scene.get(i) for i in truth_in_play]
        answer = user.answer(turn.question, in_play, target, context, foreign=mode == "text")
        heard = answer.text if isinstance(answer, UserAnswer) else f"({answer.reason})"
        said.append((turn.question.text, heard))
        if isinstance(answer, NoAnswer):
            if set(scene.holders(target.id)) & set(start):
                return Outcome(False, questions, answer.reason, None, ())
            # Lost before the first question (reading or grounding), not by a label's words.
            reason = "no option of the question holds the target"
            if mode == "text":
                reason += f" ({_left_out(episode.target, start, to_truth)})"
            return Outcome(False, questions, reason, None, ())
        session.answer(answer.option, answer.text)
        if mode == "text":
            meant = None if answer.meant is None else turn.question.options[answer.meant].meaning
            truth_in_play = _replay(session, meant, truth_in_play, start, context, to_truth)
    return Outcome(False, questions, f"no end after {MAX_TURNS} questions", None, ())


def _widen(start: list[str], candidates: Sequence[str] | frozenset[str],
           to_truth: TruthMap | None) -> list[str]:
    """Add to `start` the true objects that robot candidates it did not start with stand for
    (objects "none of those" brought back), and return them: the replay then runs over what
    the robot really considers, as objects mode does with the robot's own ids."""
    if to_truth is None:
        return []
    added = list(dict.fromkeys(t for c in sorted(candidates)
                               if (t := to_truth.truth(c)) is not None and t not in start))
    start.extend(added)
    return added


def _replay(session: Session, meant: Meaning | None, truth_in_play: list[str], start: list[str],
            context: FeatureContext, to_truth: TruthMap | None = None) -> list[str]:
    """The true objects left. A session that reports what it understood (the dialogue
    engine: answers may settle more than was asked, or correct earlier ones) is replayed
    from the start, less what the person said no to when pointed at (`set_aside`, which
    never comes back); otherwise the option the user meant narrows what was left."""
    scene = context.scene
    if not isinstance(session, ReplayableSession):
        if meant is None:  # the user said none of those: nothing narrowed
            return truth_in_play
        picked = _picked(meant, [scene.get(i) for i in truth_in_play], context, to_truth)
        return [i for i in truth_in_play if i in picked]
    aside = {t for i in session.set_aside() if (t := _truth_of(i, to_truth)) is not None}
    left = [i for i in start if i not in aside]
    for meaning, negated in session.understood():
        in_play = [scene.get(i) for i in left]
        picked = _picked(meaning, in_play, context, to_truth)
        left = [i for i in left if (i not in picked) == negated]
    return left


def _truth_of(robot_id: str, to_truth: TruthMap | None) -> str | None:
    return robot_id if to_truth is None else to_truth.truth(robot_id)


def _picked(meaning: Meaning, in_play: Sequence[SceneObject], context: FeatureContext,
            to_truth: TruthMap | None) -> frozenset[str]:
    """What `meaning` picks among the true objects in play. What the robot pointed at is the
    true object its own maps to, as the simulated user saw it (`users.meant_option`): the
    same map the delivery is judged by, not the place the robot's reading gave it."""
    if isinstance(meaning, IsObject) and to_truth is not None:
        return to_truth.gesture_picks(meaning, (o.id for o in in_play))
    return select(meaning, in_play, context, foreign=True)


def judge(episode: Episode, finish: Finish, questions: int, mode: Mode,
          truth_in_play: list[str], to_truth: TruthMap | None = None) -> Outcome:
    """The outcome of the robot's last turn. In objects mode the robot's ids are the
    truth's; in text mode `to_truth` maps them, and without it nothing maps."""
    scene = episode.scene
    mapping = TruthMap.identity(scene) if mode == "objects" else (to_truth or TruthMap({}))
    moved = tuple(a.object for a in finish.actions if a.action == "move away")
    deliveries = [a.object for a in finish.actions if a.action == "deliver"]
    delivered = deliveries[-1] if deliveries else None

    def fail(reason: str) -> Outcome:
        return Outcome(False, questions, reason, delivered, moved)

    if episode.target is None:
        if delivered is not None:
            return fail("delivered something although nothing fits")
        if not finish.nothing_fits:
            return fail("did not say that nothing fits")
        return Outcome(True, questions, None, None, moved)
    if finish.nothing_fits:
        return fail("said nothing fits")
    if delivered is None:
        return fail("delivered nothing")
    if len(finish.candidates) != 1:
        return fail(f"delivered while {len(finish.candidates)} candidates remained")
    if len(deliveries) > 1 or finish.actions[-1].action != "deliver":
        return fail("delivery is not the last and only delivery")
    true_delivered = mapping.truth(delivered)
    if true_delivered is None:
        return fail(f"delivered {_named(delivered, mode)}, which maps to no object of the ground truth"
                    f"{_why(mapping)}")
    if true_delivered not in scene.holders(episode.target):
        return fail(f"delivered {_named(delivered, mode, true_delivered)}, not {episode.target}")
    problem = _wrong_moves(scene, episode.target, moved, mapping, mode)
    if problem:
        return fail(problem)
    # The answers single out the target, or the container it is in (which delivers it).
    if mode == "text" and (len(truth_in_play) != 1 or truth_in_play[0] not in scene.holders(episode.target)):
        return fail(f"the answers leave {len(truth_in_play)} objects on the ground truth")
    return Outcome(True, questions, None, delivered, moved)


def _left_out(target: str | None, start: Sequence[str], to_truth: TruthMap | None) -> str:
    """Why the target is not among the true objects in play, in text mode."""
    if target in start:
        return "an earlier answer, replayed on the ground truth, left it out"
    if to_truth is None or target not in to_truth.pairs.values():
        unmapped = f"; unmapped: {', '.join(to_truth.unmapped)}" if to_truth and to_truth.unmapped else ""
        return f"no object the robot read maps to {target}{unmapped}{_why(to_truth) if to_truth else ''}"
    return f"the robot's candidates leave out what maps to {target}"


def _named(robot_id: str, mode: Mode, truth_id: str | None = None) -> str:
    """A robot id, with the true object it maps to when that is another id (text mode)."""
    if mode == "objects" or truth_id is None or truth_id == robot_id:
        return robot_id
    return f"{robot_id} (the truth's {truth_id})"


def _why(mapping: TruthMap) -> str:
    return f" ({'; '.join(mapping.notes)})" if mapping.notes else ""


def _wrong_moves(scene: Scene, target: str, moved: tuple[str, ...], mapping: TruthMap, mode: Mode) -> str:
    """Why the moves are wrong: one maps to nothing or to no blocker, one is moved twice,
    a blocker is left, or one is moved while another still rests on it; "" when right."""
    blockers = scene.blockers(target)
    true_moved: list[str] = []
    for obj in moved:
        truth = mapping.truth(obj)
        if truth is None:
            return f"moved {obj}, which maps to no object of the ground truth{_why(mapping)}"
        if truth not in blockers:
            return f"moved {_named(obj, mode, truth)}, which is not a blocker of {target}"
        if truth in true_moved:
            return f"moved {_named(obj, mode, truth)} twice"
        true_moved.append(truth)
    return _unmoved_or_out_of_order(scene, blockers, tuple(true_moved))


def _unmoved_or_out_of_order(scene: Scene, blockers: tuple[str, ...], moved: tuple[str, ...]) -> str:
    missing = [b for b in blockers if b not in moved]
    if missing:
        return f"did not move away {', '.join(missing)}"
    gone: set[str] = set()
    for obj in moved:
        still_on = [b for b in blockers if b not in gone and obj in scene.get(b).rests_on]
        if still_on:
            return f"moved {obj} while {', '.join(still_on)} still rested on it"
        gone.add(obj)
    return ""
