"""The chunker's cursor over a sentence's tokens: looking ahead, numbers, dimensions, and
the tests that use the parser's tags (is this a noun, a plural, one WordNet compound)."""

from __future__ import annotations

from whichone.language.reading import words as w
from whichone.language.reading.chunk_types import (
    _NOUN_ARCS,
    _TENS,
    COLOR_NOUNS,
    ONE_PRONOUN_BEFORE,
    Chunk,
    _adjective,
    _nounish,
    _plural,
    parse_number,
)
from whichone.language.reading.parse import Token
from whichone.language.reading.phrasal import made_of
from whichone.language.reading.senses import is_thing, is_unit, known_noun, noun_only, purpose_compound
from whichone.language.reading.wordlists import words


class Cursor:
    """Tokens, a position in them, and the chunks emitted so far."""

    def __init__(self, toks: list[Token]) -> None:
        self.t = toks
        self.i = 0
        self.out: list[Chunk] = []

    def word(self, k: int = 0) -> str:
        j = self.i + k
        return self.t[j].text if 0 <= j < len(self.t) else ""

    def at(self, *words: str) -> bool:
        return all(self.word(k) == x for k, x in enumerate(words))

    def token(self, k: int = 0) -> Token | None:
        j = self.i + k
        return self.t[j] if 0 <= j < len(self.t) else None

    def nounish(self, k: int = 0) -> bool:
        """Whether the word `k` ahead can be (part of) a noun: by the word lists, then by its tag.

        The parser's verbs, adverbs and adjectives are not nouns ("thick", "deep",
        "gleaming"), unless WordNet knows the word as a noun and the parser made it the
        head of a noun phrase's modifier arc (a compound or an object).
        """
        token = self.token(k)
        if token is None or not _nounish(token.text):
            return False
        if token.pos in ("NOUN", "PROPN", "NUM", "X", ""):
            return True
        if token.pos == "ADJ" and token.text in COLOR_NOUNS:
            return True
        before, after = self.token(k - 1), self.token(k + 1)
        if token.pos == "VERB" and before is not None and before.pos in ("NUM", "DET") and after is not None \
                and after.pos in ("NOUN", "PROPN") and known_noun(token.text):  # fmt: skip
            return True  # "sixteen shot glasses": a noun the tagger took for a verb
        if token.pos == "ADJ" and before is not None and (before.pos == "DET" or before.capital) \
                and (after is None or after.pos not in ("NOUN", "PROPN", "ADJ", "NUM", "PRON")) \
                and (after is None or after.text not in ("one", "ones")) and known_noun(token.text) \
                and is_thing(token.text):  # fmt: skip
            return True  # "a lighter on the right", "a Bic lighter": a noun the tagger took for a comparative
        if token.pos == "ADJ" and after is not None and after.pos in ("NOUN", "PROPN") \
                and noun_only(token.text):  # fmt: skip
            return True  # "a glue gun": a noun, never an adjective, the tagger took for one
        if token.pos in ("VERB", "AUX") and before is not None and before.text in (",", ";", ":", "+") \
                and token.text in words("household"):  # fmt: skip
            return True  # "plate, fork on the left": a thing in a list the tagger took for a verb
        return token.pos in ("ADJ", "VERB") and token.dep in _NOUN_ARCS and known_noun(token.text) \
            and token.tag not in ("VBG", "VBD", "JJR", "JJS")

    def compound(self, closed: bool = False) -> bool:
        """Whether this word and the next are one noun in WordNet ('watering can'), colours aside;
        `closed`: one noun written as one word ('tooth brush' is 'toothbrush')."""
        token, following = self.token(), self.token(1)
        if token is None or following is None or not token.text.isalpha() or not following.text.isalpha():
            return False
        said = w.attribute_of(token.text)
        if said is not None and said[0] != "material":
            return False  # "small white" is a butterfly, but here a size and a colour
        if said is not None and made_of(token.text, following.text):
            return False  # "a paper cup" is a cup made of paper
        if not _nounish(token.text) or not _nounish(following.text):
            return False
        spaced = known_noun(following.text) and known_noun(f"{token.text} {following.text}")
        if not closed and not spaced and token.tag == "VBG" and purpose_compound(token.text, following.text):
            return True  # "my reading glasses", "a spinning top": named for what it is used for
        if closed:
            return not spaced and known_noun(following.text) and known_noun(token.text + following.text)
        return spaced

    def plural(self, k: int = 0) -> bool:
        """Whether the word `k` ahead is a plural noun: the parser's tag, else the spelling rules."""
        token = self.token(k)
        return token is not None and _plural(token, token.text)

    def emit(self, kind: str, n: int, **fields: object) -> Chunk:
        chunk = Chunk(kind, self.t[self.i].start, self.t[self.i + n - 1].end, **fields)  # type: ignore[arg-type]
        self.out.append(chunk)
        self.i += n
        return chunk

    def number(self, k: int = 0) -> tuple[int, int] | None:
        """(value, tokens used) of a number starting `k` tokens ahead, or None."""
        j = self.i + k
        if j >= len(self.t):
            return None
        first = self.t[j].text
        if first.isdigit():
            return int(first), 1
        if first == "one" and (
            j > 0 and (self.t[j - 1].text in ONE_PRONOUN_BEFORE or _adjective(self.t[j - 1].text))
        ):
            return None
        if first in ("a", "an") and j + 1 < len(self.t) and self.t[j + 1].text == "dozen":
            return 12, 2
        if first == "half" and [x.text for x in self.t[j + 1 : j + 3]] == ["a", "dozen"]:
            return 6, 3
        if parse_number(first) is None or first in ("a", "an") or self.t[j].pos in ("ADV", "SCONJ"):
            return None  # "once the kettle boiled", "twice": no count
        end = j + 1
        while end < len(self.t):
            nxt = self.t[end].text
            if nxt == "and" and end + 1 < len(self.t) and parse_number(self.t[end + 1].text) is not None:
                end += 2
            elif parse_number(nxt) is not None and nxt not in ("a", "an") and not nxt.isdigit() and (
                nxt != "one" or self.t[end - 1].text in _TENS
            ):
                end += 1
            else:
                break
        value = parse_number(" ".join(x.text for x in self.t[j:end]))
        if value is None:
            return None
        if end < len(self.t) and self.t[end].text in ("dozen", "dozens"):
            return int(value) * 12, end - j + 1
        return int(value), end - j

    def measure(self, k: int) -> int:
        """Tokens used by an amount starting `k` tokens ahead ('250 g', '100 ml', 'two litre'),
        or 0: a number followed by a unit of measure says how much, never how many."""
        n = self.number(k)
        if n is None or not is_unit(self.word(k + n[1])):
            return 0
        return n[1] + 1

    def measures(self, k: int) -> int:
        """Tokens used by amounts that share the last one's unit ('80, 120 and 240 grit', '5 or
        10 ml'), or 0: each number there is how much of something, none is how many."""
        j = k
        while (n := self.number(j)) is not None and not self.measure(j):
            j += n[1]
            if self.word(j) not in (",", "and", "or", "to"):
                return 0
            j += 1 + (self.word(j) == "," and self.word(j + 1) in ("and", "or"))
        return j - k + self.measure(j) if self.measure(j) else 0

    def counted_before_unit(self, m: int) -> bool:
        """'4 pint glasses', '3 pound coins': a number above one, a unit in the singular, then a
        plural noun: the number counts the nouns and the unit sizes each ('a 4 pint jug' does not)."""
        n = self.number(0)
        unit, after = self.token(m - 1), self.token(m)
        singular_unit = unit is not None and unit.text == w.singular(unit.text)
        return n is not None and n[0] > 1 and n[1] + 1 == m and singular_unit \
            and after is not None and after.plural_noun and after.text != w.singular(after.text)  # fmt: skip

    def measured_noun(self, m: int) -> bool:
        """A noun after an amount, perhaps after one word of how it is ('100 mL graduated cylinder',
        '60 watt LED bulb'): the amount is the noun's size, not its count."""
        token = self.token(m)
        if self.nounish(m):
            return True
        return token is not None and token.pos in ("ADJ", "VERB") and token.tag not in ("VBZ", "VBP") \
            and self.nounish(m + 1)  # fmt: skip

    # -- the chunker ------------------------------------------------------------------------

    def dimensions(self, k: int) -> tuple[int, int, int] | None:
        """(first, second, tokens) of 'three by three' starting `k` tokens ahead."""
        a = self.number(k)
        if a is None or self.word(k + a[1]) not in ("by", "x"):
            return None
        b = self.number(k + a[1] + 1)
        if b is None:
            return None
        return a[0], b[0], a[1] + 1 + b[1]
