"""Finished drafts as flat `ObjectGroup`s for the expander.

`finish` splits collectives into their members, settles each count (`counts`), drops
arrangement nouns that named no members, and orders each group's parts (bottom to top,
left to right) into its attributes.
"""

from __future__ import annotations

import math
from typing import get_args

from whichone.errors import DescriptionError
from whichone.language.reading import words as w
from whichone.language.reading.compounds import counted_name
from whichone.language.reading.counts import NOT_SAID, settle_count
from whichone.language.reading.drafts import LAYOUT_NOUNS, Book, Draft, Part, ordered, phrase_of
from whichone.language.reading.groups import MAX_COUNT, GroupAttribute, GroupRelation, Layer, ObjectGroup, Place
from whichone.language.reading.members import alternate, split
from whichone.language.reading.senses import is_thing

_PLACES = frozenset(get_args(Place))


def finish(book: Book) -> list[ObjectGroup]:
    """The groups of a finished reading; clashing numbers go through `Book.clash`."""
    for draft in book.drafts:
        if draft.one_by_default and draft.parts:
            draft.count = None  # "Cutlery lies in three rows: three forks, ...": its parts say how many
        if draft.alternating is not None and not draft.dropped:
            alternate(book, draft)
    for draft in list(book.drafts):
        placed = draft.arrangement == "scattered" and draft.parts and all(p.order for p in draft.parts)
        if not draft.dropped and (any(p.category for p in draft.parts) or placed):
            split(book, draft)
    for draft in book.drafts:
        if not draft.dropped and w.singular(draft.category or "") in LAYOUT_NOUNS:
            draft.dropped = True  # "three towers in a row", "beside the grid": the members are the things
            book.unread.append(f"{phrase_of(book, draft)} (an arrangement, not a thing on the table)")
    uncounted: list[Draft] = []
    for draft in book.drafts:
        if not draft.dropped:
            settle_count(book, draft)
            if draft.dropped and draft.mass and draft.attrs:
                uncounted.append(draft)
    if not any(not d.dropped for d in book.drafts):
        _at_least_two(book, [d for d in book.drafts if d.uncounted])
    kept = [d for d in book.drafts if not d.dropped]
    _said_of_the_kind(uncounted, kept)
    return [_group(book, d, kept) for d in kept]


def _at_least_two(book: Book, drafts: list[Draft]) -> None:
    """'Some plates.', 'plates and cups': where the only things named are plurals not counted,
    each is at least two of them, the fewest a plural says; the assumption says so. (Beside
    counted things, an uncounted plural is more often a heading, contents or a part.)"""
    for draft in drafts:
        words = (draft.category or "").split()
        if not words or not is_thing(w.singular(words[-1])):
            continue
        said = f"{phrase_of(book, draft)} {NOT_SAID}"
        if said in book.unread:
            book.unread.remove(said)
        draft.dropped, draft.count = False, 2
        draft.category = " ".join([*words[:-1], w.singular(words[-1])])
        book.assumptions.append(f"'{phrase_of(book, draft)}': how many was not said; read as two, the fewest "
                                "a plural says")  # fmt: skip


def _said_of_the_kind(uncounted: list[Draft], kept: list[Draft]) -> None:
    """'Wooden blocks all over the table. The left tower is five blocks': the blocks counted
    after an uncounted plural are those blocks, and are what it says of them."""
    for said in uncounted:
        for later in kept:
            if later.span[0] > said.span[0] and later.category \
                    and w.singular(later.category) == w.singular(said.category or ""):  # fmt: skip
                for key, value in said.attrs.items():
                    later.attrs.setdefault(key, value)



def _said_in_order(draft: Draft) -> bool:
    if draft.direction is not None or len(draft.parts) <= 1:
        return True
    if (
        draft.arrangement in (None, "row", "stack", "pile", "column")
        and all(p.listed for p in draft.parts)
        and sum(p.count or 0 for p in draft.parts) == draft.count
    ):
        return True  # a row listed member by member: the list is the order, left to right
    return all(p.order is not None or p.after is not None or p.rest for p in draft.parts[1:]) and (
        draft.parts[0].order is not None or draft.arrangement in ("stack", "pile")
    )


def _group(book: Book, draft: Draft, kept: list[Draft]) -> ObjectGroup:
    count = draft.count or 1
    if count > MAX_COUNT:
        raise DescriptionError(f"{phrase_of(book, draft)!r}: {count} objects in one group is more than the "
                               f"reader takes (at most {MAX_COUNT})")  # fmt: skip
    category = counted_name(draft.category or "object", count)
    arrangement = draft.arrangement
    parts = ordered(draft)
    if arrangement is None:
        if count == 1:
            arrangement = "single"
        elif any(p.order in ("top", "bottom") or p.after is not None for p in parts):
            arrangement = "stack"
        elif any(k in ("on", "in") and t.count == count for k, t in draft.relations):
            arrangement = "row"  # one on (or in) each of as many objects: placed with them
        else:
            arrangement = "row"
            book.assumptions.append(f"how the {count} {w.plural(category)} stand was not said: assumed side by "
                                    "side in a row")  # fmt: skip
            book.features.add("axis:x")
    elif arrangement == "layer":
        arrangement = "stack"
    layers: list[Layer] = []
    if arrangement == "pyramid" and parts:
        layers = [_layer_shape(p) for p in parts]
    attributes = _attributes(draft, parts)
    place = draft.place if draft.place in _PLACES else None
    relations = [GroupRelation(kind=k, target=t.id, index=_index_in(t, draft.in_part))  # type: ignore[arg-type]
                 for k, t in draft.relations if t in kept and t is not draft]  # fmt: skip
    return ObjectGroup(
        id=draft.id,
        category=category,
        count=count,
        arrangement=arrangement,  # type: ignore[arg-type]
        rows=draft.rows if arrangement in ("grid", "pyramid") else None,
        columns=draft.columns if arrangement in ("grid", "pyramid") else None,
        layers=layers,
        attributes=attributes,
        relations=relations,
        place=place,  # type: ignore[arg-type]
    )


def _index_in(container: Draft, part: Part | None) -> int | None:
    """The number (from 1) of the first object of `part` in its group's order, if it is one of its parts."""
    if part is None:
        return None
    index = 1
    for other in ordered(container):
        if other is part:
            return index
        index += other.count or 1
    return None


def _layer_shape(part: Part) -> Layer:
    if part.rows and part.columns:
        return Layer(rows=part.rows, columns=part.columns)
    count = part.count or 1
    side = math.isqrt(count)
    if side * side == count:
        return Layer(rows=side, columns=side)
    return Layer(rows=1, columns=count)


def _attributes(draft: Draft, parts: list[Part]) -> list[GroupAttribute]:
    out: list[GroupAttribute] = []
    if (draft.indexed or draft.rest_attrs) and not parts and draft.count:
        keys = list(dict.fromkeys([*(k for said in draft.indexed.values() for k in said), *draft.rest_attrs]))
        for key in keys:
            values = [
                draft.indexed.get(i + 1, {}).get(key) or draft.rest_attrs.get(key) or draft.attrs.get(key, "")
                for i in range(draft.count)
            ]
            out.append(GroupAttribute(name=key, values=values))
        draft.attrs = {k: v for k, v in draft.attrs.items() if k not in keys}
    part_keys = [k for p in parts for k in p.attrs]
    keys = list(dict.fromkeys([*draft.attrs, *part_keys]))
    in_order = _said_in_order(draft)
    for key in keys:
        if key in part_keys:
            values = [p.attrs.get(key, draft.attrs.get(key, "")) for p in parts]
            counts = [p.count or 1 for p in parts]
            if len(set(values)) == 1 and sum(counts) == draft.count:
                out.append(GroupAttribute(name=key, values=values[:1]))
            else:
                out.append(GroupAttribute(name=key, values=values, counts=counts, in_order=in_order))
        else:
            out.append(GroupAttribute(name=key, values=[draft.attrs[key]]))
    for key in dict.fromkeys(draft.different):
        if key not in keys:
            out.append(GroupAttribute(name=key, all_different=True))
    if draft.kinds:
        out.append(GroupAttribute(name="kind", values=[" ".join(draft.kinds)]))
    return out
