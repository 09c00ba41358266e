"""Short labels a person understands, for options and questions.

Labels are plain, template-made English; the dialogue layer may rephrase them. An
ordered run is named by its end ("leftmost", "the 2 on the right"), its place
("second from the front") or the middle ("middle layer").
"""

from __future__ import annotations

from collections.abc import Sequence

ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth",
            "tenth")

# feature -> (low end, high end, level noun, counted from low, counted from high)
AXES = {
    "axis:x": ("leftmost", "rightmost", "column", "from the left", "from the right"),
    "axis:y": ("front", "back", "row", "from the front", "from the back"),
    "layer": ("bottom", "top", "layer", "from the bottom", "from the top"),
}
AXIS_PAIRS = {"axis:x": ("left", "right"), "axis:y": ("front", "back"), "layer": ("lower", "upper")}
AXIS_SIDES = {"axis:x": ("on the left", "on the right"), "axis:y": ("at the front", "at the back"),
              "layer": ("at the bottom", "at the top")}
QUESTION_NOUN = {"axis:x": "Which one from left to right", "axis:y": "Which row",
                 "layer": "Which layer"}

ORDINAL_WORDS = {
    "size": ("smaller", "larger", "smallest", "largest", "medium-sized"),
    "height": ("shorter", "taller", "shortest", "tallest", "medium-height"),
    "weight": ("lighter", "heavier", "lightest", "heaviest", "medium-weight"),
    "length": ("shorter", "longer", "shortest", "longest", "medium-length"),
    "width": ("narrower", "wider", "narrowest", "widest", "medium-width"),
}


def ordinal(n: int) -> str:
    return ORDINALS[n - 1] if n <= len(ORDINALS) else f"{n}th"


def join_or(words: Sequence[str]) -> str:
    if len(words) <= 1:
        return "".join(words)
    return ", ".join(words[:-1]) + " or " + words[-1]


def axis_run_label(feature: str, first: int, last: int, levels: int, grouped: bool) -> str:
    """Label for levels first..last of an axis; `grouped` when a level holds several objects."""
    low, high, noun, from_low, from_high = AXES[feature]
    span = last - first + 1
    if span == 1:
        if levels == 2:
            word = AXIS_PAIRS[feature][first] if feature != "axis:y" else (low, high)[first]
        elif first == 0:
            word = low
        elif last == levels - 1:
            word = high
        elif first == levels - 1 - last:
            word = "middle"
        elif first < levels - 1 - last:
            word = f"{ordinal(first + 1)} {from_low}"
        else:
            word = f"{ordinal(levels - last)} {from_high}"
        if grouped or feature == "layer":
            if " from " in word:
                head, _, tail = word.partition(" from ")
                return f"{head} {noun} from {tail}"
            return f"{word} {noun}"
        return word
    if first == 0 or last == levels - 1:
        side_low, side_high = AXIS_SIDES[feature]
        side = side_low if first == 0 else side_high
        if grouped or feature == "layer":
            end = (low if first == 0 else high) if feature != "axis:x" else (
                "left" if first == 0 else "right")
            return f"the {span} {end} {noun}s"
        return f"one of the {span} {side}"
    if first == levels - 1 - last:
        return f"the middle {span} {noun}s" if grouped else f"one of the middle {span}"
    return (f"{noun}s {first + 1} to {last + 1} {from_low}" if grouped
            else f"{ordinal(first + 1)} to {ordinal(last + 1)} {from_low}")


def ordinal_run_label(attribute: str, first: int, last: int, levels: int) -> str:
    """Label for the values first..last (ranked low to high) of a numeric attribute."""
    words = ORDINAL_WORDS.get(attribute)
    low2, high2, low3, high3, middle = words or (
        f"lower {attribute}", f"higher {attribute}", f"lowest {attribute}",
        f"highest {attribute}", f"middle {attribute}")
    span = last - first + 1
    if span == 1:
        if levels == 2:
            return (low2, high2)[first]
        if first == 0:
            return low3
        if last == levels - 1:
            return high3
        if first == levels - 1 - last:
            return middle
        if first < levels - 1 - last:
            return f"{ordinal(first + 1)} {low3}"
        return f"{ordinal(levels - last)} {high3}"
    if first == 0:
        return f"one of the {span} {low3}"
    if last == levels - 1:
        return f"one of the {span} {high3}"
    if first == levels - 1 - last:
        return f"one of the middle {span}"
    return f"{ordinal(first + 1)} to {ordinal(last + 1)} {low3}"


def other_label(feature: str) -> str:
    if feature == "category":
        return "something else"
    if feature in ("support",):
        return "somewhere else"
    if feature == "region":
        return "another part of the table"
    name = feature.partition(":")[2] or feature.replace("_", " ")
    return f"another {name.replace('_', ' ')}"
