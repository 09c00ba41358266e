"""Name an object so that a person can tell which one it is ("the blue bowl").

Used for the objects that relations point to: a question "the one under X?" is only
asked when X has a name that singles it out among everything on the table. A `Namer`
counts what it needs once per scene, so naming every object of a large scene is cheap.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from collections import Counter, defaultdict

from whichone.features.values import FeatureContext
from whichone.scene import SceneObject

_EXTREMES = (
    ("axis:x", "leftmost", "rightmost"),
    ("axis:y", "front", "back"),
    ("layer", "bottom", "top"),
)
_SIZE_WORDS = {
    "size": ("smaller", "larger", "smallest", "largest"),
    "height": ("shorter", "taller", "shortest", "tallest"),
    "weight": ("lighter", "heavier", "lightest", "heaviest"),
    "length": ("shorter", "longer", "shortest", "longest"),
}


class Namer:
    """Shortest distinguishing descriptions for the objects of one scene."""

    def __init__(self, context: FeatureContext) -> None:
        self.context = context
        self._same: dict[str, list[SceneObject]] = defaultdict(list)
        for obj in context.scene.objects:
            self._same[obj.category].append(obj)
        self._counts: dict[tuple[str, str], Counter[str]] = {}
        self._sorted: dict[tuple[str, str], list[float] | None] = {}

    def _value_counts(self, category: str, name: str) -> Counter[str]:
        key = (category, name)
        if key not in self._counts:
            self._counts[key] = Counter(
                v for o in self._same[category] if isinstance(v := o.attributes.get(name), str))
        return self._counts[key]

    def _numbers(self, category: str, feature: str) -> list[float] | None:
        """Sorted values of an ordered feature over the category; None if one lacks it."""
        key = (category, feature)
        if key not in self._sorted:
            values = []
            for o in self._same[category]:
                value = (o.ordinal().get(feature[8:]) if feature.startswith("ordinal:")
                         else self.context.value(o, feature))
                if not isinstance(value, float):
                    self._sorted[key] = None
                    return None
                values.append(value)
            self._sorted[key] = sorted(values)
        return self._sorted[key]

    def name(self, obj: SceneObject) -> str | None:
        """The shortest description that singles `obj` out in the scene, or None."""
        same = self._same[obj.category]
        if len(same) == 1:
            return f"the {obj.category}"
        for name, value in sorted(obj.categorical().items(), key=lambda kv: (kv[0] != "color", kv[0])):
            if self._value_counts(obj.category, name)[value] == 1:
                return f"the {value} {obj.category}"
        for name, number in obj.ordinal().items():
            numbers = self._numbers(obj.category, f"ordinal:{name}")
            if numbers is None or numbers.count(number) != 1:
                continue
            words = _size_words(name, len(numbers))
            if number == numbers[0]:
                return f"the {words[0]} {obj.category}"
            if number == numbers[-1]:
                return f"the {words[1]} {obj.category}"
        for feature, low, high in _EXTREMES:
            mine = self.context.value(obj, feature)
            numbers = self._numbers(obj.category, feature)
            if not isinstance(mine, float) or numbers is None:
                continue
            gap = self.context.tolerance if feature.startswith("axis:") else 0.0
            # Unique extreme: every other value is beyond the tolerance from it.
            if numbers[0] == mine and bisect_right(numbers, mine + gap) == 1:
                return f"the {low} {obj.category}"
            if numbers[-1] == mine and bisect_left(numbers, mine - gap) == len(numbers) - 1:
                return f"the {high} {obj.category}"
        return None


def referring_expression(obj: SceneObject, context: FeatureContext) -> str | None:
    """One-off naming; build a `Namer` to name many objects of one scene."""
    return Namer(context).name(obj)


def _size_words(attribute: str, count: int) -> tuple[str, str]:
    words = _SIZE_WORDS.get(attribute)
    if words is None:
        return (f"lowest-{attribute}", f"highest-{attribute}")
    return (words[0], words[1]) if count == 2 else (words[2], words[3])
