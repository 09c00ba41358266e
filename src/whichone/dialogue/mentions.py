"""Find what a free answer mentions: options of the asked question, values, places, relations.

A `Mention` is a span of the answer's tokens with what it says, before anything is
evaluated: "second from the left" is kept as words (`RankWords`) and only becomes a range
of levels relative to the candidates in play when it is applied
(`whichone.dialogue.resolve`). Overlapping mentions are settled longest first, so
"under the blue book" is one relation, not a colour and a category.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property

from whichone.dialogue import words
from whichone.dialogue.words import End
from whichone.features.colors import basic_color
from whichone.features.naming import referring_expression
from whichone.features.question import IsObject, Question, Related, ValueIn
from whichone.features.values import FeatureContext
from whichone.scene import TABLE, Scene


@dataclass(frozen=True)
class RankWords:
    """An ordered feature in words: an end, the n-th (to m-th) from it, or the K at it."""

    feature: str
    end: End
    nth: int | None = None
    to_nth: int | None = None
    count: int | None = None
    vague: bool = False
    """A bare end word ("left", "big"): for the asked feature it means that option."""


@dataclass(frozen=True)
class OptionPick:
    """An option of the asked question, by its label or by yes/no."""

    index: int


Descriptor = RankWords | OptionPick | ValueIn | Related | IsObject


@dataclass(frozen=True)
class Mention:
    """Tokens start..end of the answer say `descriptor` about `feature`."""

    start: int
    end: int
    priority: int
    feature: str
    descriptor: Descriptor
    phrase: str
    negated: bool = False

    @property
    def length(self) -> int:
        return self.end - self.start


RELATION_WORDS: dict[tuple[str, ...], str] = {
    ("under",): "under", ("underneath",): "under", ("beneath",): "under", ("below",): "under",
    ("next", "to"): "next_to", ("beside",): "next_to", ("by",): "next_to", ("near",): "next_to",
    ("alongside",): "next_to", ("on", "top", "of"): "on", ("on",): "on", ("onto",): "on",
    ("in",): "in", ("inside",): "in", ("within",): "in",
}


class Vocabulary:
    """What can be mentioned in one scene: values, colour words, named anchors."""

    def __init__(self, scene: Scene, context: FeatureContext | None = None) -> None:
        self.scene = scene
        self.context = context or FeatureContext(scene)

    @cached_property
    def values(self) -> list[tuple[str, str, list[list[str]]]]:
        """(feature, value, token forms) for every categorical value in the scene."""
        found: dict[tuple[str, str], None] = {}
        for obj in self.scene.objects:
            found[("category", obj.category)] = None
            for name, value in obj.categorical().items():
                found[(f"attr:{name}", value)] = None
        return [(f, v, words.variants(v)) for f, v in found]

    @cached_property
    def colour_values(self) -> frozenset[str]:
        return frozenset(" ".join(words.tokens(v)) for f, v, _ in self.values if f == "attr:color")

    @cached_property
    def ordinal_names(self) -> list[str]:
        return sorted({name for obj in self.scene.objects for name in obj.ordinal()})

    @cached_property
    def anchors(self) -> list[tuple[str, list[str]]]:
        """(object id, name tokens without the article) for every nameable object."""
        out = []
        for obj in self.scene.objects:
            name = referring_expression(obj, self.context)
            if name:
                toks = words.tokens(name)
                out.append((obj.id, toks[1:] if toks and toks[0] == "the" else toks))
        return out


def find_mentions(tokens: Sequence[str], vocabulary: Vocabulary, asked: Question | None) -> list[Mention]:
    """Every mention in `tokens`, overlaps settled (longest, then most specific, first)."""
    found: list[Mention] = []
    if asked is not None:
        # Only the first label said answers the question; a later one ("one of the 3 largest,
        # the smallest") speaks of what the first left, so it is read as words below.
        labels = sorted(_label_mentions(tokens, asked), key=lambda m: (m.start, -m.length))
        found.extend(labels[:1])
    found.extend(_relation_mentions(tokens, vocabulary))
    found.extend(_value_mentions(tokens, vocabulary))
    found.extend(_rank_mentions(tokens, vocabulary, asked))
    if asked is not None:
        found.extend(_yes_no_mentions(tokens, asked))
    said = [m for m in found if m.priority == 0]
    if said and _inside_a_longer_phrase(said[0], found):
        found.remove(said[0])  # "smallest" in "the 2nd smallest", "chocolate" in "the chocolate
        said = []  # bar": the longer phrase is what was said
    if said:  # what overlaps the label said, about the same feature, is that label misread
        label_span = set(range(said[0].start, said[0].end))
        found = [m for m in found if m.priority == 0 or m.feature != said[0].feature
                 or not label_span & set(range(m.start, m.end))]
    chosen: list[Mention] = []
    taken: set[int] = set()
    for mention in sorted(found, key=lambda m: (-m.length, m.priority, m.start)):
        span = set(range(mention.start, mention.end))
        if span & taken:
            continue
        taken |= span
        chosen.append(mention)
    chosen.sort(key=lambda m: m.start)
    return [_negate(m, tokens, taken) for m in chosen]


def _inside_a_longer_phrase(label: Mention, found: Sequence[Mention]) -> bool:
    """Whether an ordinal or count, or a value of the scene ("chocolate bar" around the
    label "chocolate"), about the asked feature spans the label and more: a label's words
    inside a longer name are part of that name, not the label said."""
    return any(_says_more(m) and m.feature == label.feature and m.start <= label.start
               and m.end >= label.end and m.length > label.length for m in found)


def _says_more(mention: Mention) -> bool:
    if isinstance(mention.descriptor, RankWords):
        return not mention.descriptor.vague
    return isinstance(mention.descriptor, ValueIn)


def _negate(mention: Mention, tokens: Sequence[str], taken: set[int]) -> Mention:
    if isinstance(mention.descriptor, OptionPick) and mention.priority >= 4:
        return mention  # yes/no already says which way
    for i in range(max(0, mention.start - 2), mention.start):
        if tokens[i] in words.NEGATIONS and i not in taken:
            return Mention(mention.start, mention.end, mention.priority, mention.feature,
                           mention.descriptor, mention.phrase, negated=True)
    return mention


def _phrase(tokens: Sequence[str], start: int, end: int) -> str:
    return " ".join(tokens[start:end])


def _label_mentions(tokens: Sequence[str], asked: Question) -> list[Mention]:
    out = []
    for index, option in enumerate(asked.options):
        label = words.tokens(option.label)
        if label and label[0] == "the":
            label = label[1:]
        if not label or label in (["one"], ["another"]):
            continue
        start = words.find(tokens, label)
        while start >= 0:
            end = start + len(label)
            out.append(Mention(start, end, 0, asked.feature, OptionPick(index), _phrase(tokens, start, end)))
            start = words.find(tokens, label, end)
    return out


def _relation_mentions(tokens: Sequence[str], vocabulary: Vocabulary) -> list[Mention]:
    out = []
    for object_id, name in vocabulary.anchors:
        for form in words.variants(" ".join(name)):
            at = words.find(tokens, form)
            while at >= 0:
                end = at + len(form)
                before = at - 1 if at > 0 and tokens[at - 1] == "the" else at
                for phrase, relation in RELATION_WORDS.items():
                    start = before - len(phrase)
                    if start >= 0 and tuple(tokens[start:before]) == phrase:
                        out.append(_relation(relation, object_id, start, end, tokens))
                        break
                at = words.find(tokens, form, end)
    if words.find(tokens, ["on", "the", "table"]) >= 0:
        at = words.find(tokens, ["on", "the", "table"])
        out.append(Mention(at, at + 3, 1, "support", ValueIn("support", (TABLE,)), "on the table"))
    return out


def _relation(relation: str, anchor: str, start: int, end: int, tokens: Sequence[str]) -> Mention:
    phrase = _phrase(tokens, start, end)
    if relation in ("under", "next_to"):
        return Mention(start, end, 1, f"{relation}:{anchor}",
                       Related(relation=relation, anchor=anchor, holds=True), phrase)  # type: ignore[arg-type]
    return Mention(start, end, 1, "support", ValueIn("support", (f"{relation}:{anchor}",)), phrase)


def _value_mentions(tokens: Sequence[str], vocabulary: Vocabulary) -> list[Mention]:
    out = []
    for feature, value, forms in vocabulary.values:
        for form in forms:
            at = words.find(tokens, form)
            while at >= 0:
                end = at + len(form)
                out.append(Mention(at, end, 2, feature, ValueIn(feature, (value,)), _phrase(tokens, at, end)))
                at = words.find(tokens, form, end)
    known = vocabulary.colour_values
    for i, token in enumerate(tokens):
        if token in known:
            continue
        basic = basic_color(token)
        if basic is not None:
            out.append(Mention(i, i + 1, 3, "basic_color", ValueIn("basic_color", (basic,)), token))
    return out


def _rank_mentions(tokens: Sequence[str], vocabulary: Vocabulary, asked: Question | None) -> list[Mention]:
    """Each end word widened over its counts and ordinals, and also bare (used when the
    widened span overlaps a longer mention)."""
    out: list[Mention] = []
    for mention in _widened_rank_mentions(tokens, vocabulary, asked):
        out.append(mention)
        descriptor = mention.descriptor
        if isinstance(descriptor, RankWords) and not descriptor.vague:
            name = descriptor.feature.partition(":")[2]
            heads = {**words.AXIS_WORDS.get(descriptor.feature, {}),
                     **words.ORDINAL_ATTRIBUTE_WORDS.get(name, {})}
            for i in range(mention.start, mention.end):
                if tokens[i] in heads or tokens[i] in words.MIDDLE_WORDS:
                    bare = RankWords(descriptor.feature, descriptor.end, vague=True)
                    out.append(Mention(i, i + 1, 5, descriptor.feature, bare, tokens[i]))
    return out


def _widened_rank_mentions(
    tokens: Sequence[str], vocabulary: Vocabulary, asked: Question | None
) -> list[Mention]:
    out: list[Mention] = []
    for phrase, (feature, end) in words.PHRASES.items():
        at = words.find(tokens, list(phrase))
        if at >= 0:
            out.append(_ranked(tokens, at, at + len(phrase), feature, end))
    for i, token in enumerate(tokens):
        for feature, table in words.AXIS_WORDS.items():
            if token in table:
                out.append(_ranked(tokens, i, i + 1, feature, table[token]))
        for name in vocabulary.ordinal_names:
            table = words.ORDINAL_ATTRIBUTE_WORDS.get(name, {})
            if token in table:
                out.append(_ranked(tokens, i, i + 1, f"ordinal:{name}", table[token]))
            elif token in words.GENERIC_ORDINAL_WORDS and i + 1 < len(tokens) and tokens[i + 1] == name:
                mention = _ranked(tokens, i, i + 2, f"ordinal:{name}", words.GENERIC_ORDINAL_WORDS[token])
                out.append(mention)
        if token in words.MIDDLE_WORDS:
            middle = _middle_feature(tokens, i, asked, vocabulary.ordinal_names)
            if middle is not None:
                out.append(_ranked(tokens, i, i + 1, middle, "middle"))
    return out


def _middle_feature(
    tokens: Sequence[str], i: int, asked: Question | None, ordinal_names: Sequence[str]
) -> str | None:
    """Which feature a "middle" speaks of: a level noun or attribute near it ("middle row",
    "the middle 2 by size"), else the asked one."""
    for j in (i + 1, i + 2, i - 1, i + 3):
        if 0 <= j < len(tokens) and tokens[j] in words.LEVEL_NOUNS:
            return words.LEVEL_NOUNS[tokens[j]]
        if 0 <= j < len(tokens) and tokens[j] in ordinal_names:
            return f"ordinal:{tokens[j]}"
        if 0 <= j < len(tokens) and tokens[j].endswith("s") and tokens[j][:-1] in ordinal_names:
            return f"ordinal:{tokens[j][:-1]}"  # "the middle 2 sizes"
    if asked is not None and (asked.feature in ("axis:x", "axis:y", "layer") or
                              asked.feature.startswith("ordinal:")):
        return asked.feature
    return None


def _ranked(tokens: Sequence[str], start: int, end: int, feature: str, side: End) -> Mention:
    """Widen the mention around its end word with counts and ordinals.

    Forms: "2nd (row) from the front", "2nd largest", "2nd to 4th (or 2nd or 3rd) from the left",
    "rows 2 to 4 from the front", "(one of) the 2 on the left", "the 2 back rows",
    "the 3 smallest", "the middle 3 (rows)", and the bare word.
    """
    nth = to_nth = count = None
    first = start
    # Look back over "from the", an optional level noun, and the ordinal(s).
    j = start
    if j > 0 and tokens[j - 1] == "the":
        j -= 1
    if j > 0 and tokens[j - 1] in ("on", "at", "to", "from", "of"):
        via = tokens[j - 1]
        j -= 1
        if via == "from":
            if j > 0 and words.LEVEL_NOUNS.get(tokens[j - 1]) == feature:
                j -= 1
            n = words.ordinal_value(tokens[j - 1]) if j > 0 else None
            if n is not None:
                nth, first = n, j - 1
                if first >= 2 and tokens[first - 1] in ("to", "or"):
                    lo = _number(tokens[first - 2])
                    if lo is not None:
                        nth, to_nth, first = lo, n, first - 2
                        if first > 0 and words.LEVEL_NOUNS.get(tokens[first - 1]) == feature:
                            first -= 1
            elif j >= 3 and tokens[j - 2] in ("to", "or"):
                lo, hi = _number(tokens[j - 3]), _number(tokens[j - 1])
                if lo is not None and hi is not None:
                    nth, to_nth, first = lo, hi, j - 3
                    if first > 0 and words.LEVEL_NOUNS.get(tokens[first - 1]) == feature:
                        first -= 1
        elif via in ("on", "at") and j > 0 and words.number_value(tokens[j - 1]) is not None:
            count, first = words.number_value(tokens[j - 1]), j - 1
    if nth is None and count is None and start > 0 and side != "middle":
        n = words.ordinal_value(tokens[start - 1])
        k = words.number_value(tokens[start - 1])
        if n is not None:
            nth, first = n, start - 1
            if start >= 3 and tokens[start - 2] in ("to", "or"):
                lo = words.ordinal_value(tokens[start - 3])
                if lo is not None:
                    nth, to_nth, first = lo, n, start - 3
        elif k is not None:
            count, first = k, start - 1
    last = end
    if side == "middle" and end < len(tokens) and words.number_value(tokens[end]) is not None:
        count, last = words.number_value(tokens[end]), end + 1
    if last < len(tokens) and words.LEVEL_NOUNS.get(tokens[last]) == feature:
        last += 1
    elif feature.startswith("ordinal:"):
        last += _value_noun(tokens, last, feature)
    vague = nth is None and count is None
    descriptor = RankWords(feature, side, nth=nth, to_nth=to_nth, count=count, vague=vague)
    return Mention(first, last, 2 if not vague else 3, feature, descriptor, _phrase(tokens, first, last))


def _value_noun(tokens: Sequence[str], at: int, feature: str) -> int:
    """How many tokens at `at` name the value itself ("size", "sizes"): part of the rank, so
    that "the 2nd smallest size" is not the label "the smallest size" inside it."""
    noun = words.tokens(feature.partition(":")[2].replace("_", " "))
    if not noun:
        return 0
    said = list(tokens[at:at + len(noun)])
    return len(noun) if said in (noun, [*noun[:-1], noun[-1] + "s"]) else 0


def _number(token: str) -> int | None:
    value = words.ordinal_value(token)
    return value if value is not None else words.number_value(token)


def _yes_no_mentions(tokens: Sequence[str], asked: Question) -> list[Mention]:
    flags = [getattr(o.meaning, "holds", None) for o in asked.options]
    if len(flags) != 2 or None in flags:
        return []
    yes_index = flags.index(True)
    out = []
    for table, index in ((words.NO, 1 - yes_index), (words.YES, yes_index)):
        for phrase in table:
            at = words.find(tokens, list(phrase))
            if at >= 0:
                out.append(Mention(at, at + len(phrase), 4, asked.feature, OptionPick(index),
                                   " ".join(phrase)))
    return out


def find_phrase(tokens: Sequence[str], table: Sequence[tuple[str, ...]]) -> tuple[int, int] | None:
    """The first (longest at a place) phrase of `table` in `tokens`, as a span."""
    best: tuple[int, int] | None = None
    for phrase in table:
        at = words.find(tokens, list(phrase))
        if at >= 0 and (best is None or at < best[0] or (at == best[0] and at + len(phrase) > best[1])):
            best = (at, at + len(phrase))
    return best
