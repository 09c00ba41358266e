"""Requests that state a need instead of naming a thing: "I'm thirsty", "my hands are sticky".

A need is read only when the request names nothing the grounder knows (no scene
category, no concept, no household thing): "I'm thirsty, bring me a cola" asks for a
cola. Two shapes, each a small rule over the words: a first-person need ("I", "my",
"we" before a need word: thirsty -> drinkable, sticky -> things to clean with), and an
object's need ("it needs to be cleaned": the `after` words of the entry before it ->
dirty). The need words and what meets them live in `data/household.yaml`.
"""

from __future__ import annotations

from whichone.language.grounding.concepts import NEEDS
from whichone.language.grounding.household import NeedEntry
from whichone.language.grounding.knowledge import Knowledge
from whichone.language.grounding.query import ConceptMod, Head, NounPhrase

FIRST_PERSON = frozenset(("i", "we", "my", "me", "us", "our", "'m", "im", "i'm"))


def _find(words: list[str], phrase: str) -> int:
    """Where the words of `phrase` start in `words`, or -1."""
    parts = phrase.split()
    for i in range(len(words) - len(parts) + 1):
        if words[i : i + len(parts)] == parts:
            return i
    return -1


def _object_need(words: list[str], need: NeedEntry) -> str | None:
    """'it needs to be cleaned': a need word after one of the entry's `after` words."""
    for phrase in need.words:
        at = _find(words, phrase)
        if at > 0 and any(w in need.after for w in words[:at]):
            return phrase
    return None


def _personal_need(words: list[str], need: NeedEntry) -> str | None:
    """'I'm thirsty', 'my hands are sticky': a need word after a first-person word."""
    for phrase in need.words:
        at = _find(words, phrase)
        if at > 0 and any(w in FIRST_PERSON for w in words[:at]):
            return phrase
    return None


def need_phrases(words: list[str]) -> tuple[NounPhrase, ...]:
    """What meets the need the words state (alternatives), or () when they state none."""
    shapes = ((_object_need, [n for n in NEEDS if n.after]),
              (_personal_need, [n for n in NEEDS if not n.after]))
    for rule, needs in shapes:
        for need in needs:
            said = rule(words, need)
            if said is not None:
                return tuple(
                    NounPhrase(" ".join(words), Head("", "vague"), (ConceptMod(f"needs: {said}", want),))
                    for want in need.want
                )
    return ()


def informative(phrase: NounPhrase, knowledge: Knowledge) -> bool:
    """Whether a parsed phrase names something known, so a need word in it is only colour."""
    head = phrase.head
    if head.kind in ("category", "concept", "object"):
        return True
    if head.kind == "noun":
        return knowledge.household.knows(head.said) and not phrase.unresolved
    return bool(phrase.modifiers) and not phrase.unresolved
