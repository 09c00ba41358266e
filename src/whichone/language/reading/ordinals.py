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
from whichone.language.reading.chunk_types import parse_number
from whichone.language.reading.drafts import Book, Draft, Part
from whichone.language.reading.parse import Token
from whichone.language.reading.wordlists import lines, pairs

ORDINALS = {
    "first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7, "eighth": 8,
    "ninth": 9, "tenth": 10, "eleventh": 11, "twelfth": 12, "last": -1,
}  # fmt: skip
_REST = frozenset({"others", "rest", "remaining", "other"})
_CLAUSE_START = frozenset({",", ";", ":", "and", "but", "while", "whereas"})
_ARRANGED = frozenset({"row", "layer", "column", "rows", "layers", "columns"})
_REST_WORDS = frozenset({"one", "ones", "of", "them"})
_COPULA = frozenset({"is", "are", "was", "were"})
_NOT = frozenset({"not", "n't"})  # "are not", "aren't"


@dataclass
class OrdinalFacts:
    """What a sentence says of objects by their place in the order, and of the rest."""

    indexed: dict[int, dict[str, str]] = field(default_factory=dict)  # 1-based; -1 = the last
    rest: dict[str, str] = field(default_factory=dict)
    from_right: bool = False
    used: set[int] = field(default_factory=set)  # token indices read here
    nouns: list[str] = field(default_factory=list)  # "boxes 2 and 4": what the numbers count
    line: str | None = None  # "in the back row, the second is ...": the row the places are in
    counted: list[tuple[int, dict[str, str]]] = field(default_factory=list)  # "all brown but one white one"

    @property
    def empty(self) -> bool:
        return not self.indexed and not self.rest and not self.counted


def _adjectives(tokens: list[Token], k: int) -> tuple[dict[str, str], int]:
    """Attributes from adjectives at `k` ('lit', 'red and gold' keeps the first of a kind)."""
    found: dict[str, str] = {}
    while k < len(tokens):
        attribute = w.attribute_of(tokens[k].text)
        if tokens[k].text in w.COLOR_SHADES and k + 1 < len(tokens) and tokens[k + 1].text in w.COLORS:
            attribute = ("color", f"{tokens[k].text} {tokens[k + 1].text}")  # "dark purple"
            k += 1
        if attribute is not None:
            found.setdefault(*attribute)
        elif tokens[k].text not in ("and", ","):
            break
        k += 1
    return found, k


def _number(tokens: list[Token], j: int) -> int | None:
    """A count right after an ordinal ('the first three'), when a copula, 'from' or 'ones' follows."""
    if j >= len(tokens) or tokens[j].pos != "NUM":
        return None
    value = parse_number(tokens[j].text)
    after = tokens[j + 1].text if j + 1 < len(tokens) else ""
    counted = after in _COPULA or after in ("from", "ones", "of") or w.attribute_of(after) is not None
    return value if value and counted else None


def _skip_noun(tokens: list[Token], j: int) -> int:
    """'the second spanner (in the line) is rusty': the noun after an ordinal, and where it is."""
    if j < len(tokens) and tokens[j].pos == "NOUN" and tokens[j].text not in _ARRANGED \
            and j + 1 < len(tokens) and tokens[j + 1].text in _COPULA | {"in", "on", "from", "of"}:  # fmt: skip
        j += 1
        if tokens[j].text in ("in", "on") and j + 2 < len(tokens) and tokens[j + 1].text == "the" \
                and tokens[j + 2].text in _ARRANGED | {"line", "stack", "pile", "tower"}:  # fmt: skip
            j += 3
    return j


_EXCEPT_FILLERS = frozenset({"the", "one", "for", ",", "which", "that", "this", "who", "and", "it", "of",
                             "them"})
_ENDS = {"bottom": 1, "base": 1, "left": 1, "front": 1, "top": -1, "right": -1, "back": -1}
"""An end of an arrangement, in its order (bottom to top, left to right, front to back): the
first (1) or the last (-1) of it."""


_ALL_OF_THEM = frozenset({"all", "of", "them", "are", "is", "were", "was"})


def _all_of_them(tokens: list[Token], k: int) -> tuple[tuple[str, str], int] | None:
    """'(they are) all red' right before the exception word at `k`: the value the rest take and
    where the phrase starts; None where no 'all' and value come before."""
    if k == 0 or (before := w.attribute_of(tokens[k - 1].text)) is None:
        return None
    start = k - 1
    if before[0] == "color" and k > 1 and tokens[k - 2].text in w.COLOR_SHADES:
        before, start = ("color", f"{tokens[k - 2].text} {before[1]}"), k - 2  # "all dark purple except"
    while start > 0 and tokens[start - 1].text in _ALL_OF_THEM:
        start -= 1
    if "all" not in {t.text for t in tokens[start:k]}:
        return None
    return before, start


def _exception(tokens: list[Token], facts: OrdinalFacts, text: str) -> None:
    """'all red except the last one, which is blue', 'all blue apart from the second from the left
    which is white' (any word of `_data/except_words.txt`), 'all white except the bottom one':
    the rest take the first value, the one named the second. An end of the arrangement alone
    names its first or last member (`_ENDS`)."""
    if facts.indexed:
        return
    at = next((k for k in range(1, len(tokens)) if k not in facts.used and _except_at(tokens, k) > k
               and _all_of_them(tokens, k) is not None), None)  # fmt: skip
    if at is None:
        return
    before, start = _all_of_them(tokens, at) or (("", ""), 0)
    j = _except_at(tokens, at)
    places: list[int] = []
    side = None
    while j < len(tokens):
        word = tokens[j].text
        if word in ORDINALS:
            places.append(ORDINALS[word])
        elif word.isdigit() and text and text[tokens[j].start - 1] == "#":
            places.append(int(word))
        elif word in ("from", "on", "at", "in") and j + 1 < len(tokens):
            skip = 1 + (tokens[j + 1].text == "the" and j + 2 < len(tokens))
            if tokens[j + skip].text in _ENDS:
                side = tokens[j + skip].text  # "the second from the left", "the one at the bottom"
                j += skip
        elif word in _ENDS:
            side = word  # "the bottom one", "the one right at the top": 'right' is said again
        elif word not in _EXCEPT_FILLERS and word not in _COPULA:
            break
        j += 1
    if not places and side is not None:
        places = [_ENDS[side]]  # "all white except the bottom one": the first of a stack
    elif side is not None:
        facts.from_right = _ENDS[side] < 0 and -1 not in places  # "the second from the top"
    said, end = _adjectives(tokens, j)
    if not places or not said or next(iter(said)) != before[0]:
        return
    end += end < len(tokens) and tokens[end].text in _ONES  # "which is the blue one"
    facts.rest.update([before])
    for place in places:
        facts.indexed.setdefault(place, {}).update(said)
    facts.used.update(range(start, end))


_EXCEPT_WORDS = tuple(tuple(phrase.split()) for phrase in lines("except_words"))
_WHICH = frozenset({"which", "that", "who"})
_ONES = frozenset({"one", "ones"})


def _except_at(tokens: list[Token], k: int) -> int:
    """The index after an exception word at `k` ('except (for)', 'apart from', 'but'), or `k`."""
    for phrase in _EXCEPT_WORDS:
        if all(k + i < len(tokens) and tokens[k + i].text == x for i, x in enumerate(phrase)):
            return k + len(phrase)
    return k


def _counted_exception(tokens: list[Token], facts: OrdinalFacts) -> None:
    """'all brown apart from one white one', 'all red except two, which are blue', 'all white but
    one': a count of the group, not a place in it, is set apart; the rest take the first value."""
    if facts.indexed or facts.counted:
        return
    for k in range(1, len(tokens)):
        after = _except_at(tokens, k)
        if after == k or k in facts.used:
            continue
        opening = _all_of_them(tokens, k)
        if opening is None or after >= len(tokens):
            continue
        before, start = opening
        word = tokens[after].text
        count = 1 if word in ("a", "an", "one") else parse_number(word) if tokens[after].pos == "NUM" else None
        if not count:
            continue
        j = after + 1
        said, end = _adjectives(tokens, j)  # "one white one", "two blue ones"
        if said and end < len(tokens) and tokens[end].text in ("one", "ones"):
            end += 1
        elif not said and j < len(tokens) and tokens[j].text in ("one", "ones"):
            j += 1  # "all red except one, which is blue"
        if not said:
            m = j + (j < len(tokens) and tokens[j].text == ",")
            if m + 1 < len(tokens) and tokens[m].text in _WHICH and tokens[m + 1].text in _COPULA:
                said, end = _adjectives(tokens, m + 2)
            end = end if said else j
        if said and next(iter(said)) != before[0]:
            continue
        if end < len(tokens) and tokens[end].pos in ("NOUN", "PROPN") and tokens[end].text not in _ONES:
            continue  # "all red except one blue cup on the left": a noun phrase of its own
        facts.rest.update([before])
        facts.counted.append((count, said))
        facts.used.update(range(start, end))
        return


_LINE_PLACES = frozenset({"front", "back", "middle", "first", "second", "third", "last", "rear", "near", "far"})


def _row_scope(tokens: list[Token], facts: OrdinalFacts) -> int:
    """'In the back row(,) ...' at the sentence's start: the row its places count in; the index after it."""
    if len(tokens) > 4 and tokens[0].text in ("in", "on") and tokens[1].text == "the" \
            and tokens[2].text in _LINE_PLACES and tokens[3].text == "row":  # fmt: skip
        facts.line = tokens[2].text
        end = 4 + (tokens[4].text == ",")
        facts.used.update(range(end))
        return end
    return 0


def _in_row(tokens: list[Token], j: int, facts: OrdinalFacts, placed: bool) -> int:
    """'the second muffin (from the left) in the front row is burnt': the row the place counts in,
    said after the place; the index after it."""
    if placed and facts.line is None and j + 3 < len(tokens) and tokens[j].text in ("in", "of", "on") \
            and tokens[j + 1].text == "the" and tokens[j + 2].text in _LINE_PLACES \
            and tokens[j + 3].text == "row":  # fmt: skip
        facts.line = tokens[j + 2].text
        return j + 4
    return j


def _held(tokens: list[Token], k: int) -> tuple[dict[str, str], int]:
    """'(are) cumin': one noun ending the clause, what the objects hold, or a flavour."""
    if k >= len(tokens) or tokens[k].pos not in ("NOUN", "PROPN"):
        return {}, k
    if k + 1 < len(tokens) and tokens[k + 1].text not in (",", ";", "and", ".", "but"):
        return {}, k
    word = tokens[k].text
    return ({"flavor": word} if word in w.FLAVORS else {"contents": word}), k + 1


def _numbered(tokens: list[Token], k: int) -> bool:
    """'boxes 2 and 4', 'box 3': a noun, then the numbers of its objects in the order."""
    return k + 1 < len(tokens) and tokens[k].pos in ("NOUN", "PROPN") and tokens[k + 1].text.isdigit() \
        and (k + 2 >= len(tokens) or tokens[k + 2].text in ("and", ",", *_COPULA))  # fmt: skip


def read_ordinals(tokens: list[Token], text: str = "") -> OrdinalFacts:
    """The ordinal predicates of one sentence (`text`: the description, for '#3'); the token
    indices it used are in `used`."""
    facts = OrdinalFacts()
    last_said: dict[str, str] = {}
    k = _row_scope(tokens, facts)
    scope_end = k
    while k < len(tokens):
        if k > 0 and tokens[k - 1].text not in _CLAUSE_START and k != scope_end:
            k += 1
            continue
        start = k
        j = k
        places: list[int] = []
        numbered = _numbered(tokens, k)
        if numbered:
            facts.nouns.append(tokens[k].text)
            j += 1
        while j < len(tokens):
            word = tokens[j].text
            if word in ("the", "and", ","):
                j += 1
            elif numbered and word.isdigit():
                places.append(int(word))  # "boxes 2 and 4 are open"
                j += 1
            elif word in ORDINALS and (j + 1 >= len(tokens) or tokens[j + 1].text not in _ARRANGED):
                j += 1
                span = _number(tokens, j)  # "the first three", "the last 2"
                if span is not None:
                    places.extend(range(1, span + 1) if ORDINALS[word] == 1 else range(-span, 0))
                    j += 1
                else:
                    places.append(ORDINALS[word])
                if j < len(tokens) and tokens[j].text in ("one", "ones"):
                    j += 1
                j = _skip_noun(tokens, j)
            elif word.isdigit() and text and tokens[j].start > 0 and text[tokens[j].start - 1] == "#":
                places.append(int(word))  # "#1 and #3 full"
                j += 1
            else:
                break
        j = _in_row(tokens, j, facts, bool(places))
        if j + 2 < len(tokens) and tokens[j].text == "from" and tokens[j + 1].text == "the" \
                and tokens[j + 2].text in ("left", "right"):  # fmt: skip
            facts.from_right = tokens[j + 2].text == "right"
            j += 3
        j = _in_row(tokens, j, facts, bool(places))
        rest = False
        every_other = j + 1 < len(tokens) and tokens[j].text == "every" and tokens[j + 1].text == "other"
        if not places and facts.indexed and j < len(tokens) and (tokens[j].text in _REST or every_other):
            rest = True
            j += 2 if tokens[j].text == "every" else 1
            while j < len(tokens) and (tokens[j].text in _REST_WORDS or tokens[j].pos in ("NOUN", "NUM")) \
                    and w.attribute_of(tokens[j].text) is None:  # fmt: skip
                j += 1  # "every other can", "the rest of them", "the other three"
        bare = j < len(tokens) and tokens[j].text not in _COPULA and w.attribute_of(tokens[j].text) is not None
        if (places or rest) and j < len(tokens) and (tokens[j].text in _COPULA or bare):
            negated = not bare and j + 1 < len(tokens) and tokens[j + 1].text in _NOT
            said, end = _adjectives(tokens, j + (not bare) + negated)
            if not said and facts.line is not None and not bare and not negated:
                said, end = _held(tokens, j + 1)  # "in the middle row the first two are cumin"
            if bare and end < len(tokens) and tokens[end].pos in ("NOUN", "PROPN"):
                said = {}  # "the third red cup": a noun phrase, not a predicate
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
    _exception(tokens, facts, text)
    _counted_exception(tokens, facts)
    return facts


def give_counted(facts: OrdinalFacts, group: Draft, book: Book, span: tuple[int, int]) -> bool:
    """'All brown apart from one white one': the group becomes the counted exception and the
    rest (which of them is which was not said); False where the group cannot take it."""
    taken = sum(count for count, _ in facts.counted)
    if not facts.counted or group.count is None or group.parts or taken >= group.count:
        return False
    for count, said in facts.counted:
        book.add_part(group, Part(count=count, span=span, attrs=dict(said)))
    book.add_part(group, Part(count=group.count - taken, span=span, attrs=dict(facts.rest), rest=True))
    return True
