"""The words the grounder knows things by: a `Verdict` and where it came from, the words an
object is called by (`ObjectWords`), and how a said word matches a category."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

from whichone.language.grounding.concepts import CONCEPTS, HEAD_CONCEPTS, PACKAGE_HEADS, Concept
from whichone.language.grounding.household import household
from whichone.language.lexicon import SYNONYMS, phrase_key, synonym_keys, word_forms

Source = Literal["words", "household", "wordnet", "unknown"]
SEALED = frozenset(
    ("can", "bottle", "carton", "box", "jar", "flask", "thermos", "tin", "packet", "bag", "pouch", "tub",
     "pack", "package", "tube", "sachet")
)
"""Packages perception cannot see into: with no contents given, what they hold is unknown."""
HOLDERS = frozenset(
    ("shaker", "cellar", "mill", "grinder", "dispenser", "dish", "holder", "caddy", "rack", "stand", "boat",
     "bucket", "cruet", "canister", "crock")
)
"""Heads of a category that hold what its first words name: 'pass the salt' means the salt shaker."""


def denied_value(value: str) -> str | None:
    """What a value read as negated denies ('not dirty' -> 'dirty'; None for a plain value).

    The one rule every judge shares: a value read as 'not X' never names X, so neither
    a value filter, nor a concept's markers, nor the words an object is called by take it
    as saying X; it only rules X out."""
    lowered = value.lower()
    return lowered[4:] if lowered.startswith("not ") else None


def affirmed(values: Iterable[str]) -> list[str]:
    """The values that are not read as negated, in order (see `denied_value`)."""
    return [v for v in values if denied_value(v) is None]


@dataclass(frozen=True)
class Verdict:
    """Yes, no or unknown (None), and what decided it."""

    value: bool | None
    source: Source

    @staticmethod
    def unknown() -> Verdict:
        return Verdict(None, "unknown")


@dataclass(frozen=True)
class ObjectWords:
    """The words an object is known by: what it is, what it holds, what package it is in."""

    own: tuple[str, ...]
    contents: tuple[str, ...]
    packages: tuple[str, ...]
    markers: frozenset[str]
    names: tuple[str, ...] = ()
    """Brand and kind values: more names for what it is."""
    values: frozenset[str] = frozenset()
    """The words of its attribute values alone (not its category)."""
    compounds: tuple[str, ...] = ()
    """A flavour with what it flavours ('chocolate milk'): evidence for, never against."""


def key_forms(phrase: str) -> frozenset[str]:
    """Keys of `phrase` with its last word in every form it may have ('glasses': glasses, glass)."""
    parts = phrase.lower().replace("-", " ").split()
    if not parts:
        return frozenset()
    return frozenset(" ".join([*parts[:-1], form]) for form in word_forms(parts[-1]))


def same_category(said: str, category: str) -> bool:
    """Whether `said` names `category`: plurals, synonyms, or the head of a compound ('car', 'toy car')."""
    said_keys, cat_keys = key_forms(said), key_forms(category)
    if said_keys & cat_keys:
        return True
    said_syn = set().union(*(synonym_keys(k) for k in said_keys)) if said_keys else set()
    if said_syn & set().union(*(synonym_keys(k) for k in cat_keys)):
        return True
    cat_words = category.lower().split()
    return len(said.split()) == 1 and len(cat_words) > 1 and bool(word_forms(cat_words[-1]) & said_keys)


KNOWN_WORDS = (
    frozenset(phrase_key(p) for concept in CONCEPTS.values() for p in (*concept.members, *concept.non_members))
    | frozenset(phrase_key(p) for group in SYNONYMS for p in group)
    | frozenset(HEAD_CONCEPTS)
    | PACKAGE_HEADS
    | frozenset(phrase_key(n) for n in household().entries)
)


@lru_cache(maxsize=64)
def list_keys(concept: Concept) -> tuple[frozenset[str], frozenset[str]]:
    """The concept's members and non-members as phrase keys."""
    members = frozenset(phrase_key(m) for m in concept.members) | concept.members
    return members, frozenset(phrase_key(m) for m in concept.non_members) | concept.non_members

