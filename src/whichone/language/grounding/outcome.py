"""What grounding one noun phrase gives (`Outcome`), and the words its reasons are made of."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from whichone.language.grounding.wordlists import lines
from whichone.language.lexicon import IRREGULAR_PLURALS


@dataclass
class Outcome:
    """What one noun phrase selects, the reason steps, and what is not sure."""

    ids: list[str]
    steps: list[str] = field(default_factory=list)
    unresolved: list[str] = field(default_factory=list)
    doubts: list[str] = field(default_factory=list)
    empty_reason: str = ""
    unsure: dict[str, str] = field(default_factory=dict)
    """Kept ids the grounder could not judge, with why."""
    excluded: dict[str, str] = field(default_factory=dict)
    """Ids left out, with the reason knowledge gave."""

    def keep(self, kept: Sequence[str], why: Callable[[str], str]) -> None:
        """Narrow `ids` to `kept`, recording why each one dropped."""
        left = set(kept)
        for i in self.ids:
            if i not in left:
                self.excluded.setdefault(i, why(i))
        self.ids = [i for i in self.ids if i in left]


def join_words(items: Sequence[str]) -> str:
    """'a', 'a and b', 'a, b and c'."""
    items = list(items)
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]


def plural(word: str) -> str:
    """A category's plural for reasons ('glass' -> 'glasses', 'grapes' stays)."""
    irregular = {single: many for many, single in IRREGULAR_PLURALS.items()}
    head, _, last = word.rpartition(" ")
    if last in irregular:
        return f"{head} {irregular[last]}".strip()
    if word.endswith(("ss", "x", "ch", "sh")):
        return word + "es"
    if word.endswith("s"):
        return word
    if word.endswith("y") and word[-2:-1] not in "aeiou":
        return word[:-1] + "ies"
    return word + "s"



def article(noun: str) -> str:
    """'an apple', 'a cup', 'a USB stick', 'an hour'; a plural takes none ('grapes')."""
    if is_plural(noun):
        return noun
    lowered = noun.lower()
    vowel = lowered[:1] in "aeiou" and not lowered.startswith(_YOU_SOUNDS)
    return f"{'an' if vowel or lowered.startswith(_SILENT_H) else 'a'} {noun}"


_YOU_SOUNDS = lines("you_sounds")
"""Vowel letters said as a consonant ('a USB stick', 'a utensil', 'a one-cup kettle')."""
_SILENT_H = lines("silent_h")
"""An 'h' not said ('an hour glass')."""


def is_plural(noun: str) -> bool:
    """Whether a category reads as a plural ('grapes', 'wet wipes', 'glasses'), not a
    singular ending in s ('hummus', 'glass', 'atlas', 'iris')."""
    last = noun.lower().rsplit(" ", 1)[-1]
    if last in IRREGULAR_PLURALS:
        return True
    return last.endswith("s") and not last.endswith(("ss", "us", "is", "as"))


def the_said(said: str) -> str:
    """'the leftmost' for an adjective, 'on the left' as said for a phrase."""
    return said if " " in said else f"the {said}"
