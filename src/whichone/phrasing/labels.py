"""Option labels: short English a person understands, true of exactly the option's members.

An ordered run (levels first..last of `levels` along an axis or a number) is counted in
one unit per question. When every level holds one candidate, levels are objects and the
words count objects ("second from the left", "one of the 3 largest"). Otherwise they
name the levels: columns, rows, layers, or values ("the 2 left columns", "the largest
size"). Ordinals are words up to "twentieth" and digits with the right suffix ("21st")
when a question counts more than twenty units, never both in one question.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

COLOUR = "colour"
"""The one spelling of the word people see (scene fields keep the key `color`)."""

ORDINAL_WORDS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth",
                 "ninth", "tenth", "eleventh", "twelfth", "thirteenth", "fourteenth", "fifteenth",
                 "sixteenth", "seventeenth", "eighteenth", "nineteenth", "twentieth")
WORDS_UP_TO = len(ORDINAL_WORDS)


def ordinal_digits(n: int) -> str:
    """1st, 2nd, 3rd, 4th, 11th, 12th, 13th, 21st, 22nd, 23rd, 111th."""
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return f"{n}{suffix}"


def ordinal(n: int, digits: bool = False) -> str:
    """The n-th as a word ("second"), or as digits where `digits` (or past the words)."""
    if digits or n > WORDS_UP_TO:
        return ordinal_digits(n)
    return ORDINAL_WORDS[n - 1]


def uses_digits(units: int) -> bool:
    """Whether a question counting `units` levels writes its ordinals in digits."""
    return units > WORDS_UP_TO


def join_or(words: Sequence[str]) -> str:
    if len(words) <= 1:
        return "".join(words)
    return ", ".join(words[:-1]) + " or " + words[-1]


def attribute_word(name: str) -> str:
    """How an attribute key is said: `color` -> "colour", `brand_name` -> "brand name"."""
    return COLOUR if name == "color" else name.replace("_", " ")


@dataclass(frozen=True)
class AxisWords:
    """The words of one ordered spatial feature."""

    low: str  # the single level at the low end ("leftmost")
    high: str
    pair: tuple[str, str]  # two levels in all ("left", "right")
    noun: str  # a level ("column")
    from_low: str  # counting from the low end ("from the left")
    from_high: str
    side_low: str  # several objects at the low end ("on the left")
    side_high: str
    end_low: str  # several levels at the low end ("the 2 left columns")
    end_high: str


AXES = {
    "axis:x": AxisWords("leftmost", "rightmost", ("left", "right"), "column", "from the left",
                        "from the right", "on the left", "on the right", "left", "right"),
    "axis:y": AxisWords("front", "back", ("front", "back"), "row", "from the front",
                        "from the back", "at the front", "at the back", "front", "back"),
    "layer": AxisWords("bottom", "top", ("lower", "upper"), "layer", "from the bottom",
                       "from the top", "at the bottom", "at the top", "bottom", "top"),
}


@dataclass(frozen=True)
class NumberWords:
    """The words of one numeric attribute: comparatives, superlatives, the value's noun."""

    smaller: str
    larger: str
    smallest: str
    largest: str
    medium: str
    noun: str


NUMBER_WORDS = {
    "size": NumberWords("smaller", "larger", "smallest", "largest", "medium-sized", "size"),
    "height": NumberWords("shorter", "taller", "shortest", "tallest", "medium-height", "height"),
    "weight": NumberWords("lighter", "heavier", "lightest", "heaviest", "medium-weight", "weight"),
    "length": NumberWords("shorter", "longer", "shortest", "longest", "medium-length", "length"),
    "width": NumberWords("narrower", "wider", "narrowest", "widest", "medium-width", "width"),
}


def number_words(attribute: str) -> tuple[NumberWords, bool]:
    """The attribute's words, and whether they can count objects (a plain "lowest price"
    names a value, so an attribute without its own words is always counted in values)."""
    words = NUMBER_WORDS.get(attribute)
    if words is not None:
        return words, True
    said = attribute_word(attribute)
    return NumberWords("lower", "higher", "lowest", "highest", "middle", said), False


def plural(noun: str) -> str:
    if noun.endswith(("s", "x", "ch", "sh")):
        return noun if noun.endswith("s") and not noun.endswith("ss") else noun + "es"
    if noun.endswith("y") and len(noun) > 2 and noun[-2] not in "aeiou":
        return noun[:-1] + "ies"
    return noun + "s"


def _place(first: int, last: int, levels: int) -> str:
    """Where a run sits: 'low' or 'high' end, 'middle' (symmetric), or 'inside' nearer
    the low ('inside-low') or the high end."""
    if first == 0:
        return "low"
    if last == levels - 1:
        return "high"
    if first == levels - 1 - last:
        return "middle"
    return "inside-low" if first < levels - 1 - last else "inside-high"


def _range_words(first: int, last: int, levels: int, digits: bool) -> tuple[str, bool]:
    """'second or third' / 'second to fourth' counted from the nearer end, and whether
    counted from the low end."""
    from_low = first <= levels - 1 - last
    lo, hi = (first + 1, last + 1) if from_low else (levels - last, levels - first)
    link = "or" if hi == lo + 1 else "to"
    return f"{ordinal(lo, digits)} {link} {ordinal(hi, digits)}", from_low


def axis_run_label(feature: str, first: int, last: int, levels: int, objects: bool) -> str:
    """Label for levels first..last of an axis. `objects`: every level in the question is
    one candidate, so the words count objects; otherwise they count columns, rows or
    layers (a layer is always named as one)."""
    words = AXES[feature]
    objects = objects and feature != "layer"
    digits = uses_digits(levels)
    span = last - first + 1
    place = _place(first, last, levels)
    noun = words.noun
    if span == 1:
        if levels == 2:
            word = words.pair[first]
            return word if objects else f"{word} {noun}"
        if place in ("low", "high", "middle"):
            word = {"low": words.low, "high": words.high, "middle": "middle"}[place]
            return word if objects else f"{word} {noun}"
        if place == "inside-low":
            nth, side = ordinal(first + 1, digits), words.from_low
        else:
            nth, side = ordinal(levels - last, digits), words.from_high
        return f"{nth} {side}" if objects else f"{nth} {noun} {side}"
    if place in ("low", "high"):
        if objects:
            return f"one of the {span} {words.side_low if place == 'low' else words.side_high}"
        return f"the {span} {words.end_low if place == 'low' else words.end_high} {plural(noun)}"
    if place == "middle":
        return f"one of the middle {span}" if objects else f"the middle {span} {plural(noun)}"
    said, from_low = _range_words(first, last, levels, digits)
    side = words.from_low if from_low else words.from_high
    if objects:
        return f"{said} {side}"
    return f"the {said} {noun if span == 2 else plural(noun)} {side}"


def number_run_label(attribute: str, first: int, last: int, levels: int, objects: bool) -> str:
    """Label for values first..last (ranked low to high) of a numeric attribute.

    `objects`: every candidate has its own value, so the words count objects ("the 2nd
    smallest", "one of the 3 largest"); otherwise they name values ("the largest size",
    "one of the 2 smallest sizes")."""
    words, can_count = number_words(attribute)
    objects = objects and can_count
    digits = uses_digits(levels)
    span = last - first + 1
    place = _place(first, last, levels)
    noun = "" if objects else f" {words.noun}"
    nouns = "" if objects else f" {plural(words.noun)}"
    article = "" if objects else "the "
    if span == 1:
        if levels == 2:
            return f"{article}{(words.smaller, words.larger)[first]}{noun}"
        if place == "low":
            return f"{article}{words.smallest}{noun}"
        if place == "high":
            return f"{article}{words.largest}{noun}"
        if place == "middle" and levels == 3:
            return words.medium if objects else f"the middle{noun}"
        if first <= levels - 1 - last:
            return f"{article}{ordinal(first + 1, digits)} {words.smallest}{noun}"
        return f"{article}{ordinal(levels - last, digits)} {words.largest}{noun}"
    if place == "low":
        return f"one of the {span} {words.smallest}{nouns}"
    if place == "high":
        return f"one of the {span} {words.largest}{nouns}"
    if place == "middle":
        return f"one of the middle {span}{nouns}"
    said, from_low = _range_words(first, last, levels, digits)
    end = words.smallest if from_low else words.largest
    return f"{article}{said} {end}{noun if span == 2 else nouns}"


def other_label(feature: str) -> str:
    """The option that holds every value not named by the others."""
    if feature == "category":
        return "something else"
    if feature == "support":
        return "somewhere else"
    if feature == "region":
        return "another part of the table"
    if feature == "basic_color":
        return f"another {COLOUR}"
    name = feature.partition(":")[2] or feature
    return f"another {attribute_word(name)}"
