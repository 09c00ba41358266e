"""The scorer on hand-made episodes: robots that get it wrong must fail, for the right reason."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from whichone.bench.episodes import Episode, episodes
from whichone.bench.mapping import TruthMap, map_objects
from whichone.bench.robot import Ask, Finish, TreeSession, Turn
from whichone.bench.scoring import judge, play
from whichone.bench.users import NONE_OF_THOSE, FreeUser, OptionsUser
from whichone.features.question import IsObject, Meaning, Option, Question
from whichone.features.space import QuestionSpace
from whichone.planners import Problem, make
from whichone.planners.tree import Action
from whichone.scene import Scene
from whichone.scene_io import load_scene, parse_scene

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
SNACK = load_scene(EXAMPLES / "snack-table.yaml")
BOOKS = load_scene(EXAMPLES / "book-stack.yaml")
PYRAMID = load_scene(EXAMPLES / "plum-pyramid.yaml")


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


def test_moving_something_that_is_not_a_blocker_fails() -> None:
    outcome = play(apple(), Scripted([deliver("apple-1", "toothbrush-1", "choc-1")]), OptionsUser(), "objects")
    assert not outcome.success and outcome.failure == "moved choc-1, which is not a blocker of apple-1"
    twice = play(apple(), Scripted([deliver("apple-1", "toothbrush-1", "toothbrush-1")]), OptionsUser(),
                 "objects")
    assert not twice.success and twice.failure == "moved toothbrush-1 twice"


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
    outcome = play(apple(), TreeSession(plan), OptionsUser(), "text", to_truth=TruthMap.identity(SNACK))
    assert outcome.success
    # Without a map of the robot's objects onto the truth, nothing it delivers maps.
    unmapped = play(apple(), Scripted([deliver("x")]), OptionsUser(), "text")
    assert not unmapped.success


# -- text mode: the robot's own objects, mapped onto the truth -----------------------------

def as_read(truth: Scene) -> Scene:
    """The truth as a reader might give it back: its own ids ("r-..."), categories in
    another case and number, its own spacing; links kept."""
    def rid(i: str) -> str:
        return f"r-{i}"

    objects = tuple(replace(o, id=rid(o.id), category=o.category.title() + "s",
                            position=(o.x * 1.7 + 0.3, o.y * 0.8 - 0.1, o.z * 1.1),
                            rests_on=tuple(rid(b) for b in o.rests_on),
                            inside=rid(o.inside) if o.inside else None) for o in truth.objects)
    return Scene(truth.name, truth.description, objects)


def text_judge(truth: Scene, target: str, finish: Finish, to_truth: TruthMap | None) -> tuple[bool, str]:
    outcome = judge(Episode(truth, 0, target), finish, 2, "text", [target], to_truth)
    return outcome.success, outcome.failure or ""


PYRAMID_MAP = map_objects(as_read(PYRAMID), PYRAMID, wordnet=False)


def test_the_audits_wrong_delivery_fails_as_unmapped() -> None:
    """The issue's case: two moves of anything and a delivery of something unknown."""
    finish = deliver("some-other-object", "anything", "anything")
    outcome = judge(Episode(PYRAMID, 0, "p-b-00"), finish, 2, "text", ["p-b-00"])
    assert len(PYRAMID.blockers("p-b-00")) == 2  # two moves: the old judge only counted them
    assert not outcome.success
    assert outcome.failure == "delivered some-other-object, which maps to no object of the ground truth"
    ok, failure = text_judge(PYRAMID, "p-b-00", finish, PYRAMID_MAP)  # a map does not help either
    assert not ok and "some-other-object, which maps to no object" in failure


def test_text_mode_right_delivery_with_its_blockers_topmost_first_succeeds() -> None:
    finish = deliver("r-p-b-00", "r-p-t-00", "r-p-m-00")
    assert text_judge(PYRAMID, "p-b-00", finish, PYRAMID_MAP) == (True, "")


def test_text_mode_wrong_object_fails_naming_what_it_maps_to() -> None:
    ok, failure = text_judge(PYRAMID, "p-b-00", deliver("r-p-b-01", "r-p-t-00", "r-p-m-00"), PYRAMID_MAP)
    assert not ok and failure == "delivered r-p-b-01 (the truth's p-b-01), not p-b-00"


def test_text_mode_moving_a_non_blocker_fails() -> None:
    ok, failure = text_judge(PYRAMID, "p-b-00", deliver("r-p-b-00", "r-p-t-00", "r-p-m-03"), PYRAMID_MAP)
    assert not ok and failure == "moved r-p-m-03 (the truth's p-m-03), which is not a blocker of p-b-00"


def test_text_mode_moving_an_unmapped_object_fails() -> None:
    ok, failure = text_judge(PYRAMID, "p-b-00", deliver("r-p-b-00", "r-p-t-00", "ghost"), PYRAMID_MAP)
    assert not ok and failure == "moved ghost, which maps to no object of the ground truth"


def test_text_mode_moves_out_of_order_fail() -> None:
    ok, failure = text_judge(PYRAMID, "p-b-00", deliver("r-p-b-00", "r-p-m-00", "r-p-t-00"), PYRAMID_MAP)
    assert not ok and failure == "moved p-m-00 while p-t-00 still rested on it"


def test_text_mode_too_few_moves_fail() -> None:
    ok, failure = text_judge(PYRAMID, "p-b-00", deliver("r-p-b-00", "r-p-t-00"), PYRAMID_MAP)
    assert not ok and failure == "did not move away p-m-00"
    ok, failure = text_judge(PYRAMID, "p-b-00", deliver("r-p-b-00", "r-p-t-00", "r-p-t-00", "r-p-m-00"),
                             PYRAMID_MAP)
    assert not ok and failure == "moved r-p-t-00 (the truth's p-t-00) twice"


def test_text_mode_answers_must_still_single_out_the_target_on_the_truth() -> None:
    outcome = judge(Episode(PYRAMID, 0, "p-b-00"), deliver("r-p-b-00", "r-p-t-00", "r-p-m-00"), 2, "text",
                    ["p-b-00", "p-b-01"], PYRAMID_MAP)
    assert not outcome.success and outcome.failure == "the answers leave 2 objects on the ground truth"


def test_text_mode_delivering_the_container_of_the_target_succeeds() -> None:
    books = map_objects(as_read(BOOKS), BOOKS, wordnet=False)
    egg = Episode(BOOKS, 1, "egg-1")
    assert judge(egg, deliver("r-pot-1", "r-lid-1"), 1, "text", ["egg-1"], books).success
    lid = judge(egg, deliver("r-lid-1"), 1, "text", ["egg-1"], books)
    assert not lid.success and lid.failure == "delivered r-lid-1 (the truth's lid-1), not egg-1"


def test_text_mode_says_when_the_target_maps_to_nothing_the_robot_read() -> None:
    space = QuestionSpace(SNACK, ("apple-1", "choc-1"))
    question = space.question(space.splits(space.full)[0])
    no_apple = TruthMap({"choc-1": "choc-1"}, unmapped=("apple-x",))
    robot = Scripted([Ask(question), deliver("choc-1")])
    outcome = play(apple(), robot, OptionsUser(), "text", truth_start=["choc-1"], to_truth=no_apple)
    assert not outcome.success and outcome.failure == (
        "no option of the question holds the target "
        "(no object the robot read maps to apple-1; unmapped: apple-x)")
    chocolates = QuestionSpace(SNACK, ("choc-1", "choc-2"))
    about_chocolates = chocolates.question(chocolates.splits(chocolates.full)[0])
    left_out = play(apple(), Scripted([Ask(about_chocolates), deliver("choc-1")]), OptionsUser(), "text",
                    truth_start=["choc-1", "choc-2"], to_truth=TruthMap.identity(SNACK))
    assert left_out.failure == ("no option of the question holds the target "
                                "(the robot's candidates leave out what maps to apple-1)")


def test_text_mode_replays_over_what_none_of_those_brought_back() -> None:
    """The robot starts with the chocolates; "none of those" brings the apple back and it
    asks again over all three: the apple is then in play on the truth too, so the user
    finds it, the answers single it out, and the delivery succeeds."""
    chocolates = QuestionSpace(SNACK, ("choc-1", "choc-2"))
    first = chocolates.question(chocolates.splits(chocolates.full)[0])
    widened = QuestionSpace(SNACK, ("apple-1", "choc-1", "choc-2"), max_options=3)
    second = next(widened.question(s) for s in widened.splits(widened.full) if len(s.parts) == 3)
    robot = Scripted([Ask(first), Ask(second), deliver("apple-1", "toothbrush-1")])
    outcome = play(apple(), robot, FreeUser(seed=2), "text", truth_start=["choc-1", "choc-2"],
                   to_truth=TruthMap.identity(SNACK))
    assert outcome.success, outcome
    assert outcome.dialogue[0][1] == NONE_OF_THOSE  # the first question held no apple
    assert outcome.questions == 2


ROWS_AND_CAN = parse_scene("""
name: rows-and-can
description: four pots in two rows, a watering can behind them
requests:
  - {text: a pot, targets: [pot-f1, pot-f2, pot-b1, pot-b2]}
objects:
  - {id: pot-f1, category: pot, position: [-0.2, 0.3, 0.06]}
  - {id: pot-f2, category: pot, position: [0.2, 0.3, 0.06]}
  - {id: pot-b1, category: pot, position: [-0.2, 0.6, 0.06]}
  - {id: pot-b2, category: pot, position: [0.2, 0.6, 0.06]}
  - {id: can-1, category: watering can, position: [0.0, 0.9, 0.1]}
""", source="<test>")


class Remembering(Scripted):
    """A scripted robot that reports, as the dialogue engine does, the constraints it took
    from the answers so far and what the person said no to when it pointed."""

    def __init__(self, turns: list[Turn], understood: list[list[tuple[Meaning, bool]]],
                 set_aside: list[list[str]]) -> None:
        super().__init__(turns)
        self._understood, self._set_aside = understood, set_aside

    def understood(self) -> list[tuple[Meaning, bool]]:
        return [c for answered in self._understood[:len(self.answers)] for c in answered]

    def set_aside(self) -> list[str]:
        return [i for answered in self._set_aside[:len(self.answers)] for i in answered]


def test_text_mode_replay_leaves_out_what_the_person_said_no_to() -> None:
    """The can came back and was pointed at and refused; the rows are then counted among the
    pots alone, by the robot and by the replay: the can, further back, is no third row."""
    can = ROWS_AND_CAN.get("can-1")
    pointing = Question("point:can-1", "Is it this one? (pointing at can-1)", (
        Option("this one", frozenset({"can-1"}), IsObject("can-1", can.position, True, (0, 0, 0))),
        Option("another one", frozenset({"pot-f1", "pot-f2", "pot-b1", "pot-b2"}),
               IsObject("can-1", can.position, False, (0, 0, 0)))))
    pots = QuestionSpace(ROWS_AND_CAN, ("pot-f1", "pot-f2", "pot-b1", "pot-b2"))
    rows = next(pots.question(s) for s in pots.splits(pots.full) if s.feature == "axis:y")
    front = next(o for o in rows.options if "pot-f1" in o.members)
    pair = QuestionSpace(ROWS_AND_CAN, ("pot-f1", "pot-f2"))
    sides = next(pair.question(s) for s in pair.splits(pair.full) if s.feature == "axis:x")
    left = next(o for o in sides.options if "pot-f1" in o.members)
    turns: list[Turn] = [Ask(pointing), Ask(rows), Ask(sides), deliver("pot-f1")]
    understood: list[list[tuple[Meaning, bool]]] = [[], [(front.meaning, False)], [(left.meaning, False)]]
    episode = Episode(ROWS_AND_CAN, 0, "pot-f1")
    start = ["pot-f1", "pot-f2", "pot-b1", "pot-b2"]
    refused = Remembering(list(turns), understood, [["can-1"], [], []])
    outcome = play(episode, refused, FreeUser(seed=4, sees=TruthMap.identity(ROWS_AND_CAN)), "text",
                   truth_start=start, to_truth=TruthMap.identity(ROWS_AND_CAN))
    assert outcome.success, outcome
    kept = Remembering(list(turns), understood, [[], [], []])  # as if the no were forgotten
    outcome = play(episode, kept, FreeUser(seed=4, sees=TruthMap.identity(ROWS_AND_CAN)), "text",
                   truth_start=start, to_truth=TruthMap.identity(ROWS_AND_CAN))
    assert not outcome.success and outcome.failure is not None
    assert outcome.failure.startswith("the answers leave")
