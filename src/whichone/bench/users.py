"""Simulated users: they want one target, see the true scene and understand only words.

Both users read the question and its option labels with the label reader
(`whichone.features.label_reader`) against the true objects in play: the option they
mean is the one whose words are true of their target, never the option's meaning data.
When no option's words hold the target, or several do, the labels have failed the person:
`OptionsUser` gives up with `LABEL_MISFIT`, `FreeUser` says "none of those".

Where nothing fits the request, a person asked anyway says so ("none of those", or "no" to
"is it this one?"): `FreeUser` does; `OptionsUser` picks "another one" where the robot
points, and otherwise, its options all being candidates, has no answer (`NOTHING_TO_PICK`).

`FreeUser` answers in its own words (seeded): the target's category or value, its place
in its own terms ("the 3rd from the left", "the one in the 2nd row from the front", "one
of the middle ones"), yes or no. It never tells the robot the option index.

Questions the reader has no grammar for (a language model's own wording, as the
`llm-*` planners write) are answered from their meaning, as nothing else can read them;
a robot's pointing gesture is seen, not read: in text mode (where its ids are not the
truth's) the user is given the judge's map (`whichone.bench.mapping`) and sees the true
object the pointed one maps to, as a person sees what a finger points at; a robot
object that maps to nothing is not the target ("no"), as delivering it would fail.
Without a map, the place pointed at is found from the gesture's ranks.
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

from whichone.features.label_reader import LabelReader, QuestionWords, Topic, topic
from whichone.features.levels import cluster_levels
from whichone.features.naming import referring_expression
from whichone.features.question import IsObject, Question, select
from whichone.features.values import FeatureContext
from whichone.phrasing.labels import ordinal, ordinal_digits
from whichone.scene import TABLE, Scene, SceneObject

if TYPE_CHECKING:
    from whichone.bench.mapping import TruthMap

LABEL_MISFIT = "label does not denote the target"
NOTHING_TO_PICK = "asked a question although nothing fits"
NO_LABELS = ("not ", "another ")
"""How the "no" option of a yes-or-no question starts ("another one", "not on the plate")."""


@dataclass(frozen=True)
class UserAnswer:
    """What the user says: the option they mean (None when they only speak) and the words."""

    option: int | None
    text: str
    meant: int | None  # the option the user had in mind: for records, never shown to the robot


@dataclass(frozen=True)
class NoAnswer:
    """The user cannot answer: why (a failure kind of its own in the benchmark)."""

    reason: str


class SimulatedUser(Protocol):
    def answer(self, question: Question, in_play: Sequence[SceneObject], target: SceneObject,
               context: FeatureContext, foreign: bool = False) -> UserAnswer | NoAnswer:
        """The answer, or why there is none.

        `foreign`: the robot read the scene itself, so its ids are not the truth's."""
        ...

    def answer_nothing(self, question: Question) -> UserAnswer | NoAnswer:
        """The answer of a person for whom nothing on the table fits, or why there is none."""
        ...


def meant_option(question: Question, in_play: Sequence[SceneObject], target: SceneObject,
                 context: FeatureContext, foreign: bool = False, sees: TruthMap | None = None) -> int | None:
    """The one option whose words denote a set holding the target among the true objects
    in play; None when none or several do. `sees`: the true object each robot object is."""
    about = topic(question.text, in_play)
    if about is None:
        return _by_meaning(question, in_play, target, context, foreign)
    if about.kind == "pointing" and foreign and sees is not None:
        return _seen_gesture(question, target, sees, context.scene)
    reader = LabelReader(context.scene, context)
    words = QuestionWords.of(question)
    pointed = _gesture(question, in_play, context) if foreign else None
    denoted = [reader.denoted(words, index, in_play, pointed=pointed) for index in range(len(question.options))]
    holding = [i for i, ids in enumerate(denoted) if ids is not None and target.id in ids]
    if not holding:  # "the red pot" holds the soup in it: the one way to get at it
        around = set(context.scene.holders(target.id)[1:])
        holding = [i for i, ids in enumerate(denoted) if ids is not None and around & ids]
    return holding[0] if len(holding) == 1 else None


def _by_meaning(question: Question, in_play: Sequence[SceneObject], target: SceneObject,
                context: FeatureContext, foreign: bool) -> int | None:
    for index, option in enumerate(question.options):
        if target.id in select(option.meaning, in_play, context, foreign=foreign):
            return index
    return None


def _gesture(question: Question, in_play: Sequence[SceneObject], context: FeatureContext) -> str | None:
    """The true object the robot points at, found from where it points."""
    for option in question.options:
        if isinstance(option.meaning, IsObject) and option.meaning.holds:
            found = select(option.meaning, in_play, context, foreign=True)
            return next(iter(found)) if len(found) == 1 else None
    return None


def _seen_gesture(question: Question, target: SceneObject, sees: TruthMap, scene: Scene) -> int | None:
    """'This one' when the robot points at the target, or at the container holding it (the
    pot the soup is in: handing it over hands over the soup), else the other option."""
    if not any(isinstance(o.meaning, IsObject) and o.meaning.holds for o in question.options):
        return None
    around = set(scene.holders(target.id)[1:])
    holding = [i for i, o in enumerate(question.options) if isinstance(o.meaning, IsObject)
               and o.meaning.holds and sees.truth(o.meaning.object) in around]
    if len(holding) == 1:
        return holding[0]
    wanted = [i for i, o in enumerate(question.options)
              if isinstance(o.meaning, IsObject) and target.id in sees.gesture_picks(o.meaning, (target.id,))]
    return wanted[0] if len(wanted) == 1 else None


def _in_play_for(target: SceneObject, ids: Sequence[str], scene: Scene) -> str | None:
    """The object in play (`ids`) that stands for the target: itself, else the container
    holding it (the soup is not counted among the pots; the pot it is in is)."""
    return next((i for i in scene.holders(target.id) if i in ids), None)


def _no_option(question: Question) -> int | None:
    """The "no" of a yes-or-no question: "another one" where the robot points, or the "not
    ..." / "another ..." option of a two-way "is it ...?" question; None for other questions
    ("red or another colour?" is no yes-or-no question)."""
    for index, option in enumerate(question.options):
        if isinstance(option.meaning, IsObject) and not option.meaning.holds:
            return index
    if len(question.options) == 2 and question.text.lower().startswith("is it"):
        for index, option in enumerate(question.options):
            if option.label.startswith(NO_LABELS):
                return index
    return None


class OptionsUser:
    """Answers with the label of the option whose words hold the target."""

    def __init__(self, sees: TruthMap | None = None) -> None:
        self.sees = sees

    def answer(self, question: Question, in_play: Sequence[SceneObject], target: SceneObject,
               context: FeatureContext, foreign: bool = False) -> UserAnswer | NoAnswer:
        index = meant_option(question, in_play, target, context, foreign, self.sees)
        if index is None:
            return NoAnswer(LABEL_MISFIT)
        return UserAnswer(option=index, text=question.options[index].label, meant=index)

    def answer_nothing(self, question: Question) -> UserAnswer | NoAnswer:
        """ "Another one" to "is it this one?"; other options are all candidates, and none of
        them is "none"."""
        index = _no_option(question)
        if index is None:
            return NoAnswer(NOTHING_TO_PICK)
        return UserAnswer(option=index, text=question.options[index].label, meant=index)


_ENDS = {  # feature -> (phrases for the target at the low end, at the high end, in the middle)
    "axis:x": (("the one on the left", "the leftmost one", "on the far left"),
               ("the one on the right", "the rightmost one", "on the far right"),
               ("the middle one", "the one in the middle")),
    "axis:y": (("the one nearest to me", "the closest one", "the one at the front"),
               ("the one furthest from me", "the one at the back", "the far one"),
               ("the middle one", "the one in the middle row")),
    "layer": (("the lower one", "the one at the bottom"),
              ("the upper one", "the one on top", "the top one"),
              ("the middle layer", "the one in the middle layer")),
    "size": (("the smaller one", "the small one", "the smallest"),
             ("the bigger one", "the big one", "the largest one"),
             ("the medium one", "the middle-sized one")),
}
_SIDES = {"axis:x": ("left", "right", "column"), "axis:y": ("front", "back", "row"),
          "layer": ("bottom", "top", "layer")}
_NUMBER_ENDS = {"size": ("smallest", "largest"), "height": ("shortest", "tallest"),
                "weight": ("lightest", "heaviest"), "length": ("shortest", "longest"),
                "width": ("narrowest", "widest")}
_GROUPS = {  # feature -> several at the low end, at the high end
    "axis:x": ("one of the ones on the left", "one of the ones on the right"),
    "axis:y": ("one of the ones at the front", "one of the ones at the back"),
    "layer": ("one of the lower ones", "one of the upper ones"),
    "size": ("one of the smaller ones", "one of the bigger ones"),
}
_WRAP = ("{}", "{}, please", "I'd like {}", "it's {}", "{} I think", "hmm, {}")
_YES = ("yes", "yes, that one", "that's it", "yes please")
_NO = ("no", "no, another one", "not that one", "no, a different one")
NONE_OF_THOSE = "none of those"


class FreeUser:
    """Answers in words only, from the true scene, with seeded variation.

    It says its target's category or value, where it stands in its own terms, yes or no,
    and now and then adds a second true fact ("the blue one, the 3rd from the left"), so
    that answers settling more than was asked occur.
    """

    EXTRA_RATE = 0.25

    def __init__(self, seed: int = 0, sees: TruthMap | None = None) -> None:
        self.rng = random.Random(seed)
        self.sees = sees

    def answer(self, question: Question, in_play: Sequence[SceneObject], target: SceneObject,
               context: FeatureContext, foreign: bool = False) -> UserAnswer | NoAnswer:
        index = meant_option(question, in_play, target, context, foreign, self.sees)
        if index is None:
            return UserAnswer(option=None, text=NONE_OF_THOSE, meant=None)
        about = topic(question.text, in_play)
        if about is None:  # words it cannot read: it can only repeat the label
            return UserAnswer(option=None, text=question.options[index].label, meant=index)
        if about.kind in ("pointing", "relation"):
            yes = not question.options[index].label.startswith(NO_LABELS)
            return UserAnswer(option=None, text=self.rng.choice(_YES if yes else _NO), meant=index)
        phrase = self._phrase(about, question, index, in_play, target, context)
        if self.rng.random() < self.EXTRA_RATE:
            phrase = self._with_extra(phrase, about, target)
        return UserAnswer(option=None, text=self.rng.choice(_WRAP).format(phrase), meant=index)

    def answer_nothing(self, question: Question) -> UserAnswer | NoAnswer:
        """ "No" to a yes-or-no question ("is it this one?"), else "none of those"."""
        if _no_option(question) is not None:
            return UserAnswer(option=None, text=self.rng.choice(_NO), meant=None)
        return UserAnswer(option=None, text=NONE_OF_THOSE, meant=None)

    def _phrase(self, about: Topic, question: Question, index: int, in_play: Sequence[SceneObject],
                target: SceneObject, context: FeatureContext) -> str:
        rng = self.rng
        label = question.options[index].label
        if about.kind == "category":
            return rng.choice((f"the {target.category}", f"a {target.category}", target.category))
        if about.kind in ("attribute", "colour"):
            value = target.attributes.get(about.name or "color")
            if isinstance(value, str):
                return rng.choice((f"the {value} one", value))
        if about.kind == "support":
            return self._support(target, context) or label
        if about.kind in ("axis:x", "axis:y", "layer", "number"):
            reader = LabelReader(context.scene, context)
            option = reader.denoted(QuestionWords.of(question), index, in_play) or frozenset({target.id})
            return self._place(about, in_play, target, context, option) or label
        return label  # a region of the table: its name is how a person says it

    def _support(self, target: SceneObject, context: FeatureContext) -> str | None:
        support = context.support(target)
        if support == TABLE:
            return "the one on the table"
        if support is None:
            return None
        relation, _, anchor = support.partition(":")
        name = referring_expression(context.scene.get(anchor), context)
        return None if name is None else f"the one {relation} {name}"

    def _place(self, about: Topic, in_play: Sequence[SceneObject], target: SceneObject,
               context: FeatureContext, option: frozenset[str]) -> str | None:
        """Where the target stands among those in play, counted as a person would: objects
        when each stands apart, else columns, rows, layers or values."""
        feature = about.kind if about.kind != "number" else f"ordinal:{about.name}"
        values: list[float] = []
        for obj in in_play:
            value = (obj.ordinal().get(about.name) if about.kind == "number"
                     else context.value(obj, feature))
            if not isinstance(value, int | float):
                return None
            values.append(float(value))
        ids = [o.id for o in in_play]
        placed = _in_play_for(target, ids, context.scene)
        if placed is None:
            return None
        tolerance = context.tolerance if feature.startswith("axis:") else None
        levels = cluster_levels(values, tolerance)
        count = max(levels) + 1
        mine = levels[ids.index(placed)]
        alone = count == len(in_play)
        choices: list[str] = self._group_phrases(about, feature, levels, ids, option)
        end_words = _ENDS.get(about.name if about.kind == "number" else feature)
        if end_words is not None:
            if mine == 0:
                choices.extend(end_words[0])
            elif mine == count - 1:
                choices.extend(end_words[1])
            elif count % 2 and mine == count // 2:
                choices.extend(end_words[2])
        nearer_low = mine <= count - 1 - mine
        place = mine + 1 if nearer_low else count - mine
        nth = ordinal_digits(place) if self.rng.random() < 0.5 or place > 20 else ordinal(place)
        at_end = mine in (0, count - 1)
        if about.kind == "number":
            low, high = _NUMBER_ENDS.get(about.name, ("lowest", "highest"))
            end = low if nearer_low else high
            said = about.name.replace("_", " ")
            noun = "" if about.name in _NUMBER_ENDS else f" {said}"
            if alone:
                choices.append(f"the {end}{noun}" if at_end else f"the {nth} {end}{noun}")
            else:
                choices.append(f"one of the {end} {said}" if at_end else f"one of the {nth} {end} {said}")
        elif not at_end:
            low, high, noun = _SIDES[feature]
            side = low if nearer_low else high
            if alone and feature != "layer":
                choices.append(f"the {nth} from the {side}")
            else:
                choices.append(f"the one in the {nth} {noun} from the {side}")
        return self.rng.choice(choices) if choices else None

    @staticmethod
    def _group_phrases(about: Topic, feature: str, levels: list[int], ids: list[str],
                       option: frozenset[str]) -> list[str]:
        """'One of the middle ones', 'one of the ones on the left': true when the option the
        user means holds every object at that end (or in the middle) and more."""
        count = max(levels) + 1
        at = {level: {i for i, lv in zip(ids, levels, strict=True) if lv == level} for level in range(count)}
        middle = {count // 2} if count % 2 else {count // 2 - 1, count // 2}
        out = []
        if count >= 3 and all(at[level] <= option for level in middle) and len(option) > len(
                set().union(*(at[level] for level in middle))):
            out.append("one of the middle ones")
        words = _GROUPS.get(about.name if about.kind == "number" else feature)
        if words is not None and count >= 3:
            for level, said in ((0, words[0]), (count - 1, words[1])):
                if at[level] <= option and len(option) > len(at[level]):
                    out.append(said)
        return out

    def _with_extra(self, phrase: str, about: Topic, target: SceneObject) -> str:
        asked = about.name if about.kind == "attribute" else "color" if about.kind == "colour" else ""
        facts = [v for k, v in sorted(target.categorical().items()) if k != asked]
        if not facts:
            return phrase
        return f"the {self.rng.choice(facts)} one, {phrase}"
