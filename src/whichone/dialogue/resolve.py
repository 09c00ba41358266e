"""Apply what an answer mentions to the candidates in play, one mention after another.

Mentions about the asked feature go first, then the others in a fixed order (category,
attributes, relations, layer, row, column, size), each evaluated relative to what the
previous left: "the left one on the bottom layer" is the left column of the bottom
layer. A bare end word about the asked feature ("left", "the big one") means the option
that holds that end, as the person was choosing among the options. A mention that keeps
everything says nothing and is skipped; one that keeps nothing stops the reading there,
and the caller says so instead of guessing.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any

from whichone.dialogue.mentions import Mention, OptionPick, RankWords
from whichone.errors import RequestError
from whichone.features.question import (
    IdsIn,
    IsObject,
    Meaning,
    Question,
    RankRange,
    Related,
    ValueIn,
    ordered_levels,
    select,
)
from whichone.features.values import FeatureContext
from whichone.scene import SceneObject

FEATURE_ORDER = ("category", "attr", "basic_color", "support", "under", "next_to", "region", "layer",
                 "axis:y", "axis:x", "ordinal", "point")


@dataclass(frozen=True)
class Constraint:
    """One thing an answer said, as data: the meaning (relative to the set it was applied to)."""

    feature: str
    phrase: str
    meaning: Meaning
    negated: bool = False

    def apply(self, in_play: Sequence[SceneObject], context: FeatureContext) -> frozenset[str]:
        picked = select(self.meaning, in_play, context)
        if self.negated:
            return frozenset(o.id for o in in_play) - picked
        return picked

    def to_data(self) -> dict[str, Any]:
        return {"feature": self.feature, "phrase": self.phrase, "negated": self.negated,
                "meaning": meaning_to_data(self.meaning)}

    @staticmethod
    def from_data(data: Mapping[str, Any]) -> Constraint:
        return Constraint(feature=str(data["feature"]), phrase=str(data["phrase"]),
                          meaning=meaning_from_data(data["meaning"]), negated=bool(data["negated"]))


def meaning_to_data(meaning: Meaning) -> dict[str, Any]:
    return asdict(meaning)


def meaning_from_data(data: Mapping[str, Any]) -> Meaning:
    """The inverse of `meaning_to_data`; `RequestError` on anything else."""
    kind = data.get("kind")
    try:
        if kind == "value_in":
            return ValueIn(feature=str(data["feature"]), values=tuple(str(v) for v in data["values"]))
        if kind == "rank_range":
            return RankRange(feature=str(data["feature"]), first=int(data["first"]),
                             last=int(data["last"]), levels=int(data["levels"]))
        if kind == "related":
            category = data.get("anchor_category")
            return Related(relation=data["relation"], anchor=str(data["anchor"]), holds=bool(data["holds"]),
                           anchor_category=None if category is None else str(category))
        if kind == "is_object":
            x, y, z = (float(v) for v in data["position"])
            ranks = data.get("ranks")
            place = None if ranks is None else (int(ranks[0]), int(ranks[1]), int(ranks[2]))
            return IsObject(object=str(data["object"]), position=(x, y, z), holds=bool(data["holds"]),
                            ranks=place)
        if kind == "ids_in":
            return IdsIn(ids=tuple(str(i) for i in data["ids"]))
    except (KeyError, TypeError, ValueError) as error:
        raise RequestError(f"a stored meaning is malformed ({error}): {dict(data)}") from None
    raise RequestError(f"unknown meaning kind {kind!r}")


@dataclass(frozen=True)
class Step:
    """One applied mention: its constraint and the ids left after it."""

    constraint: Constraint
    left: frozenset[str]
    snapped: bool = False


@dataclass(frozen=True)
class Resolution:
    """The steps that applied, and the mention that would have left nothing (if any)."""

    steps: tuple[Step, ...]
    failed: Mention | None = None
    failed_constraint: Constraint | None = None
    skipped: tuple[str, ...] = ()

    def left(self, start: frozenset[str]) -> frozenset[str]:
        return self.steps[-1].left if self.steps else start


def _order(mention: Mention, asked: Question | None) -> tuple[int, int]:
    if asked is not None and (mention.feature == asked.feature or isinstance(mention.descriptor, OptionPick)):
        return (-1, mention.start)
    feature = mention.feature
    for rank, name in enumerate(FEATURE_ORDER):
        if feature == name or feature.startswith(name + ":") or feature.partition(":")[0] == name:
            return (rank, mention.start)
    return (len(FEATURE_ORDER), mention.start)


def resolve(
    mentions: Sequence[Mention], asked: Question | None, in_play: Sequence[SceneObject],
    context: FeatureContext,
) -> Resolution:
    """Apply `mentions` in order to `in_play`; stop at the first that keeps nothing."""
    by_id = {o.id: o for o in in_play}
    current = frozenset(by_id)
    start = current
    steps: list[Step] = []
    skipped: list[str] = []
    for mention in sorted(mentions, key=lambda m: _order(m, asked)):
        objects = [by_id[i] for i in sorted(current)]
        made = _constraint(mention, asked, objects, context, at_start=current == start)
        if made is None:
            skipped.append(mention.phrase)
            continue
        constraint, snapped = made
        left = constraint.apply(objects, context)
        if not left:
            return Resolution(tuple(steps), mention, constraint, tuple(skipped))
        if left == current:
            skipped.append(mention.phrase)
            continue
        steps.append(Step(constraint, left, snapped))
        current = left
    return Resolution(tuple(steps), None, None, tuple(skipped))


def _constraint(
    mention: Mention, asked: Question | None, objects: Sequence[SceneObject], context: FeatureContext,
    at_start: bool,
) -> tuple[Constraint, bool] | None:
    descriptor = mention.descriptor
    if isinstance(descriptor, OptionPick):
        if asked is None or descriptor.index >= len(asked.options):
            return None
        option = asked.options[descriptor.index]
        return Constraint(asked.feature, mention.phrase, option.meaning, mention.negated), False
    if isinstance(descriptor, RankWords):
        meaning = rank_meaning(descriptor, objects, context)
        if meaning is None:
            return None
        if (descriptor.vague and not mention.negated and at_start and asked is not None
                and asked.feature == descriptor.feature):
            picked = select(meaning, objects, context)
            holding = [o for o in asked.options if o.members & picked]
            if len(holding) == 1:
                return Constraint(asked.feature, mention.phrase, holding[0].meaning), True
        return Constraint(descriptor.feature, mention.phrase, meaning, mention.negated), False
    return Constraint(mention.feature, mention.phrase, descriptor, mention.negated), False


def rank_meaning(words: RankWords, objects: Sequence[SceneObject], context: FeatureContext) -> RankRange | None:
    """The range of levels `words` names among `objects`; None when the feature is unknown.

    A range past the levels there are is returned as an empty range (first > last), which
    selects nothing: "the third from the left" of two.
    """
    levels = ordered_levels(objects, words.feature, context)
    if levels is None:
        return None
    m = max(levels, default=-1) + 1
    if m < 1:
        return None
    first, last = _range(words, m)
    if first < 0 or last >= m or first > last:
        return RankRange(words.feature, m, m - 1, m)  # nothing
    return RankRange(words.feature, first, last, m)


def _range(words: RankWords, m: int) -> tuple[int, int]:
    if words.end == "middle":
        if words.count is not None:
            k = min(words.count, m)
            lo = (m - k) // 2
            return lo, lo + k - 1
        if m <= 2:
            return 0, m - 1  # no middle: says nothing
        return ((m - 1) // 2, (m - 1) // 2) if m % 2 else (m // 2 - 1, m // 2)
    if words.nth is not None:
        lo = words.nth - 1
        hi = (words.to_nth or words.nth) - 1
    elif words.count is not None:
        lo, hi = 0, min(words.count, m) - 1
    else:
        lo = hi = 0
    if words.end == "low":
        return lo, hi
    return m - 1 - hi, m - 1 - lo
