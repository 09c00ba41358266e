"""The subject rules of the rules reader: which groups a clause's noun phrases open or name
('four cups', 'the cup', 'two screwdrivers (one flathead, one Phillips)'), and when a phrase names
no thing on the table (a place, a person, a part, what happened). A mixin of the reading in
`rules`, over the listed-contents rules of `listed_contents` (and through them the reference
rules of `referents`); `asides` tells the phrases that name a part or a picture."""

from __future__ import annotations

from whichone.language.reading import words as w
from whichone.language.reading.asides import absolute_part, detached, pictured
from whichone.language.reading.chunk_types import COVERS, Chunk, NounPhrase
from whichone.language.reading.drafts import LAYOUT_NOUNS, Part
from whichone.language.reading.entities import (
    TABLE,
    Entity,
    borrow_heads,
    is_adjectives,
    is_apposition,
    same_kind,
    table,
)
from whichone.language.reading.events import tells_a_story
from whichone.language.reading.listed_contents import ListedContents
from whichone.language.reading.mentions import said_before
from whichone.language.reading.senses import (
    is_thing,
    kind_of,
    names_a_kind_of,
    wordnet,
)
from whichone.language.reading.wordlists import words


class Subjects(ListedContents):
    """The subject rules, over the reading's state."""

    in_with: bool
    others_said: dict[int, NounPhrase]

    def subjects(self, chunks: list[Chunk]) -> tuple[Entity | None, list[Chunk]]:
        """The subject of a clause (one phrase, or a list 'a red apple and a banana') and the rest."""
        phrases: list[Chunk] = []
        k = 0
        while k < len(chunks) and chunks[k].kind in ("np", "pron", "others", "each"):
            if chunks[k].kind == "each" and k + 1 < len(chunks) and chunks[k + 1].kind in ("np", "pron"):
                k += 1  # "all of them" is them
                continue
            if phrases and phrases[-1].kind == "others" and self.text[chunks[k].start : chunks[k].end] in (
                    "one", "ones"):  # fmt: skip
                k += 1  # "the other one" is the others
                continue
            counted = chunks[k].np
            if phrases and phrases[-1].kind == "others" and counted is not None and counted.head is None \
                    and not counted.definite and self._others_left(counted.count):  # fmt: skip
                self.others_said[phrases[-1].start] = counted  # "the other two green": two, green
                k += 1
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
        spans = self.appositions(phrases)  # "a hammer, two screwdrivers (one flathead, one Phillips)"
        alone = [p for i, p in enumerate(phrases) if not any(a < i < b for a, b in spans)]
        if len(alone) > 1:
            self.share_plural_head(alone)
            borrow_heads([p.np for p in alone if p.np is not None])
        ends = dict(spans)
        entities = [self.apposition(phrases[i : ends[i]]) if i in ends else self.subject_entity(p, phrases)
                    for i, p in enumerate(phrases) if p in alone]  # fmt: skip
        said = [p for p in phrases if p in alone]
        unnamed = any(e is None and p.kind != "np" for p, e in zip(said, entities, strict=True)) \
            or (None in entities and any(p.kind == "others" for p in said))  # "the other two are red"
        found = [e for e in entities if e is not None]  # "a photo of a dog, a plate": the plate still
        if not found or unnamed:
            return None, chunks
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

    def _others_left(self, count: int | None) -> bool:
        """'the other two': whether the group in focus has that many objects not yet said of."""
        group = self.focus()
        if group is None or not count:
            return False
        return count == (group.count or 0) - sum(p.count or 0 for p in group.parts)

    @staticmethod
    def appositions(phrases: list[Chunk]) -> list[tuple[int, int]]:
        """Where in a list a counted group is followed by the ones that make it up: (first, end)."""
        out: list[tuple[int, int]] = []
        i = 0
        while i < len(phrases) - 1:
            end = next((j for j in range(len(phrases), i + 1, -1) if is_apposition(phrases[i:j])), None)
            if end is not None:
                out.append((i, end))
                i = end
            else:
                i += 1
        return out

    def apposition(self, phrases: list[Chunk]) -> Entity | None:
        """'two more cups, a red one and a blue one': the ones are the cups, listed in order."""
        whole = self.subject_entity(phrases[0], phrases)
        if whole is None or whole.single is None:
            return None
        saved = self.part_group, self.listing
        self.part_group, self.listing = whole.single, True
        for phrase in phrases[1:]:
            if phrase.np is not None and phrase.np.head is not None:  # "one flathead": of kind flathead
                phrase.np.attrs["kind"] = self.text[phrase.start : phrase.end].split()[-1].lower()
                phrase.np.head = None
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
            said = self.others_said.pop(chunk.start, None)
            attrs = dict(said.attrs) if said is not None else {}
            rest = Part(count=None, span=(chunk.start, chunk.end), rest=True, attrs=attrs)
            part = self.book.add_part(group, rest)
            entity = Entity([group], part)
            self.refs.append(entity)
            return entity
        if chunk.kind == "pron":
            return self.resolve(chunk, exclude=None)
        if chunk.np is None:  # a lone "all" or "each"
            return None
        return self.noun_entity(chunk, chunk.np)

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
        if absolute_part(np, span, self.text, self.sentence):
            self.book.unread.append(f"{self.book.phrase(span)} (a part said with how it sits, not a thing)")
            return None  # "drill on its side, battery attached", "pipette, tip pointing left"
        if self.in_with and pictured(np, span, self.text):
            self.book.unread.append(f"{self.book.phrase(span)} (a picture on a thing, not a thing of its own)")
            return None  # "a mug with a fox on it", "it has roses painted on the lid"
        cover = (np.head or "") in COVERS | words("sleeves")
        after = [x.strip(",.;:!?") for x in self.text[span[1] :].split()[:1]]
        if np.possessive and np.count is None and cover and not self.find(np.head or "") \
                and not set(after) & words("placed_apart"):
            return None  # "a box with its lid open": its lid is part of it ("its lid on" is a lid)
        stated = bool(set(after) & words("cover_states")) and not self.find(np.head or "")
        if np.definite and np.count is None and (np.head or "") in COVERS and stated:
            return None  # "my laptop with the lid up": how it is, not a thing of its own
        if np.one and np.definite:
            return self.the_one(np, span)  # "the blue one is open"; "the right one": None
        if np.head is None and not np.one and np.each and np.count and not np.definite \
                and (family := self.counted_family(np)) is not None:  # fmt: skip
            return family  # "two rows of cupcakes, four in each": four cupcakes in each row
        if np.head is None or np.one:
            focus = self.focus()
            if focus is None:
                return None
            if np.head is None and not np.one and focus.category is None and focus.count is None and np.count:
                focus.count = np.count  # "the right one is two high"
                return self._ref(Entity([focus]))
            if np.head is None and np.one and focus.category is not None:
                np.head = self.ones_kind(np, focus)
            if np.head is None and any(p.category for p in focus.parts):
                return None  # "Desk inventory: 4 highlighters, ..., top 1 grey": no more of a list's heading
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
            if (family := self.counted_family(np)) is not None:
                return family
            if (each := self.one_in_each(np, span)) is not None:
                return each
        again = np.bare and np.count is None and not self.listing and not np.arrangement \
            and said_before(np, self)  # "Salt and pepper shakers. Salt"; "two spoons ... spoons to the right"
        if np.definite or np.each or again:
            if table(np.head):
                return TABLE
            if (listed := self.listed_part(np.head or "")) is not None:
                return self._ref(listed)
            found = self.find(np.head or "")
            if found is not None and np.owner and found.owner and np.owner != found.owner:
                found = None  # "her plate, the white one, ... and my plate": another plate
            if found is not None and np.owner and not found.owner and found.count == 1:
                found.owner = np.owner  # "a mug ... my mug"
            if found is not None and np.attrs:
                found = self.agreeing(np.head or "", np.attrs, found)  # "a red cup, a blue cup ... the red cup"
            if found is not None:
                if np.attrs and not np.plural and not np.each and (found.count or 0) > 1:
                    member = self.member(found, np, span)  # "two bowls ... the white bowl"
                    if member is not None:
                        return member
                if np.attrs:
                    found.attrs.update({k: v for k, v in np.attrs.items() if k not in found.attrs})
                return self._ref(Entity([found]))
        if table(np.head):
            return TABLE
        if (some := self.some_of(np, span)) is not None:
            return some
        held = self.next_listed(np, span) or self.row_contents(np, span) or self.listed_contents(np, span)
        if held is not None:
            return held
        layout = w.singular(np.head or "") in LAYOUT_NOUNS
        if np.arrangement and np.bare and np.count is None and not np.units and layout:
            return None  # "rows 0.10 m apart", "grid centred on ...": about the layout, not its members
        if np.head is not None and not np.one and tells_a_story(self.sentence, span):
            self.book.unread.append(f"{self.book.phrase(span)} (what happened, not a thing on the table)")
            return None
        if np.head is not None and np.owned and np.count is None and np.head in words("pets"):
            self.book.unread.append(f"{self.book.phrase(span)} (a pet, not a thing on the table)")
            return None  # "Biscuit is our dog", "a drawing of our cat"
        if np.head is not None and not np.one and not is_thing(np.head) and not detached(np, self.in_with):
            why = kind_of(np.head)
            if why == "person" and (np.count or 0) > 1:
                self.people[w.singular(np.head)] = np.count or 0  # "a table for two persons": each one has
            said = self.book.phrase(span)
            self.book.unread.append(f"{said} ({_article(why)} {why}, not a thing on the table)")
            return None
        group = self.part_target(np)
        if group is not None and group.count is None and not group.parts and np.count and np.head \
                and not np.attrs and same_kind(np.head, group):  # fmt: skip
            group.category = group.category or np.head  # "two stacks of plates. The left stack has four plates"
            group.count = np.count
            if np.head != group.category and np.head.endswith(" " + group.category):
                group.kinds.append(np.head[: -len(group.category) - 1])  # "the left pile is three bath towels"
            return self._ref(Entity([group]))
        if group is not None and group.category is None and np.head:
            group.category = np.head  # "the left tower is five blocks"; "two high, a green block ..."
            if group.count is None or (not group.parts and group.count == np.count):
                group.count = group.count or np.count
                group.attrs.update(np.attrs)
                return self._ref(Entity([group]))
        if group is not None:
            other = None if same_kind(np.head or "", group) else np.head
            kinds = list(np.kinds)
            if other is not None and self.listing and np.bare and _sub_kind(other, group.category or ""):
                other, kinds = None, [*kinds, np.head or ""]  # "two screwdrivers: flathead on the left, ..."
            part = Part(count=np.count if np.count is not None else 1, attrs=dict(np.attrs), span=span,
                        category=other, kinds=kinds,
                        listed=self.listing and np.count in (None, 1) and not np.definite)  # fmt: skip
            if np.contents is not None and np.contents.head:
                inside = self.book.contents(np.contents, group, span)
                inside.in_part = part
                part.contents.append(inside)
            return self._ref(Entity([group], self.book.add_part(group, part)))
        return self._ref(Entity(self.book.new_groups(np, span)))

    def counted_family(self, np: NounPhrase) -> Entity | None:
        """'Two piles of plates, four (plates) in each': how many are in each of the groups the
        latest 'two piles of' opened, while their count is not said; a noun said must be theirs."""
        family = [d for d in self.book.latest_family()
                  if d.count is None and (np.head is None or same_kind(np.head, d))]  # fmt: skip
        if not family:
            return None
        for draft in family:
            draft.count = np.count
        return self._ref(Entity(family))

    def one_in_each(self, np: NounPhrase, span: tuple[int, int]) -> Entity | None:
        """'Three cups, a spoon in each': so many things in (or on) each of the group in focus."""
        holder = self.focus()
        if np.each_in is None or self.in_with or holder is None or (holder.count or 0) < 2 \
                or np.head is None or same_kind(np.head, holder) or not is_thing(np.head):  # fmt: skip
            return None
        np.count = (np.count or 1) * (holder.count or 1)
        made = Entity(self.book.new_groups(np, span))
        self.relate(made, np.each_in, Entity([holder]))
        return self._ref(made)


def _sub_kind(word: str, category: str) -> bool:
    """'Phillips', 'flathead' listed for screwdrivers: a word that names a kind of the group's
    thing ('Phillips screwdriver' in WordNet), or no everyday thing on its own (WordNet files
    'flathead' as a fish), so a kind of the listed thing; 'saw' listed for tools is a saw."""
    if not category or " " in word or wordnet() is None:
        return False
    return names_a_kind_of(word, category, everyday=words("household"))


def _article(word: str) -> str:
    return "an" if word[:1] in "aeiou" else "a"
