"""Relative clauses without 'that': 'the mug I poured the coffee into', 'the thing the
teapot's sitting on', 'whatever's got water in it'. Each finds where the clause starts;
what the clause says is read by the parser."""

from __future__ import annotations

from whichone.language.grounding.request_words import (
    LEAD_INS_BEFORE_PREPOSITION,
    POSSESSIVES,
    PREPOSITION_WORDS,
    PREPOSITIONS,
    longest,
)
from whichone.language.grounding.wordlists import lines, mapping, words
from whichone.language.lexicon import COPULAS, DETERMINERS, RELATIVE_PRONOUNS

SUBJECTS = words("subjects")
CLAUSE_AUX = words("clause_aux")
"""Words between a relative clause's subject and its verb ('I was just', 'you'd already')."""
OBJECT_PRONOUNS = words("object_pronouns")
NOT_IN_A_HEAD = COPULAS | words("not_in_a_head")
"""Words no noun phrase before a relative clause holds: a question word, a verb, a clause."""
MODAL_AUX = words("modal_aux")
HOLDING_ENDS = lines("holding_ends")
"""Prepositions ending a clause about what went into, onto or out of the thing."""
INVERSE_RELATIONS = mapping("inverse_relations")
"""'the thing the teapot is on' is under the teapot; 'the box the pens are in' holds them."""
COPULA_FORMS = words("copula_forms")


def free_relative(words_: list[str]) -> list[str]:
    """'whatever's got water in it', 'whichever is open': the thing that is so."""
    if not words_ or words_[0] not in {"whatever", "whichever"}:
        return words_
    rest = words_[1:]
    if rest[:2] in (["'s", "got"], ["has", "got"], ["is", "got"]):
        rest = ["has", *rest[2:]]
    if rest[:1] in (["'s"], ["is"], ["are"], ["has"], ["have"], ["holds"], ["contains"]):
        return ["something", "that", *rest]
    return ["something", *rest]


def subject_relative(words_: list[str]) -> int | None:
    """Where a relative clause without 'that' starts ('the mug | I poured the coffee into',
    'that knife | you used'): a subject pronoun after a noun phrase that starts with a
    determiner and ends in a noun, followed by more words."""
    if len(words_) < 3 or words_[0] not in DETERMINERS | POSSESSIVES:
        return None
    for j in range(1, len(words_) - 1):
        if words_[j] in SUBJECTS and words_[j - 1] not in DETERMINERS | POSSESSIVES | PREPOSITION_WORDS:
            # A relative clause has a gap: 'the mug I washed', never 'the mug I washed it'.
            return None if set(words_[j + 1 :]) & OBJECT_PRONOUNS else j
        if words_[j] in RELATIVE_PRONOUNS or words_[j] in PREPOSITION_WORDS or words_[j] in NOT_IN_A_HEAD:
            return None
    return None


def drop_before_prepositions(words_: list[str]) -> list[str]:
    """Drop an intensifier or a posture verb right before a preposition ('right behind')."""
    out = list(words_)
    for i in range(len(out) - 2, 0, -1):  # from the right: 'sitting just behind'
        if out[i] in LEAD_INS_BEFORE_PREPOSITION and longest(out, i + 1, PREPOSITIONS):
            del out[i]
    return out


def reduced_relative(words_: list[str]) -> tuple[list[str], str, list[str]] | None:
    """'the thing the teapot's sitting on' -> (['the', 'thing'], 'under', ['the', 'teapot']): a noun,
    then a clause without 'that' whose subject rests on, in or by it, ending in the preposition."""
    for n in (2, 1):
        if len(words_) < 5 or " ".join(words_[-n:]) not in INVERSE_RELATIONS:
            continue
        body = words_[:-n]
        while body and body[-1] in LEAD_INS_BEFORE_PREPOSITION | {"stored", "put", "left"}:
            body = body[:-1]
        if not body or body[-1] not in COPULA_FORMS:
            continue
        body = body[:-1]
        starts = [i for i in range(1, len(body)) if body[i] in DETERMINERS and body[i - 1] not in DETERMINERS]
        if not starts:
            continue
        at = starts[-1]
        return body[:at], INVERSE_RELATIONS[" ".join(words_[-n:])], body[at:]
    return None
