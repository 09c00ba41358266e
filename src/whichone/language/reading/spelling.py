"""Common typos, corrected against the vocabulary, each correction reported.

A word that is not English (`english.is_english_word`) is replaced by a word one edit
away (a letter added, dropped, changed, or two swapped): first an everyday thing
(`_data/household.txt`), then an English stop word or one of the reader's words, then,
for words of five letters or more, a WordNet noun. A capitalised word inside a sentence
is a name or a brand and is left as it is, and so is a word with no such neighbour.
Without WordNet nothing is corrected: a typo cannot be told from a word the lists lack.
"""

from __future__ import annotations

import string
from collections.abc import Iterable
from functools import cache

from whichone.language.reading.english import _reader_words, _stop_words, is_english_word
from whichone.language.reading.parse import Token
from whichone.language.reading.senses import is_thing, known_noun, wordnet
from whichone.language.reading.wordlists import words
from whichone.language.reading.words import plural


@cache
def _household() -> frozenset[str]:
    """The everyday things and their plurals."""
    return frozenset(words("household") | {plural(x) for x in words("household")})


def edits(word: str) -> list[set[str]]:
    """The strings one edit away from `word`, by the commonest slip first: two letters swapped
    ('teh'), a letter left out ('thre'), a letter doubled or added ('stappler'), one changed."""
    splits = [(word[:i], word[i:]) for i in range(len(word) + 1)]
    swapped = {a + b[1] + b[0] + b[2:] for a, b in splits if len(b) > 1}
    inserted = {a + c + b for a, b in splits for c in string.ascii_lowercase}
    deleted = {a + b[1:] for a, b in splits if b}
    replaced = {a + c + b[1:] for a, b in splits if b for c in string.ascii_lowercase}
    return [group - {word} for group in (swapped, inserted, deleted, replaced)]


def suggestion(word: str) -> str | None:
    """The word `word` was most likely meant to be, or None. A word of three letters is
    corrected only by a swap or a letter added ('teh', 'blu'): one letter less or changed makes
    another short word of it, and a short word the lists lack is more often a name or an
    abbreviation ('usb')."""
    groups = edits(word)
    if len(word) <= 3:
        groups = groups[:2]
    for candidates in groups:
        for vocabulary in (_household(), words("numbers"), _stop_words() | _reader_words()):
            found = sorted(candidates & vocabulary, key=lambda x: (x[0] != word[0], abs(len(x) - len(word)),
                                                                     not _doubled(word, x), x))
            if found:
                return found[0]
    if len(word) >= 5:
        for candidates in groups:  # the commonest slip first: 'chisles' is 'chisels', not 'chicle'
            ranked = [(x[0] != word[0], not _doubled(word, x), fit, x) for x in candidates
                      if x.isalpha() and (fit := _fit(x)) is not None]  # fmt: skip
            if ranked:
                return min(ranked)[3]
    return None


def _fit(word: str) -> int | None:
    """How well a candidate fits a table: 0 a thing ('speekers' is speakers, not a person), 1
    another noun, 2 any other English word ('turnd' is 'turned'); None if WordNet lacks it."""
    if known_noun(word):
        return 0 if is_thing(word) else 1
    net = wordnet()
    return 2 if net is not None and net.known_word(word) else None


def _doubled(word: str, candidate: str) -> bool:
    """Whether `candidate` is `word` with one of its letters doubled: the commonest letter left
    out ('choping' is 'chopping' before 'chomping')."""
    return len(candidate) == len(word) + 1 and any(
        candidate[:i] + candidate[i + 1 :] == word and candidate[i] == candidate[i - 1]
        for i in range(1, len(candidate))
    )


_VOWELS = frozenset("aeiou")


def undoubled(word: str) -> str | None:
    """'choping' -> 'chopping': a verb of one short vowel before one consonant doubles it before
    '-ing' and '-ed'; WordNet's morphology reads the undoubled form as the verb too. None when
    the word is right as written ('hoping' is hope + ing)."""
    net = wordnet()
    if net is None:
        return None
    for suffix in ("ing", "ed"):
        stem = word[: -len(suffix)]
        if not word.endswith(suffix) or len(stem) < 3 or stem[-1] in _VOWELS | {"w", "x", "y"} \
                or stem[-2] not in _VOWELS or stem[-3] in _VOWELS:  # fmt: skip
            continue
        doubled = stem + stem[-1] + suffix
        if not net.known_as(stem + "e", "v") and net.known_as(stem, "v") and net.known_as(doubled, "v"):
            return doubled
    return None


def is_closed_compound(word: str) -> bool:
    """'teabag', 'placemats': two known nouns written as one word, a word and no typo."""
    return any(
        known_noun(word[:i]) and is_thing(word[i:]) and known_noun(word[i:]) for i in range(3, len(word) - 2)
    )


def in_a_compound(sentence: list[Token], index: int) -> bool:
    """Whether the word is part of a compound WordNet knows with its neighbour ('petri dish',
    'tic tac'): a word of English only in that compound is no typo."""
    before = sentence[index - 1].text if index > 0 else ""
    after = sentence[index + 1].text if index + 1 < len(sentence) else ""
    word = sentence[index].text
    return (bool(after) and known_noun(f"{word} {after}")) or (bool(before) and known_noun(f"{before} {word}"))


def correct(text: str, sentences: Iterable[list[Token]]) -> tuple[str, tuple[str, ...]]:
    """`text` with its typos corrected, and one line per correction ("'spon' read as 'spoon'")."""
    changes: list[tuple[int, int, str]] = []
    notes: list[str] = []
    if wordnet() is None:
        return text, ()  # without WordNet a typo cannot be told from a word the lists lack
    for sentence in sentences:
        for index, token in enumerate(sentence):
            word = token.text
            if len(word) < 3 or not word.isalpha() or (token.capital and (index > 0 or token.dep == "poss")) \
                    or (is_english_word(word) and undoubled(word) is None) \
                    or is_closed_compound(word) or in_a_compound(sentence, index):  # fmt: skip
                continue
            better = undoubled(word) or suggestion(word)
            if better is None:
                continue
            written = text[token.start : token.end]
            changes.append((token.start, token.end, better.capitalize() if written[0].isupper() else better))
            notes.append(f"'{written}' read as '{better}'")
    for start, end, replacement in reversed(changes):
        text = text[:start] + replacement + text[end:]
    return text, tuple(notes)
