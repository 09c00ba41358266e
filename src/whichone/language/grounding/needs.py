"""Requests that state a need or a use instead of naming a thing: "I'm thirsty", "to measure".

A need is read only when the request names nothing the grounder knows (no scene
category, no concept, no household thing): "I'm thirsty, bring me a cola" asks for a
cola. Two shapes, each a small rule over the words: a first-person need ("I", "my",
"we" before a need word: thirsty -> drinkable, sticky -> things to clean with), and an
object's need ("it needs to be cleaned": the `after` words of the entry before it ->
dirty). The need words and what meets them live in `data/household.yaml`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from whichone.language.grounding import dependency
from whichone.language.grounding.concepts import NEEDS
from whichone.language.grounding.household import NeedEntry
from whichone.language.grounding.knowledge import Knowledge
from whichone.language.grounding.lead_in import wants
from whichone.language.grounding.query import ConceptMod, ExclusionMod, Head, Modifier, NounPhrase
from whichone.language.grounding.wordlists import words as word_list
from whichone.language.lexicon import tokens

FIRST_PERSON = frozenset(("i", "we", "my", "me", "us", "our", "'m", "im", "i'm"))
INTERJECTIONS = word_list("interjections")
PHRASE_DETERMINERS = frozenset(("the", "a", "an", "this", "these", "that", "those", "some"))
"""Words of a need phrase the parse need not find next to the others ('rule a line')."""
PURPOSE = frozenset(("to", "for"))
"""'something to measure with', 'for lighting the candles': a use, read like a need."""


Arcs = tuple[dependency.Word, ...] | None


def _find(words: list[str], phrase: str, arcs: Arcs = None) -> int:
    """Where the words of `phrase` start in `words`, or -1; with the parse of `words`, also
    where its content words hang together ('rule a line' in 'rule a straight line')."""
    parts = phrase.split()
    for i in range(len(words) - len(parts) + 1):
        if words[i : i + len(parts)] == parts:
            return i
    content = [p for p in parts if p not in PHRASE_DETERMINERS]
    if arcs is not None and len(arcs) == len(words) and len(content) > 1:
        return dependency.linked(arcs, content)
    return -1


def _object_need(words: list[str], need: NeedEntry, bound: frozenset[str] = frozenset(),
                 arcs: Arcs = None) -> str | None:
    """'it needs to be cleaned', 'the drawer is stuck': a need word after one of the entry's
    `after` words; by the parse, never a word that only describes a noun ('a splinter stuck
    in my thumb' is about the splinter, not a stuck drawer)."""
    for phrase in need.words:
        at = _find(words, phrase, arcs)
        if at > 0 and phrase not in bound and any(w in need.after for w in words[:at]) \
                and not _describes_a_noun(arcs, phrase):
            return phrase
    return None


def _describes_a_noun(arcs: Arcs, phrase: str) -> bool:
    """The parse has the one-word need only as a word on a noun ('a splinter stuck in ...')."""
    if arcs is None or " " in phrase:
        return False
    found = [w for w in arcs if phrase in (w.text, w.lemma)]
    return bool(found) and all(w.dep in ("acl", "amod") for w in found)


def _personal_need(words: list[str], need: NeedEntry, bound: frozenset[str] = frozenset(),
                   arcs: Arcs = None) -> str | None:
    """'I'm thirsty', 'my hands are sticky': a need word after a first-person word; by the
    parse, also a need word in a statement about the speaker's own ('there's a splinter in
    my thumb')."""
    for phrase in need.words:
        at = _find(words, phrase, arcs)
        if at < 0 or phrase in bound:
            continue
        if at > 0 and any(w in FIRST_PERSON or w in PURPOSE for w in words[:at]):
            return phrase
        if arcs is not None and len(arcs) == len(words) and dependency.about_the_speaker(arcs):
            return phrase
    return None


def _done_to_speaker(words: list[str], need: NeedEntry, arcs: tuple[dependency.Word, ...] | None) -> str | None:
    """'the mosquitoes are eating me alive': the need word is what does it to the speaker."""
    if arcs is None:
        return None
    doers = dependency.acting_on_speaker(arcs)
    return next((p for p in need.words if p in doers), None)


def bound_words(words: list[str], text: str, knowledge: Knowledge | None) -> frozenset[str]:
    """Words that only modify a noun, so they state no need: the first word of a compound
    WordNet knows ('hot dog', 'sleep mask'), and by the parse a compound or adjective on a
    noun ('a hot cup', 'something sticky')."""
    bound: set[str] = set()
    if knowledge is not None:
        for i in range(len(words) - 1):
            pair = f"{words[i]} {words[i + 1]}"
            if knowledge.knows_compound(pair):  # 'hot dog', 'phone number'
                bound.add(words[i])
    arcs = dependency.parse(text) if text else None
    if arcs is not None:
        for word, noun in dependency.noun_modifiers(arcs):
            if noun in dependency.INDEFINITES or (knowledge is not None and (
                knowledge.household.knows(noun) or knowledge.household.knows(f"{word} {noun}")
            )):
                bound.add(word)  # 'a hot cup': a cup, not a person who is hot ('a stuffy nose' is)
    return frozenset(bound)


def find_need(
    words: list[str], text: str = "", knowledge: Knowledge | None = None
) -> tuple[NeedEntry, str] | None:
    """The need the words state, and the words that said it; the longest phrase wins
    ('nail polish' over 'nail'), an object's need ('it needs cleaning') before a person's.
    Need words are looked for as said and, where spaCy parses, as lemmas ('squeaking');
    a word that only modifies a noun ('a hot dog') states none."""
    arcs = dependency.parse(text) if text else None
    readings = [words] + ([dependency.texts(arcs), dependency.lemmas(arcs)] if arcs is not None else [])
    bound = bound_words(words, text, knowledge)
    shapes = ((_object_need, [n for n in NEEDS if n.after]),
              (_personal_need, [n for n in NEEDS if not n.after]))
    for rule, needs in shapes:
        found = [(need, said) for need in needs for seq in readings
                 if (said := rule(seq, need, bound, arcs)) is not None]
        if not found and rule is _personal_need:
            found = [(need, said) for need in needs
                     if (said := _done_to_speaker(words, need, arcs)) is not None]
        if found:
            return max(found, key=lambda pair: len(pair[1].split()))
    return None


def need_phrases(words: list[str], head: Callable[[list[str]], Head] | None = None,
                 text: str = "", knowledge: Knowledge | None = None) -> tuple[NounPhrase, ...]:
    """What meets the need the words state (alternatives), or () when they state none.

    `head` turns a kind's words into a head (the parser's, so a scene category matches)."""
    found = find_need(words, text, knowledge)
    if found is None:
        return ()
    need, said = found
    wants = tuple(
        NounPhrase(" ".join(words), Head("", "vague"), (ConceptMod(f"needs: {said}", want),))
        for want in need.want
    )
    make = head or (lambda kind: Head(" ".join(kind), "noun"))
    return wants + tuple(NounPhrase(kind, make(kind.split())) for kind in need.kinds)


def statement(words: list[str], text: str = "") -> bool:
    """'I've got a runny nose', 'my stomach is upset': the person says how things are.

    By the dependency parse where spaCy is installed (the speaker is the subject, and the
    root verb does not ask for a thing), else by the first words."""
    words = _after_interjections(words)
    lexical = bool(words) and words[0] in FIRST_PERSON and words[1:2] not in (["want"], ["need"], ["'d"]) \
        and not wants(words)  # 'I could do with a coffee', 'I fancy a biscuit' ask
    arcs = dependency.parse(text) if text else None
    if arcs is None:
        return lexical
    return lexical and dependency.speaker_is_subject(arcs) and not dependency.asks_for_a_thing(arcs)


def _after_interjections(words: list[str]) -> list[str]:
    """'ow, I just nicked my finger', 'oh no, I knocked it over': an interjection before the
    speaker leaves the statement as it is."""
    at = 0
    while at < len(words) - 1 and (words[at] in INTERJECTIONS or words[at] == ","):
        at += 1
    return words[at:]


def informative(phrase: NounPhrase, knowledge: Knowledge) -> bool:
    """Whether a parsed phrase names something known, so a need word in it is only colour."""
    head = phrase.head
    if head.kind in ("category", "concept", "object"):
        return True
    if head.kind == "noun":
        return knowledge.household.knows(head.said) and not phrase.unresolved
    return False  # 'something to hold these papers together': a need may say more


def apply_needs(
    text: str, phrases: tuple[NounPhrase, ...], knowledge: Knowledge, head: Callable[[list[str]], Head],
    *, pointed: bool = False,
) -> tuple[NounPhrase, ...]:
    """The parsed phrases, with a need read in where the words name nothing known.

    A need replaces a parse that names nothing ("I'm thirsty"); it joins one that only
    describes ("something sweet to spread": sweet things, or things to spread with); a
    statement it cannot read at all leaves one `unknown` phrase (every object unsure).
    `pointed`: another clause points at the thing these words are about ('I just buttered
    that, slide it over'), so what the speaker says of it describes it and states no need.
    """
    said = tokens(text)
    known = any(informative(p, knowledge) for p in phrases)
    stated = statement(said, text) and not pointed
    if not stated and known and not _unread_need(said, text, phrases, knowledge):
        return phrases
    needed = need_phrases(said, head, text, knowledge)
    described = [p for p in phrases if p.head.kind == "vague" and p.modifiers]
    leaving_out = [p for p in described if _says_the_need_unread(p, said, text, knowledge)]
    if needed and leaving_out and len(leaving_out) == len(described):
        # 'something to sweeten my tea that isn't sugar': the need, less sugar
        needed, described = _less(needed, [m for p in leaving_out for m in p.modifiers]), []
    have = {m.concept for p in described for m in p.modifiers if isinstance(m, ConceptMod)}
    wanted = [p for p in needed if p.head.kind == "vague"]
    if needed and (all(_only_concepts(p, have) for p in needed) or (
        wanted and all(_only_concepts(p, have) and _said_in_one_word(p) for p in wanted)
    )):
        needed = ()  # the need says what the words already said ('something I can write with')
    if needed and described and not stated:
        return (*described, *needed)
    if needed:
        return needed
    if stated and not known:
        return (NounPhrase(text, Head(text.strip(), "unknown")),)
    return phrases


def _says_the_need_unread(phrase: NounPhrase, said: list[str], text: str, knowledge: Knowledge) -> bool:
    """The phrase only leaves kinds out, and the need is in the words it could not read
    ('to sweeten my tea'), so what it leaves out is left out of what meets the need."""
    if not all(isinstance(m, ExclusionMod) for m in phrase.modifiers):
        return False
    found = find_need(said, text, knowledge) if phrase.unresolved else None
    return found is not None and set(found[1].split()) <= set(phrase.unresolved)


def _less(phrases: tuple[NounPhrase, ...], exclusions: list[Modifier]) -> tuple[NounPhrase, ...]:
    """Each phrase with the exclusions the request said beside its need."""
    return tuple(replace(p, modifiers=(*p.modifiers, *exclusions)) for p in phrases) if exclusions else phrases


def _unread_need(said: list[str], text: str, phrases: tuple[NounPhrase, ...], knowledge: Knowledge) -> bool:
    """'these potatoes are a bit bland': the thing named is what the need is about, and the
    need word is one the parse could not read as a modifier, so the need is the request."""
    unread = {u for p in phrases for u in p.unresolved}
    found = find_need(said, text, knowledge) if unread else None
    return found is not None and set(found[1].split()) <= unread


def _said_in_one_word(phrase: NounPhrase) -> bool:
    """A need said by one word ('write') adds nothing to a purpose that said it; a longer one
    ('draw a circle') is more particular, and its kinds (a compass) count."""
    return all(len(m.said.removeprefix("needs: ").split()) == 1 for m in phrase.modifiers)


def _only_concepts(phrase: NounPhrase, concepts: set[str]) -> bool:
    return phrase.head.kind == "vague" and all(
        isinstance(m, ConceptMod) and m.concept in concepts for m in phrase.modifiers
    )
