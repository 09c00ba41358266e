"""Prepositional modifiers after a request's noun: relations ('in a can', 'without
caffeine', 'next to the kettle'), colours said with 'in' ('in any colour but yellow') and
positions along a named row or layer ('in the bottom layer', 'from the front row')."""

from __future__ import annotations

from dataclasses import replace

from whichone.language.grounding.concepts import PROPERTY_NOUNS
from whichone.language.grounding.noun_heads import HeadReader
from whichone.language.grounding.query import (
    ConceptMod,
    ExclusionMod,
    ExtremeMod,
    Head,
    MiddleMod,
    Modifier,
    NounPhrase,
    RelationMod,
    ValueMod,
)
from whichone.language.grounding.request_words import AMOUNT_WORDS, PREPOSITIONS
from whichone.language.grounding.wordlists import lines, mapping, words
from whichone.language.lexicon import DETERMINERS, MIDDLE_WORDS, NEGATIONS, POSITION_WORDS, Axis

COLOUR_NOUNS = frozenset(("colour", "color", "colours", "colors", "shade", "shades"))
WITH_TAILS = tuple(tuple(t.split()) for t in lines("with_tails"))
"""'with water in it', 'with ice on top': words after the thing held that only point back."""
DIMENSIONS: dict[str, Axis] = mapping("dimensions")  # type: ignore[assignment]
"""'the bottom layer', 'the front row', 'the middle column': which axis the word counts along."""
PART_NOUNS = words("part_nouns")
"""'with the flat tip', 'with a wooden handle': what a part is like, which scenes rarely say."""


class PrepositionReader(HeadReader):
    """Reads a preposition and the phrase after it; `noun_phrase` (the parser's) reads that phrase."""

    def noun_phrase(self, words: list[str]) -> NounPhrase:
        raise NotImplementedError

    def _in_colour(self, prep: list[str], words: list[str], negated: bool) -> list[Modifier] | None:
        """'in any colour other than yellow', 'in a colour but black', 'in red': what the
        colour phrase says is said of the thing itself; 'other' only points at the rest."""
        if prep != ["in"] or not words:
            return None
        kept = [w for j, w in enumerate(words)
                if w not in {"other", "another"} or words[j + 1 : j + 2] == ["than"]]
        ref = self.noun_phrase(kept)
        colour = ref.head.said in COLOUR_NOUNS or (ref.head.kind == "vague" and not ref.head.said)
        said_of_colour = all(isinstance(m, ExclusionMod) or (isinstance(m, ValueMod) and m.kind == "color")
                             for m in ref.modifiers)
        if not colour or not ref.modifiers or ref.unresolved or not said_of_colour:
            return None
        return [negate(m) if negated and isinstance(m, ValueMod) else m for m in ref.modifiers]

    def _dimension(self, words: list[str], i: int) -> tuple[Modifier, int] | None:
        """'in the bottom layer', 'from the front row', 'on the left side': (modifier, words used)."""
        if words[i] not in {"in", "on", "at", "from"}:
            return None
        j = i + 2 if words[i + 1 : i + 2] == ["the"] else i + 1
        if j + 1 >= len(words):
            return None
        position, noun = words[j], singular_dimension(words[j + 1])
        if noun not in DIMENSIONS:
            return None
        said = " ".join(words[i : j + 2])
        if position in POSITION_WORDS:
            return ExtremeMod(said, *POSITION_WORDS[position]), j + 2 - i
        if position in MIDDLE_WORDS:
            return MiddleMod(said, DIMENSIONS[noun]), j + 2 - i
        return None

    def _relation(self, prep: list[str], words: list[str], negated: bool) -> Modifier:
        relation = PREPOSITIONS[" ".join(prep)]
        if relation == "has-not":
            relation, negated = "has", not negated
        if relation == "has":
            for tail in WITH_TAILS:
                if len(words) > len(tail) and tuple(words[-len(tail) :]) == tail:
                    words = words[: -len(tail)]
                    break
            if words[:1] and words[0] in NEGATIONS:
                words, negated = words[1:], not negated
            nouns = [w for w in words if w not in DETERMINERS and w not in AMOUNT_WORDS]
            if len(nouns) == 1 and nouns[0] in PROPERTY_NOUNS:
                return ConceptMod(" ".join([*prep, *words]), PROPERTY_NOUNS[nouns[0]], negated)
        said = " ".join([*prep, *words])
        if relation == "has" and words and words[-1] in PART_NOUNS:
            # 'the screwdriver with the flat tip': parts the scene does not list; nothing left out
            return RelationMod(said, "part", NounPhrase(" ".join(words), Head("", "vague")))
        if "other" in words and all(w in DETERMINERS | {"other", "one", "ones"} for w in words):
            return RelationMod(said, relation, NounPhrase("", Head("", "vague")), negated, other=True)
        ref = self.noun_phrase(words)
        return RelationMod(said, relation, ref, negated)


def singular_dimension(word: str) -> str:
    return word[:-1] if word.endswith("s") and word[:-1] in DIMENSIONS else word


def negate(mod: Modifier) -> Modifier:
    """`mod` negated where negation means something (values, concepts, relations)."""
    if isinstance(mod, ValueMod | ConceptMod | RelationMod):
        return replace(mod, negated=not mod.negated)
    return mod
