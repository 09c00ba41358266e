"""Negated predicates: "the candle on the left is not lit", "one is chipped, the others are
not". A negated state is never the state itself: it is 'not lit' as written, or, for the rest
of a group after a state said of some of it, the state's opposite (`_data/antonyms.txt`)."""

from __future__ import annotations

from dataclasses import replace

from whichone.language.reading.chunk_types import Chunk, NounPhrase
from whichone.language.reading.drafts import Draft
from whichone.language.reading.entities import is_adjectives
from whichone.language.reading.wordlists import pairs

NEGATIONS = frozenset({"not", "n't", "never"})


def negation(chunks: list[Chunk], k: int) -> NounPhrase | None:
    """'is not lit', "isn't sharp": the adjectives after a 'not', negated. A state negated is
    'not lit', as written (never 'lit'); any other attribute negated ('not red') says nothing
    of what it is, and is left out. None where chunk `k` is no negation of adjectives."""
    if chunks[k].kind != "other" or chunks[k].word not in NEGATIONS or k + 1 >= len(chunks):
        return None
    np = chunks[k + 1].np
    if chunks[k + 1].kind != "np" or np is None or not is_adjectives(np) or not np.attrs:
        return None
    return replace(np, attrs={key: f"not {v}" for key, v in np.attrs.items() if key == "state"}, different=[])


def negate_rest(group: Draft, part: int) -> bool:
    """'One is chipped, the others are not': part `part` of `group` (the others) gets the state
    last said of another part, negated (its opposite where it has one: lit, unlit); False where
    no state was said of another part."""
    said = next((p.attrs for i, p in reversed(list(enumerate(group.parts)))
                 if i != part and "state" in p.attrs), None)  # fmt: skip
    if said is None:
        return False
    state = said["state"]
    opposite = pairs("antonyms")
    value = opposite.get(state) or next((a for a, b in opposite.items() if b == state), None)
    negated = state[4:] if state.startswith("not ") else f"not {state}"
    group.parts[part].attrs["state"] = value or negated
    return True
