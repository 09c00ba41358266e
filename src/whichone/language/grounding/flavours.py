"""A flavour said of a thing is what it has: 'anything hazelnut-flavoured', 'something
tasting of mint' ask for something with hazelnut or mint.

Read before the noun phrase, so the rest of the parser sees 'something with hazelnut'."""

from __future__ import annotations

from collections.abc import Callable

from whichone.language.grounding.wordlists import sequences, words
from whichone.language.lexicon import VAGUE_HEADS

FLAVOUR_WORDS = words("flavour_words")
FLAVOUR_LEADS = sequences("flavour_leads")


def as_had(said: list[str], known: Callable[[str], bool]) -> list[str]:
    """`said` with each flavour phrase read as 'with X'; `known` says whether X names a thing."""
    out: list[str] = []
    i = 0
    while i < len(said):
        word = said[i]
        lead = next((len(x) for x in FLAVOUR_LEADS if tuple(said[i : i + len(x)]) == x), 0)
        stem, _, tail = word.rpartition("-")
        if lead and i + lead < len(said):
            out.append("with")  # 'tasting of mint' -> 'with mint'
            i += lead
            continue
        if stem and tail in FLAVOUR_WORDS:
            flavour = stem  # 'hazelnut-flavoured'
        elif out and word in FLAVOUR_WORDS and known(out[-1]):
            flavour = out.pop()  # 'hazelnut flavoured'
        else:
            out.append(word)
            i += 1
            continue
        if i + 2 == len(said) and out and out[-1] not in VAGUE_HEADS:
            out += [said[i + 1], "with", flavour]  # 'a hazelnut-flavoured syrup': syrup with hazelnut
            i += 2
        else:
            out += ["with", flavour]
            i += 1
    return out
