"""Tokens and chunks: a scene description cut into the pieces the rules reader interprets.

A chunk is a noun phrase ("twenty identical red blocks", "a stack of three books"), a
relation ("on top of", "to their right"), an arrangement ("in a row", "in a two by two
square"), a position ("at the bottom"), a direction ("from left to right"), a pronoun, a
clause boundary, or a word nothing here knows (kept, so the reader can say it did not
read it). Number words become numbers with `number-parser`; "a dozen", "a pair of",
"a couple of" are handled here, since it does not know them. Every chunk keeps its
character span in the description, for messages. The fixed phrases a chunk may start with
are `phrases`' rules, what may follow a head `heads`'.
"""

from __future__ import annotations

from whichone.language.reading import words as w
from whichone.language.reading.brands import full_name, names_a_standard, thing_of_brand, thing_of_form
from whichone.language.reading.chunk_types import (
    _NOT_ATTRIBUTES,
    _NOT_NOUNS,
    _RELATIONS,
    ARRANGEMENT_NOUNS,
    BOUNDARIES,
    COLOR_NOUNS,
    POSITION_WORDS,
    PRONOUNS,
    Chunk,
    NounPhrase,
    _adjective,
    _nounish,
    _plural,
    _singular,
)
from whichone.language.reading.compounds import kind_before_head, name_compound
from whichone.language.reading.parse import Token
from whichone.language.reading.phrases import FixedPhrases
from whichone.language.reading.senses import kind_of, noun_only, shaker_of
from whichone.language.reading.sequences import names_a_time
from whichone.language.reading.wordlists import words as words_of


class Chunker(FixedPhrases):
    """Cuts one sentence's tokens into chunks, left to right."""

    def run(self) -> list[Chunk]:
        while self.i < len(self.t):
            if not (self.phrase() or self.noun_phrase()):
                self.single()
        return self.out

    def single(self) -> None:
        word = self.word()
        if word in BOUNDARIES:
            self.emit("boundary", 1, word=word)
        elif word in PRONOUNS:
            self.emit("pron", 1, word=word)
        elif word in w.HOLD_VERBS:
            self.emit("hold", 1, word=word)
        elif word == "with":
            self.emit("with", 1, word=word)
        elif word in w.FILLERS or word in ("of", "a", "an", "one", "all", "both", "each", "every"):
            if word in ("all", "both", "each", "every"):
                self.emit("each", 1, word=word)
            else:
                self.emit("filler", 1, word=word)
        elif word in w.SAMENESS:
            self.emit("same", 1, word=word)
        elif word in w.DIFFERENCE and self.word(1) in w.ATTRIBUTE_NOUNS:
            self.emit("diff", 2, key=w.ATTRIBUTE_NOUNS[self.word(1)])
        elif (attribute := _adjective(word)) is not None:
            self.emit("adj", 1, key=attribute[0], value=attribute[1])
        elif word in _RELATIONS:
            self.emit("rel", 1, word=_RELATIONS[word])
        elif word in POSITION_WORDS and word not in ("first", "second", "third", "next", "last"):
            self.emit("pos", 1, word=POSITION_WORDS[word])
        else:
            self.emit("other", 1, word=word)

    def noun_phrase(self) -> bool:
        start = self.i
        np = NounPhrase()
        k = 0
        pairs = 0  # "a pair of", "two pairs of": how many pairs were said
        word = self.word()
        if word in ("the", "its", "their", "my", "his", "her", "our", "your"):
            np.definite, k = True, 1
            np.possessive = word in ("its", "their")
            np.owned = word in ("my", "his", "her", "our", "your", "their")
            np.owner = word if np.owned else None
            if self.word(1) in ("other", "others", "rest", "remaining"):
                return False
            if (n := self.number(1)) is not None and not self.dimensions(1):
                np.count, k = n[0], 1 + n[1]
        elif word in ("a", "an") and self.word(1) in ("pair", "couple") and self.word(2) == "of":
            np.count, k = 2, 3
            pairs = 1 if self.word(1) == "pair" else 0
        elif word in ("left", "right", "front", "back", "top", "bottom", "middle") and self.i == 0 \
                and self.word(1) in ARRANGEMENT_NOUNS:  # "Left tower, from the bottom up: ..."
            np.definite, k = True, 0
        elif word in ("a", "an", "another", "single") and self.number() is None and self.word(1) != "few":
            np.count, k = 1, 1 + (word != "single" and self.word(1) in ("single", "lone", "solitary"))
        elif (m := self.measure(0)) and self.measured_noun(m) and not self.counted_before_unit(m):
            np.count, k = 1, m  # "250 g block of butter": one block, its weight said
            np.unknown.append(" ".join(t.text for t in self.t[self.i : self.i + m]))
        elif (m := self.measures(0)) and not self.counted_before_unit(m):
            if self.word(m) == "of" and (held := self.contents_length(m + 1)):
                m += 1 + held  # "250 ml of milk": an amount of it, held by what holds it
            said = " ".join(t.text for t in self.t[self.i : self.i + m])
            self.emit("other", m, word=said)  # "15 cm behind", "80, 120 and 240 grit": how much, not how many
            return True
        elif (n := self.number()) is not None and not self.dimensions(0):
            np.count, k = n
            if self.word(k) in ("single", "more", "other", "additional", "further", "extra"):
                k += 1  # "two more cups" are two cups
            if self.word(k) in ("pair", "pairs") and self.word(k + 1) == "of":
                pairs, np.count, k = n[0], 2 * n[0], k + 2  # "two pairs of candlesticks": four
        elif word in w.VAGUE_COUNTS or word == "some" or (word == "a" and self.word(1) == "few"):
            np.vague, k = True, (2 if word == "a" else 1)
        elif word in ("each", "every") and self.word(1) not in ("other",):
            np.each, k = True, 1
        elif self.dimensions(0) and self.word(self.dimensions(0)[2]) in ARRANGEMENT_NOUNS:  # type: ignore[index]
            k = 0
        elif not (self.word().replace(" ", "").isalpha() and (self._bare_noun_ok() or _adjective(word))):
            return False
        if np.count is not None and (m := self.measure(k)) and self.measured_noun(k + m):
            np.unknown.append(" ".join(t.text for t in self.t[self.i + k : self.i + k + m]))
            k += m  # "a 250 g block", "three 100 ml beakers": how much each holds, not how many
        np.bare = k == 0 and np.count is None and not (np.definite or np.vague or np.each)
        self.i = start + k
        dims = self.dimensions(0)
        if dims and self.word(dims[2]) in ARRANGEMENT_NOUNS:
            np.columns, np.rows = dims[0], dims[1]
            self.i += dims[2]
        # "of them" / "of the cups": a part of something said before.
        if (
            np.count is not None
            and self.word() == "of"
            and self.word(1) in ("them", "these", "those", "the", "its", "it")
        ):
            self.i += 1
            saved = len(self.out)
            if self.word() in PRONOUNS or self.word() in ("these", "those"):
                target = Chunk("pron", self.t[self.i].start, self.t[self.i].end, word="them")
                self.i += 1
            elif self.noun_phrase():
                target = self.out.pop()
            else:
                self.i = start
                return False
            del self.out[saved:]
            np.partitive = target
            self.out.append(Chunk("np", self.t[start].start, self.t[self.i - 1].end, np=np))
            return True
        self.modifiers(np)
        if np.head is None and not np.one and not np.attrs and not np.different and np.count is None \
                and np.position is None:  # fmt: skip
            self.i = start
            return False
        if word == "its" and np.head is None and not np.one and np.count is None and np.position is None \
                and self.i > start + 1:  # fmt: skip
            self.its_is(start, np)  # "the teapot its white": no noun follows, so 'its' is "it's"
            return True
        if pairs and np.head:
            last = np.head.rsplit(" ", 1)[-1]
            if w.plural(last) in w.PAIRED_NOUNS or last in w.PAIRED_NOUNS:  # a pair of scissors is one object
                np.count, np.head = (
                    pairs,
                    np.head[: len(np.head) - len(last)] + (last if last in w.PAIRED_NOUNS else w.plural(last)),
                )
        self.out.append(Chunk("np", self.t[start].start, self.t[self.i - 1].end, np=np))
        self.after_head(np)
        return True

    def its_is(self, start: int, np: NounPhrase) -> None:
        """A possessive needs a noun: 'its' before adjectives alone ('its yellow', 'its really
        heavy') is "it's" written without its apostrophe, the pronoun and what it is."""
        self.out.append(Chunk("pron", self.t[start].start, self.t[start].end, word="it"))
        np.definite = np.possessive = False
        np.bare = True
        self.out.append(Chunk("np", self.t[start + 1].start, self.t[self.i - 1].end, np=np))

    def _bare_noun_ok(self) -> bool:
        word = self.word()
        if word in _NOT_NOUNS or word in POSITION_WORDS or word in _RELATIONS or word in PRONOUNS:
            return False
        previous = self.t[self.i - 1].text if self.i > 0 else ""
        token = self.t[self.i]
        # "plate, fork on the left": a thing in a list, whatever the tagger made of it
        thing = token.pos in ("NOUN", "PROPN") or word in words_of("household")
        listed = previous in (",", "and", ";", ":", "+") and thing
        return self.i == 0 or self.plural(0) or listed or previous in ("of", "with") or previous in _RELATIONS \
            or self.possessor()

    def possessor(self) -> bool:
        """Whose it is, not what it is: the parser's possessive arc ("Dave's desk"), or a person's
        name written without its apostrophe before a noun ("grandpas cup")."""
        token, following = self.token(), self.token(1)
        if token is None or following is None or following.text in _NOT_NOUNS or not following.text.isalpha():
            return False
        if token.dep == "poss" and token.pos in ("NOUN", "PROPN"):
            return True
        return token.text.endswith("s") and len(token.text) > 3 and kind_of(token.text[:-1]) == "person" \
            and self.nounish(1)  # fmt: skip

    def _unknown_adjective(self) -> bool:
        """An adjective the parser tagged, before a noun, that names no attribute we know ('thick')."""
        token, following = self.token(), self.token(1)
        participle = token is not None and token.tag in ("VBN", "VBD") and not self.nounish(0)
        adjective = token is not None and (token.pos == "ADJ" or participle)
        return (
            token is not None and adjective and _nounish(token.text) and token.text not in COLOR_NOUNS
            and token.text not in _NOT_ATTRIBUTES and not (token.pos == "ADJ" and noun_only(token.text))
            and following is not None and (following.pos in ("NOUN", "PROPN", "ADJ") or self.nounish(1))
        )  # fmt: skip

    def modifiers(self, np: NounPhrase) -> None:
        """Adjectives, then the head noun (one or more words); sets np fields."""
        heads: list[str] = []
        last_token: Token | None = None
        while self.i < len(self.t):
            word = self.word()
            nxt = self.word(1)
            ends_noun = w.is_material_noun(word) and not self.nounish(1)  # "a biscuit tin", "a pint glass"
            if heads and (word in _NOT_NOUNS or word in _RELATIONS or (_adjective(word) and not ends_noun)):
                break
            if heads and word.isalpha() and (n := self.number()) is not None:
                if np.count is None and not np.definite:  # "toothbrush two": the count after the noun
                    np.count, np.bare = n[0], False
                    self.i += n[1]
                break
            token = self.token()
            participle = token is not None and token.tag in ("VBN", "VBD")
            if not heads and participle and nxt in words_of("particles") and self.nounish(2):
                np.unknown.append(f"{word} {nxt}")  # "three rolled-up flannels": how they are, not what
                self.i += 2
                continue
            if not heads and not np.attrs and self.possessor():  # "Pauline's glasses", "grandpas cup"
                np.definite, np.bare, np.owner = True, False, word.removesuffix("'s")
                self.i += 1
                continue
            if not heads and token is not None and token.pos == "ADJ" and self.compound() \
                    and kind_before_head(word, w.singular(nxt)):  # fmt: skip
                np.kinds.append(word)  # "an adjustable wrench": a wrench, of that kind
                self.i += 1
                continue
            if self.compound() or self.compound(closed=True):
                # "watering can", "paper clips", "wine glasses" (WordNet's "wineglass"): one noun, as written
                heads.extend([word, nxt])
                last_token = self.token(1)
                self.i += 2
                if self.plural(-1):
                    break
                continue
            if word in w.SAMENESS:
                self.i += 1
            elif word in w.DIFFERENCE and nxt in w.ATTRIBUTE_NOUNS:
                np.different.append(w.ATTRIBUTE_NOUNS[nxt])
                self.i += 2
            elif word in w.COLOR_SHADES and nxt in w.COLORS:
                np.attrs["color"] = f"{word} {nxt}"
                self.i += 2
            elif (
                word in POSITION_WORDS
                and not heads
                and np.definite
                and (nxt in ARRANGEMENT_NOUNS or self.nounish(1) or nxt in ("one", "ones"))
            ):
                np.position = POSITION_WORDS[word]
                self.i += 1 + (word in ("left", "right") and nxt == "hand" and self.nounish(2))  # "right-hand"
            elif word in ARRANGEMENT_NOUNS and (np.rows or nxt == "of" or not self.nounish(1)
                                                or (np.position is not None and not heads)):  # "front row: ..."
                heads.append(word)
                self.i += 1
                break
            elif word == "one" and not heads:
                np.one = True
                self.i += 1
                break
            elif word == "ones" and not heads:
                np.one, np.plural = True, True
                self.i += 1
                break
            elif not heads and self.t[self.i].capital and self.token(1) is not None \
                    and thing_of_brand(f"{word} {self.word(1)}") is not None:  # fmt: skip
                heads.extend([word, self.word(1)])  # "a Red Bull": the brand, not a red bull
                last_token = self.token(1)
                self.i += 2
                break
            elif (attribute := _adjective(word)) is not None and not (
                w.is_material_noun(word) and not self.nounish(1)
            ):
                np.attrs[attribute[0]] = attribute[1]
                self.i += 1
            elif word in w.FLAVORS and self.nounish(1):
                np.attrs["flavor"] = word
                self.i += 1
            elif not heads and self._unknown_adjective():
                np.unknown.append(word)
                self.i += 1
            elif self.nounish(0):
                if (
                    not heads
                    and self.t[self.i].capital
                    and self.i > 0
                    and self.nounish(1)
                    and np.count is not None
                    and not names_a_standard(word)  # "two USB sticks": the standard is the name's
                ):
                    if names_a_time(word):
                        np.unknown.append(word)  # "ten Christmas baubles": a season, not a brand
                    else:
                        np.attrs["brand"] = word
                elif not heads and w.looks_like_adjective(word) and self.nounish(1):
                    np.kinds.append(word)
                else:
                    heads.append(word)
                    last_token = self.token()
                self.i += 1
                if heads and (self.plural(-1) or word in w.PAIRED_NOUNS):
                    break  # "four plums lie": a plural ends the noun
            else:
                break
        if not heads:
            last_word = self.t[self.i - 1].text if self.i > 0 else ""
            if last_word in COLOR_NOUNS and np.attrs.get("color") == last_word and (np.count or np.definite):
                del np.attrs["color"]  # "one orange at the top": the fruit
                np.head = last_word
            return
        last = heads[-1]
        if last in ARRANGEMENT_NOUNS and len(heads) == 1:
            np.arrangement = ARRANGEMENT_NOUNS[last]
            np.plural = w.is_plural(last)
            np.head = last
            return
        np.plural = _plural(last_token, last) or (last in w.PAIRED_NOUNS and np.count is None)
        keep_plural = (last in w.PAIRED_NOUNS and (np.count or 1) == 1) or (
            np.count is None and not np.definite and np.plural and not np.arrangement
        )
        heads[-1] = last if keep_plural else _singular(last_token, last)
        if (before := np.attrs.get("brand")) is not None and len(heads) > 1 \
                and thing_of_brand(f"{before} {heads[0]}") is not None:  # fmt: skip
            np.attrs["brand"] = f"{before} {heads.pop(0)}"  # "an Oral-B electric toothbrush"
        said = self.t[self.i - len(heads) : self.i]
        naming = name_compound(heads, said if [t.text for t in said[:-1]] == heads[:-1] else None)
        np.kinds.extend(naming.kinds)
        if naming.brand is not None:
            np.attrs.setdefault("brand", naming.brand)
        np.head = " ".join(naming.head)
        before = np.attrs.get("brand")
        whole = thing_of_brand(f"{before} {np.head}") if before else None  # "two Kit Kats"
        if (branded := whole or thing_of_brand(np.head)) is not None:  # "a Sharpie" is a marker, brand Sharpie
            np.head = branded[0]
            np.attrs["brand"] = branded[1] if whole or not before else before
        if (form := thing_of_form(np.head)) is not None:  # "two paperbacks": books, format paperback
            np.attrs.setdefault(form[1], np.head)
            np.head = form[0]
        if (full := full_name(np.head)) is not None:  # "my teddy": a teddy bear
            np.head = full
        if np.count is None and not np.plural and not np.attrs and (shaker := shaker_of(np.head)) is not None:
            np.head = shaker  # "the salt and pepper": a seasoning not counted is its shaker, not "a red pepper"


def chunk_sentence(toks: list[Token]) -> list[Chunk]:
    """The chunks of one parsed sentence."""
    return Chunker(toks).run()
