"""Values listed along an arrangement: "from the bottom up: red, white, red", "blue, blue,
orange, from left to right", "two blue, a black and a red", "navy at the bottom, then white".

A rule over one sentence's tagged tokens, read before the chunker (like the ordinal
predicates): a run of bare attribute words of one kind (each perhaps counted, "two blue",
or placed, "at the bottom"), joined by commas, "and", "then" or "+", with no noun after
any of them (else "red and blue cups" is a noun phrase). A run of two needs a comma,
"then" or "+", or a colon or direction before it ("grey and yellow" alone may be one
object's colours). The rule also reads the direction the sentence gives ("left to right",
"going up", "from the top down") and "the colours are" before the run. The reader gives
the values to the group the run counts out (`whichone.language.reading.rules`).

Size gradients are read here too: "from smallest to largest", "small to large",
"biggest at the bottom": each object's size is its place along the order.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from whichone.language.reading import words as w
from whichone.language.reading.chunk_types import parse_number
from whichone.language.reading.parse import Token
from whichone.language.reading.senses import wordnet

_JOINS = frozenset({",", "and", "then", ";"})
_COUNT_WORDS = frozenset({"a", "an", "one"})
_PLACE_PREPS = frozenset({"at", "on", "in"})
_START_PLACES = frozenset({"bottom", "left", "front", "base"})
_END_PLACES = frozenset({"top", "right", "back", "end"})
_SKIP_AFTER_VALUE = frozenset({"again", "too"})
_BEFORE_RUN = frozenset({"alternating", "between", "either", "both", "or"})
_FORWARD = (
    ("from", "left", "to", "right"), ("left", "to", "right"), ("l", "to", "r"), ("from", "the", "left"),
    ("from", "left"), ("from", "the", "bottom", "up"), ("bottom", "up"), ("from", "bottom", "to", "top"),
    ("bottom", "to", "top"), ("going", "up"), ("upwards",), ("front", "to", "back"),
    ("from", "front", "to", "back"), ("from", "the", "front"), ("from", "the", "bottom"), ("from", "bottom"),
)  # fmt: skip
_BACKWARD = (
    ("from", "right", "to", "left"), ("right", "to", "left"), ("r", "to", "l"), ("from", "the", "right"),
    ("from", "right"), ("from", "the", "top", "down"), ("top", "down"), ("from", "top", "to", "bottom"),
    ("top", "to", "bottom"), ("going", "down"), ("downwards",), ("back", "to", "front"),
    ("from", "back", "to", "front"), ("from", "the", "back"), ("from", "the", "top"), ("from", "top"),
)  # fmt: skip
_SMALL = frozenset({"smallest", "small", "shortest", "short", "thinnest", "narrowest", "lowest", "least"})
_AFTER_COMPARATIVE = frozenset({"than", "the", "one", "below", "above", "it", "under", "beneath", "going", "up",
                                "down"})
_LARGE = frozenset({"largest", "large", "biggest", "big", "tallest", "tall", "widest", "longest", "highest"})


@dataclass
class Sequence:
    """Values listed in order: `items` are (count, {key: value}, place or None)."""

    key: str
    items: list[tuple[int, dict[str, str], str | None]]
    start: int  # character offset of the run, for messages
    end: int
    tokens: range = range(0)  # the run's token indices in the sentence
    pair: bool = False  # "black and white": one object's two colours, or two objects' colours
    after_colon: bool = False  # "three cups: two blue and one green": the group before the colon
    uncounted_and: tuple[bool, ...] = ()  # per item: joined to the one before by a bare "and", no count
    one_of: bool = False  # "two white mugs (one upside down)": one of the group just named

    def pairs_joined(self) -> Sequence | None:
        """'2 red and blue, 1 silver': the run with each bare 'and' joining two values of the
        same objects (two red-and-blue ones, one silver), or None where no 'and' joins."""
        absorbing = [self.items[i - 1][0] for i, joined in enumerate(self.uncounted_and) if joined and i]
        if not absorbing or max(absorbing) < 2:
            return None  # "red and yellow and blue": three values, or one object's three colours
        items: list[tuple[int, dict[str, str], str | None]] = []
        for (count, attrs, place), joined in zip(self.items, self.uncounted_and, strict=False):
            if joined and items:
                before = items[-1]
                items[-1] = (before[0], {self.key: f"{before[1][self.key]} and {attrs[self.key]}"}, before[2])
            else:
                items.append((count, attrs, place))
        return Sequence(self.key, items, self.start, self.end, self.tokens, False, self.after_colon)

    @property
    def joined(self) -> dict[str, str]:
        """A pair as one value: 'black and white'."""
        return {self.key: " and ".join(attrs[self.key] for _, attrs, _ in self.items)}

    @property
    def total(self) -> int:
        return sum(count for count, _, _ in self.items)

    @property
    def one_by_one(self) -> bool:
        return all(count == 1 for count, _, _ in self.items)


@dataclass
class SequenceFacts:
    """What one sentence lists along an arrangement."""

    runs: list[Sequence] = field(default_factory=list)
    gradient: int = 0  # +1: size grows along the order, -1: it shrinks, 0: none said
    gradient_span: tuple[int, int] = (0, 0)
    backward: bool | None = None  # the sentence's direction: None when it says none
    used: set[int] = field(default_factory=set)

    @property
    def empty(self) -> bool:
        return not self.runs and not self.gradient


def _at(tokens: list[Token], k: int, words: tuple[str, ...]) -> bool:
    return all(k + j < len(tokens) and tokens[k + j].text == x for j, x in enumerate(words))


_DIRECTIONS: dict[str, list[tuple[bool, tuple[str, ...]]]] = {}
for _backward, _phrases in ((False, _FORWARD), (True, _BACKWARD)):
    for _phrase in _phrases:
        _DIRECTIONS.setdefault(_phrase[0], []).append((_backward, _phrase))


def _direction(tokens: list[Token], facts: SequenceFacts) -> None:
    """The first direction phrase of the sentence: its tokens are used, `backward` set."""
    for k in range(len(tokens)):
        for backward, phrase in _DIRECTIONS.get(tokens[k].text, ()):
            if _at(tokens, k, phrase):
                facts.backward = backward
                lead = k > 0 and tokens[k - 1].text in ("going", "running", "counting", "reading")
                facts.used.update(range(k - lead, k + len(phrase)))
                return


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
    if j < len(tokens) and tokens[j].text in _PLACE_PREPS:
        m = j + 1 + (j + 1 < len(tokens) and tokens[j + 1].text == "the")
        if m < len(tokens) and tokens[m].text in _START_PLACES | _END_PLACES | {"middle"}:
            place, j = tokens[m].text, m + 1
    while j < len(tokens) and tokens[j].text in _SKIP_AFTER_VALUE:
        j += 1
    following = tokens[j] if j < len(tokens) else None
    if following is not None and following.pos in ("NOUN", "PROPN") and w.attribute_of(following.text) is None \
            and following.text not in _JOINS and not one:  # fmt: skip
        return None, k  # "red and blue cups": a noun phrase
    return (count, value, place), j


def _runs(tokens: list[Token], facts: SequenceFacts) -> None:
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
        pair = len(items) == 2 and not commas and not lead and not plus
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


def _gradient(tokens: list[Token], facts: SequenceFacts) -> None:
    """'from smallest to largest', 'small to large', 'biggest at the bottom', 'largest on the left'."""
    for k, token in enumerate(tokens):
        word = token.text
        if word not in _SMALL and word not in _LARGE:
            continue
        grows = 1 if word in _SMALL else -1
        j = k + 1 + (k + 1 < len(tokens) and tokens[k + 1].text in ("one", "ones"))
        j, place = _place_after(tokens, j)
        if j + 1 < len(tokens) and tokens[j].text == "to":
            m = j + 1 + (tokens[j + 1].text == "the")
            other = tokens[m].text if m < len(tokens) else ""
            if (grows == 1 and other in _LARGE) or (grows == -1 and other in _SMALL):
                end, _ = _place_after(tokens, m + 1 + (m + 1 < len(tokens) and tokens[m + 1].text == "one"))
                start = k - 1 if k > 0 and tokens[k - 1].text in ("from", "the") else k
                start = start - 1 if start > 0 and tokens[start - 1].text == "from" else start
                facts.gradient = -grows if place in _END_PLACES else grows
                facts.used.update(range(start, end))
                facts.gradient_span = (tokens[start].start, tokens[end - 1].end)
                return
        if place is not None and word.endswith("est"):  # "biggest at the bottom"
            facts.gradient = -grows if place in _END_PLACES else grows
            start = k - 1 if k > 0 and tokens[k - 1].text == "the" else k
            facts.used.update(range(start, j))
            facts.gradient_span = (tokens[start].start, tokens[j - 1].end)
            _each_smaller(tokens, j, facts)
            return


def _place_after(tokens: list[Token], j: int) -> tuple[int, str | None]:
    if j < len(tokens) and tokens[j].text in _PLACE_PREPS:
        m = j + 1 + (j + 1 < len(tokens) and tokens[j + 1].text == "the")
        if m < len(tokens) and tokens[m].text in _START_PLACES | _END_PLACES:
            return m + 1, tokens[m].text
    return j, None


def _each_smaller(tokens: list[Token], j: int, facts: SequenceFacts) -> None:
    """'... and each one smaller (than the one below it) (going up)': said of the same gradient."""
    for k in range(j, min(len(tokens), j + 12)):
        if tokens[k].text in ("smaller", "larger", "bigger", "shorter", "taller"):
            end = k + 1
            while end < len(tokens) and tokens[end].text in _AFTER_COMPARATIVE:
                end += 1
            start = k - 1 if tokens[k - 1].text == "one" else k
            start = start - 1 if tokens[start - 1].text == "each" else start
            start = start - 1 if tokens[start - 1].text == "and" else start
            facts.used.update(range(start, end))
            return


def read_sequences(tokens: list[Token], taken: set[int] | frozenset[int] = frozenset()) -> SequenceFacts:
    """The value runs and size gradient of one sentence, leaving alone the tokens in `taken`
    (read by another rule); the token indices read here are in `used`."""
    facts = SequenceFacts(used=set(taken))
    _gradient(tokens, facts)
    _runs_with_direction(tokens, facts)
    facts.used -= set(taken)
    return facts


def _runs_with_direction(tokens: list[Token], facts: SequenceFacts) -> None:
    probe = SequenceFacts(used=set(facts.used))
    _direction(tokens, probe)
    direction = probe.used - facts.used
    facts.backward = probe.backward
    facts.used |= direction
    _runs(tokens, facts)
    if not facts.runs and not facts.gradient:
        facts.used -= direction
        facts.backward = None


def names_a_time(word: str) -> bool:
    """Whether WordNet's first sense of `word` is a time ('Christmas', 'Monday'): such a capital
    before a noun names a season or a day, not a brand."""
    net = wordnet()
    senses = net.senses(word.lower()) if net is not None else ()
    return bool(senses) and senses[0].lexname == "noun.time"
