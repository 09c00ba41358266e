"""Which WordNet sense a tabletop word has, and what WordNet's hypernyms and glosses say of
it: the first artifact or food sense decides, the other senses only raise doubts."""

from __future__ import annotations

from whichone.language.grounding.object_words import Verdict
from whichone.language.lexicon import word_forms
from whichone.language.wordnet import Sense, WordNet

DOMAIN_LEXNAMES = ("noun.artifact", "noun.food", "noun.object", "noun.substance")
"""Where the sense of a tabletop category is looked for first ('plum' the fruit, not the tree)."""
LIVING_LEXNAMES = ("noun.plant", "noun.animal")
REQUEST_LEXNAMES = frozenset((*DOMAIN_LEXNAMES, *LIVING_LEXNAMES, "noun.Tops"))
"""Senses of a request noun that may name a kind of tabletop thing."""



def wordnet_verdict(
    wordnet: WordNet, senses: tuple[Sense, ...], wanted: set[str], wanted_keys: frozenset[str], backed: bool
) -> Verdict:
    """Yes when the first sense is a kind of what is wanted; no only when WordNet leaves no
    doubt. A word's other senses ('lime' the fruit after 'lime' the mineral) and a gloss
    whose genus names what is wanted ('lantern: light in a ... case') are
    doubts: the object stays, unsure, rather than being left out on a wrong sense. A
    compound judged by its head is no kind of it when no sense of its head is."""
    if wordnet.closure(senses[0].name) & wanted:
        return Verdict(True, "wordnet")
    if any(wordnet.closure(s.name) & wanted for s in senses[1:]):
        return Verdict.unknown()
    if backed:  # no sense of the head is one, and a modifier only narrows it
        return Verdict(False, "wordnet")
    if gloss_genus(wordnet.definition(senses[0].name)) & wanted_keys:
        return Verdict.unknown()
    return Verdict(False, "wordnet")


GLOSS_STOPS = frozenset(("in", "of", "for", "with", "that", "which", "used", "having", "made", "from", "to",
                         "on", "by", "as", "consisting", "containing", "usually", "especially", ";", ","))
"""Words after which a WordNet gloss stops naming what kind of thing it is."""


def gloss_genus(gloss: str) -> frozenset[str]:
    """The genus of a gloss: its first words up to a preposition or clause ('light' of
    'light in a transparent protective case'), each in its noun forms."""
    head: list[str] = []
    for word in gloss.lower().replace(";", " ; ").replace(",", " , ").split():
        if word in GLOSS_STOPS:
            break
        head.append(word)
    return frozenset(form for word in head for form in word_forms(word))


def domain_senses(wordnet: WordNet, phrase: str) -> tuple[Sense, ...]:
    """Every artifact/food/object/substance sense of `phrase`, the one `domain_sense` picks
    first; its plant and animal senses only when it has no other."""
    first = domain_sense(wordnet, phrase)
    if first is None:
        return ()
    senses = wordnet.senses(phrase) or wordnet.senses(phrase.replace("-", " "))
    group = DOMAIN_LEXNAMES if first.lexname in DOMAIN_LEXNAMES else LIVING_LEXNAMES
    return (first, *(s for s in senses if s.lexname in group and s != first))


def head_senses(wordnet: WordNet, phrase: str) -> tuple[Sense, ...]:
    """For a compound WordNet lacks, its head's artifact and food senses, the one its
    modifier is a kind of first: a 'bread roll' is the roll that is bread, not a film roll;
    then those of the modifier's own domain: a 'diaper cream' is the cream that is a thing
    (a toiletry), not the cream of milk."""
    parts = phrase.lower().replace("-", " ").split()
    if len(parts) < 2 or wordnet.knows(phrase):
        return ()
    senses = tuple(s for s in wordnet.senses(parts[-1]) if s.lexname in DOMAIN_LEXNAMES)
    modifier_senses = wordnet.senses(" ".join(parts[:-1]))
    modifier = {s.name for s in modifier_senses}
    kin = tuple(s for s in senses if wordnet.closure(s.name) & modifier)
    domain = _modifier_domain(modifier_senses)
    same = tuple(s for s in senses if s.lexname == domain and s not in kin)
    return (*kin, *same, *(s for s in senses if s not in kin and s not in same))


def _modifier_domain(senses: tuple[Sense, ...]) -> str | None:
    """The domain a modifier's first sense gives its compound: a thing's ('diaper') gives
    things, a food's gives food; a body part's ('hand', 'face') gives things, what is put
    on the body being a toiletry, not a food. None where its first sense is neither."""
    if not senses or senses[0].lexname not in (*DOMAIN_LEXNAMES, "noun.body"):
        return None
    return "noun.artifact" if senses[0].lexname == "noun.body" else senses[0].lexname


def head_sense(wordnet: WordNet, phrase: str) -> Sense | None:
    """For a compound WordNet lacks ('wall anchors', 'chili flakes'), its head's sense, when
    that is an artifact or food: a modifier narrows a thing, it does not change what it is.
    Living senses are not taken ('gummy worms' are no worms)."""
    senses = head_senses(wordnet, phrase)
    return senses[0] if senses else None


def domain_sense(wordnet: WordNet, phrase: str) -> Sense | None:
    """The first artifact/food/object/substance sense of `phrase`, else its first plant/animal one."""
    senses = wordnet.senses(phrase) or (wordnet.senses(phrase.replace("-", " ")) if "-" in phrase else ())
    for group in (DOMAIN_LEXNAMES, LIVING_LEXNAMES):
        for sense in senses:
            if sense.lexname in group:
                return sense
    return None
