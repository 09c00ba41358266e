"""Ordinal predicates: "the second and fourth are lit; the others are not".

A rule over one sentence's tagged tokens: at the start of a clause, ordinal words joined
by "and" or commas ("the first and the third", "the second, fourth and fifth", with
"from the left/right" after them), then "is"/"are", then adjectives the reader knows.
After those, in the same sentence, "the others/the rest/every other (one) are ..." gives the
remaining objects a value, and
"... are not" the opposite of the value just given (`_data/antonyms.txt`: lit, unlit).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from whichone.language.reading import words as w
from whichone.language.reading.parse import Token
from whichone.language.reading.wordlists import pairs

ORDINALS = {
    "first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7, "eighth": 8,
    "ninth": 9, "tenth": 10, "eleventh": 11, "twelfth": 12, "last": -1,
}  # fmt: skip
_REST = frozenset({"others", "rest", "remaining", "other"})
_CLAUSE_START = frozenset({",", ";", ":", "and", "but", "while", "whereas"})
_ARRANGED = frozenset({"row", "layer", "column", "rows", "layers", "columns"})
_REST_WORDS = frozenset({"one", "ones", "of", "them"})
_COPULA = frozenset({"is", "are", "was", "were"})


@dataclass
class OrdinalFacts:
    """What a sentence says of objects by their place in the order, and of the rest."""

    indexed: dict[int, dict[str, str]] = field(default_factory=dict)  # 1-based; -1 = the last
    rest: dict[str, str] = field(default_factory=dict)
    from_right: bool = False
    used: set[int] = field(default_factory=set)  # token indices read here

    @property
    def empty(self) -> bool:
        return not self.indexed and not self.rest


def _adjectives(tokens: list[Token], k: int) -> tuple[dict[str, str], int]:
    """Attributes from adjectives at `k` ('lit', 'red and gold' keeps the first of a kind)."""
    found: dict[str, str] = {}
    while k < len(tokens):
        attribute = w.attribute_of(tokens[k].text)
        if attribute is not None:
            found.setdefault(*attribute)
        elif tokens[k].text not in ("and", ","):
            break
        k += 1
    return found, k


def read_ordinals(tokens: list[Token]) -> OrdinalFacts:
    """The ordinal predicates of one sentence; the token indices it used are in `used`."""
    facts = OrdinalFacts()
    last_said: dict[str, str] = {}
    k = 0
    while k < len(tokens):
        if k > 0 and tokens[k - 1].text not in _CLAUSE_START:
            k += 1
            continue
        start = k
        j = k
        places: list[int] = []
        while j < len(tokens):
            word = tokens[j].text
            if word in ("the", "and", ","):
                j += 1
            elif word in ORDINALS and (j + 1 >= len(tokens) or tokens[j + 1].text not in _ARRANGED):
                places.append(ORDINALS[word])
                j += 1
                if j < len(tokens) and tokens[j].text in ("one", "ones"):
                    j += 1
            else:
                break
        if j + 2 < len(tokens) and tokens[j].text == "from" and tokens[j + 1].text == "the" \
                and tokens[j + 2].text in ("left", "right"):  # fmt: skip
            facts.from_right = tokens[j + 2].text == "right"
            j += 3
        rest = False
        every_other = j + 1 < len(tokens) and tokens[j].text == "every" and tokens[j + 1].text == "other"
        if not places and facts.indexed and j < len(tokens) and (tokens[j].text in _REST or every_other):
            rest = True
            j += 2 if tokens[j].text == "every" else 1
            while j < len(tokens) and (tokens[j].text in _REST_WORDS or tokens[j].pos == "NOUN"):
                j += 1  # "every other can", "the rest of them"
        if (places or rest) and j < len(tokens) and tokens[j].text in _COPULA:
            negated = j + 1 < len(tokens) and tokens[j + 1].text == "not"
            said, end = _adjectives(tokens, j + 1 + negated)
            if negated:
                opposite = pairs("antonyms")
                said = {key: opposite[v] for key, v in (said or last_said).items() if v in opposite}
            if said:
                if rest:
                    facts.rest.update(said)
                for place in places:
                    facts.indexed.setdefault(place, {}).update(said)
                last_said = said
                facts.used.update(range(start, end))
                k = end
                continue
        k = max(k + 1, start + 1)
    return facts
