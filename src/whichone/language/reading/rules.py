"""The deterministic scene reader: rules over chunks, no model.

Sentence by sentence, clause by clause, it builds drafts of object groups: noun phrases
open groups ("four cups") or refer back to them ("the apple", "them"); arrangements,
relations, positions and adjectives attach to the clause's subject; phrases after a
colon, or the members of a stack or pyramid whose count is not used up yet, are parts of
that group ("a red book at the bottom", "four plums on them in a two by two square").
`predicates` holds the predicate rules, `subjects` the subject rules, `entities` what
phrases refer to, `ordinals` the ordinal predicates, `headings` a description's heading;
`whichone.language.reading.drafts` turns the drafts into `ObjectGroup`s, checking that the
numbers add up, and the shared expander gives the objects their coordinates. Whatever
no rule used is reported in `unread`.
"""

from __future__ import annotations

from dataclasses import replace

from whichone.errors import DescriptionError
from whichone.language.reading import words as w
from whichone.language.reading.appositives import describe_appositives
from whichone.language.reading.chunk_types import Chunk, NounPhrase
from whichone.language.reading.chunks import chunk_sentence
from whichone.language.reading.drafts import Book, Draft
from whichone.language.reading.english import MESSAGE, check_english
from whichone.language.reading.entities import (
    Entity,
    clauses,
    same_kind,
)
from whichone.language.reading.expand import expand
from whichone.language.reading.finish import finish
from whichone.language.reading.headings import is_heading
from whichone.language.reading.listing import give_listed
from whichone.language.reading.mentions import first_mention, introduces
from whichone.language.reading.ordinals import ORDINALS, OrdinalFacts, give_counted, read_ordinals
from whichone.language.reading.parse import Token, parse, spell_times
from whichone.language.reading.phrasal import merge_states
from whichone.language.reading.result import ReadScene
from whichone.language.reading.rows import give_row_places, give_rows, read_rows, row_named
from whichone.language.reading.sequences import read_sequences
from whichone.language.reading.spelling import correct
from whichone.language.reading.subjects import Subjects


class RulesReader:
    """Reads descriptions with rules.

    Where the text's numbers clash, the reading keeps every object listed and says so in
    `conflicts`; `strict=True` raises `ContradictionError` there instead.
    """

    name = "rules"

    def __init__(self, strict: bool = False) -> None:
        self.strict = strict

    def read(self, description: str) -> ReadScene:
        """The objects of `description`; `DescriptionError` when it is not English or holds none."""
        spelled = spell_times(description)
        sentences = parse(spelled)
        check_english(spelled, sentences)
        text, corrections = correct(spelled, sentences)
        reading = _Reading(text, parse(text) if corrections else sentences)
        reading.book.strict = self.strict
        reading.run()
        groups = finish(reading.book)
        read = expand(
            groups,
            description=description,
            unread=reading.book.unread,
            assumptions=list(dict.fromkeys(reading.book.assumptions)),
            assumed_features=sorted(reading.book.features),
            conflicts=reading.book.conflicts,
            strict=self.strict,
            corrected=text,
        )
        if not read.scene.objects:
            raise DescriptionError(f"{MESSAGE}, and name the objects on the table: no object was found in "
                                   f"{' '.join(description.split())[:60]!r}")  # fmt: skip
        return replace(read, corrections=corrections)


class _Reading(Subjects):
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
        self.people: dict[str, int] = {}  # people counted ("for four guests"), though no things
        self.sentence_start = 0
        self.sentence: list[Token] = []
        self.per_person: tuple[int, int] | None = None  # (people, first draft) after "each person has"
        self.others_said: dict[int, NounPhrase] = {}  # "the other two green": what follows 'the other'
        self.in_with = False  # reading what follows 'with': its parts are parts
        self.fronted: tuple[str, Entity] | None = None  # "On the tray: a cup, a bowl": where the next ones are

    # --- driving -----------------------------------------------------------------------------
    def run(self) -> None:
        for number, said in enumerate(self.sentences):
            if is_heading(said, number == 0):
                self.book.unread.append(f"{self.text[said[0].start : said[-1].end]} (a heading, not a thing)")
                continue
            sentence = merge_states(said)
            self.sentence_start = sentence[0].start if sentence else 0
            self.sentence = sentence
            facts = read_ordinals(sentence, self.text)
            lines = read_rows(sentence, facts.used)
            listed = read_sequences(sentence, facts.used | lines.used)
            used = facts.used | lines.used | listed.used
            refs_before = len(self.refs)
            chunks = describe_appositives(chunk_sentence([t for i, t in enumerate(sentence) if i not in used]))
            self.share_plural_head([c for c in chunks if c.kind == "np"])  # before a colon's list splits them
            self.part_group = None
            self.direction = None
            self.subject = None
            self.fronted = None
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
            self.for_each_person()
            if not facts.empty:
                self.ordinals(facts, sentence, refs_before)
            if lines.lines:
                give_rows(lines, self.book)
            if not listed.empty:
                give_listed(listed, self.listing_candidates(refs_before), self.book, row=row_named(sentence))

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

    def ordinals(self, facts: OrdinalFacts, sentence: list[Token], refs_before: int) -> None:
        """'The second and fourth are lit': values for objects of the group in focus, by place."""
        if facts.line is not None and give_row_places(facts, self.book):
            return
        group = self.focus()
        if facts.counted:  # "all brown apart from one white one": of the sentence's group that has more
            used = sorted(facts.used)
            span = (sentence[used[0]].start, sentence[used[-1]].end)
            if not any(give_counted(facts, g, self.book, span) for g in self.listing_candidates(refs_before)):
                self.book.unread.append(self.text[span[0] : span[1]])
            return
        places = [p for p in facts.indexed if p > 0]
        counted = group is not None and all(same_kind(w.singular(noun), group) for noun in facts.nouns)
        if group is None or group.count is None or group.parts or (places and max(places) > group.count) \
                or not counted:  # fmt: skip
            used = sorted(facts.used)
            self.book.unread.append(self.text[sentence[used[0]].start : sentence[used[-1]].end])
            return
        for place, said in facts.indexed.items():
            index = group.count + 1 + place if place < 0 else place  # -1: the last
            if facts.from_right:
                index = group.count + 1 - index
            group.indexed.setdefault(index, {}).update(said)
        group.rest_attrs.update(facts.rest)

    def listing_candidates(self, refs_before: int) -> list[Draft]:
        """Who a sentence's listed values may be of: the groups it named, latest first, then the focus."""
        named = [e.single for e in reversed(self.refs[refs_before:]) if e.single is not None]
        focus = self.focus()
        earlier = [e.single for e in reversed(self.refs[:refs_before]) if e.single is not None][:1]
        return list(dict.fromkeys([*named, *([focus] if focus is not None else []), *earlier]))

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
        chunks = _one_at_layer([c for c in chunks if c.kind != "same"])
        while chunks and chunks[0].kind in ("table", "dir", "filler"):
            if chunks[0].kind == "dir":
                self.direction = chunks[0].word
            chunks = chunks[1:]
        if not chunks:
            return
        lead = next((i for i, c in enumerate(chunks) if c.kind not in ("other", "filler")), len(chunks))
        if 0 < lead < len(chunks) and chunks[lead].kind == "arr" and self.subject is not None:
            self.unread(chunks[:lead])  # ", set out in four columns of five": the subject's arrangement
            chunks = chunks[lead:]
        first = chunks[0]
        if self.trailing_adjectives(chunks):
            return
        if first.kind in ("with", "alt", "start", "arr", "hold") and self.subject is not None:
            self.predicate(self.subject, chunks)
        elif first.kind == "rel" and (first.target is not None or len(chunks) > 1):
            self.fronted_relation(chunks)
        elif first.kind == "pos" and len(chunks) > 2 and chunks[1].kind == "filler" and chunks[2].kind == "np":
            self.clause([first, *chunks[2:]])  # "in the middle there's the bowl", "at the back is a jug"
        elif first.kind == "pos" and len(chunks) > 1 and chunks[1].kind == "np":
            subjects, rest = self.subjects(chunks[1:])
            if subjects is None:
                self.salvage(chunks)
                return
            self.subject = subjects
            self.predicate(subjects, [first, *rest])
        elif first.np is not None and first.np.each and w.singular(first.np.head or "") in self.people:
            self.each_person(chunks)
        elif first.kind in ("np", "pron", "others", "each"):
            self.each = first.kind == "each" or (first.np is not None and first.np.each and not first.np.count)
            subjects, rest = self.subjects(chunks)
            if subjects is None:
                self.salvage(chunks)
                return
            self.subject = subjects
            if self.fronted is not None and not subjects.table:
                self.relate(subjects, *self.fronted)
            self.predicate(subjects, rest)
        else:
            self.salvage(chunks)

    def salvage(self, chunks: list[Chunk]) -> None:
        """A clause no rule reads ('Off to the right stands an open box', 'you find a saw'): what
        it says before its first indefinite noun phrase is unread, the rest is read as a clause."""
        k = next((i for i, c in enumerate(chunks) if i > 0 and (introduces(c) or first_mention(chunks, i, self))
                  and self.text[chunks[i - 1].start : chunks[i - 1].end].lower() not in ORDINALS), None)
        if k is None:  # "the second red cup is chipped": which cup is not read, so nothing is
            self.unread(chunks)
            return
        self.unread(chunks[:k])
        self.clause(chunks[k:])

    def fronted_relation(self, chunks: list[Chunk]) -> None:
        """'Next to the apple are two chocolate bars', 'beside them stands a cup'."""
        relation = chunks[0]
        rest = chunks[1:]
        saved = self.part_group  # "in front of the middle tower is ...": the tower is no group being filled
        if relation.target is None:
            target = self.resolve(rest[0], exclude=None)
            rest = rest[1:]
        else:
            target = self.resolve(relation.target, exclude=None)
        self.part_group = saved
        rest = [
            c
            for c in rest
            if c.kind not in ("dir", "filler", "table") or (c.kind == "dir" and self._set_direction(c))
        ]
        if target is not None and not target.table and not rest and self.fronted is None:
            self.fronted = (relation.word, target)  # "On board: a knife, 2 onions": each of them is on it
            return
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

def _one_at_layer(chunks: list[Chunk]) -> list[Chunk]:
    """'the one on (the) top': 'the top one', a layer of the stack in focus."""
    out: list[Chunk] = []
    for chunk in chunks:
        before = out[-1].np if out and out[-1].kind == "np" else None
        if chunk.kind == "pos" and chunk.word in ("top", "bottom") and before is not None and before.one \
                and before.definite and before.position is None and not before.attrs:  # fmt: skip
            before.position = chunk.word
            continue
        out.append(chunk)
    return out


def _introduces(chunk: Chunk) -> bool:
    """An indefinite noun phrase with a head ('an open box', 'three clamps'): it brings in objects."""
    np = chunk.np
    return chunk.kind == "np" and np is not None and np.head is not None and not np.definite \
        and not np.one and np.partitive is None and (np.count is not None or np.bare)
