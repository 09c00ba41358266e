"""The deterministic scene reader: rules over chunks, no model.

Sentence by sentence, clause by clause, it builds drafts of object groups: noun phrases
open groups ("four cups") or refer back to them ("the apple", "them"); arrangements,
relations, positions and adjectives attach to the clause's subject; phrases after a
colon, or the members of a stack or pyramid whose count is not used up yet, are parts of
that group ("a red book at the bottom", "four plums on them in a two by two square").
`whichone.language.drafts` turns the drafts into `ObjectGroup`s, checking that the
numbers add up, and the shared expander gives the objects their coordinates. Whatever
no rule used is reported in `unread`.
"""

from __future__ import annotations

from dataclasses import dataclass

from whichone.language import scene_words as w
from whichone.language.chunks import (
    CONTAINERS,
    COVERS,
    PARTS_OF_THINGS,
    Chunk,
    NounPhrase,
    chunk_sentence,
    sentences,
)
from whichone.language.drafts import Book, Draft, Part, finish
from whichone.language.expand import expand
from whichone.language.reading import ReadScene

_HORIZONTAL = ("next_to", "left_of", "right_of", "behind", "in_front_of")


@dataclass
class Entity:
    """What a phrase refers to: a group, a part of one, several groups, or the table."""

    drafts: list[Draft]
    part: int | None = None
    table: bool = False

    @property
    def single(self) -> Draft | None:
        return self.drafts[0] if len(self.drafts) == 1 else None


TABLE = Entity([], table=True)


class RulesReader:
    """Reads descriptions with rules; `read` raises `ContradictionError` on clashing numbers."""

    name = "rules"

    def read(self, description: str) -> ReadScene:
        reading = _Reading(description)
        reading.run()
        groups = finish(reading.book)
        return expand(
            groups,
            description=description,
            unread=reading.book.unread,
            assumptions=list(dict.fromkeys(reading.book.assumptions)),
            assumed_features=sorted(reading.book.features),
        )


class _Reading:
    def __init__(self, text: str) -> None:
        self.text = text
        self.book = Book(text)
        self.refs: list[Entity] = []
        self.part_group: Draft | None = None  # parts of this group follow (after a colon, after "has")
        self.direction: str | None = None
        self.subject: Entity | None = None
        self.listing = False  # noun phrases now list the members of part_group, in reading order

    # --- driving -----------------------------------------------------------------------------
    def run(self) -> None:
        for start, end in sentences(self.text):
            chunks = chunk_sentence(self.text, start, end)
            self.part_group = None
            self.direction = None
            self.subject = None
            self.listing = False
            for boundary, clause in _clauses(chunks):
                if boundary == ":" and self.subject is not None and self.subject.single is not None:
                    self.part_group = self.subject.single
                    self.listing = True
                self.clause(clause)

    def unread(self, chunks: list[Chunk]) -> None:
        """Report the text of chunks no rule used, one phrase per contiguous run."""
        run: list[Chunk] = []
        for chunk in [*chunks, Chunk("end", 0, 0)]:
            if chunk.kind not in ("end", "filler", "boundary", "same"):
                run.append(chunk)
                continue
            if run:
                self.book.unread.append(self.text[run[0].start : run[-1].end])
                run = []

    def clause(self, chunks: list[Chunk]) -> None:
        chunks = [c for c in chunks if c.kind != "same"]
        while chunks and chunks[0].kind in ("table", "dir", "filler"):
            if chunks[0].kind == "dir":
                self.direction = chunks[0].word
            chunks = chunks[1:]
        if not chunks:
            return
        first = chunks[0]
        if first.kind in ("with", "alt", "start") and self.subject is not None:
            self.predicate(self.subject, chunks)
        elif first.kind == "rel" and (first.target is not None or len(chunks) > 1):
            self.fronted_relation(chunks)
        elif first.kind == "pos" and len(chunks) > 1 and chunks[1].kind == "np":
            subjects, rest = self.subjects(chunks[1:])
            if subjects is None:
                self.unread(chunks)
                return
            self.subject = subjects
            self.predicate(subjects, [first, *rest])
        elif first.kind in ("np", "pron", "others", "each"):
            subjects, rest = self.subjects(chunks)
            if subjects is None:
                self.unread(chunks)
                return
            self.subject = subjects
            self.predicate(subjects, rest)
        else:
            self.unread(chunks)

    def fronted_relation(self, chunks: list[Chunk]) -> None:
        """'Next to the apple are two chocolate bars', 'beside them stands a cup'."""
        relation = chunks[0]
        rest = chunks[1:]
        if relation.target is None:
            target = self.resolve(rest[0], exclude=None)
            rest = rest[1:]
        else:
            target = self.resolve(relation.target, exclude=None)
        rest = [
            c
            for c in rest
            if c.kind not in ("dir", "filler", "table") or (c.kind == "dir" and self._set_direction(c))
        ]
        if target is None or not rest or rest[0].kind not in ("np", "pron"):
            self.unread(chunks)
            return
        subjects, after = self.subjects(rest)
        if subjects is None:
            self.unread(chunks)
            return
        self.subject = subjects
        self.relate(subjects, relation.word, target)
        self.predicate(subjects, after)

    def _set_direction(self, chunk: Chunk) -> bool:
        self.direction = chunk.word
        return False

    # --- subjects ------------------------------------------------------------------------------
    def subjects(self, chunks: list[Chunk]) -> tuple[Entity | None, list[Chunk]]:
        """The subject of a clause (one phrase, or a list 'a red apple and a banana') and the rest."""
        phrases: list[Chunk] = []
        k = 0
        while k < len(chunks) and chunks[k].kind in ("np", "pron", "others", "each"):
            if chunks[k].kind == "each" and k + 1 < len(chunks) and chunks[k + 1].kind in ("np", "pron"):
                k += 1  # "all of them" is them
                continue
            phrases.append(chunks[k])
            k += 1
            last = phrases[-1].np
            complete = phrases[-1].kind != "np" or (last is not None and not _is_adjectives(last))
            following = chunks[k].np if k < len(chunks) and chunks[k].kind == "np" else None
            if complete and following is not None and _is_adjectives(following):
                break
        phrases = [p for p in phrases if not (p.np is not None and _is_adjectives(p.np) and len(phrases) > 1)]
        if not phrases:
            return None, chunks
        rest = chunks[k:]
        if _is_apposition(phrases):
            return self.apposition(phrases), rest
        if len(phrases) > 1:
            _borrow_heads([p.np for p in phrases if p.np is not None])
        entities = [self.subject_entity(p, phrases) for p in phrases]
        if any(e is None for e in entities):
            return None, chunks
        found = [e for e in entities if e is not None]
        if len(found) == 1:
            return found[0], rest
        drafts = [d for e in found for d in e.drafts]
        if all(e.part is not None for e in found) or len({id(d) for d in drafts}) == 1:
            return found[-1], rest  # several parts of one group: the last one carries what follows
        listed = Entity(drafts)
        self.refs.append(listed)
        if self.direction:
            self.book.chain(drafts, "row", self.direction)
        return listed, rest

    def apposition(self, phrases: list[Chunk]) -> Entity | None:
        """'two more cups, a red one and a blue one': the ones are the cups, listed in order."""
        whole = self.subject_entity(phrases[0], phrases)
        if whole is None or whole.single is None:
            return None
        saved = self.part_group, self.listing
        self.part_group, self.listing = whole.single, True
        members = [self.subject_entity(p, phrases) for p in phrases[1:]]
        self.part_group, self.listing = saved
        if any(m is None for m in members):
            return None
        return self._ref(whole)

    def subject_entity(self, chunk: Chunk, phrases: list[Chunk]) -> Entity | None:
        if chunk.kind == "others":
            group = self.focus()
            if group is None:
                return None
            part = self.book.add_part(group, Part(count=None, span=(chunk.start, chunk.end), rest=True))
            entity = Entity([group], part)
            self.refs.append(entity)
            return entity
        if chunk.kind == "pron":
            return self.resolve(chunk, exclude=None)
        if chunk.np is None:  # a lone "all" or "each"
            return None
        return self.noun_entity(chunk, chunk.np)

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

    def noun_entity(self, chunk: Chunk, np: NounPhrase) -> Entity | None:
        span = (chunk.start, chunk.end)
        if np.partitive is not None:
            whole = self.resolve(np.partitive, exclude=None)
            if whole is None or whole.single is None:
                return None
            whole_group = whole.single
            index = self.book.add_part(whole_group, Part(count=np.count, attrs=dict(np.attrs), span=span))
            return self._ref(Entity([whole_group], index))
        if np.one and np.definite:
            return None  # "the right one": one object of a group, which the rules cannot pick
        if np.head is None or np.one:
            focus = self.focus()
            if focus is None:
                return None
            if np.head is None and np.one and focus.category is not None:
                np.head = focus.category
            if np.head is None:
                if np.count is None and not np.definite:
                    return None  # bare adjectives: a predicate, not a subject
                index = self.book.add_part(focus, Part(count=np.count, attrs=dict(np.attrs), span=span))
                return self._ref(Entity([focus], index))
        if np.arrangement and np.head in ("layer", "stack", "tower", "row", "line", "pile", "base") \
                and np.count in (None, 1) and not np.units:  # fmt: skip
            return self.arrangement_ref(np, span)
        if np.definite or np.each:
            if np.head in w.TABLE_WORDS:
                return TABLE
            found = self.find(np.head or "")
            if found is not None:
                if np.attrs:
                    found.attrs.update(np.attrs)
                return self._ref(Entity([found]))
        if np.head in w.TABLE_WORDS:
            return TABLE
        group = self.part_target(np)
        if group is not None:
            other = None if _same_kind(np.head or "", group) else np.head
            part = Part(count=np.count if np.count is not None else 1, attrs=dict(np.attrs), span=span,
                        category=other, kinds=list(np.kinds),
                        listed=self.listing and np.count in (None, 1) and not np.definite)  # fmt: skip
            if np.contents is not None and np.contents.head:
                inside = self.book.contents(np.contents, group, span)
                inside.in_part = part
                part.contents.append(inside)
            return self._ref(Entity([group], self.book.add_part(group, part)))
        return self._ref(Entity(self.book.new_groups(np, span)))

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
        index = _position_index(np.position, len(family), self.book.family_next)
        if index is None:
            return None
        self.book.family_next = index + 1
        unit = family[index]
        unit.attrs.update(np.attrs)
        self.part_group = unit
        return self._ref(Entity([unit]))

    def part_target(self, np: NounPhrase) -> Draft | None:
        """The group a phrase with a head is a part of, or None when it opens a new group."""
        head = np.head or ""
        if self.part_group is not None:
            return self.part_group
        for draft in reversed(self.book.drafts):
            if draft.arrangement in ("stack", "pyramid", "pile") and draft.count and _same_kind(head, draft):
                used = sum(p.count or 0 for p in draft.parts)
                if used + (np.count or 1) <= draft.count and used < draft.count:
                    return draft
            break
        return None

    def find(self, head: str) -> Draft | None:
        for draft in reversed(self.book.drafts):
            if draft.category is not None and (draft.category == head or w.singular(head) == draft.category
                                               or draft.category.endswith(" " + head)):  # fmt: skip
                return draft
        return None

    def resolve(self, chunk: Chunk, exclude: Entity | None) -> Entity | None:
        """What a relation's target or a pronoun refers to (a new group for 'an apple')."""
        if chunk.kind == "table":
            return TABLE
        if chunk.kind == "pron":
            plural = chunk.word in ("they", "them", "their", "themselves")
            for entity in reversed(self.refs):
                if entity.table or (exclude is not None and entity.drafts == exclude.drafts
                                    and entity.part == exclude.part):  # fmt: skip
                    continue
                if _is_plural(entity) == plural:
                    return entity
            return None
        if chunk.kind == "np" and chunk.np is not None:
            return self.noun_entity(chunk, chunk.np)
        return None

    # --- predicates ----------------------------------------------------------------------------
    def predicate(self, subject: Entity, chunks: list[Chunk]) -> None:
        k = 0
        while k < len(chunks):
            chunk = chunks[k]
            kind = chunk.kind
            if kind == "arr":
                self.arrange(subject, chunk)
            elif kind == "rel":
                target_chunk = chunk.target
                if target_chunk is None:
                    if k + 1 >= len(chunks) or chunks[k + 1].kind not in ("np", "pron", "table"):
                        self.unread([chunk])
                        k += 1
                        continue
                    k += 1
                    target_chunk = chunks[k]
                target = self.resolve(target_chunk, exclude=subject)
                if target is None:
                    self.unread([chunk, target_chunk])
                else:
                    self.relate(subject, chunk.word, target)
            elif kind == "alt":
                self.alternate(subject, chunk)
            elif kind == "start":
                k = self.start(subject, chunks, k)
            elif kind == "pos":
                self.position(subject, chunk)
            elif kind == "dir":
                self.direction = chunk.word
                if subject.single is not None:
                    subject.single.direction = chunk.word
            elif kind == "diff":
                if subject.single is not None:
                    subject.single.different.append(chunk.key)
            elif kind == "np" and chunk.np is not None and _is_adjectives(chunk.np):
                self.describe(subject, chunk.np)
            elif kind == "np" and chunk.np is not None and self.nominal(subject, chunk):
                pass
            elif kind == "hold":
                k = self.hold(subject, chunks, k + 1)
                continue
            elif kind == "with":
                k = self.with_phrase(subject, chunks, k + 1)
                continue
            elif kind in ("each", "filler", "table"):
                pass
            elif kind == "np":
                self.clause(chunks[k:])  # a new clause the boundaries did not show
                return
            else:
                self.unread([chunk])
            k += 1

    def alternate(self, subject: Entity, chunk: Chunk) -> None:
        """'Eight glasses stand in a line, alternating short and tall'."""
        group = subject.single
        if group is None or subject.part is not None or group.alternating is not None:
            self.unread([chunk])
            return
        group.alternating = (chunk.key, chunk.values)

    def start(self, subject: Entity, chunks: list[Chunk], k: int) -> int:
        """'starting with a short one on the left': which value comes first, and from which end.

        Returns the index of the last chunk it used."""
        chunk = chunks[k]
        group = subject.single
        values = group.alternating[1] if group is not None and group.alternating is not None else ()
        if group is None or group.alternating is None or group.alternating[0] != chunk.key \
                or chunk.values[0] not in values:  # fmt: skip
            self.unread([chunk])
            return k
        if values[0] != chunk.values[0]:
            group.alternating = (chunk.key, tuple(reversed(values)))
        group.alternation_start = True
        side = chunks[k + 1] if k + 1 < len(chunks) and chunks[k + 1].kind == "pos" else None
        if side is not None and side.word in ("left", "right"):
            if side.word == "right":
                group.direction = "x-"
            return k + 1
        return k

    def describe(self, subject: Entity, np: NounPhrase) -> None:
        """Predicate adjectives: 'two of them are blue', 'the plums are purple'."""
        target = self.book.attrs_of(subject.drafts[0], subject.part) if subject.drafts else None
        if target is None:
            return
        target.update(np.attrs)
        if subject.single is not None and subject.part is None:
            subject.single.different.extend(np.different)
        for draft in subject.drafts[1:]:
            draft.attrs.update(np.attrs)

    def nominal(self, subject: Entity, chunk: Chunk) -> bool:
        """'The bottom layer is a three by three square of nine plums'; 'X has a different size'."""
        np = chunk.np
        assert np is not None  # the caller checked
        group = subject.single
        if group is None:
            return False
        if np.different and np.head is None:
            group.different.extend(np.different)
            return True
        if subject.part is not None and (np.head is None or _same_kind(np.head, group) or np.arrangement):
            part = group.parts[subject.part]
            if np.count is not None and not (np.arrangement and np.head == "square"):
                part.count = np.count
            if np.rows and np.columns:
                part.rows, part.columns = np.rows, np.columns
                part.count = part.count if np.count is not None else np.rows * np.columns
            part.attrs.update(np.attrs)
            return True
        return False

    def arrange(self, subject: Entity, chunk: Chunk) -> None:
        group = subject.single
        if subject.part is not None and group is not None:
            part = group.parts[subject.part]
            if chunk.word == "grid" and chunk.rows and chunk.columns:
                part.rows, part.columns = chunk.rows, chunk.columns
            return
        if group is not None:
            if group.arrangement == "pyramid" and chunk.word == "stack":
                return  # "stacked in a pyramid"
            if chunk.word == "grid" and chunk.count and not chunk.rows:  # "in three rows"
                group.arrangement, group.rows = "grid", chunk.count
                return
            if group.arrangement != "pyramid" or chunk.word == "pyramid":
                group.arrangement = chunk.word
            group.rows = chunk.rows or group.rows
            group.columns = chunk.columns or group.columns
            group.arrangement_said = True
            return
        if len(subject.drafts) > 1:
            self.book.chain(subject.drafts, chunk.word, self.direction)
            if self.direction is None and chunk.word in ("row", "scattered"):
                names = ", ".join(d.category or "?" for d in subject.drafts)
                text = f"the order of {names} was not said: assumed as listed, left to right"
                self.book.assumptions.append(text)
                self.book.features.add("axis:x")

    def relate(self, subject: Entity, kind: str, target: Entity) -> None:
        if target.table:
            return
        group = subject.single
        if kind == "on" and subject.part is not None and group is not None and target.drafts == [group]:
            part = group.parts[subject.part]
            part.after = target.part if target.part is not None else max(0, subject.part - 1)
            return
        if kind == "on" and subject.part is not None and group is not None and target.part is None \
                and group in target.drafts:  # fmt: skip
            return
        anchors = target.drafts
        if not anchors:
            return
        anchor = anchors[len(anchors) // 2] if kind in _HORIZONTAL else anchors[-1]
        drafts = subject.drafts
        if kind == "between" and len(anchors) >= 1:
            drafts[0].relations.append(("right_of", anchors[0]))
            return
        for index, draft in enumerate(drafts):
            if draft is anchor:
                continue
            if kind in _HORIZONTAL and index > 0:
                draft.relations.append(("right_of", drafts[index - 1]))
            else:
                draft.relations.append((kind, anchor))

    def position(self, subject: Entity, chunk: Chunk) -> None:
        group = subject.single
        if subject.part is not None and group is not None:
            group.parts[subject.part].order = chunk.word
            return
        if group is not None and chunk.word not in ("top", "bottom", "middle"):
            group.place = chunk.word
            return
        if group is not None and any(group in family for family in self.book.families):
            return  # "a green tower in the middle": its place among its family is known
        self.unread([chunk])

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
        if group.arrangement in ("stack", "pyramid", "pile") and (
            group.category is None or _same_kind(np.head or "", group)
        ):
            self.part_group = group
            self.clause(chunks[k:])
            return len(chunks)
        kind = "on" if (np.head or "") in COVERS else "in"
        existing = next((d for d in self.book.drafts if d.category == np.head and any(
            t is group for _, t in d.relations)), None)  # fmt: skip
        if existing is not None:  # "three pots with lids ... each pot has a lid"
            objects: Entity | None = self._ref(Entity([existing]))
            rest = chunks[k + 1 :]
        else:
            saved, self.part_group = self.part_group, None
            objects, rest = self.subjects(chunks[k:])
            self.part_group = saved
            if objects is not None:
                for draft in objects.drafts:
                    draft.relations.append((kind, group))
        if objects is None:
            self.unread(chunks[k : k + 1])
            return k + 1
        rest = [c for c in rest if c.kind != "filler"]
        if (
            len(rest) >= 3
            and rest[0].kind == "pron"
            and rest[1].word == "own"
            and rest[2].word in w.ATTRIBUTE_NOUNS
        ):
            if objects.single is not None:
                _copy_attribute(group, objects.single, w.ATTRIBUTE_NOUNS[rest[2].word])
            rest = rest[3:]
        self.subject = objects
        self.part_group = objects.single
        self.predicate(objects, rest)
        return len(chunks)

    def with_phrase(self, subject: Entity, chunks: list[Chunk], k: int) -> int:
        """'a pot with a lid on it', 'a cup with grapes in it', 'three pots with lids'."""
        if k >= len(chunks) or chunks[k].kind != "np" or chunks[k].np is None:
            self.unread(chunks[k - 1 : k])
            return k
        np = chunks[k].np
        assert np is not None  # checked above
        owner = subject.single
        count_each = owner is not None and np.count is None and np.plural and (np.head or "") in {
            w.plural(c) for c in COVERS}  # fmt: skip
        if count_each and owner is not None and np.head is not None:
            np.head, np.count = w.singular(np.head), owner.count
        saved_part_group, self.part_group = self.part_group, None
        objects = self.noun_entity(chunks[k], np)
        self.part_group = saved_part_group
        if objects is None:
            self.unread(chunks[k : k + 1])
            return k + 1
        if objects.drafts == subject.drafts:  # "with a three by three base": said of the subject itself
            return k + 1
        k += 1
        if k < len(chunks) and chunks[k].kind == "rel":
            relation = chunks[k]
            target_chunk = relation.target
            if target_chunk is None and k + 1 < len(chunks) and chunks[k + 1].kind in ("np", "pron"):
                k += 1
                target_chunk = chunks[k]
            target = self.resolve(target_chunk, exclude=objects) if target_chunk else None
            if target is None:
                self.unread([relation])
            else:
                self.relate(objects, relation.word, target)
            return k + 1
        if owner is None:
            self.unread([chunks[k - 1]])
            return k
        head = np.head or ""
        if head in COVERS:
            self.relate(objects, "on", Entity([owner]))
        elif owner.category in CONTAINERS and head not in PARTS_OF_THINGS:
            self.relate(objects, "in", Entity([owner]))
        else:
            self.book.unread.append(
                self.text[chunks[k - 2].start : chunks[k - 1].end] + " (where was not said)"
            )
            self.book.drop(objects.drafts)
        return k


def _clauses(chunks: list[Chunk]) -> list[tuple[str, list[Chunk]]]:
    """Split at boundaries; a clause that is only a noun phrase joins the next (a list)."""
    out: list[tuple[str, list[Chunk]]] = []
    boundary, current = "", list[Chunk]()
    for chunk in chunks:
        if chunk.kind == "boundary":
            if current:
                out.append((boundary, current))
                current = []
                boundary = chunk.word
            elif chunk.word == ":":
                boundary = ":"
            continue
        current.append(chunk)
    if current:
        out.append((boundary, current))
    merged: list[tuple[str, list[Chunk]]] = []
    for boundary, clause in out:
        joins = (
            merged
            and boundary != ":"
            and (
                (_only_phrases(merged[-1][1]) and clause[0].kind == "np" and merged[-1][0] != ":")
                or (_only_phrases(clause) and _ends_with_phrase(merged[-1][1]))
            )
        )
        if joins:
            merged[-1] = (merged[-1][0], merged[-1][1] + clause)
        else:
            merged.append((boundary, clause))
    return merged


def _only_phrases(chunks: list[Chunk]) -> bool:
    """Noun phrases and nothing else: one item of a list ('a red apple, a pear and ...')."""
    return all(c.kind == "np" and c.np is not None and not _is_adjectives(c.np) for c in chunks)


def _ends_with_phrase(chunks: list[Chunk]) -> bool:
    """'Behind them are a green notebook' (+ 'and a black stapler'): the list goes on."""
    last = chunks[-1]
    return (
        last.kind == "np" and last.np is not None and not _is_adjectives(last.np) and len(chunks) > 1
        and chunks[-2].kind in ("np", "filler", "hold")
    )  # fmt: skip


def _is_apposition(phrases: list[Chunk]) -> bool:
    """'two cups, a red one and a blue one': a counted group, then 'one's that add up to it."""
    first = phrases[0].np
    ones = [p.np for p in phrases[1:] if p.kind == "np" and p.np is not None]
    return (
        first is not None and phrases[0].kind == "np" and first.head is not None and not first.definite
        and (first.count or 0) > 1 and len(ones) == len(phrases) - 1 > 0
        and all(o.one and o.head is None and not o.definite and not o.plural and o.partitive is None
                for o in ones)
        and sum(o.count or 1 for o in ones) == first.count
    )  # fmt: skip


def _copy_attribute(source: Draft, target: Draft, key: str) -> None:
    """'Each pot has a lid of its own colour': the lids get the pots' colours, in order."""
    if key in source.attrs:
        target.attrs[key] = source.attrs[key]
    elif any(key in p.attrs for p in source.parts) and target.count == source.count:
        target.parts = [
            Part(
                count=p.count,
                span=p.span,
                attrs={key: p.attrs[key]} if key in p.attrs else {},
                order=p.order,
                after=p.after,
            )
            for p in source.parts
        ]
        target.direction = source.direction


def _is_adjectives(np: NounPhrase) -> bool:
    return np.head is None and not np.one and np.count is None and not np.definite and np.partitive is None


def _borrow_heads(phrases: list[NounPhrase]) -> None:
    """'a red, a green and a blue cup': the headless ones take the next head."""
    following: str | None = None
    for np in reversed(phrases):
        if np.head is not None and not np.one:
            following = np.head
        elif following is not None and (np.count is not None or np.one):
            np.head, np.one = following, False


def _same_kind(head: str, draft: Draft) -> bool:
    category = draft.category
    if category is None:
        return True
    return head == category or category.endswith(" " + head) or w.singular(head) == category


def _is_plural(entity: Entity) -> bool:
    if len(entity.drafts) > 1:
        return True
    draft = entity.single
    if draft is None:
        return False
    if entity.part is not None:
        count = draft.parts[entity.part].count
        return count is None or count > 1
    return draft.count is None or draft.count > 1


def _position_index(position: str | None, n: int, following: int) -> int | None:
    if position in ("left", "front", "bottom", "first"):
        return 0
    if position in ("right", "back", "top", "last"):
        return n - 1
    if position == "middle":
        return n // 2
    if position == "second":
        return 1 if n > 1 else None
    if position == "third":
        return 2 if n > 2 else None
    return following if following < n else None
