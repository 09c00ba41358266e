"""What the rules reader's phrases refer to: the group in focus, a group said before ('the
cups', 'it', 'salt' after 'salt and pepper shakers'), a part of one ('the blue one', 'the left
stack', 'the front row'), and the sets and shared heads that lists name ('Each one: plate,
fork'; 'salt and pepper shakers')."""

from __future__ import annotations

from itertools import pairwise

from whichone.language.reading import words as w
from whichone.language.reading.chunk_types import Chunk, NounPhrase
from whichone.language.reading.drafts import Draft, Part
from whichone.language.reading.entities import TABLE, Entity, is_plural, names_kind, position_index, same_kind
from whichone.language.reading.predicates import Predicates
from whichone.language.reading.senses import known_noun, shaker_of
from whichone.language.reading.wordlists import words

_LAYERS = frozenset({"top", "bottom", "middle"})


class Referents(Predicates):
    """The reference rules, over the reading's state."""

    def each_one(self, chunks: list[Chunk]) -> Draft | None:
        """'4 place settings in a row. Each one: plate, fork, knife': the group 'each one' is."""
        np = chunks[0].np if len(chunks) == 1 else None
        if np is None or not np.each or not (np.one or np.head is None) or np.count:
            return None
        group = self.focus()
        return group if group is not None and (group.count or 0) > 1 and not group.parts else None

    def sets_of(self, group: Draft, mark: int) -> None:
        """What 'each one:' lists is in every one of the group's objects: as many of each as there
        are of them; a group of sets ('place settings', 'kits') is only those things."""
        for draft in self.book.drafts[mark:]:
            if draft.count == 1 and not draft.dropped and not draft.parts:
                draft.count = group.count
                draft.one_by_default = False
        if (group.category or "").rsplit(" ", 1)[-1] in words("collectives"):
            group.dropped = True

    def share_plural_head(self, phrases: list[Chunk]) -> None:
        """'salt and pepper shakers' (also 'the ...', 'a pair of ...'): two shakers, one of each kind;
        the first noun borrows the head."""
        for first, second in pairwise(phrases):
            a, b = first.np, second.np
            if a is None or b is None or not b.bare or a.count not in (None, 2) or a.vague \
                    or b.count is not None or a.possessive \
                    or a.plural or not b.plural or a.head is None or b.head is None \
                    or len(b.head.split()) + bool(b.kinds) != 2 or not _borrows(a.head, b.head) \
                    or self.text[first.end : second.start].strip() != "and":
                continue  # fmt: skip
            # "vinegar bottles": said as two nouns, or already named by its head with its kind
            kind, head = b.head.split() if " " in b.head else (b.kinds.pop(), b.head)
            a.head, a.kinds, a.bare = w.singular(head), [*a.kinds, a.head.split()[0]], False
            b.head, b.kinds, b.plural, b.count = w.singular(head), [*b.kinds, kind], False, 1
            a.count = 1

    def focus(self) -> Draft | None:
        """The group a headless phrase ('two are green') is about."""
        if self.part_group is not None:
            return self.part_group
        for entity in reversed(self.refs):
            if entity.single is not None and entity.part is None and not entity.table:
                return entity.single
            if entity.part is not None and entity.single is not None:
                return entity.single
        return None

    def row_contents(self, np: NounPhrase, span: tuple[int, int]) -> Entity | None:
        """'Front row: chopped tomatoes': after a colon, an uncounted noun other than the group's own
        says what that part of the group holds (the tins of the front row hold chopped tomatoes)."""
        subject = self.subject
        group = self.part_group
        if not self.listing or subject is None or subject.part is None or group is None \
                or subject.single is not group or np.count is not None or np.definite or np.head is None \
                or same_kind(np.head, group):  # fmt: skip
            return None
        said = self.book.phrase(span).lower().split()
        said[-1] = w.singular(said[-1])
        group.parts[subject.part].attrs["contents"] = " ".join(said)
        return subject

    def the_one(self, np: NounPhrase, span: tuple[int, int]) -> Entity | None:
        """'The blue one' of a group: the part already said to be blue, or a new part of one
        object that is; None for 'the right one' (which one, the rules cannot pick)."""
        family = self.book.latest_family()
        if np.position and not np.attrs and any(d.arrangement in ("stack", "pile") for d in family):
            return self.arrangement_ref(np, span)  # "three towers ... the right one"
        focus = self.focus()
        if (layer := self.layer_of(focus, np, span)) is not None:
            return layer
        many = [d for d in reversed(self.book.drafts) if d.count and d.count > 1 and not d.dropped]
        group = focus if focus is not None and focus.count and focus.count > 1 else next(iter(many), None)
        if not np.attrs or np.plural or group is None or not group.count:
            return None
        for index, part in enumerate(group.parts):
            if part.count == 1 and all(part.attrs.get(k) == v for k, v in np.attrs.items()):
                return self._ref(Entity([group], index))
        if sum(p.count or 0 for p in group.parts) >= group.count or any(k in group.attrs for k in np.attrs):
            return None
        part = Part(count=1, attrs=dict(np.attrs), span=span)
        return self._ref(Entity([group], self.book.add_part(group, part)))

    def layer_of(self, group: Draft | None, np: NounPhrase, span: tuple[int, int]) -> Entity | None:
        """'the top one' of a stack in focus: its top object, a part of one ('the top one is blue')."""
        if group is None or group.arrangement not in ("stack", "pile") or not group.count or group.count < 2 \
                or np.plural or np.position not in _LAYERS:  # fmt: skip
            return None
        said = [i for i, p in enumerate(group.parts) if p.order == np.position]
        if said:
            return self._ref(Entity([group], said[0]))
        if sum(p.count or 0 for p in group.parts) >= group.count:
            return None  # every object is said of already: which of them is the top one is not known
        part = Part(count=1, attrs=dict(np.attrs), span=span, order=np.position)
        return self._ref(Entity([group], self.book.add_part(group, part)))

    def _ref(self, entity: Entity) -> Entity:
        self.refs.append(entity)
        return entity

    def arrangement_ref(self, np: NounPhrase, span: tuple[int, int]) -> Entity | None:
        """'the bottom layer' (a part of a pyramid), 'the left stack' (one of two stacks)."""
        if np.head == "base" and np.rows and np.columns:  # "a pyramid with a three by three base"
            base_of = next((d for d in reversed(self.book.drafts) if d.arrangement == "pyramid"), None)
            if base_of is None:
                return None
            base_of.rows, base_of.columns = np.columns, np.rows
            return self._ref(Entity([base_of]))
        if np.head in ("row", "line") and (row := self.grid_row(np, span)) is not None:
            return row
        if np.head == "layer" or np.head == "base":
            group = next((d for d in reversed(self.book.drafts) if d.arrangement in ("pyramid", "stack")), None)
            if group is None:
                return None
            part = Part(count=None, span=span, order=np.position or ("bottom" if np.head == "base" else None))
            self.part_group = group
            return self._ref(Entity([group], self.book.add_part(group, part)))
        family = self.book.latest_family()
        if not family:
            return None
        index = position_index(np.position, len(family), self.book.family_next)
        if index is None:
            return None
        self.book.family_next = index + 1
        unit = family[index]
        unit.attrs.update(np.attrs)
        self.part_group = unit
        return self._ref(Entity([unit]))

    def grid_row(self, np: NounPhrase, span: tuple[int, int]) -> Entity | None:
        """'the front row' of a grid said in rows ('six eggs in two rows of three'): one row's objects."""
        grid = next((d for d in reversed(self.book.drafts) if d.arrangement == "grid"), None)
        if grid is None or not grid.count or not grid.rows or grid.rows > 3:
            return None
        columns = grid.columns or grid.count // grid.rows
        order = {"first": "front", "last": "back", "second": "middle" if grid.rows == 3 else "back"}.get(
            np.position or "", np.position)  # fmt: skip
        if order not in ("front", "middle", "back") or (order == "middle" and grid.rows != 3):
            return None
        if any(p.order == order for p in grid.parts):
            index = next(i for i, p in enumerate(grid.parts) if p.order == order)
        else:
            index = self.book.add_part(grid, Part(count=columns, span=span, order=order))
        return self._ref(Entity([grid], index))

    def part_target(self, np: NounPhrase) -> Draft | None:
        """The group a phrase with a head is a part of, or None when it opens a new group."""
        head = np.head or ""
        if self.part_group is not None:
            return self.part_group
        for draft in reversed(self.book.drafts):
            if draft.arrangement in ("stack", "pyramid", "pile") and draft.count and same_kind(head, draft):
                used = sum(p.count or 0 for p in draft.parts)
                if used + (np.count or 1) <= draft.count and used < draft.count:
                    return draft
            break
        return None

    def find(self, head: str) -> Draft | None:
        counted = [d for d in self.book.drafts if not (d.mass and d.count is None and not d.parts)]
        return self._find(head, counted) or self._find(head, self.book.drafts) or self._by_other_name(head)

    def listed_part(self, head: str) -> Entity | None:
        """'Tools: a hammer and a saw. The hammer ...': one of the things a colon listed as parts of
        a group, named again by its category, brand or contents."""
        if self._find(head, self.book.drafts) is not None:
            return None
        for draft in reversed(self.book.drafts):
            if draft.dropped:
                continue
            for index in reversed(range(len(draft.parts))):
                part = draft.parts[index]
                names = [part.category or "", part.attrs.get("brand", ""), part.attrs.get("contents", "")]
                if part.category and any(name and names_kind(head, name) for name in names):
                    return Entity([draft], index)
        return None

    def _by_other_name(self, head: str) -> Draft | None:
        """'a can of Coke ... the Coke', 'a cup of coffee ... coffee', 'a salt shaker ... the salt': a
        thing said again by its brand, by what it holds, or by the first word of its compound ('a pepper
        grinder ... pepper': the seasoning, read as its shaker where nothing was said before)."""
        first = head.split()[0] if head.split() else ""
        saids = (head, first) if first and shaker_of(first) == head else (head,)
        for draft in reversed(self.book.drafts):
            if draft.category is None or draft.dropped:
                continue
            names = [draft.attrs.get("brand", ""), draft.attrs.get("contents", ""), *draft.kinds]
            words = draft.category.split()
            if len(words) > 1 and known_noun(words[0]):
                names.append(words[0])
            if any(name and (names_kind(said, name) or names_kind(name, said))
                   for name in names for said in saids):  # fmt: skip
                return draft
        return None

    def agreeing(self, head: str, attrs: dict[str, str], found: Draft) -> Draft:
        """Of the groups `head` names, the latest whose said values agree with `attrs` ('a red cup, a
        blue cup ... the red cup' is the first cup): a value said again names the thing it was said
        of, never overwrites another's."""
        if all(found.attrs.get(k, v) == v for k, v in attrs.items()):
            return found
        for draft in reversed(self.book.drafts):
            if draft.category is not None and not draft.dropped and names_kind(head, draft.category) \
                    and all(draft.attrs.get(k, v) == v for k, v in attrs.items()):  # fmt: skip
                return draft
        return found

    def _find(self, head: str, drafts: list[Draft]) -> Draft | None:
        for draft in reversed(drafts):
            if draft.category is not None and not draft.dropped and (names_kind(head, draft.category)
                                                                     or head in draft.kinds):  # fmt: skip
                return draft
        return None

    def resolve(self, chunk: Chunk, exclude: Entity | None) -> Entity | None:
        """What a relation's target or a pronoun refers to (a new group for 'an apple')."""
        if chunk.kind == "table":
            return TABLE
        if chunk.kind == "pron":
            plural = chunk.word in ("they", "them", "their", "themselves")
            if not plural and self.each and self.subject is not None and exclude is not None \
                    and exclude.drafts != self.subject.drafts:  # fmt: skip
                return self.subject  # "each one with a bowl on it": on each one
            last = exclude.drafts[-1:] if exclude is not None and len(exclude.drafts) > 1 and not plural else []
            for entity in reversed(self.refs):
                if entity.table or (exclude is not None and entity.drafts == exclude.drafts
                                    and entity.part == exclude.part):  # fmt: skip
                    continue
                if last and entity.drafts == last:
                    continue  # "a bowl, spoon resting in it": not in itself, in the one said before it
                if is_plural(entity) == plural:
                    return entity
            return None
        if chunk.kind == "np" and chunk.np is not None:
            np = chunk.np
            if np.bare and np.count is None and np.head and (found := self.find(np.head)) is not None:
                return self._ref(Entity([found]))  # terse notes: "wine glass behind knife" is the knife
            saved = self.part_group  # "on top of the right-hand pile": a target, not the group being filled
            read = self.noun_entity(chunk, np)
            self.part_group = saved
            return read
        return None

    # --- predicates ----------------------------------------------------------------------------

    def some_of(self, np: NounPhrase, span: tuple[int, int]) -> Entity | None:
        """'Four rocks. Three rocks are grey and one rock is white': fewer of a kind just counted
        are some of them, not more of them."""
        if np.count is None or np.definite or self.listing or self.part_group is not None or np.head is None \
                or np.contents is not None:
            return None
        said = self.book.phrase(span).lower().split()
        if said[0] in ("a", "an", "another", "single") and said[-1] not in ("one", "ones"):
            return None  # "two cans ... a can of Pepsi": another one
        group = next((d for d in reversed(self.book.drafts) if not d.dropped and d.category is not None
                      and same_kind(np.head, d)), None)  # fmt: skip
        if group is not None and group.count is None and group.mass and not group.parts:
            group.count, group.category, group.mass = np.count, np.head, False  # "crackers ... three crackers"
            group.attrs.update(np.attrs)
            return self._ref(Entity([group]))
        if group is None or group.count is None or np.count >= group.count or group.arrangement == "pyramid" \
                or (group.span[0] >= self.sentence_start and said[-1] not in ("one", "ones")):  # fmt: skip
            return None  # "500 marbles, 100 marbles": a list of groups, not some of the first
        used = sum(p.count or 0 for p in group.parts)
        if used + np.count > group.count:
            return None
        part = Part(count=np.count, attrs=dict(np.attrs), span=span)
        return self._ref(Entity([group], self.book.add_part(group, part)))

    people: dict[str, int]
    sentence_start: int
    per_person: tuple[int, int] | None

    def salvage(self, chunks: list[Chunk]) -> None:
        raise NotImplementedError

    def what_it_is(self, subject: Entity, chunks: list[Chunk], k: int) -> bool:
        """'The night light is a moon', 'the big one is a T. rex': after 'is', one more noun says
        what the one thing is like, and brings in no object."""
        np, group = chunks[k].np, subject.single
        copula = k > 0 and self.text[chunks[k - 1].start : chunks[k - 1].end].lower() in ("is", "was")
        if np is None or group is None or group.category is None or group.count != 1 \
                or subject.part is not None or not copula \
                or np.count != 1 or np.definite or np.head is None or np.contents is not None:  # fmt: skip
            return False
        if k + 1 < len(chunks) and chunks[k + 1].kind in ("with", "rel", "hold"):
            return False  # "the cup is a mug with a handle": more than what it is
        self.book.unread.append(f"{self.book.phrase((chunks[k].start, chunks[k].end))} (what the "
                                f"{group.category} is, not another thing)")  # fmt: skip
        return True

    def each_person(self, chunks: list[Chunk]) -> None:
        """'A table for two persons. Each person has a plate and a glass': a plate and a glass for
        each of them, though the people are no things on the table."""
        head = chunks[0].np.head if chunks[0].np is not None else None
        self.per_person = (self.people[w.singular(head or "")], len(self.book.drafts))
        self.salvage(chunks)

    def for_each_person(self) -> None:
        """What the rest of the sentence after 'each person has' names, each of them has."""
        if self.per_person is None:
            return
        count, mark = self.per_person
        self.per_person = None
        for draft in self.book.drafts[mark:]:
            if draft.count == 1 and not draft.dropped and not draft.parts:
                draft.count, draft.one_by_default = count, False


def _borrows(first: str, second: str) -> bool:
    """Whether a noun said before 'and <noun> <plural head>' takes that head: one word ('salt and
    pepper shakers'), or a seasoning already read as its shaker; not a compound ('wine glass')."""
    said = first.split()
    return len(said) == 1 or (shaker_of(said[0]) == first and said[-1] == w.singular(second.split()[-1]))
