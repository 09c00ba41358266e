"""The pieces the chunker cuts a sentence into (`Chunk`, `NounPhrase`), the closed word
classes it knows, and the word tests it shares: noun-ish, plural, singular, adjective."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

from number_parser import parse_number as _parse_number  # type: ignore[import-untyped]

from whichone.language.reading import words as w
from whichone.language.reading.parse import Token
from whichone.language.reading.senses import noun_lemma
from whichone.language.reading.wordlists import mapping, phrase_table

ARRANGEMENT_NOUNS = mapping("arrangement_nouns")
"""Nouns that name an arrangement when an arrangement can stand there ('a stack of books')."""

POSITION_WORDS = mapping("position_words")

DETERMINERS = frozenset({"a", "an", "the", "another", "each", "every", "its", "their", "his", "her"})
ONE_PRONOUN_BEFORE = frozenset({"a", "an", "the", "each", "every", "another", "which", "this", "that", "any"})
PRONOUNS = {"it": 1, "its": 1, "itself": 1, "they": 2, "them": 2, "their": 2, "themselves": 2}
BOUNDARIES = frozenset({",", ";", ":", "and", "while", "but", "whereas", "then"})
CONTAINERS = frozenset(
    {"bowl", "cup", "mug", "glass", "box", "basket", "pot", "pan", "jar", "carton", "can", "bottle", "bag",
     "crate", "bucket", "vase", "drawer", "case", "tin", "container", "dish"}
)  # fmt: skip
_TENS = frozenset({"twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety"})
PARTS_OF_THINGS = frozenset(
    {"handle", "spout", "stem", "label", "sticker", "picture", "crack", "chip", "logo", "hole", "button",
     "strap"}
)
"""What 'a cup with a handle' has as part of itself, not beside or inside it."""
COVERS = frozenset({"lid", "cover", "cap", "napkin", "cloth"})
COLOR_NOUNS = frozenset({"orange", "lime", "olive", "mint", "lemon", "plum", "cream", "chocolate"})
"""Colour words that also name a thing; at the end of a noun phrase they are the thing."""


@lru_cache(maxsize=4096)
def parse_number(text: str) -> int | None:
    """The number that number words (or digits) give, or None; `number-parser`, cached."""
    value = _parse_number(text)
    return int(value) if isinstance(value, int | float) else None


@dataclass
class NounPhrase:
    """'twenty identical red blocks': count 20, attrs {color: red}, head 'block'."""

    count: int | None = None
    definite: bool = False
    possessive: bool = False  # "its lid", "their handles": said of the thing just named
    owned: bool = False  # "my cup", "our cat": someone's
    owner: str | None = None  # whose: "my", "her", "pauline" ("her plate ... my plate" are two)
    shows: bool = False  # "a picture of a cup": a depiction, what it shows said after 'of'
    vague: bool = False
    head: str | None = None
    plural: bool = False
    one: bool = False  # "a red one": the head is to be borrowed
    attrs: dict[str, str] = field(default_factory=dict)
    different: list[str] = field(default_factory=list)
    kinds: list[str] = field(default_factory=list)  # adjectives read by their ending only
    each: bool = False
    each_in: str | None = None  # "a spoon in each", "a sandwich on each": in or on each of a group said
    unknown: list[str] = field(default_factory=list)  # adjectives the reader has no attribute for
    bare: bool = False  # no determiner and no count: "bowl, three lemons" (one bowl)
    partitive: Chunk | None = None  # "two of them", "one of the cups"
    contents: NounPhrase | None = None  # "a cup of coffee"
    position: str | None = None  # "the bottom layer", "the left stack"
    arrangement: str | None = None  # "a stack of three books": stack (head books)
    units: int | None = None  # "two stacks of books": 2
    rows: int | None = None
    columns: int | None = None


@dataclass
class Chunk:
    """One piece of a clause; `kind` says which fields matter."""

    kind: str  # np pron rel arr pos dir adj diff hold with boundary other table base alt start
    start: int
    end: int
    word: str = ""
    np: NounPhrase | None = None
    rows: int | None = None
    columns: int | None = None
    count: int | None = None
    key: str = ""
    value: str = ""
    target: Chunk | None = None
    values: tuple[str, ...] = ()  # "alternating short and tall": short, tall


_NOUN_ARCS = frozenset({"pobj", "dobj", "compound", "nsubj", "appos", "conj"})
_NOT_ATTRIBUTES = frozenset({"more", "other", "only", "whole", "such", "few", "many", "several", "next", "last",
                             "own", "same", "single", "extra", "additional", "further", "remaining"})


def _plural(token: Token | None, word: str) -> bool:
    if token is None or token.text != word or token.pos not in ("NOUN", "PROPN"):
        return w.is_plural(word)
    return token.plural_noun or (token.tag not in ("NN", "NNP") and w.is_plural(word))


def _singular(token: Token | None, word: str) -> str:
    """The singular of a head noun: the parser's lemma of a plural ('knives' -> 'knife'); a
    singular stays as written ('atlas'); the spelling rules where the parser gave no noun."""
    if token is None or token.text != word or token.pos not in ("NOUN", "PROPN"):
        return w.singular(word)
    if token.plural_noun:
        lemma = token.lemma if token.lemma and token.lemma.isalpha() else w.singular(word)
        lemma = noun_lemma(word, lemma)
        return lemma
    return noun_lemma(word, word) if word.endswith("s") else word  # "kiwis" tagged singular


def _adjective(word: str) -> tuple[str, str] | None:
    return w.attribute_of(word)


_NOT_NOUNS = (
    w.FILLERS | w.HOLD_VERBS | w.SAMENESS | w.DIFFERENCE | BOUNDARIES
    | frozenset({"of", "with", "a", "an", "the", "by", "from", "to", "at", "for", "each", "every", "all",
                 "both",
                 "other", "others", "rest", "remaining", "alternating", "starting", "one", "ones", "is", "not",
                 "no", "than", "its", "their", "them", "it", "they", "side", "own", "some", "single"})
    | frozenset({"mine", "yours", "hers", "ours", "theirs", "eachother", "oneanother"})  # pronouns, not things
)  # fmt: skip


def _nounish(word: str) -> bool:
    return (
        bool(word) and word.isalpha() and word not in _NOT_NOUNS and word not in _RELATIONS
        and word not in PRONOUNS and word not in POSITION_WORDS
    )  # fmt: skip


_RELATIONS = mapping("relations")

_PHRASES: list[tuple[tuple[str, ...], str, dict[str, object]]] = sorted(
    ((tuple(phrase.split()), kind, fields) for kind, fields, phrase in phrase_table()),
    key=lambda item: -len(item[0]),
)
PHRASES_BY_FIRST: dict[str, list[tuple[tuple[str, ...], str, dict[str, object]]]] = {}
"""The fixed phrases by their first word, longest first: only those can start at a word."""
for _phrase in _PHRASES:
    PHRASES_BY_FIRST.setdefault(_phrase[0][0], []).append(_phrase)
