"""Brands that name the thing: 'a Sharpie' is a marker of brand Sharpie, 'two Kit Kats' two
chocolate bars. Only brands people say instead of the thing's name are listed
(`_data/brands.txt`); any other brand in a noun's slot is a thing of that name."""

from __future__ import annotations

from functools import cache

from whichone.language.reading import words as w
from whichone.language.reading.wordlists import lines, words


@cache
def _brands() -> dict[str, str]:
    out: dict[str, str] = {}
    for line in lines("brands"):
        brand, _, thing = line.partition("=")
        out[" ".join(brand.split())] = " ".join(thing.split())
    return out


def thing_of_brand(said: str) -> tuple[str, str] | None:
    """(category, brand) for a noun phrase head that is a brand of that thing, or None."""
    said = " ".join(said.lower().split())
    words = said.split()
    if not words:
        return None
    singular = " ".join([*words[:-1], w.singular(words[-1])])
    for form in (said, singular, said + "s"):
        if form in _brands():
            return _brands()[form], form
    return None


@cache
def _forms() -> dict[str, tuple[str, str]]:
    out: dict[str, tuple[str, str]] = {}
    for line in lines("formats"):
        word, _, rest = line.partition("=")
        thing, _, key = rest.partition(",")
        out[word.strip()] = (" ".join(thing.split()), key.strip())
    return out


def thing_of_form(head: str) -> tuple[str, str] | None:
    """(category, attribute) for a head that names a thing by its form ('a paperback' is a
    book of format paperback), or None."""
    return _forms().get(" ".join(head.lower().split()))


def full_name(head: str) -> str | None:
    """The whole name of a thing said by a short form of it ('a teddy' is a teddy bear), or None."""
    return _clippings().get(" ".join(head.lower().split()))


@cache
def _clippings() -> dict[str, str]:
    out: dict[str, str] = {}
    for line in lines("clippings"):
        short, _, whole = line.partition("=")
        out[" ".join(short.split())] = " ".join(whole.split())
    return out


def names_a_standard(word: str) -> bool:
    """Whether a word in capitals is a technical standard that is part of the thing's name ('a USB
    stick', 'an SD card'), not the maker a capitalised word before a noun usually is."""
    return word.lower() in words("standards")
