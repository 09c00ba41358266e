"""Relative clauses after a request's noun: what the thing is or has ('that is blue', 'which
has caffeine', 'that isn't juice'), what it does to the speaker ('that won't keep me up') and
what was done with it ('I poured the coffee into', 'I cut the bread with')."""

from __future__ import annotations

from dataclasses import replace

from whichone.language.grounding import purposes
from whichone.language.grounding.concepts import PURPOSE_VERBS
from whichone.language.grounding.prepositional import PrepositionReader, negate
from whichone.language.grounding.query import (
    RELATIVE_KINDS,
    ConceptMod,
    ExclusionMod,
    Modifier,
    NounPhrase,
    RelationMod,
)
from whichone.language.grounding.relatives import CLAUSE_AUX, HOLDING_ENDS, MODAL_AUX
from whichone.language.grounding.request_words import AMOUNT_WORDS, POSSESSIVES, PREPOSITION_WORDS
from whichone.language.grounding.wordlists import words
from whichone.language.lexicon import COPULAS, DETERMINERS, NEGATIONS, PRONOUNS, Axis, Direction

CHANGE_VERBS = words("change_verbs")
"""'that coffee is getting cold': how it is changing, which says nothing about which one."""
PLEASANT = words("pleasant")
SMELL_FORMS = words("smell_forms")
MODAL_STEMS = words("modal_stems")
"""What the tokenizer leaves of "won't", "can't", "shan't" before "n't"."""


class ClauseReader(PrepositionReader):
    """Reads what follows 'that'/'which' and clauses of what was done with the thing; the
    modifiers after a clause's verb are read by `_postmods` (PostmodReader's)."""

    def _postmod_at(self, words: list[str], i: int) -> bool:
        raise NotImplementedError

    def _postmods(
        self, words: list[str], *, negated: bool
    ) -> tuple[list[Modifier], tuple[Axis, Direction] | None, list[str]]:
        raise NotImplementedError

    def _clause(
        self, words: list[str], negated: bool
    ) -> tuple[list[Modifier], tuple[Axis, Direction] | None, list[str]]:
        """What follows 'that'/'which': '(does not) come in a can', 'is blue', 'has caffeine'."""
        if len(words) > 1 and words[0] in SMELL_FORMS and words[1] in PLEASANT:
            return [ConceptMod(" ".join(words[:2]), "fragrant", negated)], None, []  # 'smells lovely'
        having = False
        i = 0
        while i < len(words) and (words[i] in COPULAS or words[i] in NEGATIONS or words[i] in MODAL_STEMS
                                  or words[i] in MODAL_AUX):  # 'that'll cut it
            if words[i] in NEGATIONS:
                negated = not negated
            having = having or words[i] in {"has", "have", "had", "contains", "contain", "holds", "hold"}
            i += 1
        rest = words[i:]
        if not rest:
            return [], None, []
        if rest[0] in CHANGE_VERBS:
            return [], None, []  # 'is getting cold': a change, not which one
        effect = purposes.effect(rest, negated)
        if effect is not None:
            return [effect], None, []
        if rest[0] in PRONOUNS or rest[0] in PURPOSE_VERBS:
            mod = purposes.purpose(rest)
            return ([] if mod is None else [replace(mod, negated=negated)]), None, ([] if mod else rest)
        if having:
            return [self._relation(["with"], rest, negated)], None, []
        if rest[0] in DETERMINERS or rest[0] in self.vocabulary.ids:
            ref = self.noun_phrase(rest)
            said = " ".join(rest)
            return [ExclusionMod(f"not {said}", ref) if negated else RelationMod(said, "is", ref)], None, []
        if negated and (kind := self._names_a_kind(rest)) is not None:
            return [ExclusionMod(f"not {' '.join(rest)}", kind)], None, []  # 'a drink that isn't juice'
        cut = next((j for j in range(len(rest)) if self._postmod_at(rest, j) and j > 0), len(rest))
        if self._postmod_at(rest, 0):
            cut = 0
        adjectives, unresolved = self._premods(rest[:cut])
        if negated:
            unresolved += [f"not {m.said}" for m in adjectives if isinstance(m, RELATIVE_KINDS)]
        mods: list[Modifier] = [negate(m) if negated else m for m in adjectives]
        post, side, more = self._postmods(rest[cut:], negated=negated)
        return [*mods, *post], side, unresolved + more

    def _names_a_kind(self, words: list[str]) -> NounPhrase | None:
        """'(isn't) juice', '(is not) sugar': a bare noun after the copula names a kind of thing,
        the phrase for it, when knowledge or the scene knows it and nothing else is said."""
        if not words or any(w in PREPOSITION_WORDS or w in NEGATIONS for w in words):
            return None
        ref = self.noun_phrase(words)
        known = ref.head.kind in ("category", "concept") or (
            ref.head.kind == "noun" and self.knowledge.household.knows(ref.head.said))
        return ref if known and not ref.modifiers and not ref.unresolved else None

    def _done_with(self, words: list[str]) -> tuple[Modifier, ...]:
        """What a relative clause says was done with the thing: a thing put into, poured
        out of or set on it is what it holds ('I poured the coffee into'); a use names a
        purpose ('I cut the bread with'); anything else ('you used for the bread', 'I was
        reading') is history the scene cannot show, which leaves no one out."""
        rest, skipped, modal = list(words), "", False
        while rest and rest[0] in CLAUSE_AUX:
            skipped, rest = rest[0], rest[1:]
            modal = modal or skipped in MODAL_AUX
        if skipped and (not rest or rest[0] in PREPOSITION_WORDS):
            rest = [skipped, *rest]  # 'I can have without caffeine': 'have' is the verb
        if not rest:
            return ()
        verb, body = rest[0], rest[1:]
        for end in () if modal else HOLDING_ENDS:  # 'I can pour it into' is a use, not a history
            size = len(end.split())
            if len(body) > size and body[-size:] == end.split():
                held = [w for w in body[:-size] if w not in AMOUNT_WORDS - {"of"}]
                if held and (held[0] in DETERMINERS | POSSESSIVES or len(held) <= 2):
                    return (RelationMod(" ".join(rest), "has", self.noun_phrase(held)),)
        if verb in PURPOSE_VERBS:
            purpose = purposes.purpose(rest)
            return () if purpose is None else (purpose,)
        mods, _, _ = self._postmods(body, negated=False) if body else ([], None, [])
        return tuple(mods)
