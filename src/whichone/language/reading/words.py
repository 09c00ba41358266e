"""The closed word classes the scene reader knows; every other word may name an object.

Adjectives map to an attribute (`color`, `size`, `material`, `pattern`, `state`, `shape`,
`flavor`); size words are ordinal (docs/scenes.md: numbers compare only relatively). Words
not listed here are read as nouns where a noun can stand, so a category needs no list.
(The request grounder keeps its own lists in `whichone.language.lexicon`.)
"""

from __future__ import annotations

from whichone.features.colors import BASIC_COLORS
from whichone.language.reading.wordlists import mapping, words

COLORS = frozenset(BASIC_COLORS) | words("colors")
COLOR_SHADES = frozenset({"light", "dark", "pale", "bright", "deep"})
"""Words that modify a following colour word ("light blue")."""

SIZE_WORDS = {k: int(v) for k, v in mapping("sizes").items()}
COMPARATIVES = frozenset(k for k in SIZE_WORDS if k.endswith(("er", "est")))
"""Size words that compare ("taller", "the smallest"): a rank, never a word of its own."""
"""Size words on one ordinal scale: only their order matters."""

ORDINAL_KEYS = frozenset({"size", "height", "length", "width", "weight"})
"""Attributes whose values are numbers (compared only relatively)."""

_MATERIALS = mapping("materials")
_PATTERNS = words("patterns")
_STATES = words("states")
_SHAPES = words("shapes")
FLAVORS = words("flavors")
"""Read as a flavour only before another noun ("a strawberry yogurt"; "a strawberry" is fruit)."""

SAMENESS = frozenset({"identical", "same", "similar", "matching", "alike"})
DIFFERENCE = frozenset({"different", "various", "varying", "distinct"})

ATTRIBUTE_NOUNS = {
    "size": "size", "sizes": "size", "colour": "color", "colours": "color", "color": "color",
    "colors": "color", "height": "size", "heights": "size", "material": "material", "materials": "material",
    "shape": "shape", "shapes": "shape", "pattern": "pattern", "patterns": "pattern", "brand": "brand",
    "brands": "brand", "flavour": "flavor", "flavours": "flavor", "flavor": "flavor", "flavors": "flavor",
    "length": "length", "lengths": "length", "width": "width", "widths": "width",
}  # fmt: skip

FILLERS = words("fillers")
"""Words that carry no scene fact here (verbs of position, fillers); read and dropped."""

HOLD_VERBS = frozenset({"holds", "hold", "holding", "contains", "contain", "containing", "has", "have"})
"""'A bowl holds three apples': the object after the verb is inside the subject."""

VAGUE_COUNTS = frozenset({"several", "many", "few", "various", "numerous", "lots", "plenty"})
TABLE_WORDS = frozenset({"table", "desk", "counter", "tabletop", "worktop", "surface", "floor", "bench",
                         "workbench", "shelf", "countertop"})
PAIRED_NOUNS = frozenset({"scissors", "glasses", "pliers", "tongs", "tweezers", "trousers", "jeans", "shorts",
                          "goggles", "headphones", "earphones", "earbuds", "binoculars", "clippers",
                          "secateurs", "shears", "spectacles", "sunglasses", "pyjamas", "pajamas", "tights",
                          "leggings", "snips", "nutcrackers", "pincers", "protectors", "earmuffs"})  # fmt: skip
"""One object, plural in form: 'a pair of scissors' is one object."""

_IRREGULAR = mapping("irregular_plurals")
_NOT_PLURAL = frozenset(
    {"glass", "grass", "bus", "lens", "cactus", "asparagus", "hummus", "chess", "dress", "news"}
)


def attribute_of(word: str) -> tuple[str, str] | None:
    """The (attribute, value) an adjective gives, or None when it is not one we know."""
    if word in COLORS:
        return ("color", "grey" if word == "gray" else word)
    if word in SIZE_WORDS:
        return ("size", word)
    if word in _MATERIALS:
        return ("material", _MATERIALS[word])
    if word in _PATTERNS:
        return ("pattern", word)
    if word in _STATES:
        return ("state", word)
    if " " in word and (state := _state_phrase(word)) is not None:
        return ("state", state)
    if " and " in word and _flavour_pair(word):
        return ("flavor", word)  # "salt and vinegar", merged by `whichone.language.reading.phrasal`
    if word in _SHAPES:
        return ("shape", word)
    return None


def _flavour_pair(text: str) -> bool:
    from whichone.language.reading.phrasal import flavour_pair

    return flavour_pair(text)


def _state_phrase(text: str) -> str | None:
    """'switched on' -> 'on': a state said in several words (`whichone.language.reading.phrasal`)."""
    from whichone.language.reading.phrasal import state_of

    return state_of(text)


def is_material_noun(word: str) -> bool:
    """A material that is also an object when it ends a noun phrase ('a glass')."""
    return word in {"glass", "paper", "stone", "tin", "marble"}


ADJECTIVE_SUFFIXES = ("ful", "ous", "ish", "less", "able", "ible", "ive", "ed")
"""An unknown word with one of these endings before a noun is read as an adjective."""


def looks_like_adjective(word: str) -> bool:
    return len(word) > 4 and word.endswith(ADJECTIVE_SUFFIXES)


def ordinal_value(key: str, text: str) -> float | None:
    """The number an ordinal attribute's value stands for ('large' -> 4, '3' -> 3), or None."""
    if key not in ORDINAL_KEYS:
        return None
    if text in SIZE_WORDS:
        return float(SIZE_WORDS[text])
    try:
        return float(text)
    except ValueError:
        return None


def is_plural(word: str) -> bool:
    return singular(word) != word


def singular(word: str) -> str:
    """The singular of an English noun, by rule plus a list of exceptions."""
    if word in _IRREGULAR:
        return _IRREGULAR[word]
    if word in _NOT_PLURAL or len(word) < 3 or word.endswith(("ss", "us", "is")):
        return word
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "xes", "zes", "sses")):
        return word[:-2]
    if word.endswith("s"):
        return word[:-1]
    return word


def plural(word: str) -> str:
    """The plural of a noun phrase's last word, for messages ('cup' -> 'cups')."""
    head, _, last = word.rpartition(" ")
    prefix = head + " " if head else ""
    for many, one in _IRREGULAR.items():
        if one == last:
            return prefix + many
    if last in PAIRED_NOUNS or is_plural(last):
        return word
    if last.endswith("y") and len(last) > 2 and last[-2] not in "aeiou":
        return prefix + last[:-1] + "ies"
    if last.endswith(("ch", "sh", "x", "z", "s")):
        return prefix + last + "es"
    return prefix + last + "s"
