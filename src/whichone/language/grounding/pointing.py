"""Clauses that point back at a thing another clause names: 'that plate's got the raw meat on
it, bring it over', 'I set that Red Bull down somewhere, can I have it back?'. The clause beside
the pointer ('bring it', 'have it back') says which thing; what it says of the thing describes it."""

from __future__ import annotations

from whichone.language.grounding import clauses
from whichone.language.grounding.wordlists import words as word_list
from whichone.language.lexicon import DETERMINERS, tokens

SPEAKER_SUBJECTS = frozenset(("i", "we"))
DONE_ADVERBS = word_list("done_adverbs")
"""'I just set', 'I already poured', 'I accidentally knocked': how or when the speaker did it."""
DONE_AUX = frozenset(("'ve", "have", "had", "'d", "was", "were"))
DEFINITES = frozenset(("the", "that", "this", "these", "those", "my", "our", "your"))
"""What names a thing already known ('that Red Bull', 'my mug'); 'a button' is a new one, 'his
weight' a person's."""


def pointed_subjects(found: list[clauses.Clause]) -> list[clauses.Clause]:
    """'that plate's got the raw meat on it, bring it over', 'that coffee's mine, can you
    pass it?': where a clause points back ('bring it'), the thing is the subject of the
    statement beside it, and what the statement says of it describes it; what the speaker
    says they did to a thing ('I just used that toothbrush') names it."""
    if not any(c.role == "reference" for c in found):
        return found
    out = []
    for i, clause in enumerate(found):
        before_pointer = i + 1 < len(found) and found[i + 1].role == "reference"  # 'it' points back
        talk = clause.role in ("asks", "states")
        said = _as_described(tokens(clause.text)) if before_pointer and talk else None
        if said is None and talk:
            said = _done_to(tokens(clause.text))
        out.append(clauses.Clause(" ".join(said), "asks") if said else clause)
    return out


def _as_described(words: list[str]) -> list[str] | None:
    """['that', 'plate', "'s", 'got', 'meat', ...] -> ['that', 'plate', 'with', 'meat', ...];
    a possessive predicate ('is mine') says nothing the scene shows."""
    if len(words) < 3 or words[0] not in POINTING_DETERMINERS:
        return None
    at = next((j for j in range(2, len(words)) if words[j] in STATEMENT_VERBS), -1)
    if at < 0 or any(w in STATEMENT_VERBS or w in DETERMINERS for w in words[1:at]):
        return None
    subject, rest = words[:at], words[at + 1 :]
    if rest[:1] == ["got"]:
        rest = rest[1:]
    if not rest or rest[0] in OWNERS:
        return subject
    if words[at] in {"has", "have"} or words[at + 1 : at + 2] == ["got"]:
        return [*subject, "with", *rest]
    return [*subject, "that", "is", *rest]


POINTING_DETERMINERS = frozenset(("that", "this", "these", "those", "the", "my", "your"))
STATEMENT_VERBS = frozenset(("'s", "is", "are", "'re", "has", "have", "was", "were"))
OWNERS = frozenset(("mine", "yours", "his", "hers", "ours", "theirs"))


def _done_to(words: list[str]) -> list[str] | None:
    """['i', 'set', 'that', 'red', 'bull', 'down'] -> ['that', 'red', 'bull', 'down']: what the
    speaker says they did to a thing named by a definite determiner and a noun is that thing."""
    if len(words) < 4 or words[0] not in SPEAKER_SUBJECTS:
        return None
    at = 1
    while at < len(words) and (words[at] in DONE_ADVERBS or words[at] in DONE_AUX):
        at += 1
    verb = at
    at += 1
    if verb >= len(words) or words[verb] in DETERMINERS or at + 1 >= len(words):
        return None
    if words[at] in DEFINITES and words[at + 1] not in DETERMINERS:
        return words[at:]
    return None
