"""A description's heading: the line that names the table and the occasion, not its things.

Notes often open with a verbless line that pairs the table's name with a label: "Bench 3,
workspace log 14:20.", "Inventory check, kitchen counter.", "Bedside table, room 12.",
"Kitchen table, 10 items." Beside the name of the table, one bare noun phrase (no article, no
possessive; a count only as a label's number or a count of 'items') says which table, when or
what for: the label is no object. A list of things after the table's name ("Workbench, hammer,
two screwdrivers") has more than one other part, and stays a list.
"""

from __future__ import annotations

from whichone.language.reading.entities import table
from whichone.language.reading.parse import Token
from whichone.language.reading.senses import PHYSICAL, first_lexnames, kind_of

_VERBS = frozenset({"VERB", "AUX"})
_GENERIC = frozenset({"item", "items", "thing", "things", "object", "objects", "piece", "pieces"})
"""Nouns that count whatever is listed ('10 items'), whatever it is."""


def is_heading(sentence: list[Token], first: bool) -> bool:
    """Whether `sentence` (the description's first, if `first`) is a heading of its table."""
    if not first or not sentence or any(t.pos in _VERBS or t.text == ":" for t in sentence):
        return False
    words = [t for t in sentence if t.pos != "PUNCT" or t.text == ","]
    parts: list[list[Token]] = [[]]
    for token in words:
        if token.text == ",":
            parts.append([])
        else:
            parts[-1].append(token)
    if len(parts) != 2 or not all(parts):
        return False
    tables = [p for p in parts if _names_table(p)]
    if len(tables) != 1:
        return False
    label = parts[1] if tables[0] is parts[0] else parts[0]
    return _a_label(label)


def _names_table(part: list[Token]) -> bool:
    nouns = [t.text for t in part if t.pos in ("NOUN", "PROPN")]
    return bool(nouns) and not any(t.pos == "DET" for t in part) and table(nouns[-1])


def _a_label(part: list[Token]) -> bool:
    """A bare noun phrase: no article or possessive, and a number only as a label ('room 12', 'Bench 3')
    or with a noun that counts anything ('10 items')."""
    if any(t.pos in ("DET", "PRON") and t.text not in ("my", "our") for t in part):
        return False
    nouns = [t for t in part if t.pos in ("NOUN", "PROPN")]
    if not nouns:
        return False
    counted = [t for t in part if t.pos == "NUM" and t.start < nouns[-1].start]  # not 'room 12'
    if counted and not any(t.text in _GENERIC for t in nouns):
        return False  # "Desk, two pens": a thing counted
    head = nouns[-1].text
    senses = first_lexnames(head)[:1]
    return any(t.text in _GENERIC for t in nouns) or part[-1].pos == "NUM" \
        or kind_of(" ".join(t.text for t in nouns)) != "thing" \
        or (bool(senses) and senses[0] not in PHYSICAL)  # "inventory check"; "Desk, mug" lists a mug
