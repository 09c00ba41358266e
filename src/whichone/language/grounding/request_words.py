"""Word sets the request reader's modules share, read from `_data/`, and the phrase matcher."""

from __future__ import annotations

from collections.abc import Collection

from whichone.language.grounding.wordlists import lines, mapping, words
from whichone.language.lexicon import EXCLUSIONS as _SHARED_EXCLUSIONS
from whichone.language.lexicon import PREPOSITIONS as _SHARED_PREPOSITIONS

PREPOSITIONS: dict[str, str] = {**_SHARED_PREPOSITIONS, **mapping("prepositions")}
"""The shared relation words, and a few more a request uses ('lying across the paint can')."""
PREPOSITION_WORDS = frozenset(w for p in PREPOSITIONS for w in p.split()) | {"to", "for", "of"}
EXCLUSIONS: tuple[str, ...] = (*lines("exclusions"), *_SHARED_EXCLUSIONS)
"""Words that leave out what follows ('other than', 'besides'), the shared ones and a few more."""
POSSESSIVES = words("possessives")
AMOUNT_WORDS = words("amount_words")
"""'with a little sweetness', 'with a bit of a kick': how much, not what."""
LEAD_INS_BEFORE_PREPOSITION = words("lead_ins_before_preposition")
"""'right behind the cheese', 'over by the milk', 'sitting in the stand': the preposition says where."""
POINTERS = words("pointers")
"""'pass it over', 'that one': words that point back at a thing already named."""


def longest(words_: list[str], i: int, table: Collection[str]) -> int:
    """Length of the longest phrase of `table` starting at words[i], or 0."""
    for n in range(min(4, len(words_) - i), 0, -1):
        if " ".join(words_[i : i + n]) in table:
            return n
    return 0
