"""Appositive descriptions: "five biscuits, chocolate ones", "two mugs, the blue ones".

After a plural noun phrase and a comma, a phrase of adjectives ending in "ones", with no
count of its own, says what all of those things are like; it names no new things, and it
borrows no head from a phrase after it ("two mugs, blue ones, and a jug": blue mugs). A
counted "ones" phrase ("two cups, a red one and a blue one") is a list of members and is
left to the subject rules.
"""

from __future__ import annotations

from whichone.language.reading import words as w
from whichone.language.reading.chunk_types import Chunk, NounPhrase


def describe_appositives(chunks: list[Chunk]) -> list[Chunk]:
    """`chunks` with each appositive description folded into the plural phrase before it."""
    out: list[Chunk] = []
    k = 0
    while k < len(chunks):
        chunk = chunks[k]
        said, used = _description(chunks, k)
        before = _described(out) if said else None
        if before is not None:
            for key, value in said.items():
                before.attrs.setdefault(key, value)
            out.pop()  # the comma: the phrase before goes on as it was
            k += used
            continue
        out.append(chunk)
        k += 1
    return out


def _description(chunks: list[Chunk], k: int) -> tuple[dict[str, str], int]:
    """('blue ones': {color: blue}, chunks used); a flavour the chunker took for a thing before
    a bare 'ones' ('chocolate ones') is a flavour. Nothing where the phrase counts or names."""
    np = chunks[k].np
    if chunks[k].kind != "np" or np is None or np.count is not None or np.partitive is not None:
        return {}, 0
    if np.one and np.plural and np.head is None and np.attrs:
        return dict(np.attrs), 1
    following = chunks[k + 1] if k + 1 < len(chunks) else None
    if np.head in w.FLAVORS and not np.one and following is not None and following.kind == "other" \
            and following.word == "ones":  # fmt: skip
        return {**np.attrs, "flavor": np.head}, 2
    return {}, 0


def _described(out: list[Chunk]) -> NounPhrase | None:
    """The plural phrase a description after a comma is of: the last one before the comma, past
    where it is ('four biscuits on it, the chocolate ones')."""
    if not out or out[-1].kind != "boundary" or out[-1].word != ",":
        return None
    k = len(out) - 2
    while k >= 0 and out[k].kind in ("rel", "pron", "pos"):
        k -= 1
    return out[k].np if k >= 0 and _plural_things(out[k]) else None


def _plural_things(chunk: Chunk) -> bool:
    np = chunk.np
    return chunk.kind == "np" and np is not None and np.head is not None and np.plural and not np.one \
        and (np.count or 0) != 1
