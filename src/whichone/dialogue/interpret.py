"""Interpret a free answer: a deterministic matcher first, then the embedding model, then the LLM.

The matcher reads what it can (`find_mentions`, applied by `resolve`) and the special
answers ("any", "I don't know", "none of those", "start over", corrections). Only when it
finds nothing it can use are the optional tiers asked, and they may only pick one of the
asked question's options (or say none/unknown). Every result says which tier read it and
how sure it was; a tier below its threshold reads nothing, so the robot asks again rather
than forcing the answer onto an option.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Literal, Protocol

from whichone.dialogue import words
from whichone.dialogue.mentions import Mention, OptionPick, Vocabulary, find_mentions, find_phrase
from whichone.dialogue.ordinals import read_ordinals
from whichone.dialogue.resolve import Resolution, resolve
from whichone.features.question import Question
from whichone.scene import SceneObject

Kind = Literal["constraints", "any", "dont_know", "none_of_these", "restart", "unclear"]
Tier = Literal["rules", "embedding", "llm"]


@dataclass(frozen=True)
class TierChoice:
    """What a model tier made of an answer: an option index, 'none', or nothing (`index` None)."""

    index: int | None
    confidence: float
    none_of_these: bool = False
    note: str = ""


class AnswerTier(Protocol):
    """A model that maps an answer onto one option of the asked question, or declines."""

    name: Tier

    def choose(self, answer: str, question: Question, noun: str) -> TierChoice: ...


@dataclass(frozen=True)
class Interpretation:
    """What the answer was taken to mean, by which tier, how surely, and what it leaves."""

    kind: Kind
    tier: Tier
    confidence: float
    resolution: Resolution
    correction: bool = False
    affirm: bool | None = None
    unread: tuple[str, ...] = ()
    note: str = ""
    tried: tuple[str, ...] = ()
    """Tiers that were asked and declined, with why ("embedding: best 0.41 < 0.6")."""

    @property
    def mentions_anything(self) -> bool:
        return bool(self.resolution.steps) or self.resolution.failed is not None


_SPECIALS: tuple[tuple[str, Sequence[tuple[str, ...]]], ...] = (
    ("restart", words.RESTART), ("none_of_these", words.NONE_OF_THESE),
    ("dont_know", words.DONT_KNOW), ("any", words.ANY), ("correction", words.CORRECTION),
)


def _blank(tokens: list[str], table: Sequence[tuple[str, ...]]) -> bool:
    """Blank out every phrase of `table` found in `tokens` (in place); whether any was."""
    hit = False
    while True:
        span = find_phrase(tokens, table)
        if span is None:
            return hit
        hit = True
        for i in range(*span):
            tokens[i] = "_"


def read_rules(
    text: str, asked: Question | None, in_play: Sequence[SceneObject], vocabulary: Vocabulary
) -> Interpretation:
    """The deterministic matcher alone. Phrases and unread words are quoted as typed."""
    typed = words.typed_tokens(text)
    original = [token for token, _ in typed]
    toks = list(original)
    found = {name: _blank(toks, table) for name, table in _SPECIALS}
    mentions = find_mentions(toks, vocabulary, asked)
    counts = read_ordinals(toks, asked, in_play, vocabulary.context, mentions, [w for _, w in typed])
    for extra in counts.mentions:  # a count read over a shorter mention replaces it
        mentions = [m for m in mentions if not (extra.start <= m.start and m.end <= extra.end)]
    mentions = sorted([*mentions, *counts.mentions], key=lambda m: m.start)
    mentions = [replace(m, phrase=_as_typed(typed, m.start, m.end)) for m in mentions]
    resolution = resolve(mentions, asked, in_play, vocabulary.context)
    covered = {i for m in mentions for i in range(m.start, m.end)} | counts.covered
    unread = tuple(dict.fromkeys(typed[i][1] for i, t in enumerate(toks)
                                 if t != "_" and i not in covered and t not in words.STOPWORDS))
    affirm = _affirm(original)
    correction = found["correction"]
    if found["restart"]:
        return Interpretation("restart", "rules", 0.95, Resolution(()), affirm=affirm)
    has_content = bool(resolution.steps) or resolution.failed is not None
    if has_content:
        labels_only = all(isinstance(m.descriptor, OptionPick) for m in mentions)
        confidence = 1.0 if labels_only and not unread else (0.9 if not unread else 0.75)
        kind: Kind = "any" if found["any"] else "constraints"
        return Interpretation(kind, "rules", confidence, resolution, correction, affirm, unread)
    special: tuple[Kind, ...] = ("none_of_these", "dont_know", "any")
    for name in special:
        if found[name]:
            return Interpretation(name, "rules", 0.95, resolution, correction, affirm, unread)
    note = counts.note or ("every word it names is already true of all the candidates" if mentions else "")
    return Interpretation("unclear", "rules", 0.0, resolution, correction, affirm, unread, note=note)


def _as_typed(typed: Sequence[tuple[str, str]], start: int, end: int) -> str:
    """The words the person typed for tokens start..end (one word may give two tokens)."""
    out: list[str] = []
    for _, word in typed[start:end]:
        if not out or out[-1] != word:
            out.append(word)
    return " ".join(out)


def _affirm(tokens: Sequence[str]) -> bool | None:
    no = find_phrase(tokens, words.NO)
    yes = find_phrase(tokens, words.YES)
    if no is not None and (yes is None or no[0] <= yes[0] or (no[1] - no[0]) > (yes[1] - yes[0])):
        return False
    return True if yes is not None else None


class Interpreter:
    """The tiers in order: the matcher, then `tiers` (embedding, then LLM), each optional."""

    def __init__(self, tiers: Sequence[AnswerTier] = ()) -> None:
        self.tiers = tuple(tiers)

    def interpret(
        self, text: str, asked: Question | None, in_play: Sequence[SceneObject], vocabulary: Vocabulary,
        noun: str = "one",
    ) -> Interpretation:
        reading = read_rules(text, asked, in_play, vocabulary)
        if reading.kind != "unclear" or asked is None or not text.strip():
            return reading
        tried: list[str] = []
        for tier in self.tiers:
            choice = tier.choose(text, asked, noun)
            if choice.none_of_these:
                return Interpretation("none_of_these", tier.name, choice.confidence, Resolution(()),
                                      affirm=reading.affirm, note=choice.note, tried=tuple(tried))
            if choice.index is None:
                tried.append(f"{tier.name}: {choice.note or 'no option'}")
                continue
            mention = Mention(0, 0, 5, asked.feature, OptionPick(choice.index), text.strip())
            resolution = resolve([mention], asked, in_play, vocabulary.context)
            return Interpretation("constraints", tier.name, choice.confidence, resolution,
                                  reading.correction, reading.affirm, reading.unread, choice.note,
                                  tuple(tried))
        return Interpretation("unclear", "rules", 0.0, reading.resolution, reading.correction,
                              reading.affirm, reading.unread, reading.note, tuple(tried))
