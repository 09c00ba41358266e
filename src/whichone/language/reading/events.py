"""Noun phrases that say what happened, not what is on the table.

A noun phrase whose head noun is the subject of a verb in the past tense that places
nothing ("once the dishwasher finished", "the dog dug up the lawn", "his van broke
down") tells a story: its thing is not on the table. Verbs that say where or how a
thing is (`_data/placing_verbs.txt`: "a cup stood by the jug", "a bowl held three
plums") keep their subject a thing.
"""

from __future__ import annotations

from whichone.language.reading.parse import Token
from whichone.language.reading.wordlists import words


def tells_a_story(sentence: list[Token], span: tuple[int, int]) -> bool:
    """Whether the noun phrase at character `span` of `sentence` is the subject of a past action."""
    nouns = [t for t in sentence if span[0] <= t.start and t.end <= span[1] and t.pos in ("NOUN", "PROPN")]
    if not nouns:
        return False
    head = nouns[-1]
    if head.dep != "nsubj" or not 0 <= head.head < len(sentence):
        return False
    verb = sentence[head.head]
    if _comma_participle(sentence, head, verb):
        return False
    if verb.pos != "VERB" or (verb.lemma or verb.text) in words("placing_verbs"):
        return False
    return verb.tag == "VBD" or any(
        t.head == head.head and t.dep == "aux" and t.text in _PAST_AUXILIARIES for t in sentence
    )  # "his alarm didn't go off", "the kettle had boiled"


_PAST_AUXILIARIES = frozenset({"did", "had", "'d"})


def _comma_participle(sentence: list[Token], head: Token, verb: Token) -> bool:
    """'Laptop, closed.', 'The kettle, unplugged', 'a stapler, arm raised': no comma parts a subject
    from its verb, so a participle after a comma (and a bare noun: an absolute phrase) says how the
    thing is, not what it did."""
    at = sentence.index(verb)
    between = sentence[sentence.index(head) + 1 : at]
    ends = at + 1 == len(sentence) or sentence[at + 1].text in (",", ";")
    absolute = bool(between) and between[0].text == "," and all(t.pos == "NOUN" for t in between[1:])
    return absolute and verb.tag in ("VBD", "VBN") and ends  # "a stapler, arm raised": the arm's
