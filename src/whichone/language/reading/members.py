"""Collectives split into their members: 'cutlery: three forks, three knives', 'eight glasses,
alternating short and tall'."""

from __future__ import annotations

from whichone.language.reading.drafts import Book, Draft, Part, ordered, phrase_of


def split(book: Book, draft: Draft) -> None:
    """A collective with parts of other kinds ('cutlery: three forks, three knives...')."""
    total = sum(p.count or 1 for p in draft.parts)
    if draft.count is not None and total != draft.count:
        book.clash(phrase_of(book, draft), f"{total} objects listed for {draft.count}",
                   f"read the {total} listed")
        draft.count = total
    by_rows = draft.arrangement == "grid" and all(p.order in ("front", "middle", "back") for p in draft.parts)
    members = []
    scattered = draft.arrangement == "scattered"
    member_of: dict[int, Draft] = {}
    for part in ordered(draft):
        member = Draft(f"g{len(book.drafts) + 1}", part.category or draft.category, part.count or 1, part.span,
                       attrs={**draft.attrs, **part.attrs}, kinds=list(part.kinds))  # fmt: skip
        if by_rows:
            member.arrangement = "row"
        if scattered:
            member.place = part.order
        book.drafts.append(member)
        members.append(member)
        member_of[id(part)] = member
        for inside in part.contents:
            inside.relations = [("in", member)]
            inside.in_part = None
    resting = _rest_on_parts(draft, member_of)
    if not scattered:
        lined = [m for m in members if m not in resting]
        book.chain(lined, "column" if by_rows else draft.arrangement or "row", None)
    members[0].relations.extend(draft.relations)
    for other in book.drafts:
        # What lies in or on one listed member ('a box with nails in it') is that member's.
        held = member_of.get(id(other.in_part)) if other.in_part is not None else None
        other.relations = [(k, (held or members[0]) if t is draft else t) for k, t in other.relations]
        if held is not None:
            other.in_part = None
    if (
        not draft.arrangement_said
        and not by_rows
        and not scattered
        and len(members) > 1
        and draft.direction is None
    ):
        book.assumptions.append(
            f"the order of {phrase_of(book, draft)} was not said: assumed as listed, left to right"
        )
        book.features.add("axis:x")
    draft.dropped = True


def _rest_on_parts(draft: Draft, member_of: dict[int, Draft]) -> set[Draft]:
    """Members said to lie on or in another listed member ('Dessert: 16 cupcakes sit on a tray',
    'Desk: 8 clips in a dish'), or on or in another thing: they rest there, outside the row the
    others are listed in. A stack's parts lie on one another by its chain already."""
    if draft.arrangement in ("stack", "pile", "pyramid"):
        for part in draft.parts:
            member_of[id(part)].relations.extend(part.relations)
        return set()
    resting: set[Draft] = set()
    for part in draft.parts:
        member = member_of[id(part)]
        member.relations.extend(part.relations)
        if any(kind in ("in", "on") for kind, _ in part.relations):
            resting.add(member)  # "Desk: a mug, 8 clips in the tin": in it, not in the row
        held_by = draft.parts[part.within] if part.within is not None else None
        if held_by is not None and held_by is not part:
            member.relations.append(("in", member_of[id(held_by)]))
            resting.add(member)
        after = part.after
        base_part = draft.parts[after] if after is not None and 0 <= after < len(draft.parts) else None
        if base_part is not None and base_part is not part:
            member, base = member_of[id(part)], member_of[id(base_part)]
            member.relations.append(("on", base))
            resting.add(member)
    return resting


def alternate(book: Book, draft: Draft) -> None:
    """'Eight glasses, alternating short and tall': one part per object, the values taking turns."""
    assert draft.alternating is not None  # the caller checked
    key, values = draft.alternating
    if draft.parts or not draft.count:
        book.unread.append(f"{phrase_of(book, draft)} (alternating {' and '.join(values)}: over which objects "
                           "was not said)")  # fmt: skip
        return
    draft.parts = [
        Part(count=1, span=draft.span, attrs={key: values[k % len(values)]}, listed=draft.alternation_start)
        for k in range(draft.count)
    ]

