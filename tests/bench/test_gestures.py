"""In text mode the simulated user sees what the robot points at.

The robot's ids are its own, and where its layout differs from the truth's (eight clips
in a line where the truth has two rows of four), the place pointed at names no single
true object. A person still sees the clip under the finger: the judge's map says which
true object each robot object is, so the user answers yes or no by it.
"""

from __future__ import annotations

from whichone.bench.mapping import TruthMap
from whichone.bench.users import NONE_OF_THOSE, FreeUser, OptionsUser, UserAnswer
from whichone.features.question import IsObject, Option, Question
from whichone.features.space import QuestionSpace
from whichone.features.values import FeatureContext
from whichone.scene_io import parse_scene

TRUTH = parse_scene("""
name: clips
description: four paper clips in a dish, two rows of two
requests:
  - {text: a paper clip, targets: [clip-a, clip-b, clip-c, clip-d]}
objects:
  - {id: clip-a, category: paper clip, position: [-0.01, 0.29, 0.02]}
  - {id: clip-b, category: paper clip, position: [0.01, 0.29, 0.02]}
  - {id: clip-c, category: paper clip, position: [-0.01, 0.31, 0.02]}
  - {id: clip-d, category: paper clip, position: [0.01, 0.31, 0.02]}
""", source="<test>")

# The robot read them in a line, left to right; the map pairs them in that order.
SEES = TruthMap({"clip-1": "clip-a", "clip-2": "clip-b", "clip-3": "clip-c", "clip-4": "clip-d"})


def pointing(at: str, rank: int) -> Question:
    ranks = (rank, 0, 0)
    position = (rank * 0.075, 0.4, 0.03)
    return Question(
        feature=f"point:{at}", text=f"Is it this one, the paper clip at the left end? (pointing at {at})",
        options=(Option("this one", frozenset({at}), IsObject(at, position, True, ranks)),
                 Option("another one", frozenset({"clip-2", "clip-3", "clip-4"}),
                        IsObject(at, position, False, ranks))))


def ask(user: FreeUser | OptionsUser, question: Question, target: str) -> UserAnswer:
    answer = user.answer(question, list(TRUTH.objects), TRUTH.get(target), FeatureContext(TRUTH), foreign=True)
    assert isinstance(answer, UserAnswer)
    return answer


def test_without_the_map_the_place_names_no_single_clip() -> None:
    assert ask(FreeUser(seed=1), pointing("clip-1", 0), "clip-a").text == NONE_OF_THOSE


def test_the_user_sees_the_clip_pointed_at() -> None:
    user = FreeUser(seed=1, sees=SEES)
    yes = ask(user, pointing("clip-1", 0), "clip-a")
    assert yes.meant == 0 and yes.text != NONE_OF_THOSE
    no = ask(user, pointing("clip-1", 0), "clip-c")
    assert no.meant == 1 and no.text != NONE_OF_THOSE
    assert ask(OptionsUser(sees=SEES), pointing("clip-3", 2), "clip-c").text == "this one"


def test_an_object_that_maps_to_nothing_is_not_the_target() -> None:
    user = OptionsUser(sees=TruthMap({"clip-1": "clip-a"}, unmapped=("clip-9",)))
    assert ask(user, pointing("clip-9", 3), "clip-a").text == "another one"


def test_the_judge_replays_a_pointing_answer_on_the_object_the_user_saw() -> None:
    """Rule 4 of docs/scenes.md replays the answers on the truth; a gesture picks what the map
    says it points at, as the user saw it, not the place the robot's own layout gave it."""
    from whichone.bench.episodes import Episode
    from whichone.bench.robot import Ask, Finish
    from whichone.bench.scoring import play
    from whichone.features.question import Meaning

    said: list[Meaning] = []

    class PointsInTurn:  # the robot's line of four, pointed at from the left until a yes
        def __init__(self) -> None:
            self.at = 0
            self.done = False

        def turn(self) -> Ask | Finish:
            if self.done:
                from whichone.planners.tree import Action

                return Finish((Action("deliver", f"clip-{self.at + 1}", "it is the one"),), False,
                              (f"clip-{self.at + 1}",))
            return Ask(pointing(f"clip-{self.at + 1}", self.at))

        def answer(self, option: int | None, text: str) -> None:
            held = text.startswith("yes") or text in ("that's it", "this one")
            said.append(IsObject(f"clip-{self.at + 1}", (0.0, 0.0, 0.0), held, (self.at, 0, 0)))
            if held:
                self.done = True
            else:
                self.at += 1

        def understood(self) -> list[tuple[Meaning, bool]]:
            return [(m, False) for m in said]

        def set_aside(self) -> list[str]:
            return []

    for target in ("clip-a", "clip-b", "clip-c", "clip-d"):
        said.clear()
        outcome = play(Episode(TRUTH, 0, target), PointsInTurn(), FreeUser(seed=1, sees=SEES), "text",
                       None, SEES)
        assert outcome.success, (target, outcome.failure, outcome.dialogue)


POTS = parse_scene("""
name: pots
description: a red pot of soup and a black pot of rice
requests:
  - {text: something to eat, targets: [soup-1, rice-1]}
objects:
  - {id: pot-1, category: pot, color: red, position: [-0.2, 0.4, 0.06]}
  - {id: soup-1, category: soup, in: pot-1, position: [-0.2, 0.4, 0.04]}
  - {id: pot-2, category: pot, color: black, position: [0.2, 0.4, 0.06]}
  - {id: rice-1, category: rice, in: pot-2, position: [0.2, 0.4, 0.04]}
""", source="<test>")
# The robot read "a red pot of soup" as one pot with soup in it: its pots are the candidates.
POT_SEES = TruthMap({"pot-a": "pot-1", "pot-b": "pot-2"})


def pointing_at_pot(at: str) -> Question:
    position = (-0.2 if at == "pot-a" else 0.2, 0.4, 0.06)
    other = "pot-b" if at == "pot-a" else "pot-a"
    return Question(
        feature=f"point:{at}", text=f"Is it this one? (pointing at {at})",
        options=(Option("this one", frozenset({at}), IsObject(at, position, True, (0, 0, 0))),
                 Option("another one", frozenset({other}), IsObject(at, position, False, (0, 0, 0)))))


def test_the_user_says_yes_to_the_container_holding_their_thing() -> None:
    in_play, context = [POTS.get("pot-1"), POTS.get("pot-2")], FeatureContext(POTS)
    for user in (FreeUser(seed=3, sees=POT_SEES), OptionsUser(sees=POT_SEES)):
        said = user.answer(pointing_at_pot("pot-a"), in_play, POTS.get("soup-1"), context, foreign=True)
        assert isinstance(said, UserAnswer) and said.meant == 0  # the pot the soup is in
        said = user.answer(pointing_at_pot("pot-a"), in_play, POTS.get("rice-1"), context, foreign=True)
        assert isinstance(said, UserAnswer) and said.meant == 1  # the rice is in the other pot


ROW_OF_POTS = parse_scene("""
name: row-of-pots
description: three pots in a row, soup in the middle one
requests:
  - {text: a pot, targets: [pot-1, pot-2, pot-3]}
objects:
  - {id: pot-1, category: pot, position: [-0.3, 0.4, 0.06]}
  - {id: pot-2, category: pot, position: [0.0, 0.4, 0.06]}
  - {id: soup-1, category: soup, in: pot-2, position: [0.0, 0.4, 0.04]}
  - {id: pot-3, category: pot, position: [0.3, 0.4, 0.06]}
""", source="<test>")


def test_a_user_whose_thing_is_in_a_container_places_the_container() -> None:
    """Asked which of a row of pots, a user after the soup counts the pot it is in; the soup
    itself is not among those in play (this was an internal error while playing)."""
    context = FeatureContext(ROW_OF_POTS)
    space = QuestionSpace(ROW_OF_POTS, ("pot-1", "pot-2", "pot-3"), max_options=3)
    question = next(space.question(s) for s in space.splits(space.full)
                    if s.feature == "axis:x" and len(s.parts) == 3)
    in_play = [ROW_OF_POTS.get(i) for i in ("pot-1", "pot-2", "pot-3")]
    middle = next(i for i, o in enumerate(question.options) if "pot-2" in o.members)
    for seed in range(8):
        said = FreeUser(seed=seed).answer(question, in_play, ROW_OF_POTS.get("soup-1"), context, foreign=True)
        assert isinstance(said, UserAnswer) and said.meant == middle, said
        assert said.text not in {o.label for o in question.options} or "middle" in said.text
