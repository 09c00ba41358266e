"""Where things are: the relation rules of a clause ('in the bowl', 'on top', 'behind it',
'in the fridge'). A mixin of the reading under `predicates`, which calls these."""

from __future__ import annotations

from whichone.language.reading import words as w
from whichone.language.reading.chunk_types import COVERS, Chunk
from whichone.language.reading.drafts import Part
from whichone.language.reading.entities import Entity, table
from whichone.language.reading.holding import Holding, holds_things
from whichone.language.reading.parse import Token
from whichone.language.reading.senses import elsewhere, kind_of
from whichone.language.reading.wordlists import words

HORIZONTAL = ("next_to", "left_of", "right_of", "behind", "in_front_of")


class Relating(Holding):
    """The relation rules, over the reading's state (`Holding` declares the rest)."""

    sentence: list[Token]
    sentence_start: int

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
        anchor = anchors[len(anchors) // 2] if kind in HORIZONTAL else anchors[-1]
        drafts = subject.drafts
        if not drafts:
            return
        if kind == "between":
            drafts[0].relations.append(("right_of", anchors[0]))
            return
        for index, draft in enumerate(drafts):
            if draft is anchor:
                continue
            if kind in HORIZONTAL and index > 0:
                draft.relations.append(("right_of", drafts[index - 1]))
            else:
                draft.relations.append((kind, anchor))
                if kind in ("in", "on") and target.part is not None and len(anchors) == 1:
                    draft.in_part = anchor.parts[target.part]  # "in the big bowl (of two) are ..."

    def last_listed(self, subject: Entity, relation: Chunk) -> Entity:
        """'a ruler, two erasers and ten pins in a tin': a place said right after the last item of
        a list set off by commas, with no verb between, is that item's when that item is a counted
        handful of small things and every item was counted; 'pens and pencils
        in a mug' and 'a cup, a bowl and a jug are on the tray' place them all."""
        if len(subject.drafts) < 2 or subject.part is not None:
            return subject
        first, last = subject.drafts[0], subject.drafts[-1]
        if (last.count or 0) < 2 or any(d.count is None for d in subject.drafts):
            return subject  # "a pen, a pencil and an eraser in a case", "apples and pears in a bowl": all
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
        anchor = target.drafts[len(target.drafts) // 2] if kind in HORIZONTAL else target.drafts[-1]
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
