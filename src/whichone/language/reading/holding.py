"""The "holds" and "with" rules: what a thing holds or carries ("a bowl holds three apples",
"a pot with a lid on it", "a cup with tea"). A mixin of the predicate rules, which supply
the subject, reference and relation rules these call."""

from __future__ import annotations

from whichone.language.reading import words as w
from whichone.language.reading.chunk_types import CONTAINERS, COVERS, PARTS_OF_THINGS, Chunk, NounPhrase
from whichone.language.reading.drafts import Book, Draft
from whichone.language.reading.entities import Entity, copy_attribute, held_stuff_named, same_kind
from whichone.language.reading.senses import is_container, is_thing
from whichone.language.reading.wordlists import words


class Holding:
    """The holding rules, over the reading's state."""

    text: str
    book: Book
    part_group: Draft | None
    subject: Entity | None
    each: bool
    in_with: bool

    def unread(self, chunks: list[Chunk]) -> None:
        raise NotImplementedError

    def clause(self, chunks: list[Chunk]) -> None:
        raise NotImplementedError

    def subjects(self, chunks: list[Chunk]) -> tuple[Entity | None, list[Chunk]]:
        raise NotImplementedError

    def noun_entity(self, chunk: Chunk, np: NounPhrase) -> Entity | None:
        raise NotImplementedError

    def resolve(self, chunk: Chunk, exclude: Entity | None) -> Entity | None:
        raise NotImplementedError

    def _ref(self, entity: Entity) -> Entity:
        raise NotImplementedError

    def predicate(self, subject: Entity, chunks: list[Chunk]) -> None:
        raise NotImplementedError

    def relate(self, subject: Entity, kind: str, target: Entity) -> None:
        raise NotImplementedError

    def arrange(self, subject: Entity, chunk: Chunk) -> None:
        raise NotImplementedError

    def describe(self, subject: Entity, np: NounPhrase) -> None:
        raise NotImplementedError

    def hold(self, subject: Entity, chunks: list[Chunk], k: int) -> int:
        """'A bowl holds three apples', 'the left stack has a red book at the bottom'."""
        group = subject.single
        if group is None or k >= len(chunks) or chunks[k].kind != "np" or chunks[k].np is None:
            self.unread(chunks[k - 1 : k])
            return k
        np = chunks[k].np
        assert np is not None  # checked above
        if np.different and np.head is None:
            group.different.extend(np.different)
            return k + 1
        lined = group.arrangement in ("row", "line", "column") and group.count is None and not group.parts
        if (group.arrangement in ("stack", "pyramid", "pile") or lined) and (
            group.category is None or same_kind(np.head or "", group)
        ):  # "the front row has five pots" of "two rows of pots": the row's pots
            self.part_group = group
            self.clause(chunks[k:])
            return len(chunks)
        held = held_stuff_named(np)
        if held is not None:
            group.attrs["contents"] = held  # "a beaker containing clear liquid": what it holds
            return k + 1
        kind = "on" if (np.head or "") in COVERS else "in"
        existing = next((d for d in self.book.drafts if d.category == np.head and any(
            t is group for _, t in d.relations)), None)  # fmt: skip
        if existing is not None:  # "three pots with lids ... each pot has a lid"
            objects: Entity | None = self._ref(Entity([existing]))
            rest = chunks[k + 1 :]
        else:
            saved, self.part_group = self.part_group, None
            self.in_with = True  # "the jar has a label": a part of it
            objects, rest = self.subjects(chunks[k:])
            self.part_group, self.in_with = saved, False
            if objects is not None:
                for draft in objects.drafts:
                    draft.relations.append((kind, group))
                    if subject.part is not None:  # "the white bowl (of two) has three apples in it"
                        draft.in_part = group.parts[subject.part]
                    if self.each and draft.count == 1 and (group.count or 0) > 1:
                        draft.count = group.count  # "each cup has a teabag in it": one teabag per cup
        if objects is None:
            self.unread(chunks[k : k + 1])
            return k + 1
        rest = [c for c in rest if c.kind != "filler"]
        if rest and (on_top(self.text, rest[0]) or (rest[0].kind == "rel" and rest[0].target is None
                                                    and self.text[rest[0].start : rest[0].end].lower()
                                                    in INSIDE)):  # fmt: skip
            rest = rest[1:]  # "has a sandwich and an apple inside": in it, as 'has' said
        if (
            len(rest) >= 3
            and rest[0].kind == "pron"
            and rest[1].word == "own"
            and rest[2].word in w.ATTRIBUTE_NOUNS
        ):
            if objects.single is not None:
                copy_attribute(group, objects.single, w.ATTRIBUTE_NOUNS[rest[2].word])
            rest = rest[3:]
        self.subject = objects
        self.part_group = None  # "a bowl has three apples and a pear": the pear is no part of the apples
        self.predicate(objects, rest)
        return len(chunks)

    def held_stuff(self, owner: Draft | None, np: NounPhrase, placed: bool) -> bool:
        """'A cup with tea', 'a box with screws': a container with something not counted holds it
        (`contents`), like 'a cup of tea'; counted or described things ('a bowl with three apples',
        'a cup with green grapes in it') are objects, and so are plurals said to be in it."""
        head = np.head or ""
        stuff = held_stuff_named(np) is not None  # "a beaker with clear liquid": what it holds
        category = owner.category or "" if owner is not None else ""
        holder = category in CONTAINERS or (stuff and is_container(category))
        if owner is None or not holder or not head or np.count is not None or np.each \
                or np.vague or head in COVERS or head in PARTS_OF_THINGS or np.partitive is not None \
                or (np.attrs and not stuff) or (placed and np.plural):  # fmt: skip
            return False
        if np.definite and w.is_plural(head):
            return False  # "with the apples": ones already said
        named = held_stuff_named(np) if np.attrs else None
        owner.attrs["contents"] = named or " ".join([*head.split()[:-1], w.singular(head.split()[-1])])
        return True

    def _nearest(self, subject: Entity, chunk: Chunk) -> Entity:
        """'mug, two spoons, bowl with three lemons': a 'with' right after a list's last item, with
        nothing between, is said of that item, not of the list."""
        if len(subject.drafts) < 2 or subject.part is not None:
            return subject
        last = subject.drafts[-1]
        if last.span[1] <= chunk.start and not self.text[last.span[1] : chunk.start].strip():
            return Entity([last])
        return subject

    def _with_list(self, first: Entity, chunks: list[Chunk], k: int) -> tuple[Entity, int, bool]:
        """'with two pens and a ruler in it': the phrases listed before the relation, as one entity."""
        if not any(c.kind == "rel" for c in chunks[k:]):
            return first, k, False
        found = [first]
        saved, self.part_group = self.part_group, None
        while k < len(chunks) and chunks[k].kind == "np" and (np := chunks[k].np) is not None and np.head:
            another = self.noun_entity(chunks[k], np)
            if another is None:
                break
            found.append(another)
            k += 1
        self.part_group = saved
        if len(found) == 1:
            return first, k, False
        return Entity([d for e in found for d in e.drafts]), k, True

    def with_phrase(self, subject: Entity, chunks: list[Chunk], k: int) -> int:
        """'a pot with a lid on it', 'a cup with grapes in it', 'three pots with lids'."""
        if k >= len(chunks) or chunks[k].kind != "np" or chunks[k].np is None:
            self.unread(chunks[k - 1 : k])
            return k
        np = chunks[k].np
        assert np is not None  # checked above
        subject = self._nearest(subject, chunks[k - 1])
        owner = subject.single
        count_each = owner is not None and np.count is None and np.plural and (np.head or "") in {
            w.plural(c) for c in COVERS}  # fmt: skip
        if count_each and owner is not None and np.head is not None:
            np.head, np.count = w.singular(np.head), owner.count
        elif self.each and owner is not None and (owner.count or 0) > 1 and np.count == 1:
            np.count = owner.count  # "four placemats, each one with a bowl on it": four bowls
        elif np.each_in is not None and owner is not None and (owner.count or 0) > 1 and np.count:
            np.count *= owner.count or 1  # "two plates with a sandwich on each": two sandwiches
        placed = k + 1 < len(chunks) and chunks[k + 1].kind == "rel" and chunks[k + 1].word == "in"
        if self.held_stuff(owner, np, placed):
            k += 1  # "a cup with tea (in it)": what the cup holds, not an object of its own
            if k < len(chunks) and chunks[k].kind == "rel" and chunks[k].word == "in":
                k += 1 + (chunks[k].target is None and k + 1 < len(chunks) and chunks[k + 1].kind == "pron")
            return k
        saved_part_group, self.part_group = self.part_group, None
        self.in_with = True
        objects = self.noun_entity(chunks[k], np)
        self.part_group, self.in_with = saved_part_group, False
        if objects is None:
            self.unread(chunks[k : k + 1])
            return k + 1
        if subject.drafts and {id(d) for d in subject.drafts} <= {id(d) for d in objects.drafts}:
            return k + 1  # "with a 3 by 3 base", "two stacks of books with three in each": the subject
        k += 1
        objects, k, listed = self._with_list(objects, chunks, k)
        if k + 1 < len(chunks) and _said_after(chunks[k]) and chunks[k + 1].kind == "rel":
            self.describe(objects, chunks[k].np or NounPhrase())  # "two mugs upside down on it"
            k += 1
        if k < len(chunks) and chunks[k].kind == "arr" and objects.single is not None \
                and (objects.single.count or 0) > 1:  # fmt: skip
            self.arrange(objects, chunks[k])  # "a tray with twelve muffins in three rows": the muffins' rows
            k += 1
        near = owner is not None and not any(c.kind == "np" and owner.span[1] <= c.start < chunks[k - 1].start
                                             for c in chunks)  # fmt: skip
        if k < len(chunks) and owner is not None and near and on_top(self.text, chunks[k]):
            self.relate(objects, "on", Entity([owner]))  # "a red block with a white one on top"
            return k + 1
        if k + 1 < len(chunks) and owner is not None and near and chunks[k].kind == "rel" \
                and chunks[k].word == "on" and chunks[k].target is None \
                and on_top(self.text, chunks[k + 1]):  # fmt: skip
            self.relate(objects, "on", Entity([owner]))  # "with a saucer perched on top"
            return k + 2
        if k < len(chunks) and chunks[k].kind == "rel":
            relation = chunks[k]
            target_chunk = relation.target
            if target_chunk is None and k + 1 < len(chunks) and chunks[k + 1].kind in ("np", "pron"):
                k += 1
                target_chunk = chunks[k]
            target = self.resolve(target_chunk, exclude=objects) if target_chunk else None
            if listed and owner is not None and target_chunk is not None and target_chunk.kind == "pron":
                target = Entity([owner])  # "a mug with a pen and two pencils in it": in the mug
            if target is None and target_chunk is None and relation.word in ("in", "on") and owner is not None:
                self.relate(objects, relation.word, Entity([owner]))  # "a box with bolts inside", "its lid on"
            elif target is None:
                self.unread([relation])
            else:
                self.relate(objects, relation.word, target)
            return k + 1
        if owner is None:
            self.unread([chunks[k - 1]])
            return k
        head = np.head or ""
        if np.each_in is not None:
            self.relate(objects, np.each_in, Entity([owner]))  # "two bowls with an apple in each"
        elif head in COVERS or (head not in PARTS_OF_THINGS and (owner.category or "").rsplit(" ", 1)[-1]
                              in words("supports") and (np.count or 0) >= 1 and k >= len(chunks)):  # fmt: skip
            self.relate(objects, "on", Entity([owner]))  # "a tray with six buns": on it, no other place said
        elif _holds(owner.category or "", head) and head not in PARTS_OF_THINGS:
            self.relate(objects, "in", Entity([owner]))  # "an egg carton with twelve eggs": in it
        elif head not in PARTS_OF_THINGS and is_thing(head) and (np.count or 0) >= 1:
            self.relate(objects, "next_to", Entity([owner]))  # "a stack of card with a ruler lying along it"
        else:
            self.book.unread.append(
                self.text[chunks[k - 2].start : chunks[k - 1].end] + " (where was not said)"
            )
            self.book.drop(objects.drafts)
        return k


INSIDE = frozenset({"inside", "within", "in there", "inside it"})
"""Said last, with nothing after: in the thing said before ('a basket, six lemons inside')."""


def on_top(text: str, chunk: Chunk) -> bool:
    """'on top' said alone ('a saucer on top'): on the thing said before; not 'at the top' (of a
    stack) nor 'on top of the box'."""
    return chunk.kind == "pos" and chunk.word == "top" \
        and text[chunk.start : chunk.end].lower().split() in (["on", "top"], ["top"])  # fmt: skip


def holds_things(category: str) -> bool:
    """A container by its head word or by WordNet ('a pencil cup', 'an egg carton', 'a tote'):
    what it is said to be 'with', and no other place is said, is in it."""
    return bool(category) and (category.rsplit(" ", 1)[-1] in CONTAINERS or is_container(category))


def _holds(category: str, head: str) -> bool:
    """A container with things that are no containers themselves holds them ('an egg carton with
    twelve eggs'); 'a jug with four glasses' is a set, the glasses beside it."""
    if category in CONTAINERS:
        return True
    return holds_things(category) and not is_container(head)


def _said_after(chunk: Chunk) -> bool:
    """Adjectives alone after a noun, before where it is ('with two mugs upside down on it'): the
    noun's state, not the owner's."""
    np = chunk.np
    return chunk.kind == "np" and np is not None and np.head is None and np.count is None and not np.one \
        and bool(np.attrs) and not np.definite  # fmt: skip
