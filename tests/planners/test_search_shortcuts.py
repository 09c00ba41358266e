"""The exact search's shortcuts keep it exact, and a restricted optimal stays in its families.

Shortcuts: a set where only pointing is left is costed in closed form; of candidates every
feature treats alike only the first is pointed at; a chooser that ranks by part sizes sees
one pointing question. Each is checked here against plain exhaustive search.
"""

from __future__ import annotations

import random
from functools import cache

import pytest

from whichone.errors import RequestError
from whichone.features.question import IsObject, point_ranks
from whichone.features.space import QuestionSpace
from whichone.generate import generate_scene
from whichone.planners import Problem, make
from whichone.planners.greedy import greedy_chooser, greedy_key
from whichone.planners.tree import walk
from whichone.scene import Request, Scene, SceneObject


def brute_force(space: QuestionSpace) -> int:
    """Exhaustive recursion over every split, unpruned (small sets only)."""

    @cache
    def best(mask: int) -> int:
        if mask.bit_count() <= 1:
            return 0
        return mask.bit_count() + min(sum(best(p) for p in s.parts) for s in space.splits(mask))

    return best(space.full)


def look_alikes(seed: int, n: int) -> Scene:
    """Marbles on a few spots, some of one colour: many candidates are each other's twins."""
    rng = random.Random(seed)
    spots = rng.randint(1, 3)
    objects = tuple(
        SceneObject(id=f"m{i}", category="marble", position=(0.1 * rng.randrange(spots), 0.0, 0.01),
                    attributes={"color": rng.choice(["red", "blue"])} if rng.random() < 0.3 else {})
        for i in range(n))
    return Scene(name=f"look-alikes-{seed}", description="", objects=objects,
                 requests=(Request("a marble", tuple(o.id for o in objects)),))


@pytest.mark.parametrize("seed", range(16))
def test_optimal_is_exact_on_sets_full_of_twins(seed: int) -> None:
    scene = look_alikes(seed, 7 + seed % 4)
    targets = scene.requests[0].targets
    for k in (2, 3):
        plan = make("optimal").plan(Problem(scene, targets, max_options=k, time_budget=30.0))
        space = QuestionSpace(scene, targets, max_options=k)
        assert plan.proven_optimal
        assert round(plan.expected_questions * len(targets)) == brute_force(space), (seed, k)


def test_greedy_with_one_pointing_question_chooses_as_with_all() -> None:
    for seed in range(10):
        scene = generate_scene(seed, 10, "mixed", attribute_rate=0.3)
        space = QuestionSpace(scene, scene.requests[0].targets)
        choose = greedy_chooser(space)
        for mask in (space.full, space.full >> 1, space.full & ~0b101):
            if mask & (mask - 1) == 0:
                continue
            every = min(space.splits(mask), key=lambda s: greedy_key(s, mask.bit_count()))
            assert choose(mask) == every


def test_pointing_ranks_match_the_general_computation() -> None:
    """The pointing labels' places (x, y, layer among those in play), computed fast, equal
    `point_ranks` over the same objects."""
    rng = random.Random(7)
    checked = 0
    for seed in range(20):  # 90 in a line: more values than FEW_VALUES, the other way of counting
        layout = ("line", "grid", "pyramid", "stacks", "scatter", "mixed")[seed % 6]
        scene = generate_scene(seed, 90 if layout == "line" else 25, layout)
        space = QuestionSpace(scene, scene.requests[0].targets)
        for _ in range(6):
            mask = rng.getrandbits(space.n) | 0b11
            mask &= space.full
            for split in space.splits(mask):
                if not split.feature.startswith("point:"):
                    continue
                meaning = space.question(split).options[0].meaning
                assert isinstance(meaning, IsObject)
                in_play = [space.objects[i] for i in range(space.n) if mask >> i & 1]
                expected = point_ranks(in_play, space.context)[[o.id for o in in_play].index(meaning.object)]
                assert meaning.ranks == expected
                checked += 1
    assert checked > 500


def test_restricted_optimal_falls_back_within_its_families() -> None:
    """Past its budget, an optimal restricted to category and pointing completes its tree
    with those alone: no colour, region or position question appears (issue 10)."""
    scene = generate_scene(4, 120, "grid", categories=["cup", "plum", "block", "book"], attribute_rate=1.0)
    problem = Problem(scene, scene.requests[0].targets, time_budget=0.001)
    plan = make("optimal", families={"category", "pointing"}).plan(problem)
    assert any("budget" in note for note in plan.notes)  # the fallback did run
    features = {node.question.feature for node, _ in walk(plan.root) if node.question}  # type: ignore[arg-type]
    assert features and all(f == "category" or f.startswith("point:") for f in features)
    assert "category" in features


def test_restricted_families_that_cannot_split_are_an_input_error() -> None:
    scene = look_alikes(1, 6)
    with pytest.raises(RequestError, match="no question of the families category"):
        make("optimal", families={"category"}).plan(Problem(scene, scene.requests[0].targets))
