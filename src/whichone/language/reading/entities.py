"""What the reader's phrases refer to (`Entity`), and the small rules over chunks that the
clause and predicate rules share: clause splitting, lists, appositions, same-kind tests."""

from __future__ import annotations

from dataclasses import dataclass

from whichone.language.reading import words as w
from whichone.language.reading.chunk_types import Chunk, NounPhrase
from whichone.language.reading.drafts import Draft, Part
from whichone.language.reading.senses import first_lexnames, known_noun, names_a_kind_of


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


def clauses(chunks: list[Chunk]) -> list[tuple[str, list[Chunk]]]:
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
                (only_phrases(merged[-1][1]) and clause[0].kind == "np" and merged[-1][0] != ":")
                or (only_phrases(clause) and ends_with_phrase(merged[-1][1]))
                or (_held_inside(clause) and ends_with_phrase(merged[-1][1])
                    and any(c.kind == "with" for c in merged[-1][1]))
            )
        )
        if joins:
            merged[-1] = (merged[-1][0], merged[-1][1] + clause)
        else:
            merged.append((boundary, clause))
    return merged


def _held_inside(chunks: list[Chunk]) -> bool:
    """'(with two pens) and a ruler inside': the list goes on, and ends with where they are."""
    if len(chunks) > 2 and chunks[-1].kind == "pron" and chunks[-1].word in ("it", "them"):
        chunks = chunks[:-1]  # "... and a ruler in it"
    last = chunks[-1]
    return len(chunks) > 1 and only_phrases(chunks[:-1]) and last.kind == "rel" and last.target is None


def only_phrases(chunks: list[Chunk]) -> bool:
    """Noun phrases and nothing else: one item of a list ('a red apple, a pear and ...')."""
    return all(c.kind == "np" and c.np is not None and not is_adjectives(c.np) for c in chunks)


def ends_with_phrase(chunks: list[Chunk]) -> bool:
    """'Behind them are a green notebook' (+ 'and a black stapler'): the list goes on."""
    last = chunks[-1]
    fronted = len(chunks) > 2 and chunks[-2].kind == "pron" and chunks[-3].kind == "rel"  # "inside it two cans"
    return (
        last.kind == "np" and last.np is not None and not is_adjectives(last.np) and len(chunks) > 1
        and (chunks[-2].kind in ("np", "filler", "hold", "with") or fronted)
    )  # fmt: skip


def is_apposition(phrases: list[Chunk]) -> bool:
    """'two cups, a red one and a blue one': a counted group, then 'one's that add up to it."""
    first = phrases[0].np
    ones = [p.np for p in phrases[1:] if p.kind == "np" and p.np is not None]
    return (
        first is not None and phrases[0].kind == "np" and first.head is not None and not first.definite
        and (first.count or 0) > 1 and len(ones) == len(phrases) - 1 > 0
        and all(((o.one and o.head is None) or _counted_kind(o, first.head)) and not o.definite
                and o.partitive is None and (o.count or 1) < (first.count or 0) for o in ones)
        and sum(o.count or 1 for o in ones) == first.count
    )  # fmt: skip


def _counted_kind(np: NounPhrase, head: str) -> bool:
    """'2 magnifying glasses (1 big, 1 small)', 'two screwdrivers (one flathead, one Phillips)':
    a count with values only, or with a word that says which kind of the group's thing (it makes a
    compound with the group's head, or names nothing made or eaten): some of the group, not more."""
    if np.count is None or np.one or np.contents is not None:
        return False
    if np.head is None:
        return bool(np.attrs)
    if " " in np.head or np.attrs or np.kinds:  # "a salt shaker": a thing named in full, not a kind word
        return False
    return names_a_kind_of(np.head, head)


def copy_attribute(source: Draft, target: Draft, key: str) -> None:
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


def is_adjectives(np: NounPhrase) -> bool:
    return np.head is None and not np.one and np.count is None and not np.definite and np.partitive is None


def borrow_heads(phrases: list[NounPhrase]) -> None:
    """'a red, a green and a blue cup': the headless ones take the next head."""
    following: str | None = None
    for np in reversed(phrases):
        if np.head is not None and not np.one:
            following = np.head
        elif following is not None and (np.count is not None or np.one):
            np.head, np.one = following, False


def table(head: str | None) -> bool:
    """'the table', 'the kitchen table', 'the bathroom shelf': where things stand, not a thing."""
    return head is not None and (head in w.TABLE_WORDS or head.rsplit(" ", 1)[-1] in w.TABLE_WORDS)


def same_kind(head: str, draft: Draft) -> bool:
    category = draft.category
    if category is None:
        return True
    return names_kind(head, category)


def names_kind(head: str, category: str) -> bool:
    """Whether `head` names things of `category`: the same noun, its plural, the compound's head
    ('the bowls' are 'dessert bowls'), or the head of a closed compound ('each cup' of 'teacups')."""
    if head == category:
        return True
    head = w.singular(head)
    words = category.split()
    category = " ".join([*words[:-1], w.singular(words[-1])]) if words and w.is_plural(words[-1]) else category
    if head == category or category.endswith(" " + head) or head.endswith(" " + category):
        return True  # "the bowls" of "dessert bowls"; "three bath towels" of "towels"
    prefix = category[: -len(head)] if category.endswith(head) and " " not in category else ""
    return len(prefix) >= 3 and known_noun(prefix)


def is_plural(entity: Entity) -> bool:
    if len(entity.drafts) > 1:
        return True
    draft = entity.single
    if draft is None:
        return False
    if entity.part is not None:
        count = draft.parts[entity.part].count
        return count is None or count > 1
    uncounted = draft.count is None and draft.category is not None and not draft.parts
    if uncounted and not w.is_plural(draft.category or ""):
        return False  # "a stack of card, three sheets of it": stuff not counted is 'it'
    return draft.count is None or draft.count > 1


def position_index(position: str | None, n: int, following: int) -> int | None:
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


def held_stuff_named(np: NounPhrase) -> str | None:
    """'containing clear liquid', 'holds a blue solution', 'with cold tea': a substance, or food said
    without an article, that a thing holds is what it holds, not an object of its own (WordNet's first
    sense); its words are the thing's contents. Counted, plural or definite things are objects."""
    head = np.head or ""
    if not head or np.plural or np.definite or np.possessive or np.owned or np.each or np.vague \
            or np.partitive is not None or np.count not in (None, 1):  # fmt: skip
        return None
    senses = first_lexnames(head) or first_lexnames(head.rsplit(" ", 1)[-1])
    if senses[:1] != ("noun.substance",) and not (senses[:1] == ("noun.food",) and np.count is None):
        return None
    return " ".join([*np.attrs.values(), head])
