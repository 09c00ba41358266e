"""The small word lists the request grounder reads requests with.

Function words, lead-ins, plurals, synonyms, and the adjectives and phrases that select
by position, by an ordinal attribute or by a known attribute kind. What things *are*
(food, drinks, things to write with...) lives in `whichone.language.grounding.concepts`.
Everything here is data plus tiny pure lookups; matching happens in the grounder.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Literal

Axis = Literal["x", "y", "z"]
Direction = Literal["min", "max"]


def words(text: str) -> frozenset[str]:
    """The space-separated words of `text`, as a set (keeps the tables below short)."""
    return frozenset(text.split())


def phrases(text: str) -> frozenset[str]:
    """The comma-separated phrases of `text`, stripped ('box cutter, utility knife')."""
    return frozenset(p.strip() for p in text.split(",") if p.strip())


LEAD_VERBS = words(
    "bring give hand get fetch grab pass pick find show take point fetch bring hand want need like have"
)
LEAD_FILLERS = words(
    "please can could would will you kindly robot hey ok okay me us i i'd id i'm im would "
    "like love looking for up over out here just maybe"
)
TRAILERS = (
    "for me",
    "for us",
    "please",
    "thanks",
    "thank you",
    "now",
    "over here",
    "if you can",
    "quickly",
)

DETERMINERS = words(
    "a an the that this these those some any my your our their its his her another each every all both either"
)
NUMBER_WORDS = words(
    "one two three four five six seven eight nine ten eleven twelve dozen couple pair few several"
)
VAGUE_HEADS = words(
    "something anything thing things stuff item items object objects one ones it them everything"
)
"""Heads that name no kind: every object fits until a modifier narrows it."""
UNRESOLVABLE = words("other same usual last previous")
"""Words that refer to the conversation so far, which the grounder does not see."""

IRREGULAR_PLURALS = {
    "knives": "knife", "leaves": "leaf", "loaves": "loaf", "halves": "half", "shelves": "shelf",
    "mice": "mouse", "teeth": "tooth", "feet": "foot", "geese": "goose", "children": "child",
    "people": "person", "men": "man", "women": "woman", "dice": "die", "potatoes": "potato",
    "tomatoes": "tomato", "mangoes": "mango", "cookies": "cookie", "pies": "pie", "ties": "tie",
}  # fmt: skip


def word_forms(word: str) -> frozenset[str]:
    """The word and the singulars it may be a plural of ('glasses' -> glasses, glass)."""
    forms = {word}
    if word in IRREGULAR_PLURALS:
        forms.add(IRREGULAR_PLURALS[word])
    elif len(word) > 3 and word.endswith("ies"):
        forms.add(word[:-3] + "y")
    elif len(word) > 3 and re.search(r"(ch|sh|ss|x|z|o)es$", word):
        forms.update({word[:-2], word[:-1]})
    elif len(word) > 2 and word.endswith("s") and not word.endswith("ss"):
        forms.add(word[:-1])
    return frozenset(forms)


def singular(word: str) -> str:
    """The shortest singular form: a canonical key for comparing category words."""
    return min(word_forms(word), key=lambda w: (len(w), w))


SYNONYMS = (
    ("cola", "coke", "soda", "pop", "soft drink", "fizzy drink"),
    ("chocolate bar", "candy bar", "chocolate"),
    ("box cutter", "boxcutter", "utility knife", "stanley knife", "carton cutter"),
    ("cup", "teacup"),
    ("mug", "coffee mug"),
    ("glass", "tumbler"),
    ("pen", "ballpoint", "ballpoint pen", "biro"),
    ("marker", "felt tip", "felt-tip pen", "sharpie"),
    ("block", "cube", "brick"),
    ("toothbrush", "tooth brush"),
    ("phone", "cellphone", "cell phone", "mobile phone", "smartphone", "mobile"),
    ("remote", "remote control", "tv remote", "clicker"),
    ("notebook", "notepad", "exercise book"),
    ("sofa", "couch"),
    ("bin", "trash can", "wastebasket", "garbage can"),
    ("yogurt", "yoghurt"),
    ("doughnut", "donut"),
    ("cookie", "biscuit"),
    ("sweet", "candy"),
    ("water bottle", "bottle of water"),
    ("toy car", "car"),
)  # fmt: skip
"""Groups of names a person uses for the same kind of object."""


def synonym_keys(phrase: str) -> frozenset[str]:
    """Canonical keys of every synonym group `phrase` belongs to (plural forms reduced)."""
    key = phrase_key(phrase)
    return frozenset(group[0] for group in SYNONYMS if key in {phrase_key(p) for p in group})


def phrase_key(phrase: str) -> str:
    """Lower case, hyphens as spaces, the last word singular: 'Chocolate-Bars' -> 'chocolate bar'."""
    words = phrase.lower().replace("-", " ").split()
    if not words:
        return ""
    return " ".join([*words[:-1], singular(words[-1])])


@dataclass(frozen=True)
class OrdinalWord:
    """An adjective that compares an ordinal attribute: `keys` in order of preference."""

    keys: tuple[str, ...]
    direction: Direction
    degree: Literal["positive", "comparative", "superlative"]


def _ordinal_family(keys: tuple[str, ...], direction: Direction, words: str) -> dict[str, OrdinalWord]:
    """`words`: positive forms, then comparative and superlative ones after '|'."""
    positive, comparative, superlative = (part.split() for part in words.split("|"))
    table = {w: OrdinalWord(keys, direction, "positive") for w in positive}
    table.update({w: OrdinalWord(keys, direction, "comparative") for w in comparative})
    table.update({w: OrdinalWord(keys, direction, "superlative") for w in superlative})
    return table


ORDINAL_WORDS: dict[str, OrdinalWord] = {
    **_ordinal_family(("size", "volume"), "max", "big large huge giant|bigger larger|biggest largest"),
    **_ordinal_family(
        ("size", "volume"), "min", "small little tiny mini|smaller littler|smallest littlest tiniest"
    ),
    **_ordinal_family(("height", "size"), "max", "tall|taller|tallest"),
    **_ordinal_family(("height", "length", "size"), "min", "short|shorter|shortest"),
    **_ordinal_family(("length", "size"), "max", "long|longer|longest"),
    **_ordinal_family(("weight", "size"), "max", "heavy|heavier|heaviest"),
    **_ordinal_family(("width", "size"), "max", "wide broad|wider broader|widest broadest"),
    **_ordinal_family(("width", "size"), "min", "narrow thin|narrower thinner|narrowest thinnest"),
}
"""Relative words: compared among the candidates, as docs/scenes.md says numbers are."""

POSITION_WORDS: dict[str, tuple[Axis, Direction]] = {
    **dict.fromkeys(("leftmost", "left", "left-hand", "left-most"), ("x", "min")),
    **dict.fromkeys(("rightmost", "right", "right-hand", "right-most"), ("x", "max")),
    **dict.fromkeys(("front", "frontmost", "nearest", "closest", "near", "nearer", "closer"), ("y", "min")),
    **dict.fromkeys(("back", "rear", "rearmost", "backmost", "furthest", "farthest", "far"), ("y", "max")),
    **dict.fromkeys(("top", "topmost", "upper", "uppermost", "highest", "higher"), ("z", "max")),
    **dict.fromkeys(("bottom", "bottommost", "lowest", "lower", "undermost"), ("z", "min")),
}  # fmt: skip
"""Adjectives that pick the extreme row, column or layer among the candidates."""
MIDDLE_WORDS = frozenset(("middle", "center", "centre", "central", "centermost", "centremost"))
POSITION_PHRASES: dict[str, tuple[Axis, Direction] | None] = {
    "on the left": ("x", "min"), "to the left": ("x", "min"), "at the left": ("x", "min"),
    "on the far left": ("x", "min"), "on the right": ("x", "max"), "to the right": ("x", "max"),
    "at the right": ("x", "max"), "on the far right": ("x", "max"),
    "at the front": ("y", "min"), "in front": ("y", "min"), "in the front": ("y", "min"),
    "closest to me": ("y", "min"), "nearest to me": ("y", "min"), "nearest me": ("y", "min"),
    "closest to you": ("y", "min"), "nearest you": ("y", "min"),
    "at the back": ("y", "max"), "in the back": ("y", "max"), "at the rear": ("y", "max"),
    "furthest from me": ("y", "max"), "farthest from me": ("y", "max"), "furthest away": ("y", "max"),
    "farthest away": ("y", "max"), "at the far end": ("y", "max"),
    "on top": ("z", "max"), "at the top": ("z", "max"), "on the top": ("z", "max"),
    "at the bottom": ("z", "min"), "on the bottom": ("z", "min"), "underneath": ("z", "min"),
    "in the middle": None, "in the center": None, "in the centre": None, "at the center": None,
}  # fmt: skip
"""Phrases after the noun that pick an extreme (None: the middle)."""
ORDINALS = {
    "first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7,
    "eighth": 8, "ninth": 9, "tenth": 10, "1st": 1, "2nd": 2, "3rd": 3, "4th": 4, "5th": 5,
}  # fmt: skip
FROM_SIDES: dict[str, tuple[Axis, Direction]] = {
    "left": ("x", "min"), "right": ("x", "max"), "front": ("y", "min"), "back": ("y", "max"),
    "top": ("z", "max"), "bottom": ("z", "min"), "near side": ("y", "min"), "far side": ("y", "max"),
}  # fmt: skip
"""'second from the left': the side counting starts from."""

ATTRIBUTE_KINDS: dict[str, tuple[str, ...]] = {
    "color": ("color", "colour"),
    "material": ("material",),
    "state": ("state", "condition"),
    "pattern": ("pattern",),
}
"""Keys a known adjective's attribute is filed under in scene files."""
MATERIAL_ADJECTIVES = {
    "wooden": "wood", "wood": "wood", "metal": "metal", "metallic": "metal", "steel": "steel",
    "plastic": "plastic", "glass": "glass", "paper": "paper", "cardboard": "cardboard",
    "ceramic": "ceramic", "porcelain": "porcelain", "leather": "leather", "cotton": "cotton",
    "woollen": "wool", "woolen": "wool", "wool": "wool", "silver": "silver", "golden": "gold",
    "gold": "gold", "rubber": "rubber", "stone": "stone", "iron": "iron", "copper": "copper",
    "aluminium": "aluminium", "aluminum": "aluminium", "brass": "brass", "clay": "clay",
    "glazed": "ceramic", "stainless": "steel",
}  # fmt: skip
STATE_ADJECTIVES = words("open closed empty full hot cold warm clean dirty ripe fresh new old broken wet dry")
PATTERN_ADJECTIVES = words("striped spotted dotted plain checked patterned")

PREPOSITIONS: dict[str, str] = {
    "in": "in", "inside": "in", "into": "in", "within": "in",
    "on": "on", "onto": "on", "upon": "on", "atop": "on", "on top of": "on",
    "under": "under", "underneath": "under", "beneath": "under", "below": "under",
    "above": "above", "over": "above",
    "with": "has", "containing": "has", "holding": "has", "carrying": "has", "without": "has-not",
    "next to": "near", "beside": "near", "near": "near", "by": "near", "close to": "near",
    "alongside": "near", "nearest to": "near", "closest to": "near",
    "behind": "behind", "in front of": "front-of", "left of": "left-of", "to the left of": "left-of",
    "right of": "right-of", "to the right of": "right-of",
}  # fmt: skip
"""Relations to another object, by the words that introduce them."""
EXCLUSIONS = ("but not", "except for", "except", "other than", "apart from", "excluding", "but", "not")
RELATIVE_PRONOUNS = frozenset(("that", "which", "who", "whose"))
COPULAS = words(
    "is are was were be 's does do did has have had can could will would should might may "
    "comes come sits sit lies lie stands stand goes go tastes taste looks look "
    "contains contain holds hold"
)
NEGATIONS = frozenset(("not", "no", "never", "n't", "isnt", "doesnt", "dont", "arent"))
PRONOUNS = frozenset(("i", "you", "we", "one", "someone", "somebody", "they", "he", "she"))
MADE_OF = ("made of", "made from", "made out of")


def tokens(text: str) -> list[str]:
    """Lower-case words; contractions split so 'doesn't' reads as 'does not'."""
    text = text.lower().replace("’", "'")
    text = re.sub(r"n't\b", " not", text)
    text = re.sub(r"\bcannot\b", "can not", text)
    text = re.sub(r"'(s|re|m|d|ll|ve)\b", r" '\1", text)
    return re.findall(r"[a-z0-9]+(?:[-'][a-z0-9]+)*|'[a-z]+", text)
