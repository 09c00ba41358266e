"""Answers that count: "the second one", "the 2nd", "number three", "the last one".

The mention finder reads ordinals that say where they count from ("third from the left").
Here are the ones that do not, read relative to the asked question:

- When a position is asked (left-right, front-back, layer), "the n-th" may mean the n-th
  option as listed or the n-th along the asked feature (from the left, the front, the
  bottom; "the last" from the other end). The answer picks an option only when both
  readings agree: the n-th along the feature lies inside the n-th option. Otherwise it
  is not guessed; the reply says what it could mean.
- "the second row" (a level noun of another feature) is the second row from the front,
  whatever was asked.
- When anything else with listed options is asked (a colour, a category, a size),
  "the n-th" is the n-th option as listed; so is "option n" for any question.
- "the second one from the right" is the second from the right.

Every reading is a `Mention`, as the mention finder makes them, so it goes through the
same resolution; the tokens it covers are not reported as unread.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

from whichone.dialogue import words
from whichone.dialogue.mentions import Mention, OptionPick, RankWords
from whichone.dialogue.resolve import rank_meaning
from whichone.dialogue.words import End
from whichone.features.question import Question, select
from whichone.features.values import FeatureContext
from whichone.scene import SceneObject

POSITIONAL = ("axis:x", "axis:y", "layer")
LISTED = ("category", "attr:", "basic_color", "ordinal:")
"""Features whose options a person may count as listed ("the second one": green)."""


@dataclass(frozen=True)
class OrdinalReading:
    """The mentions read from ordinals, the tokens they cover, and why one was not read."""

    mentions: tuple[Mention, ...] = ()
    covered: frozenset[int] = frozenset()
    note: str = ""


@dataclass(frozen=True)
class _Count:
    start: int
    end: int  # past the last token of the count and its noun
    nth: int
    side: End  # "low": from the start (the first); "high": from the end (the last)
    option_only: bool = False  # "option 2": the listed option, nothing else
    noun_feature: str | None = None  # "the second row": axis:y


def read_ordinals(tokens: Sequence[str], asked: Question | None, in_play: Sequence[SceneObject],
                  context: FeatureContext, taken: Sequence[Mention],
                  typed: Sequence[str] | None = None) -> OrdinalReading:
    """Read the counting words no mention in `taken` covers. `typed`: the word typed for
    each token, so that a note quotes the person ("second", not "2nd")."""
    shown = list(typed) if typed is not None and len(typed) == len(tokens) else list(tokens)
    covered_by = {i for m in taken for i in range(m.start, m.end)}
    mentions: list[Mention] = []
    covered: set[int] = set()
    for idiom in words.COUNT_IDIOMS:  # "first of all" counts nothing: neither read nor unread
        at = words.find(tokens, idiom)
        while at >= 0:
            covered |= set(range(at, at + len(idiom)))
            at = words.find(tokens, idiom, at + len(idiom))
    covered_by |= covered
    notes: list[str] = []
    i = 0
    while i < len(tokens):
        count = None if i in covered_by else _count_at(tokens, i)
        if count is None:
            i += 1
            continue
        phrase = " ".join(dict.fromkeys(shown[count.start:count.end]))
        made, end, note = _reading(count, tokens, asked, in_play, context, phrase)
        span = set(range(count.start, end))
        overlapped = [m for m in taken if set(range(m.start, m.end)) & span]
        if made is not None and not all(set(range(m.start, m.end)) <= span for m in overlapped):
            made, note = None, ""  # it would cut through a longer mention: leave that one
        if made is not None:
            negated = any(tokens[j] in words.NEGATIONS for j in range(max(0, made.start - 2), made.start))
            mentions.append(replace(made, negated=True) if negated else made)
        if note:
            notes.append(note)
        covered |= span
        i = end
    return OrdinalReading(tuple(mentions), frozenset(covered), "; ".join(notes))


def _count_at(tokens: Sequence[str], i: int) -> _Count | None:
    """A count that starts at token i, with the noun after it ("one", "row", "cup")."""
    token = tokens[i]
    nxt = tokens[i + 1] if i + 1 < len(tokens) else ""
    count: _Count | None = None
    if token in words.OPTION_NOUNS and _number(nxt) is not None:
        return _Count(i, i + 2, _number(nxt) or 0, "low", option_only=True)
    if token in words.NUMBER_NOUNS and words.number_value(nxt) is not None:
        count = _Count(i, i + 2, words.number_value(nxt) or 0, "low")
    elif token in words.LAST_WORDS:
        count = _Count(i, i + 1, words.LAST_WORDS[token], "high")
    elif token == "next" and nxt == "to" and i + 2 < len(tokens) and tokens[i + 2] in words.LAST_WORDS:
        count = _Count(i, i + 3, 2, "high")
    elif words.ordinal_value(token) is not None:
        n = words.ordinal_value(token) or 0
        if nxt in words.LAST_WORDS:  # "second last"
            count = _Count(i, i + 2, n, "high")
        elif nxt == "to" and i + 2 < len(tokens) and tokens[i + 2] in words.LAST_WORDS:  # "second to last"
            count = _Count(i, i + 3, n, "high")
        elif nxt in ("to", "or", "and") or (nxt and words.ordinal_value(nxt) is not None):
            return None  # a range ("second to fourth"): not a single count
        else:
            count = _Count(i, i + 1, n, "low")
    if count is None or count.nth < 1:
        return None
    after = tokens[count.end] if count.end < len(tokens) else ""
    if after in words.SIDE_NOUNS:
        return _Count(count.start, count.end + 1, count.nth, count.side)
    if after in words.LEVEL_NOUNS:
        return _Count(count.start, count.end + 1, count.nth, count.side, noun_feature=words.LEVEL_NOUNS[after])
    return count


def _number(token: str) -> int | None:
    value = words.ordinal_value(token)
    return value if value is not None else words.number_value(token)


def _reading(count: _Count, tokens: Sequence[str], asked: Question | None, in_play: Sequence[SceneObject],
             context: FeatureContext, phrase: str) -> tuple[Mention | None, int, str]:
    """The mention a count makes, the token it reads up to, and a note when it is not read."""
    end = count.end
    if count.option_only:
        return _listed(count, asked, phrase, end)
    origin = _origin(tokens, end)
    if origin is not None:  # "the second one from the right"
        axis, side, end = origin
        descriptor = RankWords(axis, side, nth=count.nth)
        return Mention(count.start, end, 2, axis, descriptor, phrase), end, ""
    named = count.noun_feature or (asked.feature if asked is not None else None)
    if named is None:
        return None, end, ""
    feature = named
    if feature in POSITIONAL and (asked is None or feature != asked.feature):
        descriptor = RankWords(feature, count.side, nth=count.nth)
        return Mention(count.start, end, 2, feature, descriptor, phrase), end, ""
    if asked is None:
        return None, end, ""
    if feature in POSITIONAL:
        return _positional(count, asked, in_play, context, phrase, end)
    if feature.startswith(LISTED):
        return _listed(count, asked, phrase, end)
    return None, end, ""


def _origin(tokens: Sequence[str], end: int) -> tuple[str, End, int] | None:
    """ "from the left" (or "from the top layer") right after a count, or after the count
    and one word ("the fifth cup from the left"): feature, side, end."""
    j = end
    if j + 1 < len(tokens) and tokens[j] != "from" and tokens[j + 1] == "from":
        j += 1
    if j < len(tokens) and tokens[j] == "from":
        j += 1
        if j < len(tokens) and tokens[j] == "the":
            j += 1
        if j < len(tokens):
            for feature, table in words.AXIS_WORDS.items():
                if tokens[j] in table:
                    last = j + 1
                    if last < len(tokens) and words.LEVEL_NOUNS.get(tokens[last]) == feature:
                        last += 1
                    return feature, table[tokens[j]], last
    return None


def _listed(count: _Count, asked: Question | None, phrase: str, end: int) -> tuple[Mention | None, int, str]:
    """The n-th option as listed (the last: the last listed)."""
    if asked is None:
        return None, end, ""
    total = len(asked.options)
    if count.nth > total:
        return None, end, f"{phrase!r}: there are only {total} options"
    index = count.nth - 1 if count.side == "low" else total - count.nth
    return Mention(count.start, end, 0, asked.feature, OptionPick(index), phrase), end, ""


def _positional(count: _Count, asked: Question, in_play: Sequence[SceneObject], context: FeatureContext,
                phrase: str, end: int) -> tuple[Mention | None, int, str]:
    """Both readings of a count when a position is asked; an option only when they agree."""
    meaning = rank_meaning(RankWords(asked.feature, count.side, nth=count.nth), in_play, context)
    along = select(meaning, in_play, context) if meaning is not None else frozenset()
    total = len(asked.options)
    listed = None
    if count.nth <= total:
        listed = count.nth - 1 if count.side == "low" else total - count.nth
    holding = [i for i, option in enumerate(asked.options) if along and along <= option.members]
    if listed is not None and holding == [listed]:
        return Mention(count.start, end, 0, asked.feature, OptionPick(listed), phrase), end, ""
    if listed is None and len(holding) == 1:
        return Mention(count.start, end, 0, asked.feature, OptionPick(holding[0]), phrase), end, ""
    if listed is None and not along:
        return None, end, f"{phrase!r}: there are not that many"
    counted = f"{asked.options[holding[0]].label!r} counting along" if len(holding) == 1 else "no single option"
    as_listed = repr(asked.options[listed].label) if listed is not None else "no option"
    return None, end, f"{phrase!r} could be {as_listed} as listed or {counted}"
