"""Objects named as a person would: "the blue mug", "the plum in the bottom layer, leftmost".

A description adds what sets the object apart among the others of its category: its
attribute values, then its layer, row and place from left to right, each counted in
one unit as the labels are (levels holding one object each are counted as objects, so
objects in one row are "second from the left", never "in the second column").
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

from whichone.features.question import ordered_levels
from whichone.features.values import FeatureContext
from whichone.phrasing.labels import AXES, ordinal, uses_digits
from whichone.scene import Scene, SceneObject


class ActionLike(Protocol):
    """What an action says: `action` ("move away" or "deliver") and the `object` id."""

    @property
    def action(self) -> str: ...

    @property
    def object(self) -> str: ...


_PLACE_ORDER = ("layer", "axis:y", "axis:x")


def describe(scene: Scene, target: str, among: Sequence[str], context: FeatureContext | None = None) -> str:
    """A description that singles `target` out among `among` ("the blue cup", "the plum at the top")."""
    context = context or FeatureContext(scene)
    obj = scene.get(target)
    pool: list[SceneObject] = [scene.get(i) for i in among if i in scene.by_id] or [obj]
    pool = [o for o in pool if o.category == obj.category] or [obj]
    adjectives: list[str] = []
    for name, value in sorted(obj.categorical().items(), key=lambda kv: (kv[0] != "color", kv[0])):
        if len(pool) == 1:
            break
        narrowed = [o for o in pool if o.attributes.get(name) == value]
        if len(narrowed) < len(pool):
            adjectives.append(value)
            pool = narrowed
    places: list[str] = []
    for feature in _PLACE_ORDER:
        if len(pool) == 1:
            break
        phrase = place_phrase(feature, obj, pool, context)
        if phrase is not None:
            places.append(phrase[0])
            pool = phrase[1]
    head = " ".join(["the", *adjectives, obj.category])
    if len(pool) > 1:
        return f"{head} ({obj.id})"
    return head + ("" if not places else " " + ", ".join(places))


def place_phrase(
    feature: str, obj: SceneObject, pool: Sequence[SceneObject], context: FeatureContext
) -> tuple[str, list[SceneObject]] | None:
    """Where `obj` stands along `feature` among `pool`, and the objects that phrase keeps;
    None when the feature does not tell them apart."""
    levels = ordered_levels(pool, feature, context)
    if levels is None:
        return None
    count = max(levels) + 1
    if count < 2:
        return None
    mine = levels[[o.id for o in pool].index(obj.id)]
    kept = [o for o, level in zip(pool, levels, strict=True) if level == mine]
    words = AXES[feature]
    objects = feature != "layer" and len(kept) == 1 and count == len(pool)
    digits = uses_digits(count)
    if mine == 0:
        where = words.low
    elif mine == count - 1:
        where = words.high
    elif count % 2 and mine == count // 2:
        where = "middle"
    elif mine < count - 1 - mine:
        where = f"{ordinal(mine + 1, digits)} {words.from_low}"
    else:
        where = f"{ordinal(count - mine, digits)} {words.from_high}"
    if objects:
        ends = {"axis:x": ("at the left end", "at the right end"),
                "axis:y": ("at the front", "at the back")}[feature]
        if mine in (0, count - 1):
            return ends[0 if mine == 0 else 1], kept
        return ("in the middle" if where == "middle" else where), kept
    if " from " in where:
        nth, _, side = where.partition(" from ")
        return f"in the {nth} {words.noun} from {side}", kept
    return f"in the {where} {words.noun}", kept


def action_text(
    scene: Scene, action: ActionLike, among: Sequence[str], context: FeatureContext | None = None,
    first: bool = True,
) -> str:
    """What the robot says as it acts: blockers named among everything on the table."""
    if action.action == "move away":
        everything = [o.id for o in scene.objects]
        lead = "First I'll move" if first else "Then I'll move"
        return f"{lead} {describe(scene, action.object, everything, context)} out of the way."
    return f"Here is {describe(scene, action.object, among, context)}."
