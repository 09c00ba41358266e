"""Whether a noun phrase brings in new objects or names ones already said: 'an open box' and
'there's the kettle' bring them in; 'spoons to the right' after 'two spoons' names them again."""

from __future__ import annotations

from typing import Protocol

from whichone.language.reading.chunk_types import Chunk, NounPhrase
from whichone.language.reading.drafts import Book, Draft
from whichone.language.reading.entities import table
from whichone.language.reading.senses import is_thing
from whichone.language.reading.wordlists import words

BE_FORMS = frozenset({"is", "are", "was", "were", "'s", "there", "stands", "sits", "lies", "stand", "sit",
                      "lie"})  # fmt: skip
"""'There is', 'is', 'stands': what may come between a fronted place and the thing it holds."""


class Said(Protocol):
    """What was read so far: the drafts, and the latest one a noun names."""

    book: Book

    def find(self, head: str) -> Draft | None: ...


def introduces(chunk: Chunk) -> bool:
    """An indefinite noun phrase with a head ('an open box', 'three clamps'): it brings in objects."""
    np = chunk.np
    return chunk.kind == "np" and np is not None and np.head is not None and not np.definite \
        and not np.one and np.partitive is None and (np.count is not None or np.bare)  # fmt: skip


def first_mention(chunks: list[Chunk], k: int, said: Said) -> bool:
    """'On the left there's the kettle', 'next to it the toaster': a definite noun phrase after
    'there is', 'is', a relation's target or a verb of placing ('I put the plates on it'), naming
    a thing not said before, brings it in as 'a kettle' would."""
    chunk, before = chunks[k], chunks[k - 1]
    after_be = before.kind in ("filler", "other") and said.book.phrase((before.start, before.end)).lower() \
        in BE_FORMS  # fmt: skip
    after_relation = before.kind in ("pron", "np") and k >= 2 and chunks[k - 2].kind == "rel"
    if not (after_be or after_relation or _placed(chunks, k, said)):
        return False
    np = chunk.np
    if chunk.kind != "np" or np is None or not np.definite or np.possessive or np.one or not np.head \
            or np.partitive is not None or np.position is not None or table(np.head):  # fmt: skip
        return False
    return said.find(np.head) is None and is_thing(np.head)


def _placed(chunks: list[Chunk], k: int, said: Said) -> bool:
    """'I put the plates on the table', 'I left the spoon in front of the bowl': the object of a
    verb of placing, followed by where it is."""
    before, after = chunks[k - 1], chunks[k + 1] if k + 1 < len(chunks) else None
    verb = said.book.phrase((before.start, before.end)).lower()
    return before.kind in ("filler", "other") and verb in words("placing_actions") and after is not None \
        and after.kind in ("rel", "pos", "table", "arr")  # fmt: skip


def said_before(np: NounPhrase, said: Said) -> bool:
    """A bare noun naming things already counted is those things: one of one, or several of many.
    Said with another value of what they were said to be, it is another thing ('red cup, blue
    cup', 'big knife, small knife')."""
    found = said.find(np.head or "")
    if found is None or any(found.attrs.get(key, value) != value for key, value in np.attrs.items()):
        return False
    return not np.plural or (found.count or 0) > 1
