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

from whichone.features.question import IsObject, Meaning, Question, RankRange, ValueIn, select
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
               context: FeatureContext, foreign: bool = False) -> UserAnswer | None:
        """The answer, or None when no option holds the target (the question misfits).

        `foreign`: the robot read the scene itself, so its ids are not the truth's."""
        ...


def meant_option(question: Question, in_play: Sequence[SceneObject], target: SceneObject,
                 context: FeatureContext, foreign: bool = False) -> int | None:
    """The option whose meaning picks the target among the ground-truth objects in play."""
    for index, option in enumerate(question.options):
        if target.id in select(option.meaning, in_play, context, foreign=foreign):
            return index
    return None


class OptionsUser:
    """Answers with the option's label."""

    def answer(self, question: Question, in_play: Sequence[SceneObject], target: SceneObject,
               context: FeatureContext, foreign: bool = False) -> UserAnswer | None:
        index = meant_option(question, in_play, target, context, foreign)
        if index is None:
            return None
        return UserAnswer(option=index, text=question.options[index].label, meant=index)


_ENDS = {  # feature -> (phrases for the low end, for the high end, for the middle)
    "axis:x": (("left", "the one on the left", "the leftmost one", "on the far left"),
               ("right", "the one on the right", "the rightmost one", "on the far right"),
               ("the middle one", "the one in the middle")),
    "axis:y": (("front", "the one nearest to me", "the closest one", "the one at the front"),
               ("back", "the one furthest from me", "the one at the back", "the far one"),
               ("the middle one", "the one in the middle row")),
    "layer": (("bottom", "the lower one", "the one at the bottom"),
              ("top", "the upper one", "the one on top", "the top one"),
              ("the middle layer", "the one in the middle layer")),
    "ordinal:size": (("the smaller one", "the small one", "the smallest"),
                     ("the bigger one", "the big one", "the largest one"),
                     ("the medium one", "the middle-sized one")),
}
_WRAP = ("{}", "{}, please", "I'd like {}", "it's {}", "{} I think", "hmm, {}")
_YES = ("yes", "yes, that one", "that's it", "yes please")
_NO = ("no", "no, another one", "not that one", "no, a different one")


class FreeUser:
    """Answers in words only, from the target's ground truth, with seeded variation.

    It names the end of a row or layer in several ways ("the one furthest from me" =
    back), says attribute values as a person would ("the blue one"), answers pointing
    with yes/no in words, and now and then adds a second true fact about the target
    ("the blue one on the left"), so that answers settling more than was asked occur.
    """

    EXTRA_RATE = 0.25

    def __init__(self, seed: int = 0) -> None:
        self.rng = random.Random(seed)

    def answer(self, question: Question, in_play: Sequence[SceneObject], target: SceneObject,
               context: FeatureContext, foreign: bool = False) -> UserAnswer | None:
        index = meant_option(question, in_play, target, context, foreign)
        if index is None:
            return None
        option = question.options[index]
        phrase = self._phrase(option.meaning, option.label, target)
        if isinstance(option.meaning, IsObject):  # a yes or a no, said as it is
            return UserAnswer(option=None, text=phrase, meant=index)
        if self.rng.random() < self.EXTRA_RATE:
            phrase = self._with_extra(phrase, option.meaning, target)
        text = self.rng.choice(_WRAP).format(phrase)
        return UserAnswer(option=None, text=text, meant=index)

    def _phrase(self, meaning: Meaning, label: str, target: SceneObject) -> str:
        rng = self.rng
        if isinstance(meaning, IsObject):
            return rng.choice(_YES if meaning.holds else _NO)
        if isinstance(meaning, RankRange) and meaning.feature in _ENDS and meaning.first == meaning.last:
            low, high, middle = _ENDS[meaning.feature]
            if meaning.first == 0:
                return rng.choice(low)
            if meaning.last == meaning.levels - 1:
                return rng.choice(high)
            if meaning.first == meaning.levels - 1 - meaning.last:
                return rng.choice(middle)
        if isinstance(meaning, ValueIn):
            value = _value_of(target, meaning.feature)
            if value is not None and (len(meaning.values) == 1 or rng.random() < 0.5):
                if meaning.feature == "category":
                    return rng.choice((f"the {value}", f"a {value}", value))
                if meaning.feature.startswith(("attr:", "basic_color")):
                    return rng.choice((f"the {value} one", value, f"{value}"))
        return rng.choice((label, f"the {label} one" if len(label.split()) == 1 else label))

    def _with_extra(self, phrase: str, meaning: Meaning, target: SceneObject) -> str:
        asked = getattr(meaning, "feature", "")
        facts = [v for k, v in sorted(target.categorical().items()) if f"attr:{k}" != asked]
        if not facts:
            return phrase
        return f"the {self.rng.choice(facts)} one, {phrase}"


def _value_of(target: SceneObject, feature: str) -> str | None:
    if feature == "category":
        return target.category
    if feature.startswith("attr:"):
        value = target.attributes.get(feature[5:])
        return value if isinstance(value, str) else None
    if feature == "basic_color":
        from whichone.features.colors import basic_color

        color = target.attributes.get("color")
        return basic_color(color) if isinstance(color, str) else None
    return None
