"""The deterministic scene reader: rules over chunks, no model.

Sentence by sentence, clause by clause, it builds drafts of object groups: noun phrases
open groups ("four cups") or refer back to them ("the apple", "them"); arrangements,
relations, positions and adjectives attach to the clause's subject; phrases after a
colon, or the members of a stack or pyramid whose count is not used up yet, are parts of
that group ("a red book at the bottom", "four plums on them in a two by two square").
`predicates` holds the predicate rules, `entities` what phrases refer to, `ordinals` the
ordinal predicates; `whichone.language.reading.drafts` turns the drafts into `ObjectGroup`s, checking that the
numbers add up, and the shared expander gives the objects their coordinates. Whatever
no rule used is reported in `unread`.
"""

from __future__ import annotations

from dataclasses import replace

from whichone.errors import DescriptionError
from whichone.language.reading import words as w
from whichone.language.reading.chunk_types import Chunk, NounPhrase
from whichone.language.reading.chunks import chunk_sentence
from whichone.language.reading.drafts import LAYOUT_NOUNS, Book, Draft, Part, finish
from whichone.language.reading.english import MESSAGE, check_english
from whichone.language.reading.entities import (
    TABLE,
    Entity,
    borrow_heads,
    clauses,
    is_adjectives,
    is_apposition,
    is_plural,
    names_kind,
    position_index,
    same_kind,
    table,
)
from whichone.language.reading.expand import expand
from whichone.language.reading.ordinals import OrdinalFacts, read_ordinals
from whichone.language.reading.parse import Token, parse, spell_times
from whichone.language.reading.predicates import Predicates
from whichone.language.reading.result import ReadScene
from whichone.language.reading.senses import is_thing, kind_of
from whichone.language.reading.spelling import correct
from whichone.language.reading.wordlists import words


class RulesReader:
    """Reads descriptions with rules; `read` raises `ContradictionError` on clashing numbers."""

    name = "rules"

    def read(self, description: str) -> ReadScene:
        """The objects of `description`; `DescriptionError` when it is not English or holds none."""
        spelled = spell_times(description)
        sentences = parse(spelled)
        check_english(spelled, sentences)
        text, corrections = correct(spelled, sentences)
        reading = _Reading(text, parse(text) if corrections else sentences)
        reading.run()
        groups = finish(reading.book)
        read = expand(
            groups,
            description=description,
            unread=reading.book.unread,
            assumptions=list(dict.fromkeys(reading.book.assumptions)),
            assumed_features=sorted(reading.book.features),
        )
        if not read.scene.objects:
            raise DescriptionError(f"{MESSAGE}, and name the objects on the table: no object was found in "
                                   f"{' '.join(description.split())[:60]!r}")  # fmt: skip
        return replace(read, corrections=corrections)


class _Reading(Predicates):
    def __init__(self, text: str, sentences: list[list[Token]]) -> None:
        self.text = text
        self.sentences = sentences
        self.book = Book(text)
        self.refs: list[Entity] = []
        self.part_group: Draft | None = None  # parts of this group follow (after a colon, after "has")
        self.direction: str | None = None
        self.subject: Entity | None = None
        self.listing = False  # noun phrases now list the members of part_group, in reading order
        self.each = False  # the clause's subject is 'each cup': what it has, each one has

    # --- driving -----------------------------------------------------------------------------
    def run(self) -> None:
        for sentence in self.sentences:
            facts = read_ordinals(sentence)
            chunks = chunk_sentence([t for i, t in enumerate(sentence) if i not in facts.used])
            self.part_group = None
            self.direction = None
            self.subject = None
            self.listing = False
            sets: Draft | None = None
            clause_before: list[Chunk] = []
            mark = 0
            for boundary, clause in clauses(chunks):
                if boundary == ":" and sets is None and (sets := self.each_one(clause_before)) is not None:
                    mark = len(self.book.drafts)
                elif boundary == ":" and (group := self.colon_group()) is not None:
                    self.part_group = group
                    self.listing = True
                self.clause(clause)
                clause_before = clause
            if sets is not None:
                self.sets_of(sets, mark)
            if not facts.empty:
                self.ordinals(facts, sentence)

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

    def colon_group(self) -> Draft | None:
        """The group whose members a colon lists: the subject's, else the one in focus ('... on the
        workbench, left to right: white, grey')."""
        if self.subject is not None and self.subject.single is not None:
            held = self.book.drafts[-1]
            if self.subject.single.count == 1 and (held.count or 0) > 1 \
                    and any(t is self.subject.single for _, t in held.relations):  # fmt: skip
                return held  # "a pot with four pens in it: two blue, a black and a red"
            return self.subject.single
        if self.subject is not None and self.subject.table:
            return self.focus()
        return None

    def ordinals(self, facts: OrdinalFacts, sentence: list[Token]) -> None:
        """'The second and fourth are lit': values for objects of the group in focus, by place."""
        group = self.focus()
        places = [p for p in facts.indexed if p > 0]
        if group is None or group.count is None or group.parts or (places and max(places) > group.count):
            used = sorted(facts.used)
            self.book.unread.append(self.text[sentence[used[0]].start : sentence[used[-1]].end])
            return
        for place, said in facts.indexed.items():
            index = group.count if place == -1 else place
            if facts.from_right:
                index = group.count + 1 - index
            group.indexed.setdefault(index, {}).update(said)
        group.rest_attrs.update(facts.rest)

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
        if first.kind in ("with", "alt", "start", "arr") and self.subject is not None:
            self.predicate(self.subject, chunks)
        elif first.kind == "rel" and (first.target is not None or len(chunks) > 1):
            self.fronted_relation(chunks)
        elif first.kind == "pos" and len(chunks) > 1 and chunks[1].kind == "np":
            subjects, rest = self.subjects(chunks[1:])
            if subjects is None:
                self.salvage(chunks)
                return
            self.subject = subjects
            self.predicate(subjects, [first, *rest])
        elif first.kind in ("np", "pron", "others", "each"):
            self.each = first.kind == "each" or (first.np is not None and first.np.each and not first.np.count)
            subjects, rest = self.subjects(chunks)
            if subjects is None:
                self.salvage(chunks)
                return
            self.subject = subjects
            self.predicate(subjects, rest)
        else:
            self.salvage(chunks)

    def salvage(self, chunks: list[Chunk]) -> None:
        """A clause no rule reads ('Off to the right stands an open box', 'you find a saw'): what
        it says before its first indefinite noun phrase is unread, the rest is read as a clause."""
        k = next((i for i, c in enumerate(chunks) if i > 0 and _introduces(c)), None)
        if k is None:
            self.unread(chunks)
            return
        self.unread(chunks[:k])
        self.clause(chunks[k:])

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
            self.salvage(chunks)
            return
        subjects, after = self.subjects(rest)
        if subjects is None:
            self.salvage(chunks)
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
            complete = phrases[-1].kind != "np" or (last is not None and not is_adjectives(last))
            following = chunks[k].np if k < len(chunks) and chunks[k].kind == "np" else None
            if complete and following is not None and is_adjectives(following):
                break
        phrases = [p for p in phrases if not (p.np is not None and is_adjectives(p.np) and len(phrases) > 1)]
        if not phrases:
            return None, chunks
        rest = chunks[k:]
        if is_apposition(phrases):
            return self.apposition(phrases), rest
        if len(phrases) > 1:
            borrow_heads([p.np for p in phrases if p.np is not None])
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
        for word in np.unknown:
            self.book.unread.append(f"{word} (in '{self.book.phrase(span)}': no attribute the reader knows)")
        np.unknown = []
        if np.partitive is not None:
            whole = self.resolve(np.partitive, exclude=None)
            if whole is None or whole.single is None:
                return None
            whole_group = whole.single
            index = self.book.add_part(whole_group, Part(count=np.count, attrs=dict(np.attrs), span=span))
            return self._ref(Entity([whole_group], index))
        if np.one and np.definite:
            return self.the_one(np, span)  # "the blue one is open"; "the right one": None
        if np.head is None or np.one:
            focus = self.focus()
            if focus is None:
                return None
            if np.head is None and np.one and focus.category is not None:
                np.head = focus.category
            if np.head is None:
                if np.count is None and not np.definite and self.listing and focus is self.part_group \
                        and np.attrs:  # "stacked: from the bottom up, red, white, ..."
                    if self.direction:
                        focus.direction = self.direction
                    part = Part(count=1, attrs=dict(np.attrs), span=span, listed=True)
                    return self._ref(Entity([focus], self.book.add_part(focus, part)))
                if np.count is None and not np.definite:
                    return None  # bare adjectives: a predicate, not a subject
                if np.count is not None and focus.count is not None and np.count > focus.count:
                    return None  # "three teacups ... there were six": not some of the teacups
                index = self.book.add_part(focus, Part(count=np.count, attrs=dict(np.attrs), span=span))
                return self._ref(Entity([focus], index))
        if np.arrangement and np.head in ("layer", "stack", "tower", "row", "line", "pile", "base") \
                and np.count in (None, 1) and not np.units:  # fmt: skip
            return self.arrangement_ref(np, span)
        if np.each and np.count and not np.definite:
            family = [d for d in self.book.latest_family() if d.count is None and same_kind(np.head or "", d)]
            if family:
                for draft in family:
                    draft.count = np.count
                return self._ref(Entity(family))
        if np.definite or np.each:
            if table(np.head):
                return TABLE
            found = self.find(np.head or "")
            if found is not None:
                if np.attrs:
                    found.attrs.update(np.attrs)
                return self._ref(Entity([found]))
        if table(np.head):
            return TABLE
        if (held := self.row_contents(np, span)) is not None:
            return held
        layout = w.singular(np.head or "") in LAYOUT_NOUNS
        if np.arrangement and np.bare and np.count is None and not np.units and layout:
            return None  # "rows 0.10 m apart", "grid centred on ...": about the layout, not its members
        if np.head is not None and not np.one and not is_thing(np.head):
            why = kind_of(np.head)
            said = self.book.phrase(span)
            self.book.unread.append(f"{said} ({_article(why)} {why}, not a thing on the table)")
            return None
        group = self.part_target(np)
        if group is not None:
            other = None if same_kind(np.head or "", group) else np.head
            part = Part(count=np.count if np.count is not None else 1, attrs=dict(np.attrs), span=span,
                        category=other, kinds=list(np.kinds),
                        listed=self.listing and np.count in (None, 1) and not np.definite)  # fmt: skip
            if np.contents is not None and np.contents.head:
                inside = self.book.contents(np.contents, group, span)
                inside.in_part = part
                part.contents.append(inside)
            return self._ref(Entity([group], self.book.add_part(group, part)))
        return self._ref(Entity(self.book.new_groups(np, span)))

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
        focus = self.focus()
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
        for draft in reversed(self.book.drafts):
            if draft.category is not None and not draft.dropped and names_kind(head, draft.category):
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
                if is_plural(entity) == plural:
                    return entity
            return None
        if chunk.kind == "np" and chunk.np is not None:
            np = chunk.np
            if np.bare and np.count is None and np.head and (found := self.find(np.head)) is not None:
                return self._ref(Entity([found]))  # terse notes: "wine glass behind knife" is the knife
            return self.noun_entity(chunk, np)
        return None

    # --- predicates ----------------------------------------------------------------------------


def _introduces(chunk: Chunk) -> bool:
    """An indefinite noun phrase with a head ('an open box', 'three clamps'): it brings in objects."""
    np = chunk.np
    return chunk.kind == "np" and np is not None and np.head is not None and not np.definite \
        and not np.one and np.partitive is None and (np.count is not None or np.bare)


def _article(word: str) -> str:
    return "an" if word[:1] in "aeiou" else "a"
