"""Runs of bare attribute words along an arrangement: "red, white, red", "two blue, a black and
a red", "navy at the bottom, then white", "..., blue, and a green one at the top". Each item is
perhaps counted or placed; a noun after the run makes it a noun phrase ("red and blue cups")."""

from __future__ import annotations

from whichone.language.reading import words as w
from whichone.language.reading.chunk_types import parse_number
from whichone.language.reading.parse import Token
from whichone.language.reading.sequence_facts import Sequence, SequenceFacts

_JOINS = frozenset({",", "and", "then", ";"})
_COUNT_WORDS = frozenset({"a", "an", "one"})
PLACE_PREPS = frozenset({"at", "on", "in"})
START_PLACES = frozenset({"bottom", "left", "front", "base"})
END_PLACES = frozenset({"top", "right", "back", "end"})
UNDER_WORDS = frozenset({"underneath", "beneath", "below", "under"})
"""A place said alone after a value: at the bottom of the arrangement."""
_SKIP_AFTER_VALUE = frozenset({"again", "too"})
_BEFORE_RUN = frozenset({"alternating", "between", "either", "both", "or"})


def _value(tokens: list[Token], k: int) -> tuple[tuple[str, str] | None, int]:
    """The attribute at `k` ('red', 'pale blue') and the index after it."""
    if k >= len(tokens):
        return None, k
    word = tokens[k].text
    if word in w.COLOR_SHADES and k + 1 < len(tokens) and tokens[k + 1].text in w.COLORS:
        return ("color", f"{word} {tokens[k + 1].text}"), k + 2
    attribute = w.attribute_of(word)
    if attribute is None and word in w.FLAVORS:
        attribute = ("flavor", word)
    return attribute, k + 1


def _item(
    tokens: list[Token], k: int, last: str | None = None
) -> tuple[tuple[int, tuple[str, str], str | None] | None, int]:
    """One item of a run at `k`: [count] value [one] [at the bottom] [again]. With `last` (the
    run's key), the run's last item may be said as a noun phrase: '..., blue, and a (little)
    green one (at the top)'."""
    if k >= len(tokens):
        return None, k
    count = 1
    j = k
    word = tokens[j].text
    if word in _COUNT_WORDS:
        j += 1
    elif word.isdigit() or (tokens[j].pos == "NUM" and (n := parse_number(word)) is not None):
        count = int(word) if word.isdigit() else n  # type: ignore[assignment]
        j += 1
    if last is not None and j > k:
        while j < len(tokens) and (said := w.attribute_of(tokens[j].text)) is not None and said[0] != last \
                and said[0] == "size":  # fmt: skip
            j += 1  # "and a little yellow one"
    value, j = _value(tokens, j)
    if value is None:
        return None, k
    place = None
    one = j < len(tokens) and tokens[j].text in ("one", "ones") and not _next_item(tokens, j, value[0])
    if one and (last is None or value[0] != last or j == k + 1):
        return None, k  # "a red one on the left": a noun phrase of its own
    j += one
    while j < len(tokens) and tokens[j].text in _SKIP_AFTER_VALUE:
        j += 1
    if j < len(tokens) and tokens[j].text in PLACE_PREPS:
        m = j + 1 + (j + 1 < len(tokens) and tokens[j + 1].text == "the")
        if m < len(tokens) and tokens[m].text in START_PLACES | END_PLACES | {"middle"}:
            place, j = tokens[m].text, m + 1
    elif j < len(tokens) and tokens[j].text in UNDER_WORDS:
        place, j = "bottom", j + 1  # "blue underneath and red on top"
    while j < len(tokens) and tokens[j].text in _SKIP_AFTER_VALUE:
        j += 1
    following = tokens[j] if j < len(tokens) else None
    if following is not None and following.pos in ("NOUN", "PROPN") and w.attribute_of(following.text) is None \
            and following.text not in _JOINS and not one:  # fmt: skip
        return None, k  # "red and blue cups": a noun phrase
    return (count, value, place), j


def read_runs(tokens: list[Token], facts: SequenceFacts) -> None:
    k = 0
    while k < len(tokens):
        if k in facts.used or (k > 0 and tokens[k - 1].text in _BEFORE_RUN):
            k += 1
            continue
        if k > 0 and tokens[k - 1].text in ("a", "an", "the") and tokens[k].text not in _COUNT_WORDS:
            k += 1
            continue
        items: list[tuple[int, tuple[str, str], str | None]] = []
        spans: list[tuple[int, int]] = []
        bare_and: list[bool] = []
        commas = pending = 0
        j = k
        join_words: list[str] = []
        while True:
            item, end = _item(tokens, j)
            ends = False
            if len(items) >= 2 and join_words and (item is None or item[1][0] != items[0][1][0]):
                then = j < len(tokens) and tokens[j].text == "then"  # ", and then a green one"
                item, end = _item(tokens, j + then, last=items[0][1][0])  # "..., blue and a green one"
                ends = item is not None
            if item is None or (items and item[1][0] != items[0][1][0]):
                break
            items.append(item)
            spans.append((j, end))
            bare_and.append(join_words == ["and"] and end == j + 1)
            commas += pending
            j = end
            if ends:
                break
            joined = pending = 0
            join_words = []
            while j < len(tokens) and tokens[j].text in _JOINS and joined < 2:
                pending += tokens[j].text in (",", "then")
                join_words.append(tokens[j].text)
                j += 1
                joined += 1
            if not joined and _next_item(tokens, j, items[0][1][0]):
                pending += 1  # "one white one grey": 'one' starts the next item
                continue
            if not joined and not (j < len(tokens) and _plus_between(tokens, spans[-1][1] - 1, j)):
                break
        if len(items) == 1 and _one_of(tokens, k, spans[0][1]):
            facts.used.update(range(k, spans[0][1]))
            run = Sequence(items[0][1][0], [(1, {items[0][1][0]: items[0][1][1]}, items[0][2])],
                           tokens[k].start, tokens[spans[0][1] - 1].end, range(k, spans[0][1]),
                           one_of=True)  # fmt: skip
            facts.runs.append(run)
            k = spans[0][1]
            continue
        if len(items) < 2:
            k += 1
            continue
        lead = k > 0 and (tokens[k - 1].text == ":" or facts.backward is not None)
        plus = _plus_between(tokens, spans[0][1] - 1, spans[1][0])
        placed = items[0][2] is not None and items[1][2] not in (None, items[0][2])
        pair = len(items) == 2 and not commas and not lead and not plus and not placed
        last = spans[-1][1]
        counted_flavours = items[0][1][0] == "flavor" and k > 1 and tokens[k - 1].text == "," \
            and tokens[k - 2].tag == "NNS" and items[0][0] > 1 and items[1][0] > 1  # fmt: skip
        if pair and not counted_flavours and (items[0][0] != 1 or items[1][0] != 1 or items[0][2]
                                              or tokens[k].text in _COUNT_WORDS):
            k = last
            continue
        _place_said_again(items)
        facts.used.update(range(k, last))
        _lead_in(tokens, k, facts)
        run = Sequence(items[0][1][0], [(c, {v[0]: v[1]}, p) for c, v, p in items],
                       tokens[k].start, tokens[last - 1].end, range(k, last), pair,
                       k > 0 and tokens[k - 1].text == ":", tuple(bare_and))  # fmt: skip
        facts.runs.append(run)
        k = last


def _one_of(tokens: list[Token], k: int, end: int) -> bool:
    """'two white mugs (one upside down),': 'one' and a value right after a plural noun, ending
    the phrase, say one of those things has the value."""
    return k > 0 and tokens[k].text == "one" and tokens[k - 1].tag in ("NNS", "NNPS") \
        and (end >= len(tokens) or tokens[end].text in (",", ";", ":"))  # fmt: skip


def _next_item(tokens: list[Token], j: int, key: str) -> bool:
    """Whether 'one' at `j` counts the next value of the run ('one white one grey'), rather
    than standing for the noun ('a white one')."""
    if j + 1 >= len(tokens) or tokens[j].text != "one":
        return False
    value, _ = _value(tokens, j + 1)
    return value is not None and value[0] == key


def _place_said_again(items: list[tuple[int, tuple[str, str], str | None]]) -> None:
    """'one red, one grey, red on the left': a last value said again with a place is where the
    one of that value is, not one more object."""
    if len(items) < 3:
        return
    count, value, place = items[-1]
    same = [i for i, item in enumerate(items[:-1]) if item[1] == value]
    if place is None or count != 1 or len(same) != 1 or items[same[0]][0] != 1 or items[same[0]][2]:
        return
    items[same[0]] = (1, value, place)
    items.pop()


def _plus_between(tokens: list[Token], a: int, b: int) -> bool:
    """'red + blue': the parser drops '+', so two values meet with nothing kept between them."""
    return 0 <= a < b < len(tokens) and b == a + 1 and tokens[b].start - tokens[a].end <= 3 \
        and w.attribute_of(tokens[b].text) is not None  # fmt: skip


def _lead_in(tokens: list[Token], k: int, facts: SequenceFacts) -> None:
    """'the colours are', 'Colours left to right:', 'by colour:' before a run: read with it."""
    j = k - 1
    while j >= 0 and (tokens[j].text in (":", ",", "are", "is", "the", "by") or j in facts.used):
        j -= 1
    if j >= 0 and tokens[j].text in w.ATTRIBUTE_NOUNS:
        start = j - 1 if j > 0 and tokens[j - 1].text in ("the", "by") else j
        facts.used.update(i for i in range(start, k) if tokens[i].text not in (":", ","))
