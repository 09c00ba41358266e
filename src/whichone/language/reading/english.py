"""Whether a description is English: most of its words must be English words.

A word is English when it is one of spaCy's English stop words, one of the reader's
own words, or known to WordNet in any part of speech (through its base form). Less
than half English words (without WordNet: less than 30%), or no word at all, is refused; so, after reading, is a
description in which no object was found.
"""

from __future__ import annotations

from functools import lru_cache

from whichone.errors import DescriptionError
from whichone.language.reading import words as w
from whichone.language.reading.parse import Token
from whichone.language.reading.senses import wordnet
from whichone.language.reading.wordlists import mapping, phrase_table, words

MESSAGE = "descriptions must be in English"
SHARE = 0.5
SHARE_WITHOUT_WORDNET = 0.3
"""Without WordNet only stop words and the reader's own words are known: English prose has
about half stop words, other languages next to none."""


@lru_cache(maxsize=1)
def _stop_words() -> frozenset[str]:
    from spacy.lang.en.stop_words import STOP_WORDS

    return frozenset(STOP_WORDS)


def _reader_words() -> frozenset[str]:
    return (
        w.COLORS | frozenset(w.SIZE_WORDS) | w.FILLERS | w.HOLD_VERBS | w.VAGUE_COUNTS | w.TABLE_WORDS
        | words("household") | words("places") | words("measures") | words("units") | words("people")
        | words("numbers")
        | frozenset(mapping("arrangement_nouns")) | frozenset(mapping("position_words"))
        | frozenset(mapping("relations")) | frozenset(w for _, _, p in phrase_table() for w in p.split())
    )  # fmt: skip


@lru_cache(maxsize=16384)
def is_english_word(word: str) -> bool:
    word = word.lower()
    if word in _stop_words() or word in _reader_words() or w.attribute_of(word) is not None:
        return True
    net = wordnet()
    if net is None:
        return False
    return net.known_word(word)


def english_share(sentences: list[list[Token]]) -> tuple[int, int]:
    """(English words, words) over the alphabetic tokens."""
    alphabetic = [t.text for sentence in sentences for t in sentence if t.text.isalpha()]
    return sum(is_english_word(x) for x in alphabetic), len(alphabetic)


def check_english(description: str, sentences: list[list[Token]]) -> None:
    """`DescriptionError` unless most words of `description` are English."""
    known, total = english_share(sentences)
    share = SHARE if wordnet() is not None else SHARE_WITHOUT_WORDNET
    if total == 0 or known < share * total:
        shown = " ".join(description.split())
        shown = shown if len(shown) <= 60 else shown[:57] + "..."
        raise DescriptionError(f"{MESSAGE}: {known} of {total} words of {shown!r} are English words")
