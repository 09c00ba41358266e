"""The "next to" grid index: the same pairs as comparing every object with every other."""

from __future__ import annotations

import random
import time

from whichone.features.relations import near_index
from whichone.features.space import QuestionSpace
from whichone.features.values import FeatureContext
from whichone.scene import Scene, SceneObject


def scattered(count: int, seed: int, spread: float) -> Scene:
    rng = random.Random(seed)
    objects = tuple(SceneObject(f"o{i}", rng.choice(["cup", "plate", "bowl"]),
                                (rng.uniform(-spread, spread), rng.uniform(-spread, spread), 0.05),
                                attributes={"color": rng.choice(["red", "blue"])})
                    for i in range(count))
    return Scene("scattered", "", objects)


def test_grid_finds_exactly_the_pairs_within_reach() -> None:
    for seed in range(5):
        scene = scattered(120, seed, 0.6)
        context = FeatureContext(scene)
        index = near_index(context)
        for obj in scene.objects:
            brute = tuple(o.id for o in scene.objects if context.next_to(obj, o))
            assert index.near(obj.id) == brute


def test_index_is_built_once_per_scene() -> None:
    scene = scattered(50, 1, 0.5)
    assert near_index(FeatureContext(scene)) is near_index(FeatureContext(scene))


def test_relations_of_a_large_scene_are_prepared_quickly() -> None:
    scene = scattered(3000, 2, 20.0)
    ids = [o.id for o in scene.objects][:400]
    started = time.perf_counter()
    space = QuestionSpace(scene, ids, families={"relation"})
    # Generous: the quadratic preparation took tens of seconds for a scene this size.
    assert time.perf_counter() - started < 10.0
    context = space.context
    assert any(f.startswith("next_to:") for f, _, _, _ in space._binary)
    for feature, _, mask, _ in space._binary:
        kind, _, anchor_id = feature.partition(":")
        if kind == "next_to":
            anchor = scene.get(anchor_id)
            expected = sum(1 << i for i, o in enumerate(space.objects) if context.next_to(o, anchor))
            assert mask == expected
