"""A request's clauses: which ones ask for a thing, and which only say how things are.

People wrap a request in talk: "um, a napkin or a paper towel? I spilled a bit", "my
AirPods or the headphones, I've got a call in a minute", "a Phillips or a flathead,
doesn't matter", "where'd the Haribo go? pass it over". The clause that names a thing is
the request; the others are fillers ("um"), indifference ("doesn't matter"), warnings
("careful, it's hot"), reference back ("pass it over": the thing already named), the
speaker's purpose ("so I can wash it") or a statement of a need ("I spilled a bit"),
which counts only when the request itself names nothing. Clauses end at punctuation, at
a spaced dash, and before a subordinating word that opens a clause of its own
("... before I forget it"). Each rule is a small named function over the words.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

from whichone.language.grounding.lead_in import MOVE_VERBS
from whichone.language.grounding.request_words import POINTERS, POSSESSIVES
from whichone.language.grounding.wordlists import sequences, words
from whichone.language.lexicon import DETERMINERS, LEAD_VERBS, tokens

Role = Literal["asks", "states", "purpose", "filler", "indifferent", "warning", "reference"]

_BREAKS = re.compile(r"\s+[-\u2013\u2014]+\s+|[,;:?!]+|\.(?:\s|$)|\u2026")
"""Punctuation that ends a clause, and a dash with spaces around it ('stand - careful')."""
SUBORDINATORS = sequences("subordinators")
"""Words that open a clause of the speaker's own ('so I can wash it', 'while I solder')."""
CLAUSE_SUBJECTS = words("clause_subjects")
"""What follows a subordinating word when it opens a clause (not 'before the exam')."""
FILLERS = words("fillers")
"""Words of a clause that asks nothing by itself ('um', 'would you', 'thanks')."""
INDIFFERENCE = words("indifference")
INDIFFERENCE_CORE = words("indifference_core")
WARNINGS = sequences("warnings")
PARTICLES = words("clause_particles")
PLACING_VERBS = words("placing_verbs") | MOVE_VERBS
"""'stick it in the drawer', 'slide that over': verbs that move the thing a pronoun points at."""
DESTINATIONS = words("destinations")


@dataclass(frozen=True)
class Clause:
    text: str
    role: Role


def split(text: str) -> list[str]:
    """The clauses of `text`, at punctuation, spaced dashes and subordinating words; a piece
    that narrows the one before ('some fruit, but no apples', 'a pen, the blue one') stays
    with it."""
    out: list[str] = []
    narrowed = False
    for piece in _BREAKS.split(text):
        for part in _at_subordinators(piece):
            part = part.strip()
            if not tokens(part):
                continue
            if out and narrowed and continues_a_list(tokens(part)):
                out[-1] = f"{out[-1]} , {part}"  # 'not the white, black or navy': one list left out
            elif out and narrows(tokens(part)):
                narrowed = True
                said = part.split()
                while len(said) > 1 and tokens(said[0])[:1] and tokens(said[0])[0] in HEDGES:
                    said = said[1:]  # 'just not the coffee': not the coffee
                part = " ".join(said)
                if tokens(said[0])[:1] and tokens(said[0])[0] in VAGUE_STARTS and len(said) > 1:
                    part = " ".join(said[1:])  # 'a snack, anything but chocolate': the snack, but not
                out[-1] = _refined(out[-1], part)
            else:
                narrowed = False
                out.append(part)
    return out


def continues_a_list(said: list[str]) -> bool:
    """'black or navy': after a piece that leaves out, a short piece of single words joined
    by 'or' that ends the list ('not the white, black or navy') belongs to it. A single word
    does not: 'something to drink, not the water, Pepsi' asks for the Pepsi."""
    return len(said) == 3 and said[1] in {"or", "and", "nor"} and not set(said) & (FILLERS - {"no"}) \
        and said[0] not in VAGUE_STARTS


NARROWING_STARTS = words("narrowing_starts")
"""Words that open a piece which narrows the thing just named, not a clause of its own."""
VAGUE_STARTS = words("vague_starts")
HEDGES = words("hedges")
"""Words before a narrowing piece that do not change it ('just not the coffee')."""
REFINING_HEADS = words("refining_heads")


def _bare_noun_phrase(said: str) -> bool:
    """'that soda', 'the mug', 'a cola': a determiner and at most two words, the last its noun;
    'the mug on the left' or 'a cup please' end in something else, which a describing word must
    not be put before."""
    words = said.lower().split()
    return 1 <= len(words) <= 3 and words[0] in {"the", "a", "an", "that", "this", "my", "your", "some"} \
        and words[-1] not in FILLERS | PARTICLES


def _refined(before: str, part: str) -> str:
    """'that soda' + 'the diet one' -> 'that diet soda': words that only describe the one
    just named go before its noun; any other narrowing piece follows it."""
    said = part.split()
    lower = [w.lower() for w in said]
    if len(said) > 2 and lower[0] in {"the", "a", "an"} and lower[-1] in {"one", "ones"} \
            and not set(lower[1:-1]) & NARROWING_STARTS and _bare_noun_phrase(before):
        head, _, noun = before.rpartition(" ")
        if noun.lower() not in {"one", "ones"}:
            return f"{head} {' '.join(said[1:-1])} {noun}".strip()
    return f"{before} {part}"


def narrows(said: list[str]) -> bool:
    """'but no apples', 'not the red one', 'anything but white', 'the blue one', 'any kind',
    'just not the coffee'."""
    if said[0] in NARROWING_STARTS or said[0] == "or":  # 'biscuits, or shortbread?': one more alternative
        return True
    if said[0] in HEDGES and len(said) > 1:
        return narrows(said[1:])
    if said[0] in VAGUE_STARTS and said[1:2] and said[1] in {"but", "except", "other", "apart", "without"}:
        return True
    return said[-1] in REFINING_HEADS and len(said) <= 4 and said[0] in {"the", "a", "an", "that", "this"}


def _at_subordinators(piece: str) -> list[str]:
    """'write this down before I forget it' -> ['write this down', 'before I forget it']."""
    said = piece.split()
    lower = [w.lower().strip("'\"") for w in said]
    for i in range(1, len(said)):
        for sub in SUBORDINATORS:
            n = len(sub)
            if tuple(lower[i : i + n]) == sub and i + n < len(said) and lower[i + n] in CLAUSE_SUBJECTS:
                return [" ".join(said[:i]), *_at_subordinators(" ".join(said[i:]))]
    return [piece]


def _starts(words_: list[str], options: tuple[tuple[str, ...], ...]) -> bool:
    return any(tuple(words_[: len(o)]) == o for o in options)


def is_filler(said: list[str]) -> bool:
    return all(w in FILLERS for w in said)


def is_indifferent(said: list[str], after_another: bool = False) -> bool:
    """'doesn't matter', 'either is fine', 'I don't mind': no preference, nothing named; and,
    after a clause that named the things, 'whichever's handy', 'whichever you can reach'."""
    if after_another and said[0] == "whichever":
        return True
    return all(w in INDIFFERENCE for w in said) and any(w in INDIFFERENCE_CORE for w in said)


def is_warning(said: list[str]) -> bool:
    return _starts(said, WARNINGS)


def is_purpose(said: list[str]) -> bool:
    return _starts(said, SUBORDINATORS)


def is_reference(said: list[str]) -> bool:
    """'pass it over', 'hand them here', 'stick it in the drawer': a verb and a pronoun for
    what was named before; where it is to go or come from ('to the grill') says nothing of it."""
    if said[:1] == ["where"]:  # 'where is it?', 'where'd they go?'
        said = [w for w in said[1:] if w not in {"is", "'s", "are", "'re", "did", "'d", "go", "gone", "went"}]
    said = _before_destination(said)
    if len(said) > 2 and said[0] in {"can", "could", "may", "might"} and said[1] in {"i", "we"}:
        said = said[2:]  # 'can I have it back?'
    rest = [w for w in said if w not in PARTICLES and w not in LEAD_VERBS and w not in FILLERS
            and w not in PLACING_VERBS and w not in {"can", "could", "would", "will", "you", "for"}]
    return bool(rest) and all(w in POINTERS for w in rest)


def _before_destination(said: list[str]) -> list[str]:
    """'bring it over to the grill' -> 'bring it over': the words before a preposition of place
    that follows a pronoun pointing back and comes before the place ('the', 'my'); 'take it off
    completely' ends in no place."""
    for at in range(1, len(said) - 1):
        if said[at] in DESTINATIONS and any(w in POINTERS for w in said[:at]) \
                and said[at + 1] in DETERMINERS | POSSESSIVES:
            return said[:at]
    return said


def roles(text: str, states: Callable[[list[str], str], bool] | None = None) -> list[Clause]:
    """Each clause of `text` with its role; `states` tells a statement ('I spilled a bit')."""
    out: list[Clause] = []
    for clause in split(text):
        said = tokens(clause)
        role: Role = "asks"
        if is_filler(said):
            role = "filler"
        elif is_indifferent(said, after_another=bool(out)):
            role = "indifferent"
        elif is_warning(said):
            role = "warning"
        elif is_purpose(said):
            role = "purpose"
        elif is_reference(said):
            role = "reference"
        elif states is not None and states(said, clause):
            role = "states"
        out.append(Clause(clause, role))
    return out
