"""What a request says the thing is for ('to cut paper with', 'for cutting') and what it does
to the speaker ('won't keep me up'): each names a concept the household file knows."""

from __future__ import annotations

from whichone.language.grounding.concepts import NEEDS, PURPOSE_VERBS
from whichone.language.grounding.query import ConceptMod
from whichone.language.grounding.request_words import POSSESSIVES
from whichone.language.grounding.wordlists import words

CONSUMED = frozenset(("edible", "drinkable"))
TOOL_USES = words("tool_uses")
GROUND_ENDS = words("ground_ends")
"""'to chop these onions on', 'to rinse my brushes in': a use ending in a preposition of place
asks for the ground or the vessel of the work, not the tool, which says nothing of which."""
INSTRUMENT_ENDS = words("instrument_ends")
"""'something to eat it with', 'something to drink out of': the thing is a tool, not food."""
FASTENING = words("fastening")
"""'hold it down', 'keep them together': a particle that makes holding fastening."""
NEED_VERBS = frozenset(w for need in NEEDS for w in need.words if " " not in w) | frozenset(PURPOSE_VERBS)


def effect(words: list[str], negated: bool) -> ConceptMod | None:
    """'(won't) keep me up', 'will wake me up': what the thing does to the speaker is a
    need the household file meets by a property (caffeinated), said of the thing."""
    if not ({"me", "us"} & set(words)):
        return None
    said = " ".join(words)
    for need in NEEDS:
        if len(need.want) == 1 and not need.after and any(f" {p} " in f" {said} " for p in need.words
                                                          if {"me", "us"} & set(p.split())):
            return ConceptMod(said, need.want[0], negated)
    return None


def purpose(words: list[str]) -> ConceptMod | None:
    """'to eat', 'I can write with', 'for cutting': the first purpose verb names the concept.
    'to eat my cereal with' asks for what one eats with, not for food: a need says what."""
    for at, word in enumerate(words):
        if word in PURPOSE_VERBS and words[at + 1 : at + 2] not in (["me"], ["us"]):  # not 'keep me going'
            concept = PURPOSE_VERBS[word]
            if concept in CONSUMED and words[-1] in INSTRUMENT_ENDS and len(words) > 2:
                return None
            if concept in TOOL_USES and words[-1] in GROUND_ENDS and len(words) > at + 2:
                return None  # 'I can chop these onions on', 'to scribble a note on': where, not with
            if concept == "container" and set(words[at + 1 :]) & FASTENING:
                return None  # 'to hold the gauze down' fastens it; it does not hold it inside
            return ConceptMod(" ".join(words), concept)
    return None


def purpose_at(words: list[str], start: int) -> int:
    """Where a purpose ('to drink', 'for cutting') starts at or after `start`, else the end."""
    for j in range(start, len(words) - 1):
        if words[j] in {"to", "for"} and words[j + 1] in NEED_VERBS:
            return j
    return len(words)


def for_whom(words: list[str]) -> bool:
    """'for my hot dog', 'for the kids', 'for my old fashioned': a purpose named by a noun
    phrase, which says what the thing is for but leaves out none that fit the head."""
    if len(words) == 2 and words[0] == "for":  # 'the book for maths', not 'for cutting'
        return words[1] not in PURPOSE_VERBS and not words[1].endswith("ing")
    return len(words) > 2 and words[0] == "for" and words[1] in POSSESSIVES | {"the", "a", "an", "this", "that"}
