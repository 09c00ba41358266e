"""Size gradients: "from smallest to largest", "small to large", "biggest at the bottom (and each
one smaller going up)": each object's size is its place along the order."""

from __future__ import annotations

from whichone.language.reading.parse import Token
from whichone.language.reading.sequence_facts import SequenceFacts
from whichone.language.reading.value_runs import END_PLACES, PLACE_PREPS, START_PLACES

_SMALL = frozenset({"smallest", "small", "shortest", "short", "thinnest", "narrowest", "lowest", "least"})
_AFTER_COMPARATIVE = frozenset({"than", "the", "one", "below", "above", "it", "under", "beneath", "going", "up",
                                "down"})
_LARGE = frozenset({"largest", "large", "biggest", "big", "tallest", "tall", "widest", "longest", "highest"})


def read_gradient(tokens: list[Token], facts: SequenceFacts) -> None:
    """'from smallest to largest', 'small to large', 'biggest at the bottom', 'largest on the left'."""
    for k, token in enumerate(tokens):
        word = token.text
        if word not in _SMALL and word not in _LARGE:
            continue
        grows = 1 if word in _SMALL else -1
        j = k + 1 + (k + 1 < len(tokens) and tokens[k + 1].text in ("one", "ones"))
        j, place = _place_after(tokens, j)
        if j + 1 < len(tokens) and tokens[j].text == "to":
            m = j + 1 + (tokens[j + 1].text == "the")
            other = tokens[m].text if m < len(tokens) else ""
            if (grows == 1 and other in _LARGE) or (grows == -1 and other in _SMALL):
                end, _ = _place_after(tokens, m + 1 + (m + 1 < len(tokens) and tokens[m + 1].text == "one"))
                start = k - 1 if k > 0 and tokens[k - 1].text in ("from", "the") else k
                start = start - 1 if start > 0 and tokens[start - 1].text == "from" else start
                facts.gradient = -grows if place in END_PLACES else grows
                facts.used.update(range(start, end))
                facts.gradient_span = (tokens[start].start, tokens[end - 1].end)
                return
        if place is not None and word.endswith("est"):  # "biggest at the bottom"
            facts.gradient = -grows if place in END_PLACES else grows
            start = k - 1 if k > 0 and tokens[k - 1].text == "the" else k
            facts.used.update(range(start, j))
            facts.gradient_span = (tokens[start].start, tokens[j - 1].end)
            _each_smaller(tokens, j, facts)
            return


def _place_after(tokens: list[Token], j: int) -> tuple[int, str | None]:
    if j < len(tokens) and tokens[j].text in PLACE_PREPS:
        m = j + 1 + (j + 1 < len(tokens) and tokens[j + 1].text == "the")
        if m < len(tokens) and tokens[m].text in START_PLACES | END_PLACES:
            return m + 1, tokens[m].text
    return j, None


def _each_smaller(tokens: list[Token], j: int, facts: SequenceFacts) -> None:
    """'... and each one smaller (than the one below it) (going up)': said of the same gradient."""
    for k in range(j, min(len(tokens), j + 12)):
        if tokens[k].text in ("smaller", "larger", "bigger", "shorter", "taller"):
            end = k + 1
            while end < len(tokens) and tokens[end].text in _AFTER_COMPARATIVE:
                end += 1
            start = k - 1 if tokens[k - 1].text == "one" else k
            start = start - 1 if tokens[start - 1].text == "each" else start
            start = start - 1 if tokens[start - 1].text == "and" else start
            facts.used.update(range(start, end))
            return
