"""Listed contents: bare foods or stuffs listed along a counted row of containers are what
each container holds ('a row of six spice jars. From left to right: paprika, cumin'), and
'two brown ones' take the kind said with that many. A mixin of the reading in `rules`, over
the reference rules of `referents`."""

from __future__ import annotations

from whichone.language.reading.chunk_types import NounPhrase
from whichone.language.reading.drafts import Draft, Part
from whichone.language.reading.entities import Entity, same_kind
from whichone.language.reading.referents import Referents
from whichone.language.reading.senses import first_lexnames, is_container


class ListedContents(Referents):
    """The rules for what a listed noun is of a row of containers, over the reading's state."""

    def listed_contents(self, np: NounPhrase, span: tuple[int, int]) -> Entity | None:
        """'a row of six spice jars. From left to right: paprika, cumin, ...': a bare food or stuff
        listed along a counted row of containers is what the next of them holds, not a thing."""
        focus = self.focus()
        head = np.head or ""
        if focus is None or not focus.count or focus.category is None or not is_container(focus.category) \
                or np.count is not None or np.definite or not np.bare or not head or same_kind(head, focus) \
                or not (self.listing or self.direction) \
                or first_lexnames(head)[:1] not in _STUFF:  # fmt: skip
            return None
        if sum(p.count or 0 for p in focus.parts) >= focus.count:
            return None
        if self.direction:
            focus.direction = self.direction
        part = Part(count=1, attrs={**np.attrs, "contents": head}, span=span, listed=True)
        return self._ref(Entity([focus], self.book.add_part(focus, part)))

    def ones_kind(self, np: NounPhrase, focus: Draft) -> str | None:
        """What 'two brown ones' are: the focus's kind, unless fewer of it were said ('a box of six
        eggs, two brown ones'): then the latest kind said with that many."""
        if np.count and np.count > 1 and (focus.count or 1) < np.count:
            for draft in reversed(self.book.drafts):
                if draft.category and not draft.dropped and (draft.count or 0) >= np.count:
                    return draft.category
        return focus.category

    def next_listed(self, np: NounPhrase, span: tuple[int, int]) -> Entity | None:
        """'jars in a row: jam, jam, honey': after one listed item, the next is what the next container
        holds, not more of what the last one holds (`row_contents`)."""
        subject, group = self.subject, self.part_group
        if subject is None or subject.part is None or group is None or subject.single is not group \
                or not group.parts[subject.part].listed:  # fmt: skip
            return None
        return self.listed_contents(np, span)


_STUFF = (("noun.food",), ("noun.substance",), ("noun.plant",))
"""What a container holds, by WordNet's first sense: food, a substance, a plant ('paprika', 'basil')."""
