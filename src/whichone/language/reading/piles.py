"""A counted group said to stand in several stacks or piles of so many ("ten plates in two
stacks of five"): that many stacks, side by side, like "two stacks of plates"."""

from __future__ import annotations

from whichone.language.reading.chunk_types import Chunk
from whichone.language.reading.drafts import Book, Draft


def split_into(book: Book, group: Draft, chunk: Chunk, direction: str | None) -> bool:
    """'Ten plates in two stacks of five': two stacks of five plates side by side (a family,
    as 'two stacks of plates' opens), not one stack of ten."""
    units, each = chunk.count or 0, chunk.columns or 0
    if chunk.word not in ("stack", "pile") or units < 2 or not each or group.parts \
            or group.count not in (None, units * each) or group.arrangement == "pyramid":  # fmt: skip
        return False
    group.count, group.arrangement, group.arrangement_said = each, chunk.word, True
    made = [group]
    for _ in range(units - 1):
        twin = Draft(f"g{len(book.drafts) + 1}", group.category, each, group.span,
                     arrangement=chunk.word, arrangement_said=True, attrs=dict(group.attrs),
                     kinds=list(group.kinds), relations=list(group.relations))  # fmt: skip
        book.drafts.append(twin)
        made.append(twin)
    book.families.append(made)
    book.family_next = 0
    book.chain(made, "row", direction)
    return True
