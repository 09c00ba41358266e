"""Modifiers before a request's noun: 'the larger blue cup', 'a non-alcoholic drink',
'neither black nor white', 'the still hot one'. Words the scene uses as values come first
(so 'red bull' is a brand), then colours, materials, states, concepts and relative words."""

from __future__ import annotations

from whichone.features.colors import basic_color
from whichone.language.grounding.concepts import ADJECTIVE_CONCEPTS
from whichone.language.grounding.knowledge import Knowledge
from whichone.language.grounding.query import (
    ConceptMod,
    ExtremeMod,
    MiddleMod,
    Modifier,
    OrdinalMod,
    RankMod,
    ValueMod,
    Vocabulary,
)
from whichone.language.grounding.request_words import longest
from whichone.language.grounding.wordlists import words
from whichone.language.lexicon import (
    MATERIAL_ADJECTIVES,
    MIDDLE_WORDS,
    NEGATIONS,
    ORDINAL_WORDS,
    ORDINALS,
    PATTERN_ADJECTIVES,
    POSITION_WORDS,
    STATE_ADJECTIVES,
    UNRESOLVABLE,
    VAGUE_HEADS,
)

ADVERBS_BEFORE_STATES = words("adverbs_before_states")
PLACE_WORDS = words("place_trailers") | {"left", "in", "on", "inside", "out", "open", "sealed", "unopened"}
"""Adverbs that only grade the word after them ('still hot', 'nearly empty')."""


class PremodReader:
    """Reads the words before a noun against one scene's vocabulary."""

    def __init__(self, vocabulary: Vocabulary, knowledge: Knowledge) -> None:
        self.vocabulary = vocabulary
        self.knowledge = knowledge


    def _premods(self, words: list[str]) -> tuple[list[Modifier], list[str]]:
        mods: list[Modifier] = []
        unresolved: list[str] = []
        negated = False
        i = 0
        while i < len(words):
            word = words[i]
            n = longest(words, i, self.vocabulary.values)
            if word in {"and", ",", "or"} or (word in VAGUE_HEADS and i + 1 < len(words)):
                i += 1
                continue
            if word in NEGATIONS or word == "non":
                negated, i = not negated, i + 1
                continue
            if word in {"neither", "nor"} and i + 1 < len(words):  # 'neither black nor white'
                negated, i = True, i + 1
                continue
            if word in ADVERBS_BEFORE_STATES and i + 1 < len(words) and (
                words[i + 1] in STATE_ADJECTIVES or words[i + 1] in ADJECTIVE_CONCEPTS
            ):  # 'still full', 'still hot': not 'still' water
                i += 1
                continue
            if word in ADVERBS_BEFORE_STATES and words[i + 1 : i + 2] and words[i + 1] in PLACE_WORDS:
                i += 2  # 'that's still there', 'still around': time and place, not 'still' water
                continue
            if n:
                said = " ".join(words[i : i + n])
                known = self._adjective(said, negated) if n == 1 else None  # 'blue' is a colour
                kind = known.kind if isinstance(known, ValueMod) and known.value == said else None
                mods.append(ValueMod(said, said, kind, negated))
                i += n
            else:
                mod = self._adjective(word.removeprefix("non-"), negated != word.startswith("non-"))
                if mod is None:
                    unresolved.append(word)
                else:
                    mods.append(mod)
                i += 1
            negated = False
        return mods, unresolved

    def _adjective(self, word: str, negated: bool) -> Modifier | None:
        if word in UNRESOLVABLE:
            return None
        if word in ADJECTIVE_CONCEPTS:
            concept, positive = ADJECTIVE_CONCEPTS[word]
            return ConceptMod(word, concept, negated == positive)
        if word in MATERIAL_ADJECTIVES:
            return ValueMod(word, MATERIAL_ADJECTIVES[word], "material", negated)
        if basic_color(word) is not None:
            return ValueMod(word, word, "color", negated)
        if word in STATE_ADJECTIVES or word in PATTERN_ADJECTIVES:
            return ValueMod(word, word, "state" if word in STATE_ADJECTIVES else "pattern", negated)
        if negated:
            return None
        if word in ORDINAL_WORDS:
            return OrdinalMod(word, ORDINAL_WORDS[word])
        if word in POSITION_WORDS:
            return ExtremeMod(word, *POSITION_WORDS[word])
        if word in MIDDLE_WORDS:
            return MiddleMod(word)
        if word in ORDINALS:
            return RankMod(word, ORDINALS[word])
        return None
