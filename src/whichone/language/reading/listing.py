"""Giving a sentence's listed values (`sequences`) to the group they count out.

The group is the first of the candidates (the groups the sentence named, latest first,
then the group in focus) whose count is the run's total: "three spools, white, red and
gold" are the spools. Values listed one by one, or in a said direction, are in order
(left to right, bottom to top, or the reverse); counted values ("two blue, a black")
without a direction are only a distribution, and the expander says it assumed which.
"""

from __future__ import annotations

from whichone.language.reading.drafts import Book, Draft, Part
from whichone.language.reading.rows import give_row_values
from whichone.language.reading.sequences import Sequence, SequenceFacts

_PLACE_ORDER = {"base": "bottom", "end": "right"}


def give_listed(facts: SequenceFacts, candidates: list[Draft], book: Book, row: str | None = None) -> None:
    """Each run and the gradient of `facts` to its group; what fits none is reported unread.
    `row`: the row of a grid the sentence names ('the back row, left to right: ...')."""
    for run in facts.runs:
        values = [attrs for _, attrs, _ in run.items]
        if row is not None and run.one_by_one and not run.pair and not run.one_of \
                and give_row_values(row, values, bool(facts.backward), book):  # fmt: skip
            continue
        before = [d for d in candidates if d.span[0] < run.start]
        if run.one_of:
            _one_of(run, before, book)
            continue
        if run.pair and (single := next((d for d in before if not d.dropped), None)) is not None \
                and _count(single) == 1:  # fmt: skip
            single.attrs.update(run.joined)  # "the feather is black and white"
            continue
        target = next((d for d in before if _fits(d, run.total)), None)
        joined = run.pairs_joined() if target is None and not run.pair else None
        if joined is not None and (target := next((d for d in before if _fits(d, joined.total)), None)):
            run = joined  # "3 magnets (2 red and blue, 1 silver)": two red-and-blue ones
        if target is None and before and _count(before[0]) is None and not before[0].parts \
                and not before[0].dropped:  # fmt: skip
            target = before[0]  # "Left tower, from the bottom up: red, white, red": the run counts it
        first = next(iter(before), None)
        if target is None and run.after_colon and not run.one_by_one and first is not None \
                and (count := _count(first)) is not None:  # fmt: skip
            listed = f"{run.total} objects listed for {count}"
            if first.parts or first.dropped:
                book.clash(book.phrase((first.span[0], run.end)), listed, "the values left unread")
                book.unread.append(f"{book.phrase((run.start, run.end))} ({listed})")
                continue
            # Recall first, as where parts outnumber their count: every object listed is kept.
            book.clash(book.phrase((first.span[0], run.end)), listed, f"read the {run.total} listed")
            first.count, target = run.total, first
        if target is None or not _give(target, run, facts.backward):
            phrase = book.phrase((run.start, run.end))
            book.unread.append(f"{phrase} (which objects have these values was not said)")
    if facts.gradient:
        target = next((d for d in candidates if (_count(d) or 0) > 1 and not d.dropped), None)
        if target is None:
            book.unread.append(f"{book.phrase(facts.gradient_span)} (which objects was not said)")
        else:
            _grade(target, facts.gradient, facts.backward)


def _one_of(run: Sequence, before: list[Draft], book: Book) -> None:
    """'two white mugs (one upside down)': one of the group just named has the value."""
    group = next(iter(before), None)
    if group is None or group.dropped or (_count(group) or 0) < 2 or group.parts:
        phrase = book.phrase((run.start, run.end))
        book.unread.append(f"{phrase} (which objects have these values was not said)")
        return
    _, attrs, place = run.items[0]
    book.add_part(group, Part(count=1, attrs=dict(attrs), span=(run.start, run.end), order=place))


def _count(draft: Draft) -> int | None:
    if draft.count is not None:
        return draft.count
    if draft.parts and all(p.count for p in draft.parts) and not any(p.rest for p in draft.parts):
        return sum(p.count or 0 for p in draft.parts)
    return None


def _fits(draft: Draft, total: int) -> bool:
    return not draft.dropped and _count(draft) == total


def _one_by_one(draft: Draft) -> bool:
    return bool(draft.parts) and all(p.count == 1 and not p.rest for p in draft.parts)


def _give(group: Draft, run: Sequence, backward: bool | None) -> bool:
    if group.parts and _one_by_one(group) and run.one_by_one and len(group.parts) == run.total:
        for part, (_, attrs, _) in zip(group.parts, run.items, strict=True):
            part.attrs.update(attrs)
        return True
    if group.parts and not (len(group.parts) == 1 and not group.parts[0].attrs and not group.parts[0].order):
        return False
    if group.parts:
        group.count = group.count or group.parts[0].count
        group.parts = []
    in_order = (run.one_by_one and not run.pair) or backward is not None
    for count, attrs, place in run.items:
        order = _PLACE_ORDER.get(place or "", place)
        group.parts.append(Part(count=count, attrs=dict(attrs), span=(run.start, run.end), order=order,
                                listed=in_order))  # fmt: skip
    if backward is not None and group.direction is None:
        group.direction = "x-" if backward else "x+"
    return True


def _grade(group: Draft, grows: int, backward: bool | None) -> None:
    """Sizes 1, 2, ... along the group's order (or the reverse, when the size falls along it)."""
    n = _count(group) or 0
    sizes = [str(i + 1) for i in range(n)]
    if grows < 0:
        sizes.reverse()
    if _one_by_one(group) and len(group.parts) == n:
        for part, size in zip(group.parts, sizes, strict=True):
            part.attrs["size"] = size
        return
    if group.parts:
        return
    group.parts = [Part(count=1, attrs={"size": size}, span=group.span, listed=True) for size in sizes]
    if backward is not None and group.direction is None:
        group.direction = "x-" if backward else "x+"
