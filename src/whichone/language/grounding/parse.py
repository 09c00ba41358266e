"""Read a request into a query: a head (what kind of thing) and modifiers (which of them).

"bring me the larger blue cup" -> head `cup` (a scene category), modifiers `blue` (a
value) and `larger` (relative, by size); "a drink that doesn't come in a can" -> head
`drink` (a concept) and a negated relation `in a can`. Parsing is lexical and uses the
scene's own words (its categories and attribute values) so that multi-word categories
("chocolate bar") and brands ("milka") are found; every word it cannot place is kept in
`unresolved`, never dropped silently. Evaluation lives in `evaluate`.
"""

from dataclasses import replace

from whichone.language.grounding import clauses, dependency
from whichone.language.grounding.concepts import PROPERTY_NOUNS
from whichone.language.grounding.flavours import as_had
from whichone.language.grounding.knowledge import Knowledge
from whichone.language.grounding.lead_in import plain_positions, plain_returns, plain_times, strip_lead_in
from whichone.language.grounding.needs import apply_needs, informative, statement
from whichone.language.grounding.pointing import pointed_subjects
from whichone.language.grounding.postmods import NEED_VERBS, PostmodReader
from whichone.language.grounding.query import (
    ConceptMod,
    Head,
    NounPhrase,
    Query,
    RankMod,
    RelationMod,
    ValueMod,
)
from whichone.language.grounding.relatives import (
    drop_before_prepositions,
    free_relative,
    reduced_relative,
    subject_relative,
)
from whichone.language.grounding.request_words import EXCLUSIONS, PREPOSITIONS, longest
from whichone.language.grounding.wordlists import words
from whichone.language.lexicon import DETERMINERS, NEGATIONS, VAGUE_HEADS, tokens

__all__ = ["RequestParser", "strip_lead_in"]

PARTITIVES = words("partitives")
"""'one of the cups', 'any of them': a word before 'of' that picks from the phrase after."""
NAMING_HEADS = frozenset(("category", "noun", "concept", "object"))


class RequestParser(PostmodReader):
    """Parses requests against one scene's vocabulary; `knowledge` knows compound nouns."""

    def parse(self, text: str) -> Query:
        """The request's clauses that ask for a thing are read; the rest is talk around it
        (`clauses`). Where no clause names a thing, the whole text is read as before, so a
        need stated in any clause ("I spilled a bit") is found."""
        found = pointed_subjects(clauses.roles(text, _says_how_things_are))
        asks = [c.text for c in found if c.role == "asks"]
        if len(found) > 1 and asks:
            read = _appositions([(c, self._phrases(c)) for c in asks])
            if any(_names_something(p, self.knowledge) for _, phrases in read for p in phrases):
                # 'I just topped up the nails in it, pass that jar back': the clause that names
                # a thing here is the request; a need in the other ('nails') is only talk.
                here = [(c, ps) for c, ps in read if any(p.head.kind in ("category", "object") for p in ps)]
                merged = tuple(p for c, phrases in here or read for p in apply_needs(c, phrases, self.knowledge,
                                                                                       self._noun_head))
                named = tuple(p for p in merged if p.head.kind != "vague" or p.modifiers)
                return Query(text, named or merged)  # a clause that names nothing adds nothing
        said = [c.text for c in found if c.role in ("asks", "states")]
        if len(found) > 1 and said and len(said) < len(found):
            # 'I need to protect my eyes while I solder': the main clauses say the need; a clause
            # that asks is read first ('could I get some cutlery? mine just fell on the floor').
            # Each clause is read by itself ('whose coffee is that? it can't stay on the bench':
            # joined, one runs into the next); the need is looked for in them all.
            for parts in dict.fromkeys(tuple(m) for m in (asks, said) if m):
                main = " , ".join(parts)
                phrases = apply_needs(main, self._clause_phrases(parts) or self._phrases(main), self.knowledge,
                                      self._noun_head)
                if any(_names_something(p, self.knowledge) or p.head.kind == "noun" for p in phrases):
                    return Query(text, phrases)
        whole = found[0].text if len(found) == 1 else text  # 'a snack, anything but chocolate' joined
        needed, pointed = text, len(found) > 1 and any(c.role == "reference" for c in found)
        if pointed:
            # 'that thing ticking away is driving me nuts, stick it in the drawer': what moves the
            # thing pointed at says nothing of it, and is no need ('stick' is no call for glue)
            whole = needed = " , ".join(c.text for c in found if c.role in ("asks", "states")) or text
        phrases = apply_needs(needed, self._phrases(whole), self.knowledge, self._noun_head, pointed=pointed)
        unread = [w for p in phrases for w in p.unresolved]
        if not asks and any(c.role == "states" for c in found) and unread \
                and not any(self._category_at(unread, i) for i in range(len(unread))) \
                and not any(_names_something(p, self.knowledge) for p in phrases):
            # 'the sun's frying the back of my neck': a statement that names nothing known and
            # no need this file reads; any object may be meant, never 'nothing fits'.
            return Query(text, (NounPhrase(text, Head(text.strip(), "unknown")),))
        return Query(text, phrases)

    def _clause_phrases(self, parts: tuple[str, ...]) -> tuple[NounPhrase, ...]:
        """The phrases of the clauses that name a thing, each read by itself; () where more than
        one clause is given and none names a thing."""
        if len(parts) < 2:
            return ()
        return tuple(p for part in parts for p in self._phrases(part) if _names_something(p, self.knowledge))

    def _phrases(self, text: str) -> tuple[NounPhrase, ...]:
        """The noun phrases of one clause, split at 'or' where an alternative starts."""
        words = plain_times(plain_positions(strip_lead_in(plain_returns(tokens(text)))))
        words = as_had(_doses(words), self._names_a_thing)
        if len(words) > 2 and _acts_on(words):
            words = ["something", "to", *words]  # 'I need to open this box': a thing to open it with
        parts: list[list[str]] = [[]]
        for i, word in enumerate(words):
            after = words[i + 1] if i + 1 < len(words) else ""
            if (
                word == "or"
                and parts[-1]
                and not self._neither(parts[-1], words, i)
                and (after in DETERMINERS | VAGUE_HEADS or self._category_at(words, i + 1)
                     or self._thing_at(words, i + 1) or self._nouns_either_side(words, i))
            ):
                parts.append([])
            elif not (word == "either" and not parts[-1]):
                parts[-1].append(word)
        return tuple(self.noun_phrase(p) for p in parts if p) or (NounPhrase("", Head("", "vague")),)

    def _neither(self, part: list[str], words: list[str], at: int) -> bool:
        """'that isn't white or black', 'not red or blue': after a negation, 'or' between two
        describing words says neither, within one phrase, not two alternatives."""
        skip = 2 if words[at + 1 : at + 2] in (["the"], ["a"], ["an"]) else 1  # 'not the red or the blue'
        after = words[at + skip] if at + skip < len(words) else ""
        return any(w in NEGATIONS for w in part) and bool(after) and self._is_modifier(part[-1]) \
            and self._is_modifier(after)

    def _joins_modifiers(self, words: list[str], at: int) -> bool:
        """'fizzy but with no sugar', 'a soda but without ice', 'small but sharp': 'but' between
        what describes the thing and more that describes it adds, as 'and' does. After a vague
        head or a determiner it leaves out ('anything but sharp', 'all but the red')."""
        if not 0 < at < len(words) - 1 or words[at] != "but" or words[at - 1] in VAGUE_HEADS | DETERMINERS:
            return False
        after = words[at + 1]
        if after in NEGATIONS or after in DETERMINERS or longest(words, at, EXCLUSIONS) > 1:
            return False  # 'but not the red', 'but no apples'
        preposition = longest(words, at + 1, PREPOSITIONS) > 0 and after not in {"of", "to", "for"}
        # 'fizzy but Coke', 'cold but water': a name after 'but' is the thing left out
        describes = self._is_modifier(after) and not self._names_a_thing(after)
        return preposition or (self._is_modifier(words[at - 1]) and describes)

    def _names_a_thing(self, word: str) -> bool:
        """Whether a word names a thing household knowledge or the scene knows ('hazelnut')."""
        return self.knowledge.household.knows(word) or word in self.vocabulary.values

    # -- noun phrases ---------------------------------------------------------------------------

    def _nouns_either_side(self, words: list[str], i: int) -> bool:
        """'biscuits or shortbread': words that describe nothing on both sides of 'or' are
        two things ('black or white' describes one)."""
        before, after = words[i - 1], words[i + 1] if i + 1 < len(words) else ""
        return bool(after) and not any(
            self._is_modifier(w) or w in DETERMINERS or w in NEGATIONS for w in (before, after)
        )

    def noun_phrase(self, words: list[str]) -> NounPhrase:
        said = " ".join(words)
        words = drop_before_prepositions(free_relative(words))
        if words[:2] == ["full", "of"] and len(words) > 2:
            words = ["something", "with", *words[2:]]  # '(which is) full of sugar'
        relative = reduced_relative(words)
        if relative is not None:  # 'the thing the teapot's sitting on'
            head_words, relation, ref_words = relative
            inner = self.noun_phrase(head_words)
            ref = self.noun_phrase(ref_words)
            mod = RelationMod(" ".join(words[len(head_words):]), relation, ref)
            return NounPhrase(said, inner.head, (*inner.modifiers, mod), inner.unresolved)
        at = subject_relative(words)
        if at is not None:  # 'the mug I poured the coffee into', 'that knife you used for the bread'
            inner = self.noun_phrase(words[:at])
            done = self._done_with(words[at + 1 :])
            return NounPhrase(said, inner.head, (*inner.modifiers, *done), inner.unresolved)
        while (
            len(words) > 2
            and words[0] in PARTITIVES
            and words[1] == "of"
        ):
            words = words[2:]
        cut = next((i for i in range(len(words)) if self._postmod_at(words, i)), len(words))
        if self._joins_modifiers(words, cut):  # 'something fizzy but with no sugar': and, not except
            return self.noun_phrase([*words[:cut], *words[cut + 1 :]])
        head, pre, unresolved = self._head_and_premods(words[:cut])
        post, side, more = self._postmods(words[cut:], negated=False)
        mods = [*reversed(pre), *post]
        if side is not None:
            mods = [replace(m, side=side) if isinstance(m, RankMod) and m.side is None else m for m in mods]
        return NounPhrase(said, head, tuple(mods), tuple(unresolved + more))


def _appositions(read: list[tuple[str, tuple[NounPhrase, ...]]]) -> list[tuple[str, tuple[NounPhrase, ...]]]:
    """'the one I was drinking, the coffee': a clause that only names what the one before
    describes is the same thing; its head and the other's modifiers make one phrase."""
    out: list[tuple[str, tuple[NounPhrase, ...]]] = []
    for clause, phrases in read:
        if out and len(phrases) == 1 and len(out[-1][1]) == 1:
            first, second = out[-1][1][0], phrases[0]
            pair = _joined(first, second) or _joined(second, first)
            if pair is not None and tokens(clause)[:1] and tokens(clause)[0] in DETERMINERS:
                out[-1] = (f"{out[-1][0]}, {clause}", (pair,))
                continue
        out.append((clause, phrases))
    return out


def _joined(vague: NounPhrase, named: NounPhrase) -> NounPhrase | None:
    """`named`'s head with `vague`'s modifiers, when `vague` names nothing but says something."""
    if vague.head.kind != "vague" or not vague.modifiers or named.head.kind not in NAMING_HEADS:
        return None
    return NounPhrase(f"{vague.said}, {named.said}", named.head, (*named.modifiers, *vague.modifiers),
                      (*named.unresolved, *vague.unresolved))


def _says_how_things_are(words: list[str], text: str) -> bool:
    """A clause that states a need or a fact rather than asking ('I spilled a bit', 'these
    papers keep falling apart'); by the parse where spaCy is installed."""
    if statement(words, text):
        return True
    arcs = dependency.parse(text)
    return arcs is not None and dependency.states_a_fact(arcs)


DOSE_NOUNS = words("dose_nouns")


def _doses(said: list[str]) -> list[str]:
    """'a caffeine hit', 'a sugar rush': a dose of a property's substance is something with it."""
    for i in range(1, len(said)):
        if said[i] in DOSE_NOUNS and said[i - 1] in PROPERTY_NOUNS and said[i - 1] != said[i]:
            start = i - 2 if i > 1 and said[i - 2] in DETERMINERS else i - 1
            return [*said[:start], "something", "with", said[i - 1], *said[i + 1 :]]
    return said


def _acts_on(words: list[str]) -> bool:
    """'open this box', 'write this number down', 'fix my glasses': a verb of a use or need
    and then the thing it acts on, so the request is for something to do it with."""
    return words[0] in NEED_VERBS and words[1] in {"this", "these", "that", "those", "my", "our", "the", "it"}


def _names_something(phrase: NounPhrase, knowledge: Knowledge) -> bool:
    """Whether a clause's phrase names a thing or a value, so that clause is the request."""
    if informative(phrase, knowledge):
        return True
    return phrase.head.kind != "unknown" and any(
        isinstance(m, ValueMod | ConceptMod)
        or (isinstance(m, RelationMod) and _names_something(m.ref, knowledge))
        for m in phrase.modifiers
    )
