"""What a sentence says of whole rows or columns of a grid: "Front row vanilla, second row
chocolate", "the front two rows are filled with water", "the glasses in the leftmost column
are blue; the others are clear", "the first column is tomato seedlings; the second is peppers".

A rule over one sentence's tagged tokens, read before the chunker: at the start of a clause,
a place word (front, back, middle, first, second, ..., last, leftmost, rightmost), perhaps
a count ("the back two"), then "row(s)" or "column(s)" (or nothing, right after such a
clause: "the second is peppers"), then "is"/"are"/":" and the value: known adjectives, or a
noun phrase, which is what the objects hold ("chopped tomatoes"). "The others" after it
gives the rest a value. `give_rows` sets the values by each object's place in the grid.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from whichone.language.reading import words as w
from whichone.language.reading.drafts import Book, Draft
from whichone.language.reading.ordinals import ORDINALS, OrdinalFacts
from whichone.language.reading.parse import Token
from whichone.language.reading.senses import is_container

_CLAUSE_START = frozenset({",", ";", ":", "and", "but", "while", "whereas", "then"})
_NEAR = {"front": 1, "first": 1, "near": 1, "nearest": 1, "left": 1, "leftmost": 1, "bottom": 1}
_FAR = {"back": -1, "last": -1, "far": -1, "furthest": -1, "rear": -1, "right": -1, "rightmost": -1, "top": -1}
_AXES = {"row": "row", "rows": "row", "column": "column", "columns": "column"}
_COPULA = frozenset({"is", "are", "was", "were", ":"})
_FILLED = (("filled", "with"), ("full", "of"))
_REST = frozenset({"others", "rest", "remaining"})
_COUNTS = {"two": 2, "three": 3, "four": 4, "2": 2, "3": 3, "4": 4}


@dataclass
class LineFact:
    """Rows or columns (1-based; negative from the far end) and what is said of their objects."""

    axis: str
    which: list[int]
    attrs: dict[str, str]
    contents: list[Token] = field(default_factory=list)  # a noun phrase: what they hold
    span: tuple[int, int] = (0, 0)


@dataclass
class RowFacts:
    lines: list[LineFact] = field(default_factory=list)
    rest: dict[str, str] = field(default_factory=dict)
    used: set[int] = field(default_factory=set)


def _which(tokens: list[Token], j: int) -> tuple[list[int], int]:
    """'front', 'second', 'back two', 'front two': the lines named at `j`."""
    word = tokens[j].text if j < len(tokens) else ""
    place = _NEAR.get(word) or _FAR.get(word) or ORDINALS.get(word)
    if word == "middle":
        return [0], j + 1  # resolved against the grid: its middle line
    if place is None:
        return [], j
    j += 1
    count = _COUNTS.get(tokens[j].text) if j < len(tokens) else None
    if count is not None and j + 1 < len(tokens) and tokens[j + 1].text in ("rows", "columns"):
        return (list(range(1, count + 1)) if place > 0 else list(range(-count, 0))), j + 1
    return [place], j


def _value(tokens: list[Token], j: int) -> tuple[dict[str, str], list[Token], int]:
    """Adjectives, or a noun phrase, up to the clause's end."""
    end = j
    while end < len(tokens) and tokens[end].text not in (",", ";") and not _with(tokens, end) and not (
        tokens[end].text == "and" and end + 1 < len(tokens) and tokens[end + 1].text in ("the", *_NEAR, *_FAR)
    ):
        end += 1
    words = [t for t in tokens[j:end] if t.text not in ("all", "the", "a", "an", "has", "have")
             and not (t.pos == "ADV" and w.attribute_of(t.text) is None)]  # "still empty", "all vanilla"
    attrs: dict[str, str] = {}
    for pair in _FILLED:
        if tuple(t.text for t in words[:2]) == pair:
            attrs["state"] = "full"
            words = words[2:]
    known = [w.attribute_of(t.text) or (("flavor", t.text) if t.text in w.FLAVORS else None) for t in words]
    for i in range(len(words) - 1):  # "coconut milk", "strawberry jam": a flavour before a food names it
        if (said := known[i]) is not None and said[0] == "flavor" and known[i + 1] is None \
                and words[i + 1].pos == "NOUN":  # fmt: skip
            known[i] = None
    if len(words) == 1 and known[0] is None and words[0].tag == "VBN":
        known[0] = ("state", words[0].text)  # "the middle row are treated": a state, not what they hold
    nouns = [t for t, k in zip(words, known, strict=True) if k is None]
    for attribute in known:
        if attribute is not None:
            attrs.setdefault(*attribute)
    if nouns and any(t.pos not in ("NOUN", "PROPN", "ADJ", "VERB") for t in nouns):
        return {}, [], j
    if nouns and not attrs and j < len(tokens) and tokens[j].text == "the":
        return {}, [], end  # "the front row are the controls": what they are, no value of theirs
    return attrs, nouns, end


def _with(tokens: list[Token], k: int) -> bool:
    """'strawberry with pink icing': the value ends before 'with', unless it is 'filled with'."""
    return tokens[k].text == "with" and (k == 0 or tokens[k - 1].text != "filled")


def read_rows(tokens: list[Token], taken: set[int] | frozenset[int] = frozenset()) -> RowFacts:
    """The row and column predicates of one sentence; the token indices read are in `used`."""
    facts = RowFacts()
    axis: str | None = None
    k = 0
    while k < len(tokens):
        if (k > 0 and tokens[k - 1].text not in _CLAUSE_START) or k in taken:
            k += 1
            continue
        j = k + (tokens[k].text == "the")
        if j + 2 < len(tokens) and tokens[j].pos == "NOUN" and tokens[j + 1].text in ("in", "of") \
                and tokens[j + 2].text == "the":  # fmt: skip
            j += 3  # "the glasses in the leftmost column"
        which, j = _which(tokens, j)
        said_axis = _AXES.get(tokens[j].text) if which and j < len(tokens) else None
        if said_axis is not None:
            j += 1
            if j + 1 < len(tokens) and tokens[j].pos == "NOUN" and tokens[j + 1].text in _COPULA:
                j += 1  # "the front row pots are red": the row's objects
        elif not which or axis is None or tokens[k].text != "the":
            if axis is not None and facts.lines and tokens[j].text in _REST if j < len(tokens) else False:
                attrs, _, end = _value(tokens, j + 1 + (j + 1 < len(tokens) and tokens[j + 1].text in _COPULA))
                if attrs:
                    facts.rest.update(attrs)
                    facts.used.update(range(k, end))
                    k = end
                    continue
            k += 1
            continue
        line_axis = said_axis or axis
        if j < len(tokens) and tokens[j].text == ",":  # "the first column, on the left, is"
            close = next((m for m in range(j + 1, min(len(tokens), j + 6)) if tokens[m].text == ","), None)
            if close is not None:
                j = close + 1
        j += j < len(tokens) and tokens[j].text in _COPULA
        attrs, contents, end = _value(tokens, j)
        if end == j or any(i in taken for i in range(k, end)) or line_axis is None \
                or _listed(tokens, end, attrs):  # fmt: skip
            k += 1
            continue
        if attrs and not contents and facts.lines and facts.lines[-1].contents \
                and set(attrs) == set(facts.lines[-1].attrs) and "state" not in attrs:  # fmt: skip
            contents = facts.lines[-1].contents  # "the left column has red labels, the middle yellow": labels
        facts.lines.append(LineFact(line_axis, which, attrs, contents, (tokens[k].start, tokens[end - 1].end)))
        facts.used.update(range(k, end))
        axis = line_axis
        k = end
    return facts


def _listed(tokens: list[Token], end: int, attrs: dict[str, str]) -> bool:
    """'Front row: red, red, blue, white': the first of values listed along the row, not the row's one value."""
    if not attrs or end + 1 >= len(tokens) or tokens[end].text != ",":
        return False
    following = w.attribute_of(tokens[end + 1].text)
    return following is not None and following[0] in attrs


def give_rows(facts: RowFacts, book: Book) -> None:
    """Each line's values to the objects of the latest grid, by their place (front row first,
    left to right); what fits no grid is reported unread."""
    grid = _latest_grid(book)
    if grid is None or grid.rows is None:
        book.unread.extend(f"{book.phrase(line.span)} (no grid of these rows was read)" for line in facts.lines)
        return
    rows = grid.rows
    count = grid.count or rows * (grid.columns or 0)  # "the cupcakes, three rows of four": twelve
    columns = grid.columns or count // rows
    for line in facts.lines:
        size = rows if line.axis == "row" else columns
        said = _said(line, grid)
        if not said:
            book.unread.append(book.phrase(line.span))
            continue
        for place in line.which:
            index = _line_index(place, size)
            if not 1 <= index <= size or not said:
                book.unread.append(f"{book.phrase(line.span)} (the grid has {size} {line.axis}s)")
                continue
            for member in _members(line.axis, index, rows, columns, count):
                grid.indexed.setdefault(member, {}).update(said)
    grid.rest_attrs.update(facts.rest)


def give_row_places(facts: OrdinalFacts, book: Book) -> bool:
    """'In the middle row the first two are cumin, the third is empty': the places count along
    that row of the latest grid, left to right; False where there is no such grid or row."""
    grid = _latest_grid(book)
    if grid is None or grid.rows is None or facts.line is None:
        return False
    count = grid.count or grid.rows * (grid.columns or 0)
    columns = grid.columns or count // grid.rows
    which, _ = _which([Token(facts.line, 0, 0)], 0)
    place = which[0] if which else None
    if place is None:
        return False
    index = _line_index(place, grid.rows)
    members = _members("row", index, grid.rows, columns, count) if 1 <= index <= grid.rows else []
    if not members or any(abs(p) > len(members) for p in facts.indexed):
        return False
    if facts.from_right:
        members = members[::-1]
    for place_in_row, said in facts.indexed.items():
        member = members[place_in_row if place_in_row < 0 else place_in_row - 1]
        grid.indexed.setdefault(member, {}).update({_held_key(k, grid): v for k, v in said.items()})
    for member in members:
        if member not in {members[p if p < 0 else p - 1] for p in facts.indexed}:
            grid.indexed.setdefault(member, {}).update({_held_key(k, grid): v for k, v in facts.rest.items()})
    return True


def _line_index(place: int, size: int) -> int:
    """The line (from 1) a place names among `size`: 0 the middle one, negative from the far end."""
    if place == 0:
        return (size + 1) // 2 if size % 2 else 0
    return size + 1 + place if place < 0 else place


def _held_key(key: str, grid: Draft) -> str:
    """A flavour said of a container is what it holds."""
    own = (grid.category or "").rsplit(" ", 1)[-1]
    return "contents" if key == "flavor" and is_container(own) else key


def _latest_grid(book: Book) -> Draft | None:
    return next((d for d in reversed(book.drafts) if d.arrangement == "grid" and d.rows
                 and (d.count or d.columns) and not d.dropped and not d.parts), None)  # fmt: skip


def _said(line: LineFact, grid: Draft) -> dict[str, str]:
    """What a line's value says: adjectives; a noun phrase is what the objects hold ("chopped
    tomatoes"), unless adjectives describe it ("pink icing": icing pink); the grid's own noun
    ("all empty pots") adds nothing."""
    said = dict(line.attrs)
    own = grid.category or ""
    if "flavor" in said and "contents" not in said and is_container(own.rsplit(" ", 1)[-1]):
        said["contents"] = said.pop("flavor")  # "the back row (of jars) is cinnamon": what they hold
    held = [t.text for t in line.contents]
    if held and (held[-1] in (own, w.plural(own)) or w.singular(held[-1]) == own):
        held = held[:-1]
    if not held:
        return said
    noun = " ".join([*held[:-1], w.singular(held[-1])])
    described = [k for k in said if k != "state" or "contents" in said]
    if len(described) == 1 and "contents" not in said:
        return {noun: said[described[0]]}
    said["contents"] = noun
    return said


def _members(axis: str, index: int, rows: int, columns: int, count: int) -> list[int]:
    if axis == "row":
        return [m for m in range((index - 1) * columns + 1, index * columns + 1) if m <= count]
    return [r * columns + index for r in range(rows) if r * columns + index <= count]


def row_named(tokens: list[Token]) -> str | None:
    """'The back row, left to right: ...', 'Front row: ...': the row a sentence starts by naming."""
    j = (len(tokens) > 0 and tokens[0].text in ("in", "on")) + 0
    j += j < len(tokens) and tokens[j].text == "the"
    if j + 1 < len(tokens) and tokens[j + 1].text == "row" and _which(tokens, j)[0]:
        return tokens[j].text
    return None


def give_row_values(row: str, values: list[dict[str, str]], backward: bool, book: Book) -> bool:
    """Values listed one by one along a named row of the latest grid ('the back row, left to
    right: strawberry, strawberry, lemon, lemon'), when they are as many as the row holds."""
    grid = next((d for d in reversed(book.drafts) if d.arrangement == "grid" and d.rows
                 and (d.count or d.columns) and not d.dropped), None)  # fmt: skip
    if grid is None or grid.rows is None or any(p.attrs or p.order != row for p in grid.parts):
        return False  # (the row's own mention, "the back row", is a bare part of the grid)
    count = grid.count or grid.rows * (grid.columns or 0)
    columns = grid.columns or count // grid.rows
    which, _ = _which([Token(row, 0, 0)], 0)
    index = _line_index(which[0], grid.rows) if which else 0
    members = _members("row", index, grid.rows, columns, count) if 1 <= index <= grid.rows else []
    if not members or len(members) != len(values):
        return False
    grid.parts = []
    for member, said in zip(members[::-1] if backward else members, values, strict=True):
        grid.indexed.setdefault(member, {}).update({_held_key(k, grid): v for k, v in said.items()})
    return True
