"""The scorer on hand-made episodes: robots that get it wrong must fail, for the right reason."""

from __future__ import annotations

from pathlib import Path

from whichone.bench.episodes import Episode, episodes
from whichone.bench.robot import Ask, Finish, TreeSession, Turn
from whichone.bench.scoring import play
from whichone.bench.users import FreeUser, OptionsUser
from whichone.features.space import QuestionSpace
from whichone.planners import Problem, make
from whichone.planners.tree import Action
from whichone.scene_io import load_scene

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
SNACK = load_scene(EXAMPLES / "snack-table.yaml")
BOOKS = load_scene(EXAMPLES / "book-stack.yaml")


class Scripted:
    """A robot that asks the given questions and then finishes as told."""

    def __init__(self, turns: list[Turn]) -> None:
        self.turns = turns
        self.answers: list[tuple[int | None, str]] = []

    def turn(self) -> Turn:
        return self.turns[len(self.answers)]

    def answer(self, option: int | None, text: str) -> None:
        self.answers.append((option, text))


def deliver(target: str, *moves: str, left: tuple[str, ...] | None = None) -> Finish:
    actions = (*tuple(Action("move away", m, "") for m in moves), Action("deliver", target, ""))
    return Finish(actions, False, left or (target,))


def apple() -> Episode:
    return Episode(SNACK, 0, "apple-1")


def test_right_delivery_after_the_blocker_succeeds() -> None:
    outcome = play(apple(), Scripted([deliver("apple-1", "toothbrush-1")]), OptionsUser(), "objects")
    assert outcome.success and outcome.failure is None and outcome.questions == 0


def test_wrong_object_fails() -> None:
    outcome = play(apple(), Scripted([deliver("choc-1")]), OptionsUser(), "objects")
    assert not outcome.success and outcome.failure == "delivered choc-1, not apple-1"


def test_delivery_with_two_candidates_left_fails_even_when_lucky() -> None:
    finish = deliver("apple-1", "toothbrush-1", left=("apple-1", "choc-1"))
    outcome = play(apple(), Scripted([finish]), OptionsUser(), "objects")
    assert not outcome.success and "2 candidates remained" in (outcome.failure or "")


def test_skipped_blocker_fails() -> None:
    outcome = play(apple(), Scripted([deliver("apple-1")]), OptionsUser(), "objects")
    assert not outcome.success and outcome.failure == "did not move away toothbrush-1"


def test_blockers_out_of_order_fail() -> None:
    episode = Episode(BOOKS, 0, "book-red")
    good = play(episode, Scripted([deliver("book-red", "book-blue", "book-green")]), OptionsUser(),
                "objects")
    bad = play(episode, Scripted([deliver("book-red", "book-green", "book-blue")]), OptionsUser(),
               "objects")
    assert good.success
    assert not bad.success and "book-green while book-blue still rested on it" in (bad.failure or "")


def test_container_delivery_counts_for_its_contents() -> None:
    egg = Episode(BOOKS, 1, "egg-1")
    assert play(egg, Scripted([deliver("pot-1", "lid-1")]), OptionsUser(), "objects").success
    assert not play(egg, Scripted([deliver("pot-1")]), OptionsUser(), "objects").success


def test_nothing_fits() -> None:
    banana = Episode(SNACK, 2, None)
    silent = play(banana, Scripted([Finish((), True, ())]), OptionsUser(), "objects")
    assert silent.success and silent.questions == 0
    guess = play(banana, Scripted([deliver("apple-1", "toothbrush-1")]), OptionsUser(), "objects")
    assert not guess.success and guess.failure == "delivered something although nothing fits"
    space = QuestionSpace(SNACK, ("apple-1", "choc-1"))
    question = space.question(space.splits(space.full)[0])
    asks = play(banana, Scripted([Ask(question), Finish((), True, ())]), OptionsUser(), "objects")
    assert not asks.success and asks.questions == 1


def test_saying_nothing_fits_when_something_does_fails() -> None:
    outcome = play(apple(), Scripted([Finish((), True, ())]), OptionsUser(), "objects")
    assert not outcome.success and outcome.failure == "said nothing fits"


def test_options_user_answers_from_the_truth_and_a_tree_reaches_every_target() -> None:
    plan = make("optimal").plan(Problem(SNACK, SNACK.requests[0].targets, max_options=2))
    for episode in episodes(SNACK)[:4]:
        outcome = play(episode, TreeSession(plan), OptionsUser(), "objects")
        assert outcome.success, outcome
        assert outcome.questions == plan.depths[episode.target or ""]


def test_free_user_never_reveals_the_option() -> None:
    plan = make("optimal").plan(Problem(SNACK, SNACK.requests[0].targets, max_options=2))
    robot = Scripted([Ask(plan.root.question), deliver("apple-1", "toothbrush-1")])  # type: ignore[union-attr]
    play(apple(), robot, FreeUser(seed=1), "objects")
    (option, text), = robot.answers
    assert option is None and text


def test_text_mode_replays_answers_on_the_truth() -> None:
    plan = make("optimal").plan(Problem(SNACK, SNACK.requests[0].targets, max_options=3))
    outcome = play(apple(), TreeSession(plan), OptionsUser(), "text")
    assert outcome.success
    # Text mode counts moves: the apple has one blocker.
    wrong_moves = play(apple(), Scripted([deliver("x")]), OptionsUser(), "text")
    assert not wrong_moves.success
