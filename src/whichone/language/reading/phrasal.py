"""States said in several words ("half full", "face down", "switched on", "not lit"), read
as one adjective before the chunker sees the sentence.

`_data/state_phrases.txt` lists the phrases and the state each gives; "not" before a state
with an opposite (`_data/antonyms.txt`: lit, unlit) gives the opposite. The merged token
spans the words it replaces, so messages still quote the description.
"""

from __future__ import annotations

from dataclasses import replace
from functools import cache

from whichone.language.reading import words as w
from whichone.language.reading.parse import Token
from whichone.language.reading.wordlists import lines, pairs


@cache
def state_phrases() -> dict[tuple[str, ...], str]:
    """Phrase words -> the state they say, longest first."""
    out: dict[tuple[str, ...], str] = {}
    for line in lines("state_phrases"):
        phrase, _, value = line.partition("=")
        out[tuple(phrase.split())] = " ".join(value.split())
    return dict(sorted(out.items(), key=lambda item: -len(item[0])))


@cache
def state_values() -> dict[str, str]:
    """A state phrase as written ('switched on') -> the state it says ('on'), for `words.attribute_of`."""
    return {" ".join(phrase): value for phrase, value in state_phrases().items()}


def _match(tokens: list[Token], k: int) -> tuple[int, str] | None:
    """(words used, state) of a state phrase at `k`, or None."""
    for phrase, value in state_phrases().items():
        if tuple(t.text for t in tokens[k : k + len(phrase)]) == phrase:
            return len(phrase), value
    if tokens[k].text == "not" and k + 1 < len(tokens):
        following = tokens[k + 1].text
        opposite = pairs("antonyms").get(following)
        attribute = w.attribute_of(following)
        if opposite is not None and attribute is not None and attribute[0] == "state" \
                and (k == 0 or tokens[k - 1].text not in ("is", "are", "was", "were")):  # fmt: skip
            return 2, opposite  # "candle (not lit)"; "... are not" is the ordinal rule's
    return None


def merge_states(tokens: list[Token]) -> list[Token]:
    """`tokens` with each state phrase as one adjective token."""
    out: list[Token] = []
    moved: dict[int, int] = {}
    k = 0
    while k < len(tokens):
        found = _match(tokens, k)
        if found is None:
            moved[k] = len(out)
            out.append(tokens[k])
            k += 1
            continue
        n, value = found
        text = " ".join(t.text for t in tokens[k : k + n]) if value in state_values().values() else value
        for j in range(k, k + n):
            moved[j] = len(out)
        first, last = tokens[k], tokens[k + n - 1]
        out.append(replace(first, text=text, end=last.end, pos="ADJ", tag="JJ", lemma=text, dep="amod"))
        k += n
    if len(out) == len(tokens):
        return tokens
    return [replace(t, head=moved.get(t.head, -1)) for t in out]
