"""Name an object so that a person can tell which one it is ("the blue bowl").

Used for the objects that relations point to: a question "the one under X?" is only
asked when X has a name that singles it out among everything on the table.
"""

from __future__ import annotations

from whichone.features.values import FeatureContext
from whichone.scene import SceneObject

_EXTREMES = (
    ("axis:x", "leftmost", "rightmost"),
    ("axis:y", "front", "back"),
    ("layer", "bottom", "top"),
)


def referring_expression(obj: SceneObject, context: FeatureContext) -> str | None:
    """The shortest description that singles `obj` out in the scene, or None."""
    same = [o for o in context.scene.objects if o.category == obj.category]
    if len(same) == 1:
        return f"the {obj.category}"
    for name, value in sorted(obj.categorical().items(), key=lambda kv: (kv[0] != "color", kv[0])):
        if sum(1 for o in same if o.attributes.get(name) == value) == 1:
            return f"the {value} {obj.category}"
    for name, number in obj.ordinal().items():
        found = [o.ordinal().get(name) for o in same]
        numbers = sorted(v for v in found if v is not None)
        if len(numbers) != len(found) or numbers.count(number) != 1:
            continue
        words = _size_words(name, len(numbers))
        if number == numbers[0]:
            return f"the {words[0]} {obj.category}"
        if number == numbers[-1]:
            return f"the {words[1]} {obj.category}"
    for feature, low, high in _EXTREMES:
        mine = context.value(obj, feature)
        others = [context.value(o, feature) for o in same if o.id != obj.id]
        if not isinstance(mine, float) or not all(isinstance(v, float) for v in others):
            continue
        gap = context.tolerance if feature.startswith("axis:") else 0.0
        if all(mine < v - gap for v in others if isinstance(v, float)):
            return f"the {low} {obj.category}"
        if all(mine > v + gap for v in others if isinstance(v, float)):
            return f"the {high} {obj.category}"
    return None


def _size_words(attribute: str, count: int) -> tuple[str, str]:
    pairs = {
        "size": ("smaller", "larger", "smallest", "largest"),
        "height": ("shorter", "taller", "shortest", "tallest"),
        "weight": ("lighter", "heavier", "lightest", "heaviest"),
        "length": ("shorter", "longer", "shortest", "longest"),
    }
    words = pairs.get(attribute)
    if words is None:
        return (f"lowest-{attribute}", f"highest-{attribute}")
    return (words[0], words[1]) if count == 2 else (words[2], words[3])
