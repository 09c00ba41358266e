"""The request reader's word lists: data files in `_data/`, one entry a line, '#' starts a comment.

Kept as data so that a list can grow by a whole class of words without touching a rule. A line
`@<name> [tag]` takes in a list shared with the description's reader (`whichone.language.shared_words`)."""

from __future__ import annotations

from functools import cache

from whichone.language.shared_words import package_lines


def lines(name: str) -> tuple[str, ...]:
    """The entries of `_data/<name>.txt`, in file order, lower case, spaces normalised."""
    return package_lines("whichone.language.grounding", name)


@cache
def words(name: str) -> frozenset[str]:
    """The entries of `_data/<name>.txt` as a set."""
    return frozenset(lines(name))


def sequences(name: str) -> tuple[tuple[str, ...], ...]:
    """The entries of `_data/<name>.txt` as word tuples, in file order ('which of these')."""
    return tuple(tuple(entry.split()) for entry in lines(name))


def mapping(name: str) -> dict[str, str]:
    """`_data/<name>.txt` read as 'phrase: value' lines, in file order."""
    out: dict[str, str] = {}
    for entry in lines(name):
        key, _, value = entry.partition(":")
        out[key.strip()] = value.strip()
    return out
