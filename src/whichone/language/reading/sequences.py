"""Values listed along an arrangement: "from the bottom up: red, white, red", "blue, blue,
orange, from left to right", "two blue, a black and a red", "navy at the bottom, then white".

A rule over one sentence's tagged tokens, read before the chunker (like the ordinal
predicates): a run of bare attribute words of one kind (each perhaps counted, "two blue",
or placed, "at the bottom"), joined by commas, "and", "then" or "+", with no noun after
any of them (else "red and blue cups" is a noun phrase). A run of two needs a comma,
"then" or "+", or a colon or direction before it ("grey and yellow" alone may be one
object's colours). The rule also reads the direction the sentence gives ("left to right",
"going up", "from the top down") and "the colours are" before the run. The reader gives
the values to the group the run counts out (`whichone.language.reading.rules`).

Size gradients are read here too: "from smallest to largest", "small to large",
"biggest at the bottom": each object's size is its place along the order. The runs are
`whichone.language.reading.value_runs`, the gradients `gradients`, the directions
`_data/directions.txt`; this module reads a sentence with all three.
"""

from __future__ import annotations

from whichone.language.reading.gradients import read_gradient
from whichone.language.reading.parse import Token
from whichone.language.reading.senses import wordnet
from whichone.language.reading.sequence_facts import Sequence, SequenceFacts
from whichone.language.reading.value_runs import read_runs
from whichone.language.reading.wordlists import lines

__all__ = ["Sequence", "SequenceFacts", "names_a_time", "read_sequences"]

def _at(tokens: list[Token], k: int, words: tuple[str, ...]) -> bool:
    return all(k + j < len(tokens) and tokens[k + j].text == x for j, x in enumerate(words))


_DIRECTIONS: dict[str, list[tuple[bool, tuple[str, ...]]]] = {}
for _line in lines("directions"):
    _way, _, _said = _line.partition(" ")
    _phrase = tuple(_said.split())
    _DIRECTIONS.setdefault(_phrase[0], []).append((_way == "backward", _phrase))


def _direction(tokens: list[Token], facts: SequenceFacts) -> None:
    """The first direction phrase of the sentence: its tokens are used, `backward` set."""
    for k in range(len(tokens)):
        for backward, phrase in _DIRECTIONS.get(tokens[k].text, ()):
            if _at(tokens, k, phrase):
                facts.backward = backward
                lead = k > 0 and tokens[k - 1].text in ("going", "running", "counting", "reading")
                facts.used.update(range(k - lead, k + len(phrase)))
                return


def read_sequences(tokens: list[Token], taken: set[int] | frozenset[int] = frozenset()) -> SequenceFacts:
    """The value runs and size gradient of one sentence, leaving alone the tokens in `taken`
    (read by another rule); the token indices read here are in `used`."""
    facts = SequenceFacts(used=set(taken))
    read_gradient(tokens, facts)
    _runs_with_direction(tokens, facts)
    facts.used -= set(taken)
    return facts


def _runs_with_direction(tokens: list[Token], facts: SequenceFacts) -> None:
    probe = SequenceFacts(used=set(facts.used))
    _direction(tokens, probe)
    direction = probe.used - facts.used
    facts.backward = probe.backward
    facts.used |= direction
    read_runs(tokens, facts)
    if not facts.runs and not facts.gradient:
        facts.used -= direction
        facts.backward = None


def names_a_time(word: str) -> bool:
    """Whether WordNet's first sense of `word` is a time ('Christmas', 'Monday'): such a capital
    before a noun names a season or a day, not a brand."""
    net = wordnet()
    senses = net.senses(word.lower()) if net is not None else ()
    return bool(senses) and senses[0].lexname == "noun.time"
