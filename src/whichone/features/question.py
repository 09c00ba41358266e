"""Questions and their options, with each option's meaning kept as data.

An option's `meaning` says which objects it picks *relative to the candidates in
play* (a colour value, a range of ranks along an axis, a relation to a named
object), so the simulated user and the scorer can evaluate it on ground truth,
not only on the robot's own ids.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Literal

from whichone.features.levels import cluster_levels
from whichone.features.values import FeatureContext
from whichone.scene import SceneObject


@dataclass(frozen=True)
class ValueIn:
    """Objects whose value of `feature` is one of `values` (category, colour, region...)."""

    feature: str
    values: tuple[str, ...]
    kind: Literal["value_in"] = "value_in"


@dataclass(frozen=True)
class RankRange:
    """Objects on levels first..last (0-based) of the `levels` levels of an ordered feature."""

    feature: str
    first: int
    last: int
    levels: int
    kind: Literal["rank_range"] = "rank_range"


@dataclass(frozen=True)
class Related:
    """Objects that are (holds) or are not (not holds) `relation` to `anchor`."""

    relation: Literal["under", "next_to"]
    anchor: str
    holds: bool
    anchor_category: str | None = None  # finds the anchor where its id means nothing
    kind: Literal["related"] = "related"


@dataclass(frozen=True)
class IsObject:
    """The object pointed at (holds) or every other one.

    Where the id means nothing (the robot read the scene from text, the truth has other
    ids), `ranks` finds it: its level along x, y and layer among the candidates in play.
    """

    object: str
    position: tuple[float, float, float]
    holds: bool
    ranks: tuple[int, int, int] | None = None
    kind: Literal["is_object"] = "is_object"


@dataclass(frozen=True)
class IdsIn:
    """Objects whose id is listed: options a language model wrote as lists of object ids."""

    ids: tuple[str, ...]
    kind: Literal["ids_in"] = "ids_in"


Meaning = ValueIn | RankRange | Related | IsObject | IdsIn


@dataclass(frozen=True)
class Option:
    """One possible answer: its label, the candidates it keeps, and what it means."""

    label: str
    members: frozenset[str]
    meaning: Meaning


@dataclass(frozen=True)
class Question:
    """One feature, 2..k options that partition the candidates in play."""

    feature: str
    text: str
    options: tuple[Option, ...]

    @property
    def candidates(self) -> frozenset[str]:
        return frozenset().union(*(o.members for o in self.options))


def ordered_levels(
    objects: Sequence[SceneObject], feature: str, context: FeatureContext
) -> list[int] | None:
    """Level of each object along an ordered feature, or None if one lacks a value."""
    values: list[float] = []
    for obj in objects:
        value = context.value(obj, feature)
        if value is None or isinstance(value, str):
            return None
        values.append(value)
    tolerance = context.tolerance if feature.startswith("axis:") else None
    return cluster_levels(values, tolerance)


def select(meaning: Meaning, in_play: Iterable[SceneObject], context: FeatureContext, *,
           foreign: bool = False) -> frozenset[str]:
    """The ids among `in_play` that `meaning` picks, computed relative to them.

    `foreign`: the meaning was made on another reading of the scene (the robot read it from
    text; these are the ground truth's objects), so its object ids mean nothing here: what
    was pointed at is found by its place, an anchor by its category, and a list of ids
    cannot be evaluated at all.
    """
    objects = list(in_play)
    if isinstance(meaning, ValueIn):
        wanted = set(meaning.values)
        if foreign:
            return frozenset(o.id for o in objects if wanted & _names(o, meaning.feature, context))
        return frozenset(o.id for o in objects if context.value(o, meaning.feature) in wanted)
    if isinstance(meaning, RankRange):
        levels = ordered_levels(objects, meaning.feature, context)
        if levels is None or max(levels, default=-1) + 1 != meaning.levels:
            return frozenset()  # the scene in play does not have that many levels
        return frozenset(
            o.id for o, lv in zip(objects, levels, strict=True) if meaning.first <= lv <= meaning.last
        )
    if isinstance(meaning, Related):
        anchor = _anchor(meaning, context, foreign)
        if anchor is None:
            return frozenset()
        test = context.under if meaning.relation == "under" else context.next_to
        return frozenset(o.id for o in objects if test(o, anchor) == meaning.holds)
    if isinstance(meaning, IdsIn):
        if foreign:
            return frozenset()
        listed = set(meaning.ids)
        return frozenset(o.id for o in objects if o.id in listed)
    if not foreign:
        if meaning.holds:
            return frozenset(o.id for o in objects if o.id == meaning.object)
        return frozenset(o.id for o in objects if o.id != meaning.object)
    pointed = set()
    if meaning.ranks is not None:
        pointed = {o.id for o, ranks in zip(objects, point_ranks(objects, context), strict=True)
                   if ranks == meaning.ranks}
    if len(pointed) != 1:
        return frozenset()  # the place pointed at holds no single object here
    if meaning.holds:
        return frozenset(pointed)
    return frozenset(o.id for o in objects if o.id not in pointed)


def other_names(obj: SceneObject) -> set[str]:
    """The names a container of something uncounted answers to besides its category. It is
    one object with two names, written either way in scene files (`category: jar,
    contents: honey` or `category: honey, container: jar`), so "the jar" and "the honey"
    both pick it, whichever way each reading wrote it."""
    return {v for k in ("contents", "container") if isinstance(v := obj.attributes.get(k), str)}


def _names(obj: SceneObject, feature: str, context: FeatureContext) -> set[object]:
    """The values `obj` answers to on `feature`, read on another reading of the scene."""
    value = context.value(obj, feature)
    names: set[object] = {value} if value is not None else set()
    container, contents = obj.attributes.get("container"), obj.attributes.get("contents")
    if feature == "category":
        names |= other_names(obj)
    elif isinstance({"attr:contents": container, "attr:container": contents}.get(feature), str):
        names.add(obj.category)  # the category names the other half of the pair
    return names


def _anchor(meaning: Related, context: FeatureContext, foreign: bool) -> SceneObject | None:
    if not foreign:
        return context.scene.by_id.get(meaning.anchor)
    same = [o for o in context.scene.objects if o.category == meaning.anchor_category]
    return same[0] if len(same) == 1 else None


POINT_AXES = ("axis:x", "axis:y", "layer")


def point_ranks(objects: Sequence[SceneObject], context: FeatureContext) -> list[tuple[int, int, int]]:
    """Each object's level along x, y and layer among `objects`: where it stands."""
    columns = [ordered_levels(objects, axis, context) or [0] * len(objects) for axis in POINT_AXES]
    return [(x, y, z) for x, y, z in zip(*columns, strict=True)]
