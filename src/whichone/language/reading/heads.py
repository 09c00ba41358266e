"""What may follow a noun phrase's head in a description: 'of three books', 'of honey', 'of
different sizes', 'of it', 'each', 'either side of'. The chunker's second half (`chunks`)."""

from __future__ import annotations

from whichone.language.reading import words as w
from whichone.language.reading.brands import thing_of_brand
from whichone.language.reading.chunk_types import ARRANGEMENT_NOUNS, Chunk, NounPhrase, _nounish, _singular
from whichone.language.reading.cursor import Cursor
from whichone.language.reading.parse import Token
from whichone.language.reading.senses import depicts, known_noun
from whichone.language.reading.wordlists import words as words_of

_TITLE_GLUE = frozenset({",", "and", "of", "the", "a", "an", "in", "to", "&", ":", "'s"})


class HeadTail(Cursor):
    """The rules for what comes after a head; `noun_phrase` is the chunker's."""

    def noun_phrase(self) -> bool:
        raise NotImplementedError

    def either_side(self, np: NounPhrase) -> bool:
        """'a basket either side of the tureen', 'a lamp on each side of it': two of them, beside it."""
        skip = 1 if self.word() == "on" else 0
        if (self.word(skip), self.word(skip + 1)) not in _either_side_words() or np.count not in (None, 1):
            return False
        np.count, np.plural = 2, True
        if np.head is not None and not np.one:
            np.head = w.singular(np.head) if np.head not in w.PAIRED_NOUNS else np.head
        self.i += skip + 2
        if self.word() == "of":
            self.emit("rel", 1, word="next_to")
        return True

    def contents_length(self, k: int) -> int:
        """How many words from `k` ahead name what a container holds ('olive oil', 'Heinz ketchup')."""
        n = 0
        while (token := self.token(k + n)) is not None and (_flavour(token) or (token.text.isalpha()
                and _nounish(token.text) and (token.pos in ("NOUN", "PROPN", "ADJ") or token.tag == "VBN")
                and token.text not in ARRANGEMENT_NOUNS)):  # fmt: skip  # "baked beans", "chopped nuts"
            n += 1
        while n and (last := self.token(k + n - 1)) is not None and last.pos not in ("NOUN", "PROPN"):
            n -= 1
        return n

    def shown(self, np: NounPhrase) -> bool:
        """Reads the noun phrase after 'of' as what a picture shows, kept unread; False if none."""
        start = self.i
        self.i += 1
        if not self.noun_phrase():
            self.i = start
            return False
        inner = self.out.pop()
        np.unknown.append(f"of {inner.np.head if inner.np is not None and inner.np.head else 'it'}")
        np.shows = True
        return True

    def title_length(self, k: int) -> int:
        """How many words from `k` ahead are a title: capitalised words, with the small words
        and commas between them ('The Hobbit', 'Thinking, Fast and Slow'); 0 if none."""
        n = last = 0
        while (token := self.token(k + n)) is not None and (token.capital or token.text in _TITLE_GLUE):
            n += 1
            if token.capital:
                last = n
        return last

    def of_contents(self, np: NounPhrase, words: list[Token]) -> None:
        """'a jar of honey': one object, the jar, holding honey; 'a can of Coke': a can, brand
        coke; 'a roll of tape': the tape itself; 'a bunch of grapes', 'a roll of paper towels':
        one object, named by the plural, as people name it."""
        for token in [t for t in words if _flavour(t)]:  # "a bag of salt and vinegar crisps"
            np.attrs["flavor"] = token.text
        words = [t for t in words if not _flavour(t)]
        brand = [t.text for t in words if t.capital and t.pos == "PROPN"]
        rest = [t for t in words if not (t.capital and t.pos == "PROPN")]
        held = " ".join([*(t.text for t in rest[:-1]), _singular(rest[-1], rest[-1].text)]) if rest else ""
        branded = thing_of_brand(" ".join(t.text for t in words))
        portion = w.singular(np.head or "") in words_of("portions")  # "three sheets of paper", too
        if portion and branded is not None:
            np.head, np.attrs["brand"] = branded  # "two bars of Dove": two soaps, brand Dove
            return
        if portion and held:
            said = [t.text for t in rest]
            while len(said) > 1 and not known_noun(" ".join(said)) and (attribute := w.attribute_of(said[0])):
                np.attrs.setdefault(*attribute)  # "two balls of yellow wool": wool, yellow
                said.pop(0)
            many = rest[-1].plural_noun and rest[-1].text == said[-1]  # "a bunch of grapes": the grapes
            np.head = " ".join([*said[:-1], said[-1] if many else held.split()[-1]])
            if brand:
                np.attrs["brand"] = " ".join(brand)
            return
        if brand:
            np.attrs["brand"] = " ".join(brand)
        if held:
            np.attrs["contents"] = held

    def after_head(self, np: NounPhrase) -> None:
        """What may follow a head: 'of three books', 'of different sizes', 'of coffee', 'each'."""
        if np.arrangement and self.word() == "of":
            self.i += 1
            if self.noun_phrase():
                inner = self.out.pop()
                assert inner.np is not None  # noun_phrase() only emits np chunks with one
                members = inner.np
                members.arrangement = np.arrangement
                members.rows, members.columns = np.rows, np.columns
                members.units = np.count if np.plural else None
                members.definite = np.definite
                members.position = np.position
                kept = {k: v for k, v in np.attrs.items() if k != "size"}  # "a little pyramid of blocks"
                members.attrs = {**kept, **members.attrs}
                if members.head and members.plural and members.head not in w.PAIRED_NOUNS:
                    members.head = w.singular(members.head)
                self.out[-1] = Chunk("np", self.out[-1].start, inner.end, np=members)
            return
        if self.word() in ("of", "in") and self.word(1) in w.DIFFERENCE and self.word(2) in w.ATTRIBUTE_NOUNS:
            np.different.append(w.ATTRIBUTE_NOUNS[self.word(2)])
            self.i += 3
        elif self.word() == "of" and self.word(1) in ("it", "them") and np.head in words_of("portions") \
                and np.count is not None:  # fmt: skip
            # "a stack of card, three sheets of it": the card is three sheets
            np.partitive = Chunk("pron", self.t[self.i + 1].start, self.t[self.i + 1].end, word=self.word(1))
            np.head = None
            self.i += 2
        elif self.word() == "of" and np.head in words_of("copies") and (n := self.title_length(1)):
            np.attrs["title"] = " ".join(t.text for t in self.t[self.i + 1 : self.i + 1 + n]).replace(" ,", ",")
            np.head = "book"  # "a copy of The Hobbit": a book, titled
            self.i += 1 + n
        elif self.word() == "of" and np.head is not None and depicts(np.head) and self.shown(np):
            pass  # "a framed photo of his dog": what it shows is on it, not on the table
        elif self.word() == "of" and (n := self.contents_length(1)):
            self.of_contents(np, self.t[self.i + 1 : self.i + 1 + n])
            self.i += 1 + n
        elif self.word() == "of" and (m := self.measure(1)) and (n := self.contents_length(1 + m)):
            np.unknown.append(" ".join(t.text for t in self.t[self.i + 1 : self.i + 1 + m]))
            self.of_contents(np, self.t[self.i + 1 + m : self.i + 1 + m + n])  # "two sheets of 120 grit paper"
            self.i += 1 + m + n
        elif self.word() == "of" and self.number(1) is not None and np.count in (None, 1):
            self.i += 1  # "a box of 48 crayons": the crayons are objects, in the box
            inner_start = self.i
            if self.noun_phrase():
                inner = self.out.pop()
                np.contents = inner.np
            else:
                self.i = inner_start - 1
        self.out[-1].end = self.t[self.i - 1].end
        if self.either_side(np):
            return
        if self.word() == "each" and np.count is not None:
            np.each = True
            self.i += 1
        elif self.word() in ("in", "on") and self.word(1) == "each" and np.count is not None:
            np.each = True  # "four plates in each": so many in each of the groups just named
            np.each_in = self.word()
            self.i += 2
        self.out[-1].end = self.t[self.i - 1].end


def _either_side_words() -> tuple[tuple[str, ...], ...]:
    return tuple((first, second) for first in ("either", "each", "both") for second in ("side", "sides"))


def _flavour(token: Token) -> bool:
    """A flavour of two foods, merged into one token ('salt and vinegar')."""
    said = w.attribute_of(token.text) if " and " in token.text else None
    return said is not None and said[0] == "flavor"
