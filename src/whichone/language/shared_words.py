"""Word lists both readers share, the description's and the request's: data files in
`language/_data/`, so that a class of words (the furniture things stand on, the portions a
thing comes in) is written once and the two packages cannot drift apart.

A line is `words: tags` (the tags optional): the words are one entry's forms ('bar bars'),
the tags say which reader uses it. A package's own list takes a shared one in with a line
`@<name> [tag]` (`reading/_data/places.txt`: '@furniture'). `package_lines` is the one reader
of every package's list, so both packages read a line the same way. Nothing here imports either
package, so neither depends on the other through it."""

from __future__ import annotations

from functools import cache
from importlib import resources


@cache
def _entries(name: str) -> tuple[tuple[tuple[str, ...], frozenset[str]], ...]:
    """(forms, tags) per line of `language/_data/<name>.txt`; '#' starts a comment."""
    text = resources.files("whichone.language").joinpath("_data", f"{name}.txt").read_text("utf-8")
    out = []
    for line in text.splitlines():
        forms, _, tags = line.split("#", 1)[0].lower().partition(":")
        if forms.split():
            out.append((tuple(forms.split()), frozenset(tags.split())))
    return tuple(out)


def shared(name: str, tag: str | None = None) -> tuple[str, ...]:
    """Every form in the shared list `name`, in file order; with `tag`, of its lines so tagged.

    A missing list raises: a data file is part of the package."""
    return tuple(form for forms, tags in _entries(name) if tag is None or tag in tags for form in forms)


def expand(entry: str) -> tuple[str, ...] | None:
    """The words an include line of a package list stands for ('@portions form'), or None
    when `entry` is no include line."""
    if not entry.startswith("@"):
        return None
    name, _, tag = entry[1:].partition(" ")
    return shared(name.strip(), tag.strip() or None)


@cache
def package_lines(package: str, name: str, *, per_word: bool = False) -> tuple[str, ...]:
    """The entries of `<package>/_data/<name>.txt`, in file order, lower case, spaces normalised;
    '#' starts a comment and an include line ('@furniture') stands for the shared list's words.
    With `per_word`, each word of a line is an entry (lists of single words, many to a line).

    A missing list raises: a data file is part of the package."""
    text = resources.files(package).joinpath("_data", f"{name}.txt").read_text("utf-8")
    out: list[str] = []
    for line in text.splitlines():
        entry = " ".join(line.split("#", 1)[0].lower().split())
        if (included := expand(entry)) is not None:
            out.extend(included)
        elif entry and per_word:
            out.extend(entry.split())
        elif entry:
            out.append(entry)
    return tuple(out)
