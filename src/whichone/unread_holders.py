"""Text mode's recall: what the reading may hold of a thing asked for that it did not read.

A reader that leaves "soup" unread in "a big pot with the lid, inside is soup" gives a
scene with a pot and no soup. Asked for "the soup", grounding then finds nothing and the
robot says nothing fits, though the soup is on the table, in the pot: handing over the
pot hands it over. So where a request names a thing that no read object is, and the
description mentions that thing, the container whose contents were not read that the
sentence names nearest to the mention may hold it (English puts what a thing holds next
to it: "a pot with soup in it", "soup in the pot", "the bowl has two bananas"): it stays a
candidate, unsure, and a question ("Is it this one?") finds out. A thing the description
never mentions is not on the table.
"""

from __future__ import annotations

from collections.abc import Collection, Sequence
from dataclasses import dataclass
from functools import lru_cache

from whichone.language.grounding.concepts import CONTENT_KEYS
from whichone.language.grounding.object_words import key_forms
from whichone.language.reading.parse import Token, parse
from whichone.language.reading.senses import is_container
from whichone.language.shared_words import shared
from whichone.scene import Scene, SceneObject

HOLDERS = frozenset(shared("holders"))
"""What holds other things on a table (`language/_data/holders.txt`), besides WordNet's containers."""


@dataclass(frozen=True)
class Mention:
    """Where a description mentions a noun of a request: per sentence that does, its words
    (text and lemma per token) and the index of the mention's last word."""

    noun: str
    places: tuple[tuple[tuple[frozenset[str], ...], int], ...]


def mentions(description: str, noun: str, compounds: Collection[str] = ()) -> Mention | None:
    """Where `description` mentions `noun` ("soup", "hair gel"), by word forms; None when nowhere.

    A word that is the modifier of one of `compounds` (categories read: "a wine glass",
    "a toast rack") names that thing, not what it holds: it is no mention."""
    wanted = noun.lower().replace("-", " ").split()
    if not wanted:
        return None
    last = key_forms(wanted[-1])
    heads = {key for c in compounds if len(c.split()) > 1 and c.split()[-2] in last
             for key in key_forms(c.split()[-1])}
    found = []
    for sentence in _sentences(description):
        words = tuple(frozenset((t.text, t.lemma)) for t in sentence)
        texts = [t.text for t in sentence]
        at = next((k for k in range(len(wanted) - 1, len(words))
                   if words[k] & last and texts[k - len(wanted) + 1 : k] == wanted[:-1]
                   and not (k + 1 < len(words) and words[k + 1] & heads)), None)
        if at is not None:
            found.append((words, at))
    return Mention(noun, tuple(found)) if found else None


@lru_cache(maxsize=64)
def _sentences(description: str) -> tuple[tuple[Token, ...], ...]:
    return tuple(tuple(sentence) for sentence in parse(description))


def holders(scene: Scene, mention: Mention) -> list[SceneObject]:
    """The containers whose contents were not read that a sentence mentioning the thing
    names nearest to it ("a jug, a pot with soup in it": the pot)."""
    return nearest(mention, [obj for obj in scene.objects if _open_container(obj)])


def nearest(mention: Mention, objects: Sequence[SceneObject]) -> list[SceneObject]:
    """Of `objects`, those whose category a sentence that mentions the thing names nearest
    to the mention, in words (every object of that category: the words do not say which)."""
    best: dict[str, int] = {}
    for words, at in mention.places:
        for obj in objects:
            head = key_forms(obj.category.split()[-1])
            gaps = [abs(k - at) for k, word in enumerate(words) if k != at and head & word]
            if gaps:
                best[obj.id] = min(best.get(obj.id, len(words)), *gaps)
    if not best:
        return []
    closest = min(best.values())
    return [obj for obj in objects if best.get(obj.id) == closest]


def _open_container(obj: SceneObject) -> bool:
    """A container whose contents the reading did not give (what was read inside it may be
    only some of what it holds)."""
    if any(key.lower() in CONTENT_KEYS for key in obj.attributes):
        return False
    return bool(key_forms(obj.category.split()[-1]) & HOLDERS) or is_container(obj.category)


def unread_holders(scene: Scene, nouns: Sequence[str]) -> dict[str, str]:
    """For each container that may hold a thing the request names and the reading did not
    read as an object, why it may: object id -> reason."""
    found: dict[str, str] = {}
    for noun in nouns:
        mention = mentions(scene.description, noun, {o.category for o in scene.objects})
        if mention is None:
            continue
        for obj in holders(scene, mention):
            found.setdefault(obj.id, f"the description mentions {noun}, which was not read as an object "
                                     f"of its own: the {obj.category} may hold it")
    return found

