"""Drafts of object groups while the rules reader reads, and their conversion to groups.

A draft may still lack its count ("two stacks of books" before the stacks are
described), hold parts (layers of a pyramid, the books of a stack, "two of them are
blue") and name other drafts in its relations. `finish` checks that the parts add up
(where they do not, `Book.clash` notes the reading taken, or raises `ContradictionError`
when strict), orders them (bottom to top, left to
right) and writes flat `ObjectGroup`s for the expander.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from itertools import pairwise
from typing import get_args

from whichone.errors import ContradictionError, DescriptionError
from whichone.language.reading import words as w
from whichone.language.reading.chunk_types import NounPhrase
from whichone.language.reading.compounds import counted_name
from whichone.language.reading.groups import MAX_COUNT, GroupAttribute, GroupRelation, Layer, ObjectGroup, Place

LAYOUT_NOUNS = frozenset({"row", "line", "column", "stack", "tower", "pile", "heap", "pyramid", "grid", "layer",
                          "base", "rectangle"})  # fmt: skip
"""Arrangement nouns that never name a thing: a group still called so at the end named no members."""
STACK_NOUNS = frozenset({"tower", "stack", "pile", "heap"})
"""'Three towers': three groups, each of things one on another, what things said later."""

_START = frozenset({"bottom", "left", "front", "first", "front-left"})
_END = frozenset({"top", "right", "back", "last", "back-right"})
_PLACES = frozenset(get_args(Place))


@dataclass
class Part:
    """Some of a group's objects, said apart from the rest."""

    count: int | None
    span: tuple[int, int]
    attrs: dict[str, str] = field(default_factory=dict)
    order: str | None = None  # bottom, top, left, middle, front, ...
    after: int | None = None  # index of the part it lies on ("a green book on it")
    rows: int | None = None
    columns: int | None = None
    category: str | None = None  # set when it differs from the group's ("six drinks: a can of cola")
    kinds: list[str] = field(default_factory=list)
    rest: bool = False  # "the others"
    contents: list[Draft] = field(default_factory=list)  # "a red pot of soup": the soup
    listed: bool = False  # one item of a list of the group's members ("three mugs: a red one, ...")


@dataclass(eq=False)
class Draft:
    """A group being read; compared by identity."""

    id: str
    category: str | None
    count: int | None
    span: tuple[int, int]
    arrangement: str | None = None
    arrangement_said: bool = False
    rows: int | None = None
    columns: int | None = None
    attrs: dict[str, str] = field(default_factory=dict)
    different: list[str] = field(default_factory=list)
    kinds: list[str] = field(default_factory=list)
    parts: list[Part] = field(default_factory=list)
    relations: list[tuple[str, Draft]] = field(default_factory=list)
    place: str | None = None
    direction: str | None = None
    mass: bool = False
    dropped: bool = False
    in_part: Part | None = None  # it is inside the objects of this part of its container group
    alternating: tuple[str, tuple[str, ...]] | None = None  # "alternating short and tall": size, values
    owner: str | None = None  # whose it was said to be ("her plate")
    indexed: dict[int, dict[str, str]] = field(default_factory=dict)  # "the second is lit": 2 -> state lit
    rest_attrs: dict[str, str] = field(default_factory=dict)  # "the others are unlit"
    one_by_default: bool = False  # "bowl" or "the cutlery": one object, unless its parts are listed
    alternation_start: bool = False  # which value comes first was said ("starting with a short one")


@dataclass
class Book:
    """Everything read so far: drafts, and what was not read or was assumed."""

    text: str
    drafts: list[Draft] = field(default_factory=list)
    unread: list[str] = field(default_factory=list)
    assumptions: list[str] = field(default_factory=list)
    features: set[str] = field(default_factory=set)
    strict: bool = False  # raise `ContradictionError` where the numbers clash, instead of a note
    conflicts: list[str] = field(default_factory=list)
    families: list[list[Draft]] = field(default_factory=list)
    family_next: int = 0
    _chained: set[tuple[str, str]] = field(default_factory=set)

    def phrase(self, span: tuple[int, int]) -> str:
        return " ".join(self.text[span[0] : span[1]].split())

    def clash(self, phrase: str, problem: str, taken: str) -> None:
        """The text's numbers clash at `phrase`: refuse when strict, else note the reading `taken`.

        Recall first: the reading taken keeps every object the text lists, so that a
        misread number ("3pm: 16 cupcakes") costs a question, not the target."""
        if self.strict:
            raise ContradictionError(phrase, problem)
        self.conflicts.append(f"{phrase!r}: {problem}; {taken}")

    def new_groups(self, np: NounPhrase, span: tuple[int, int]) -> list[Draft]:
        """The drafts a noun phrase opens: one, or one per unit ('two stacks of books')."""
        category = np.head
        units = np.units or 1
        count = np.count
        stacks = w.singular(category or "") in STACK_NOUNS and not np.definite and not np.vague
        if stacks:  # "three towers in a row": three stacks whose members are said later
            units, count, category = count or 1, None, None
        if np.vague:
            self.unread.append(f"{self.phrase(span)} (how many was not said)")
        made = []
        for _ in range(units):
            draft = Draft(f"g{len(self.drafts) + 1}", category, count, span, attrs=dict(np.attrs),
                          different=list(np.different), kinds=list(np.kinds))  # fmt: skip
            draft.mass = count is None and np.plural and not np.definite and not np.vague and not np.units
            draft.owner = np.owner
            if np.arrangement:
                draft.arrangement, draft.arrangement_said = np.arrangement, True
                draft.rows, draft.columns = np.rows, np.columns
            if stacks:
                draft.arrangement = "pile" if w.singular(np.head or "") in ("pile", "heap") else "stack"
            paired = category is not None and _paired(category)
            if count is None and (not np.plural or paired) and not np.vague and (np.definite or np.bare):
                draft.count, draft.one_by_default = 1, True
            if np.vague:
                draft.dropped = True
            self.drafts.append(draft)
            made.append(draft)
            if np.contents is not None and np.contents.head:
                self.contents(np.contents, draft, span)
        if units > 1:
            self.families.append(made)
            self.family_next = 0
            self.chain(made, "row", None)
        return made

    def contents(self, np: NounPhrase, container: Draft, span: tuple[int, int]) -> Draft:
        """A draft for what 'a pot of soup' holds, inside its container."""
        inside = Draft(f"g{len(self.drafts) + 1}", np.head, np.count or 1, span, attrs=dict(np.attrs))
        inside.relations.append(("in", container))
        self.drafts.append(inside)
        return inside

    def latest_family(self) -> list[Draft]:
        return self.families[-1] if self.families else []

    def add_part(self, group: Draft, part: Part) -> int:
        group.parts.append(part)
        return len(group.parts) - 1

    def attrs_of(self, group: Draft, part: int | None) -> dict[str, str]:
        return group.attrs if part is None else group.parts[part].attrs

    def chain(self, drafts: list[Draft], arrangement: str, direction: str | None) -> None:
        """Relations that put listed groups in a row (or column, or stack), in the order given."""
        kind = {"row": "right_of", "column": "behind", "stack": "on", "pile": "on", "scattered": "right_of"}
        relation = kind.get(arrangement, "right_of")
        ordered = list(reversed(drafts)) if direction in ("x-", "y-", "z-") else list(drafts)
        for before, after in pairwise(ordered):
            if (before.id, after.id) in self._chained:
                continue
            self._chained.add((before.id, after.id))
            after.relations.append((relation, before))

    def drop(self, drafts: list[Draft]) -> None:
        for draft in drafts:
            draft.dropped = True


def finish(book: Book) -> list[ObjectGroup]:
    """The groups of a finished reading; clashing numbers go through `Book.clash`."""
    for draft in book.drafts:
        if draft.one_by_default and draft.parts:
            draft.count = None  # "Cutlery lies in three rows: three forks, ...": its parts say how many
        if draft.alternating is not None and not draft.dropped:
            _alternate(book, draft)
    for draft in list(book.drafts):
        placed = draft.arrangement == "scattered" and draft.parts and all(p.order for p in draft.parts)
        if not draft.dropped and (any(p.category for p in draft.parts) or placed):
            _split(book, draft)
    for draft in book.drafts:
        if not draft.dropped and w.singular(draft.category or "") in LAYOUT_NOUNS:
            draft.dropped = True  # "three towers in a row", "beside the grid": the members are the things
            book.unread.append(f"{_phrase(book, draft)} (an arrangement, not a thing on the table)")
    uncounted: list[Draft] = []
    for draft in book.drafts:
        if not draft.dropped:
            _settle_count(book, draft)
            if draft.dropped and draft.mass and draft.attrs:
                uncounted.append(draft)
    kept = [d for d in book.drafts if not d.dropped]
    _said_of_the_kind(uncounted, kept)
    return [_group(book, d, kept) for d in kept]


def _said_of_the_kind(uncounted: list[Draft], kept: list[Draft]) -> None:
    """'Wooden blocks all over the table. The left tower is five blocks': the blocks counted
    after an uncounted plural are those blocks, and are what it says of them."""
    for said in uncounted:
        for later in kept:
            if later.span[0] > said.span[0] and later.category \
                    and w.singular(later.category) == w.singular(said.category or ""):  # fmt: skip
                for key, value in said.attrs.items():
                    later.attrs.setdefault(key, value)


def _split(book: Book, draft: Draft) -> None:
    """A collective with parts of other kinds ('cutlery: three forks, three knives...')."""
    total = sum(p.count or 1 for p in draft.parts)
    if draft.count is not None and total != draft.count:
        book.clash(_phrase(book, draft), f"{total} objects listed for {draft.count}",
                   f"read the {total} listed")
        draft.count = total
    by_rows = draft.arrangement == "grid" and all(p.order in ("front", "middle", "back") for p in draft.parts)
    members = []
    scattered = draft.arrangement == "scattered"
    member_of: dict[int, Draft] = {}
    for part in _ordered(draft):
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
            f"the order of {_phrase(book, draft)} was not said: assumed as listed, left to right"
        )
        book.features.add("axis:x")
    draft.dropped = True


def _rest_on_parts(draft: Draft, member_of: dict[int, Draft]) -> set[Draft]:
    """Members said to lie on another listed member ('Dessert: 16 cupcakes sit on a tray'):
    they rest on it, outside the row the others are listed in. A stack's parts lie on one
    another by its chain already."""
    if draft.arrangement in ("stack", "pile", "pyramid"):
        return set()
    resting: set[Draft] = set()
    for part in draft.parts:
        after = part.after
        base_part = draft.parts[after] if after is not None and 0 <= after < len(draft.parts) else None
        if base_part is not None and base_part is not part:
            member, base = member_of[id(part)], member_of[id(base_part)]
            member.relations.append(("on", base))
            resting.add(member)
    return resting


def _alternate(book: Book, draft: Draft) -> None:
    """'Eight glasses, alternating short and tall': one part per object, the values taking turns."""
    assert draft.alternating is not None  # the caller checked
    key, values = draft.alternating
    if draft.parts or not draft.count:
        book.unread.append(f"{_phrase(book, draft)} (alternating {' and '.join(values)}: over which objects "
                           "was not said)")  # fmt: skip
        return
    draft.parts = [
        Part(count=1, span=draft.span, attrs={key: values[k % len(values)]}, listed=draft.alternation_start)
        for k in range(draft.count)
    ]


def _settle_count(book: Book, draft: Draft) -> None:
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
            if draft.category and not _paired(draft.category):
                words = draft.category.split()
                draft.category = " ".join([*words[:-1], w.singular(words[-1])])
        elif draft.mass and draft.category and (not w.is_plural(draft.category) or _paired(draft.category)
                                                or any(k in ("in", "on") for k, _ in draft.relations)):
            draft.count = 1
            if not _paired(draft.category):
                book.assumptions.append(f"'{draft.category}' is read as one object: how many was not said")
        else:
            book.unread.append(f"{_phrase(book, draft)} (how many was not said)")
            draft.dropped = True
            return
    for part in parts:
        if part.rest:
            part.count = draft.count - known
            if part.count < 1 and known <= draft.count:  # more than all: the total's clash says it
                many = w.plural(draft.category or "object")
                book.clash(_phrase(book, draft), f"no {many} are left for the others (the rest)",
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
        book.clash(_phrase(book, draft), f"the parts add up to {total} {many}, not {draft.count}",
                   f"read the {total} of the parts")
        draft.count = total
    if draft.arrangement == "pyramid" and parts and total != draft.count:
        _pyramid_clash(book, draft, total)
    if any(p.count is None for p in parts):
        book.unread.extend(f"{book.phrase(p.span)} (how many was not said)" for p in parts if p.count is None)
        draft.parts = [p for p in parts if p.count is not None]
    _fill_between(draft)


def _fill_between(draft: Draft) -> None:
    """'The bottom one is blue and the top one red' (of three): the one not said of lies between them."""
    parts = draft.parts
    left = (draft.count or 0) - sum(p.count or 0 for p in parts)
    if left > 0 and any(p.order in _END for p in parts) and all(p.order is not None for p in parts):
        draft.parts = [*parts, Part(count=left, span=draft.span, order="middle")]


def _pyramid_clash(book: Book, draft: Draft, total: int) -> None:
    """Layers that do not hold the pyramid's count: keep the larger number (recall first),
    and since the layers' shapes no longer follow from the words, place them by assumption."""
    many = w.plural(draft.category or "object")
    phrase = _phrase(book, draft)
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
        book.clash(_phrase(book, draft), problem, f"read {draft.count}, the square's shape left out")
        draft.rows = draft.columns = None


def _paired(category: str) -> bool:
    """'safety goggles', 'headphones': one object, plural in form."""
    return category.rsplit(" ", 1)[-1] in w.PAIRED_NOUNS


def _phrase(book: Book, draft: Draft) -> str:
    end = max([draft.span[1], *(p.span[1] for p in draft.parts)])
    return book.phrase((draft.span[0], end))


def _ordered(draft: Draft) -> list[Part]:
    keys: list[tuple[int, float]] = []
    for index, part in enumerate(draft.parts):
        if part.after is not None and part.after < index:
            band, at = keys[part.after]
            keys.append((band, at + 0.5 / (index + 1)))
        elif part.order in _START:
            keys.append((0, index))
        elif part.order in _END:
            keys.append((2, index))
        else:
            keys.append((1, index))
    order = sorted(range(len(draft.parts)), key=lambda i: keys[i])
    if draft.direction in ("x-", "y-", "z-"):
        order.reverse()
    return [draft.parts[i] for i in order]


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
        raise DescriptionError(f"{_phrase(book, draft)!r}: {count} objects in one group is more than the "
                               f"reader takes (at most {MAX_COUNT})")  # fmt: skip
    category = counted_name(draft.category or "object", count)
    arrangement = draft.arrangement
    parts = _ordered(draft)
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
    for other in _ordered(container):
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
