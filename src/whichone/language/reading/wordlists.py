"""The reader's word lists: data files in `_data/`, one entry a line, '#' starts a comment; a line
`@<name> [tag]` takes in a list shared with the request reader (`whichone.language.shared_words`)."""

from __future__ import annotations

from functools import cache

from whichone.language.shared_words import package_lines

_WORD_PER_ITEM = frozenset({"household"})
"""Lists of single words, many to a line."""


def lines(name: str) -> tuple[str, ...]:
    """The entries of `_data/<name>.txt`, in file order, lower case."""
    return package_lines("whichone.language.reading", name, per_word=name in _WORD_PER_ITEM)


@cache
def words(name: str) -> frozenset[str]:
    """The entries of `_data/<name>.txt` as a set."""
    return frozenset(lines(name))


@cache
def pairs(name: str) -> dict[str, str]:
    """`_data/<name>.txt` read as 'a b' lines, both ways: a -> b and b -> a; a word in more
    than one line keeps its first pair (cold: hot, though 'warm cold' comes later)."""
    out: dict[str, str] = {}
    for line in lines(name):
        first, _, second = line.partition(" ")
        out.setdefault(first, second.strip())
        out.setdefault(second.strip(), first)
    return out


@cache
def phrase_table() -> tuple[tuple[str, dict[str, object], str], ...]:
    """`_data/phrases.txt`: (kind, fields, phrase) for every phrase ('arr', {'word': 'row'}, 'in a row')."""
    out: list[tuple[str, dict[str, object], str]] = []
    for line in lines("phrases"):
        head, _, phrases = line.partition(":")
        kind, _, field = head.strip().partition(" ")
        key, _, value = field.partition("=")
        for phrase in phrases.split("|"):
            out.append((kind, {key: value}, " ".join(phrase.split())))
    return tuple(out)


@cache
def mapping(name: str) -> dict[str, str]:
    """`_data/<name>.txt` read as 'word value' lines: word -> value."""
    out: dict[str, str] = {}
    for line in lines(name):
        word, _, value = line.partition(" ")
        out[word] = value.strip()
    return out
