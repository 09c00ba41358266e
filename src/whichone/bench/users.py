"""Simulated users: they want one target and answer from the ground truth only.

`OptionsUser` picks the option whose meaning, evaluated on the ground-truth objects in
play, holds the target. `FreeUser` says the same thing in varied English (seeded), so
that answer interpretation is exercised; it never tells the robot the option index.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

from whichone.features.question import Question, select
from whichone.features.values import FeatureContext
from whichone.scene import SceneObject


@dataclass(frozen=True)
class UserAnswer:
    """What the user says: the option they mean (None when they only speak) and the words."""

    option: int | None
    text: str
    meant: int  # the option the user had in mind: for records, never shown to the robot


class SimulatedUser(Protocol):
    def answer(self, question: Question, in_play: Sequence[SceneObject], target: SceneObject,
               context: FeatureContext) -> UserAnswer | None:
        """The answer, or None when no option holds the target (the question misfits)."""
        ...


def meant_option(question: Question, in_play: Sequence[SceneObject], target: SceneObject,
                 context: FeatureContext) -> int | None:
    """The option whose meaning picks the target among the ground-truth objects in play."""
    for index, option in enumerate(question.options):
        if target.id in select(option.meaning, in_play, context):
            return index
    return None


class OptionsUser:
    """Answers with the option's label."""

    def answer(self, question: Question, in_play: Sequence[SceneObject], target: SceneObject,
               context: FeatureContext) -> UserAnswer | None:
        index = meant_option(question, in_play, target, context)
        if index is None:
            return None
        return UserAnswer(option=index, text=question.options[index].label, meant=index)


_TEMPLATES = ("{label}", "the {label} one", "{label}, please", "I'd like the {label} one",
              "it's the {label} one", "{label} I think")


class FreeUser:
    """Answers in words only, phrased from the option label with seeded variations."""

    def __init__(self, seed: int = 0) -> None:
        self.rng = random.Random(seed)

    def answer(self, question: Question, in_play: Sequence[SceneObject], target: SceneObject,
               context: FeatureContext) -> UserAnswer | None:
        index = meant_option(question, in_play, target, context)
        if index is None:
            return None
        label = question.options[index].label
        template = self.rng.choice(_TEMPLATES)
        return UserAnswer(option=None, text=template.format(label=label), meant=index)
