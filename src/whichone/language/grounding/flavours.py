"""A flavour said of a thing is what it has: 'anything hazelnut-flavoured', 'something
tasting of mint', 'something chocolatey' ask for something with hazelnut, mint, chocolate.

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
        elif out and out[-1] in VAGUE_HEADS and (flavour := _y_stem(word, known)):
            pass  # 'something chocolatey'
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


def _y_stem(word: str, known: Callable[[str], bool]) -> str:
    """'chocolatey' -> 'chocolate', 'nutty' -> 'nut', 'minty' -> 'mint' when that names a thing."""
    if len(word) < 5 or not word.endswith("y") or known(word):
        return ""
    base = word[:-2] if word.endswith("ey") else word[:-1]
    for stem in (base, base + "e", base[:-1] if len(base) > 2 and base[-1] == base[-2] else "", word[:-1]):
        if stem and known(stem):
            return stem
    return ""
