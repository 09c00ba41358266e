"""The predicate rules: what a clause says of its subject (arrangements, relations,
positions, adjectives; "holds" and "with" are in `holding`). A mixin of the reading in `rules`, which
supplies the subject, reference and clause rules these call."""

from __future__ import annotations

import re
from dataclasses import replace

from whichone.language.reading import words as w
from whichone.language.reading.chunk_types import COVERS, Chunk, NounPhrase
from whichone.language.reading.drafts import Draft, Part
from whichone.language.reading.entities import (
    Entity,
    is_adjectives,
    same_kind,
    table,
)
from whichone.language.reading.holding import INSIDE, Holding, holds_things, on_top
from whichone.language.reading.negation import NEGATIONS, negate_rest, negation
from whichone.language.reading.parse import Token
from whichone.language.reading.piles import split_into
from whichone.language.reading.senses import elsewhere, kind_of
from whichone.language.reading.wordlists import words

_HORIZONTAL = ("next_to", "left_of", "right_of", "behind", "in_front_of")
_ENDS = frozenset({"left", "right", "front", "back", "top", "bottom"})
_WORD = re.compile(r"[a-z]+(?:'[a-z]+)?|'[a-z]+")


class Predicates(Holding):
    """The predicate rules, over the reading's state (`Holding` declares the rest)."""

    refs: list[Entity]
    direction: str | None
    listing: bool
    sentence: list[Token]
    sentence_start: int

    def what_it_is(self, subject: Entity, chunks: list[Chunk], k: int) -> bool:
        raise NotImplementedError

    def predicate(self, subject: Entity, chunks: list[Chunk]) -> None:
        subject = self.one_by_place(subject, chunks)
        k = 0
        while k < len(chunks):
            chunk = chunks[k]
            kind = chunk.kind
            if kind == "arr":
                self.arrange(subject, chunk)
            elif kind == "rel":
                target_chunk = chunk.target
                if target_chunk is None and self.own_side(chunks, k):
                    k += 3  # "the glue gun is lying on its side": how it lies, not on what
                    continue
                if target_chunk is None:
                    if k + 1 < len(chunks) and on_top(self.text, chunks[k + 1]) and chunk.word == "on" \
                            and self.on_or_in_it(subject, "on", chunk):  # fmt: skip
                        k += 2  # "a saucer perched on top"
                        continue
                    if k + 1 >= len(chunks) or chunks[k + 1].kind not in ("np", "pron", "table"):
                        alone = self.text[chunk.start : chunk.end].lower() in INSIDE and all(
                            c.kind == "filler" for c in chunks[k + 1 :])  # fmt: skip
                        if not (alone and self.on_or_in_it(subject, chunk.word, chunk)):
                            self.unread([chunk])
                        k += 1
                        continue
                    k += 1
                    target_chunk = chunks[k]
                if self.away(subject, chunk, target_chunk):
                    k += 1
                    continue
                target = self.resolve(target_chunk, exclude=subject)
                if target is None:
                    self.unread([chunk, target_chunk])
                else:
                    self.relate(self.last_listed(subject, chunk), chunk.word,
                                self.covered(target) if chunk.word == "in" else target)  # fmt: skip
            elif kind == "alt":
                self.alternate(subject, chunk)
            elif kind == "start":
                k = self.start(subject, chunks, k)
            elif kind == "pos" and on_top(self.text, chunk) and self.on_or_in_it(subject, "on", chunk):
                pass  # "a plate, a saucer on top"
            elif kind == "pos":
                self.position(subject, chunk)
            elif kind == "dir":
                self.direction = chunk.word
                if subject.single is not None:
                    subject.single.direction = chunk.word
            elif kind == "diff":
                if subject.single is not None:
                    subject.single.different.append(chunk.key)
            elif kind == "np" and chunk.np is not None and is_adjectives(chunk.np):
                plain = all(c.kind in ("filler", "other") for c in chunks[:k])
                self.describe(self.said_of(subject, chunk) if plain else subject, chunk.np)
            elif kind == "other" and chunk.word in NEGATIONS and k == len(chunks) - 1 \
                    and self.the_others_not(subject):  # fmt: skip
                pass  # "the others are not"
            elif (negated := negation(chunks, k)) is not None:
                self.describe(subject, negated)  # "the candle on the left is not lit"
                k += 2
                continue
            elif kind == "np" and chunk.np is not None and self.nominal(subject, chunk):
                pass
            elif kind == "hold":
                k = self.hold(subject, chunks, k + 1)
                continue
            elif kind == "with":
                k = self.with_phrase(subject, chunks, k + 1)
                continue
            elif kind in ("each", "filler", "table") or (kind == "np" and self.what_it_is(subject, chunks, k)):
                pass
            elif kind == "np":
                self.clause(chunks[k:])  # a new clause the boundaries did not show
                return
            else:
                self.unread([chunk])
            k += 1

    def one_by_place(self, subject: Entity, chunks: list[Chunk]) -> Entity:
        """'The candle on the left is not lit' (of three candles): one of the group, the one at
        that place, and not the group standing on the left. A place right after a singular
        subject, then 'is', names the member; 'the candles are on the left' places them all."""
        group = subject.single
        if group is None or subject.part is not None or (group.count or 0) < 2 or len(chunks) < 3:
            return subject
        if chunks[0].kind != "pos" or chunks[1].kind != "filler" or chunks[1].word not in ("is", "was"):
            return subject
        place = chunks[0].word
        if place not in _ENDS:
            return subject  # "the candle in the middle": which one of an even row, or of the rest, is not known
        said = [i for i, p in enumerate(group.parts) if p.order == place and p.count == 1]
        if said:
            entity = Entity([group], said[0])
        elif sum(p.count or 0 for p in group.parts) < (group.count or 0):
            part = Part(count=1, span=(chunks[0].start, chunks[0].end), order=place)
            entity = Entity([group], self.book.add_part(group, part))
        else:
            return subject
        chunks[0] = replace(chunks[0], kind="filler")  # used: the place names the member
        self.refs.append(entity)
        self.subject = entity
        return entity

    def the_others_not(self, subject: Entity) -> bool:
        """'One is chipped, the others are not' (`negation.negate_rest`)."""
        group = subject.single
        return group is not None and subject.part is not None and negate_rest(group, subject.part)

    def away(self, subject: Entity, relation: Chunk, target: Chunk) -> bool:
        """'The milk is in the fridge', 'I put the butter back in the cupboard', 'the newspaper is on
        the bed': a thing said to be (or put) in or on a place other than the table is elsewhere,
        and no object of the table."""
        np = target.np
        if relation.word not in ("in", "on") or np is None or np.head is None or table(np.head) \
                or subject.part is not None or not subject.drafts or subject.table \
                or any(d.span[0] < self.sentence_start for d in subject.drafts) \
                or not elsewhere(np.head, relation.word == "in"):  # fmt: skip
            return False  # ("it's still in the dishwasher": 'it' is no thing said before)
        before = [t for t in self.sentence if t.end <= relation.start][-3:]
        if not before or (before[-1].lemma or before[-1].text).lower() not in words("elsewhere_glue"):
            return False  # "a cup with tea I made in the kitchen": where it was made, not where it is
        for draft in subject.drafts:
            draft.dropped = True
        where = self.text[relation.start : target.end]
        self.book.unread.append(f"{where} (somewhere else, not on the table)")
        return True

    def covered(self, target: Entity) -> Entity:
        """What 'in it' means when 'it' is a lid on something: the thing the lid covers."""
        lid = target.single
        if lid is None or target.part is not None or (lid.category or "") not in COVERS:
            return target
        under = next((t for k, t in lid.relations if k == "on"), None)
        return Entity([under]) if under is not None else target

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

    def said_of(self, subject: Entity, chunk: Chunk) -> Entity:
        """'laptop, stapler, a mug, empty': an adjective set off by a comma right after a list,
        with no verb between, is said of the list's last item; 'the cup and the bowl are empty'
        (a verb between) and 'both empty' describe them all."""
        if len(subject.drafts) < 2 or subject.part is not None:
            return subject
        last = subject.drafts[-1]
        if last.span[1] > chunk.start:
            return subject
        between = self.text[last.span[1] : chunk.start].lower().replace("\u2019", "'")
        if not set(_WORD.findall(between)) & words("list_copulas"):
            return Entity([last])  # "a tub of ice cream that's melting", "a mug gone cold": the tub, the mug
        return subject

    def describe(self, subject: Entity, np: NounPhrase) -> None:
        """Predicate adjectives: 'two of them are blue', 'the plums are purple'."""
        target = self.book.attrs_of(subject.drafts[0], subject.part) if subject.drafts else None
        if target is None:
            return
        if np.attrs.get("state") == "full" and "contents" in np.attrs:
            np.attrs.pop("state")  # "a tin full of buttons": what it holds, as "a tin of buttons"
        target.update(np.attrs)
        if subject.single is not None and subject.part is None:
            subject.single.different.extend(np.different)
        for draft in subject.drafts[1:]:
            draft.attrs.update(np.attrs)

    def member(self, group: Draft, np: NounPhrase, span: tuple[int, int]) -> Entity | None:
        """'The white bowl' of two bowls: the one already said to be white, or a new part of one
        object that is; None when the group's parts are all said and none is white."""
        for index, part in enumerate(group.parts):
            if part.count == 1 and all(part.attrs.get(k) == v for k, v in np.attrs.items()):
                return self._ref(Entity([group], index))
        if group.count is None or sum(p.count or 0 for p in group.parts) >= group.count \
                or any(k in group.attrs for k in np.attrs):  # fmt: skip
            return None
        part = Part(count=1, attrs=dict(np.attrs), span=span)
        return self._ref(Entity([group], self.book.add_part(group, part)))

    def trailing_adjectives(self, chunks: list[Chunk]) -> bool:
        """'Water jug on the left, full.', 'two tumblers in front, both empty': a clause of only
        adjectives describes the subject of the clause before it."""
        each = any(c.kind == "each" for c in chunks)
        chunks = [c for c in chunks if c.kind != "other" or self.text[c.start : c.end].lower() != "still"]
        words = [c for c in chunks if c.kind not in ("each", "filler")
                 and not (each and c.kind == "pron" and c.word in ("them", "they"))]  # "all of them orange"
        if self.subject is None or not words or len(words) > 2 or chunks[0].kind not in ("np", "each",
                                                                                         "filler"):
            return False  # ("still warm": 'still' says nothing of the state)
        if not all(c.kind == "np" and c.np is not None and is_adjectives(c.np) and c.np.attrs for c in words):
            return False
        subject = self.subject
        if len(subject.drafts) > 1 and not any(c.kind == "each" for c in chunks):
            subject = Entity(subject.drafts[-1:])  # "salt, a candle (not lit), pepper": the candle
        subject = self._held(subject)
        for chunk in words:
            assert chunk.np is not None  # checked above
            self.describe(subject, chunk.np)
        return True

    def _held(self, subject: Entity) -> Entity:
        """'a plate with six rolls on it, still warm': what the subject was just said to hold
        is the nearest phrase, and the adjectives after it describe that."""
        latest = next((d for d in reversed(self.book.drafts) if not d.dropped), None)
        if latest is None or subject.single is None or latest is subject.single or subject.part is not None:
            return subject
        if latest.span[0] > subject.single.span[0] and any(t is subject.single for _, t in latest.relations):
            return Entity([latest])
        return subject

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
        if subject.part is not None and (np.head is None or same_kind(np.head, group) or np.arrangement):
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
            if split_into(self.book, group, chunk, self.direction):
                return
            if chunk.word == "grid" and chunk.count and not chunk.rows:  # "in three rows"
                group.arrangement, group.rows = "grid", chunk.count
                return
            if group.count is None and chunk.word != "grid" and chunk.count and chunk.columns:
                group.count = chunk.count * chunk.columns  # "the plates are in two piles of four": eight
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
        if kind == "in":
            target = self.covered(target)  # "a pot with its lid on, and inside it four potatoes": in the pot
        group = subject.single
        if kind == "on" and subject.part is not None and group is not None and target.drafts == [group]:
            part = group.parts[subject.part]
            part.after = target.part if target.part is not None else max(0, subject.part - 1)
            return
        if kind == "on" and subject.part is not None and group is not None and target.part is None \
                and group in target.drafts:  # fmt: skip
            return
        if subject.part is not None and group is not None and self.member_related(group.parts[subject.part],
                                                                                  kind, target):  # fmt: skip
            return
        anchors = target.drafts
        if not anchors:
            return
        anchor = anchors[len(anchors) // 2] if kind in _HORIZONTAL else anchors[-1]
        drafts = subject.drafts
        if not drafts:
            return
        if kind == "between":
            drafts[0].relations.append(("right_of", anchors[0]))
            return
        for index, draft in enumerate(drafts):
            if draft is anchor:
                continue
            if kind in _HORIZONTAL and index > 0:
                draft.relations.append(("right_of", drafts[index - 1]))
            else:
                draft.relations.append((kind, anchor))
                if kind in ("in", "on") and target.part is not None and len(anchors) == 1:
                    draft.in_part = anchor.parts[target.part]  # "in the big bowl (of two) are ..."

    def last_listed(self, subject: Entity, relation: Chunk) -> Entity:
        """'pens, 4 pencils, scissors and six clips in a dish': a place said right after the last
        item of a list set off by commas, with no verb between, is that item's; 'pens and pencils
        in a mug' and 'a cup, a bowl and a jug are on the tray' place them all."""
        if len(subject.drafts) < 2 or subject.part is not None:
            return subject
        first, last = subject.drafts[0], subject.drafts[-1]
        if last.span[1] > relation.start or self.text[last.span[1] : relation.start].strip() \
                or "," not in self.text[first.span[1] : last.span[0]]:  # fmt: skip
            return subject
        return Entity([last])

    def own_side(self, chunks: list[Chunk], k: int) -> bool:
        """'lying on its side', 'stood on their ends', 'face down on its front': a relation to a
        possessive and a word for a side or part of no thing of its own says how the subject lies."""
        if k + 2 >= len(chunks) or chunks[k + 1].kind != "pron" \
                or chunks[k + 2].kind not in ("other", "pos", "np"):  # fmt: skip
            return False
        if self.text[chunks[k + 1].start : chunks[k + 1].end].lower() not in ("its", "their", "his", "her"):
            return False
        said = self.text[chunks[k + 2].start : chunks[k + 2].end].lower().split()
        return len(said) == 1 and kind_of(w.singular(said[0])) in ("place", "part")

    def on_or_in_it(self, subject: Entity, kind: str, chunk: Chunk) -> bool:
        """'A wire basket, 6 lemons inside', 'a plate, and a saucer on top': 'inside' or 'on top'
        with nothing after it is in or on it, the thing said before the subject. A member of a group
        ('the blue one on top' of a stack) is placed in its group instead."""
        if kind not in ("in", "on") or subject.part is not None or not subject.drafts or subject.table:
            return False
        if len(subject.drafts) > 1:  # "a stack of plates and a saucer on top": on the one listed before
            subject, it = Entity(subject.drafts[-1:]), Entity(subject.drafts[-2:-1])
        else:
            found = self.resolve(Chunk("pron", chunk.start, chunk.end, word="it"), exclude=subject)
            if found is None or found.table or not found.drafts or found.drafts[-1] in subject.drafts:
                return False
            it = found
        lidded = kind == "in" and self.covered(it) is not it  # what has a lid on it holds things
        it = self.covered(it) if kind == "in" else it
        holder = it.single
        if kind == "in" and holder is not None and not lidded and not holds_things(holder.category or ""):
            outer = next((t for k, t in holder.relations if k == "in"), None)
            if outer is None:
                return False  # "a knife, three eggs inside": inside nothing said
            it = Entity([outer])  # "has a sandwich and an apple inside": in the box
        self.relate(subject, kind, it)
        return True

    def member_related(self, part: Part, kind: str, target: Entity) -> bool:
        """'Desk inventory: 8 paper clips in a small dish, a stapler next to the mug': a listed member
        of another kind than its heading's is a thing of its own, and so is where it is."""
        if part.category is None or not target.drafts:
            return False
        anchor = target.drafts[len(target.drafts) // 2] if kind in _HORIZONTAL else target.drafts[-1]
        if anchor in self.book.drafts and any(p is part for p in anchor.parts):
            if kind != "in" or target.part is None or anchor.parts[target.part] is part:
                return False
            part.within = target.part  # in another member of the same list
            return True
        if kind == "between":
            kind = "right_of"
        part.relations.append((kind, anchor))
        return True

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
