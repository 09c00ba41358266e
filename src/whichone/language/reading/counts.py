"""Settling how many objects a draft is: the count said, its parts and the arrangement's shape.

Where the numbers clash, `Book.clash` notes the reading taken (or raises when strict).
"""

from __future__ import annotations

from whichone.language.reading import words as w
from whichone.language.reading.drafts import END, Book, Draft, Part, is_paired, phrase_of
from whichone.language.reading.wordlists import words as words_of

NOT_SAID = "(how many was not said)"
"""What the reading says of a group whose count it could not read."""


def settle_count(book: Book, draft: Draft) -> None:
    """Give `draft` its count (from its parts, rows by columns, or one of a mass noun),
    or drop it where how many was not said."""
    parts = draft.parts
    known = sum(p.count or 0 for p in parts if not p.rest)
    if draft.count is None:
        if parts and all(p.count for p in parts if not p.rest) and known and any(p.rest for p in parts):
            draft.parts = parts = [p for p in parts if not p.rest]  # "has five pots: ... the rest have mint":
            book.unread.append(f"the rest of {known} {draft.category or 'them'} (which ones was not said)")
        if parts and all(p.count for p in parts if not p.rest) and not any(p.rest for p in parts):
            draft.count = known
        elif draft.rows and draft.columns and (draft.mass or draft.arrangement == "grid"
                                               or draft.category is not None):
            draft.count = draft.rows * draft.columns  # "pots set out in four columns of five"; "the cupcakes
            # are in a grid, three rows of four": the arrangement says how many
            if draft.category and not is_paired(draft.category):
                words = draft.category.split()
                draft.category = " ".join([*words[:-1], w.singular(words[-1])])
        elif draft.mass and draft.category and (not w.is_plural(draft.category) or is_paired(draft.category)
                                                or any(k in ("in", "on") for k, _ in draft.relations)):
            draft.count = 1
            if not is_paired(draft.category):
                book.assumptions.append(f"'{draft.category}' is read as one object: how many was not said")
        elif draft.category and one_set(draft.category):
            words = draft.category.split()
            draft.category = " ".join([*words[:-1], w.plural(w.singular(words[-1]))])
            draft.count = 1
            book.assumptions.append(f"'{draft.category}' is read as one set (a pair, a bunch): how many "
                                    "was not said")  # fmt: skip
        else:
            book.unread.append(f"{phrase_of(book, draft)} {NOT_SAID}")
            draft.dropped = draft.uncounted = True
            return
    for part in parts:
        if part.rest:
            part.count = draft.count - known
            if part.count < 1 and known <= draft.count:  # more than all: the total's clash says it
                many = w.plural(draft.category or "object")
                book.clash(phrase_of(book, draft), f"no {many} are left for the others (the rest)",
                           "the others read as none")
    parts = draft.parts = [p for p in parts if not (p.rest and (p.count or 0) < 1)]
    for part in parts:
        if part.count is None and part.rows and part.columns:
            part.count = part.rows * part.columns
        if part.rows and part.columns and part.count != part.rows * part.columns:
            holds = part.rows * part.columns
            problem = f"a {part.rows} by {part.columns} square holds {holds}, not {part.count}"
            book.clash(book.phrase(part.span), problem, f"read {part.count}, the square's shape left out")
            part.rows = part.columns = None
    if not parts:
        _grid_clash(book, draft)
    total = sum(p.count or 0 for p in parts)
    many = w.plural(draft.category or "object")
    if total > draft.count and draft.arrangement == "pyramid":
        _pyramid_clash(book, draft, total)
    elif total > draft.count:
        book.clash(phrase_of(book, draft), f"the parts add up to {total} {many}, not {draft.count}",
                   f"read the {total} of the parts")
        draft.count = total
    if draft.arrangement == "pyramid" and parts and total != draft.count:
        _pyramid_clash(book, draft, total)
    if any(p.count is None for p in parts):
        book.unread.extend(f"{book.phrase(p.span)} (how many was not said)" for p in parts if p.count is None)
        draft.parts = [p for p in parts if p.count is not None]
    _fill_between(draft)


def one_set(category: str) -> bool:
    """'my gloves', 'the car keys': a plural of a thing used as one set (a pair, a bunch) is one object."""
    return w.singular(category.rsplit(" ", 1)[-1]) in words_of("sets")


def _fill_between(draft: Draft) -> None:
    """'The bottom one is blue and the top one red' (of three): the one not said of lies between them."""
    parts = draft.parts
    left = (draft.count or 0) - sum(p.count or 0 for p in parts)
    if left > 0 and any(p.order in END for p in parts) and all(p.order is not None for p in parts):
        draft.parts = [*parts, Part(count=left, span=draft.span, order="middle")]


def _pyramid_clash(book: Book, draft: Draft, total: int) -> None:
    """Layers that do not hold the pyramid's count: keep the larger number (recall first),
    and since the layers' shapes no longer follow from the words, place them by assumption."""
    many = w.plural(draft.category or "object")
    phrase = phrase_of(book, draft)
    if total < (draft.count or 0):
        book.clash(phrase, f"the layers hold {total} {many}, not {draft.count}",
                   f"read the {draft.count} said, the layers' places left unread")
        book.unread.append(f"{phrase} (layers that do not add up)")
        draft.parts = []
        book.features.update(("axis:x", "axis:y", "layer"))  # wherever they are laid, it was not read
    else:
        book.clash(phrase, f"the layers hold {total} {many}, not {draft.count}",
                   f"read the {total} of the layers")
        draft.count = total
        book.assumptions.append(f"the layers of {phrase} were laid out by assumption: their numbers clash")
        book.features.update(("axis:x", "axis:y"))


def _grid_clash(book: Book, draft: Draft) -> None:
    """'A two by two square of five eggs': the count said is kept, the shape left out."""
    if draft.arrangement != "grid" or not (draft.rows and draft.columns and draft.count):
        return
    holds = draft.rows * draft.columns
    if holds != draft.count:
        problem = f"a {draft.rows} by {draft.columns} square holds {holds}, not {draft.count}"
        book.clash(phrase_of(book, draft), problem, f"read {draft.count}, the square's shape left out")
        draft.rows = draft.columns = None
