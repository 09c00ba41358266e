"""Drafts of object groups while the rules reader reads.

A draft may still lack its count ("two stacks of books" before the stacks are
described), hold parts (layers of a pyramid, the books of a stack, "two of them are
blue") and name other drafts in its relations. `whichone.language.reading.finish` turns
the finished drafts into `ObjectGroup`s.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import pairwise

from whichone.errors import ContradictionError
from whichone.language.reading import words as w
from whichone.language.reading.chunk_types import NounPhrase

LAYOUT_NOUNS = frozenset({"row", "line", "column", "stack", "tower", "pile", "heap", "pyramid", "grid", "layer",
                          "base", "rectangle"})  # fmt: skip
"""Arrangement nouns that never name a thing: a group still called so at the end named no members."""
STACK_NOUNS = frozenset({"tower", "stack", "pile", "heap"})
"""'Three towers': three groups, each of things one on another, what things said later."""

START = frozenset({"bottom", "left", "front", "first", "front-left"})
"""Orders that come first: bottom to top, left to right, front to back."""
END = frozenset({"top", "right", "back", "last", "back-right"})
"""Orders that come last."""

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
    within: int | None = None  # index of the part it is in ("Desk: 8 clips in a dish, ...")
    relations: list[tuple[str, Draft]] = field(default_factory=list)  # of a member of another kind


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
    uncounted: bool = False  # dropped because how many was not said ("some plates")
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
            paired = category is not None and is_paired(category)
            if count is None and (not np.plural or paired) and not np.vague and (np.definite or np.bare):
                draft.count, draft.one_by_default = 1, True
            if np.vague:
                draft.dropped = draft.uncounted = True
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


def phrase_of(book: Book, draft: Draft) -> str:
    """The words of a draft and its parts, for messages."""
    end = max([draft.span[1], *(p.span[1] for p in draft.parts)])
    return book.phrase((draft.span[0], end))


def ordered(draft: Draft) -> list[Part]:
    """A draft's parts in their order along the arrangement (bottom to top, left to right)."""
    keys: list[tuple[int, float]] = []
    for index, part in enumerate(draft.parts):
        if part.after is not None and part.after < index:
            band, at = keys[part.after]
            keys.append((band, at + 0.5 / (index + 1)))
        elif part.order in START:
            keys.append((0, index))
        elif part.order in END:
            keys.append((2, index))
        else:
            keys.append((1, index))
    order = sorted(range(len(draft.parts)), key=lambda i: keys[i])
    if draft.direction in ("x-", "y-", "z-"):
        order.reverse()
    return [draft.parts[i] for i in order]


def is_paired(category: str) -> bool:
    """'safety goggles', 'headphones': one object, plural in form."""
    return category.rsplit(" ", 1)[-1] in w.PAIRED_NOUNS
