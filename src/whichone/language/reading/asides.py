"""Noun phrases that name a part or a picture, not a thing of its own: an absolute phrase
('drill on its side, battery attached'), a picture on a thing ('a mug with a fox printed on
it'), and the parts that come off their thing and so are things when said alone ('three
shipping labels'). Pure tests over a phrase, its span and its sentence."""

from __future__ import annotations

from whichone.language.reading import words as w
from whichone.language.reading.chunk_types import NounPhrase
from whichone.language.reading.parse import Token
from whichone.language.reading.senses import first_lexnames, kind_of, wordnet
from whichone.language.reading.wordlists import words


def detached(np: NounPhrase, in_with: bool) -> bool:
    """A part that comes off its thing ('three shipping labels in a row', 'my sparkly sticker'), or
    a depiction of something ('a picture of a cup'), said on its own: a thing, not a part of one;
    'a jar with a label', 'its sticker' are parts."""
    head = w.singular(np.head or "").rsplit(" ", 1)[-1]
    return not in_with and not np.possessive and (np.shows or head in words("detachables"))


def absolute_part(np: NounPhrase, span: tuple[int, int], text: str, sentence: list[Token]) -> bool:
    """'Drill on its side, battery attached', 'lamp, bulb lit', 'pipette, tip pointing left':
    after a comma, a bare noun with a participle (or a word of how it sits: 'screen up', 'lid
    off') and little more to its clause is an absolute phrase, a part of the thing before it and
    how that part is. Placed somewhere ('a bowl, spoon resting in it'), it is a thing."""
    head = np.head or ""
    if not np.bare or np.plural or not head or not text[: span[0]].rstrip().endswith(","):
        return False
    said = [t for t in sentence if span[0] <= t.start < span[1]]
    rest = [t for t in sentence if t.start >= span[1]]
    end = next((i for i, t in enumerate(rest) if t.text in (",", ";", ":")), len(rest))
    clause = rest[:end]
    if len(said) > 1 and _how_it_sits(said[-1]):
        clause = [said[-1], *clause]  # "tip pointing": the parser joined the participle to the noun
    if not clause or not _how_it_sits(clause[0]) or len(clause) > 3:
        return False
    if clause[0].start >= span[1] and text[span[1] : clause[0].start].strip():
        return False  # "small towel (folded)": said of the towel itself, in brackets
    if clause[0].tag in ("IN", "RP") and len(clause) > 1:
        return False  # "knife on the board": where it is, not how a part sits ('lid on')
    if clause[0].text in words("absolute_states"):
        return True
    placed = clause[0].lemma in words("placing_verbs") or (len(clause) > 1 and clause[1].tag == "IN")
    return not placed  # "pipette lying flat", "spoon resting in it", "fork placed beside it": a thing


def pictured(np: NounPhrase, span: tuple[int, int], text: str) -> bool:
    """'A mug with a fox printed on it', 'a tin that has roses painted on the lid', 'a cup with a
    parrot on the front': a living thing put on a thing, or on its face, is a picture on it. Said
    only 'on it', it is really there ('a plate with a crab on it', 'a cushion with the cat on
    it'), and a toy is owned or named so ('with my toy horse on it')."""
    head = np.head or ""
    after = [x.strip(",.;:!?") for x in text[span[1] :].lower().split()[:4]]
    made = bool(after) and after[0] in words("picture_verbs")
    if made:
        after = after[1:]
    if len(after) < 2 or after[0] != "on" or np.possessive or np.owned:
        return False
    named = w.singular(after[2]) if len(after) > 2 and after[1] == "the" else ""
    on_a_face = bool(named) and named in words("picture_surfaces")  # "a parrot on the front"
    surface = on_a_face or (made and (after[1] in ("it", "them", "its", "their")
                                      or (bool(named) and kind_of(named) != "place")))
    living = ("noun.animal", "noun.person", *(("noun.plant",) if made else ()))
    senses = first_lexnames(head.rsplit(" ", 1)[-1])  # "a cartoon fox printed on it": a fox
    everyday = w.singular(head) in words("household") or "noun.food" in senses[:2]  # a mouse, an egg
    return surface and not everyday and senses[:1] in tuple((k,) for k in living) \
        and not any(t in words("likenesses") for t in head.split())


def _how_it_sits(token: Token) -> bool:
    """A participle by the parse ('attached', 'cracked', 'resting'), a verb's -ed or -ing form the
    parser took for something else ('bulb lit' as a name), or a word of how a part sits ('up')."""
    if token.text in words("absolute_states") or token.tag in ("VBN", "VBD", "VBG"):
        return True
    net = wordnet()
    return token.text.endswith(("ed", "ing")) and net is not None and net.known_as(token.text, "v") \
        and not net.known_as(token.text, "n")  # fmt: skip
