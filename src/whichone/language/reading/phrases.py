"""Fixed phrases of a description, before its noun phrases: relations, arrangements ('in two rows
of six', 'in a 2 by 2 square'), positions, directions, alternations ('alternating short and
tall') and which value starts one ('starting with a short one'). The chunker's first half
(`chunks`)."""

from __future__ import annotations

from whichone.language.reading import words as w
from whichone.language.reading.chunk_types import (
    ARRANGEMENT_NOUNS,
    PHRASES_BY_FIRST,
    Chunk,
    _adjective,
)
from whichone.language.reading.heads import HeadTail


class FixedPhrases(HeadTail):
    """The rules for the phrases a chunk may start with; `noun_phrase` is the chunker's."""

    def phrase(self) -> bool:
        """Fixed multi-word phrases: relations, arrangements, positions, directions."""
        if self.word() in ("in", "into", "as", "within") and self.arrangement_after(1):
            return True
        if (n := self.number()) is not None and self.word(n[1]) in ("rows", "columns", "lines", "layers") \
                and self.word(n[1] + 1) == "of" and self.arrangement_after(0):  # fmt: skip
            return True  # ", 2 rows of 6"
        if self.alternation() or self.start_value():
            return True
        for words, kind, fields in PHRASES_BY_FIRST.get(self.word(), ()):
            if self.at(*words):
                if kind == "rel_pron":
                    chunk = self.emit("rel", len(words), word=str(fields["rel"]))
                    chunk.target = Chunk("pron", chunk.start, chunk.end, word=words[1])
                else:
                    self.emit(kind, len(words), **fields)
                return True
        dims = self.dimensions(0)
        if dims and self.word(dims[2]) not in ARRANGEMENT_NOUNS and not self.word(dims[2]).isalpha():
            self.emit("arr", dims[2], word="grid", rows=dims[1], columns=dims[0])
            return True
        if self.word() in w.FILLERS and self.word(1) in ("a", "an") and self.arrangement_after(1):
            return True
        if self.word() in ("with",) and self.word(1) in ("a", "an") and self.word(2) == "base":
            self.i += 1  # "with a base of nine": the base chunk follows
            return False
        return False

    def alternation(self) -> bool:
        """'alternating short and tall', 'alternating between red and blue ones'."""
        if self.word() != "alternating":
            return False
        k = 2 if self.word(1) == "between" else 1
        first, second = _adjective(self.word(k)), _adjective(self.word(k + 2))
        if first is None or second is None or first[0] != second[0] or self.word(k + 1) not in ("and", "or"):
            return False
        n = k + 3 + (self.word(k + 3) == "ones")
        self.emit("alt", n, word="alternating", key=first[0], values=(first[1], second[1]))
        return True

    def start_value(self) -> bool:
        """'starting with a short one', 'beginning with red': which value of an alternation comes first."""
        if self.word() not in ("starting", "beginning") or self.word(1) != "with":
            return False
        k = 3 if self.word(2) in ("a", "an", "the") else 2
        value = _adjective(self.word(k))
        if value is None:
            return False
        n = k + 1 + (self.word(k + 1) == "one" or self.nounish(k + 1))
        self.emit("start", n, word="starting", key=value[0], values=(value[1],))
        return True

    def arrangement_after(self, skip: int) -> bool:
        """'in a row', 'in two rows of six', 'in a 2 by 2 square'; consumes from here if so."""
        k = skip
        units = None
        if self.word(k) in ("a", "an", "one", "the", "its", "their"):
            k += 1
        dims = self.dimensions(k)
        if dims:
            k += dims[2]
        elif (n := self.number(k)) is not None:
            units, used = n
            k += used
        noun = self.word(k)
        if noun not in ARRANGEMENT_NOUNS or ARRANGEMENT_NOUNS[noun] in ("layer", "base"):
            return False
        if self.word(k + 1) == "of":  # "two rows of six" is an arrangement; "a square of nine plums" is not
            n = self.number(k + 2)
            after = k + 2 + (n[1] if n else 0)
            while n is not None and _adjective(self.word(after)) and self.word(after + 1).isalpha():
                after += 1  # "a pile of three folded towels"
            if n is None or self.nounish(after):
                return False
        kind = ARRANGEMENT_NOUNS[noun]
        if noun == "tray" and not dims:
            return False  # "in a tray": the tray is an object
        rows = columns = None
        if dims:
            columns, rows = dims[0], dims[1]
        end = k + 1
        if self.word(end) == "of" and (n := self.number(end + 1)) is not None:  # "two rows of six"
            columns = n[0]
            end += 1 + n[1]
        if kind == "row" and units and units > 1:
            kind, rows = "grid", units
        elif kind == "column" and units and units > 1:  # "in four columns of five": 5 rows of 4
            kind, rows, columns = "grid", columns, units
        chunk = self.emit("arr", end, word=kind, rows=rows, columns=columns, count=units)
        if kind == "grid" and rows is None and columns is None:
            chunk.count = None
        return True

