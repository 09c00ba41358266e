"""Modifiers after a request's noun: relations ('in a can', 'without caffeine'),
purposes ('to cut paper with'), relative clauses ('that is blue', 'I poured the coffee
into'), exclusions ('but not the gin'), positions ('on the left', 'in the bottom layer')
and what the thing does to the speaker ('won't keep me up')."""

from __future__ import annotations

from dataclasses import replace

from whichone.language.grounding.concepts import NEEDS, PROPERTY_NOUNS, PURPOSE_VERBS
from whichone.language.grounding.noun_heads import HeadReader
from whichone.language.grounding.premods import ADVERBS_BEFORE_STATES
from whichone.language.grounding.query import (
    RELATIVE_KINDS,
    ConceptMod,
    ExclusionMod,
    ExtremeMod,
    Head,
    MiddleMod,
    Modifier,
    NounPhrase,
    RelationMod,
    ValueMod,
)
from whichone.language.grounding.relatives import CLAUSE_AUX, HOLDING_ENDS, MODAL_AUX
from whichone.language.grounding.request_words import (
    AMOUNT_WORDS,
    EXCLUSIONS,
    POSSESSIVES,
    PREPOSITION_WORDS,
    PREPOSITIONS,
    longest,
)
from whichone.language.grounding.wordlists import lines, mapping, words
from whichone.language.lexicon import (
    COPULAS,
    DETERMINERS,
    FROM_SIDES,
    MADE_OF,
    MIDDLE_WORDS,
    NEGATIONS,
    POSITION_PHRASES,
    POSITION_WORDS,
    PRONOUNS,
    RELATIVE_PRONOUNS,
    VAGUE_HEADS,
    Axis,
    Direction,
)

COLOUR_NOUNS = frozenset(("colour", "color", "colours", "colors", "shade", "shades"))
WITH_TAILS = tuple(tuple(t.split()) for t in lines("with_tails"))
"""'with water in it', 'with ice on top': words after the thing held that only point back."""
EXCLUDING = tuple(e for e in EXCLUSIONS if e != "not")
DIMENSIONS: dict[str, Axis] = mapping("dimensions")  # type: ignore[assignment]
"""'the bottom layer', 'the front row', 'the middle column': which axis the word counts along."""
CONSUMED = frozenset(("edible", "drinkable"))
TOOL_USES = frozenset(("cutting", "writing", "cleaning"))
GROUND_ENDS = frozenset(("on", "onto", "in", "into", "off", "from", "of"))
"""'to chop these onions on', 'to rinse my brushes in': a use ending in a preposition of place
asks for the ground or the vessel of the work, not the tool, which says nothing of which."""
INSTRUMENT_ENDS = words("instrument_ends")
"""'something to eat it with', 'something to drink out of': the thing is a tool, not food."""
CHANGE_VERBS = words("change_verbs")
"""'that coffee is getting cold': how it is changing, which says nothing about which one."""
PART_NOUNS = words("part_nouns")
"""'with the flat tip', 'with a wooden handle': what a part is like, which scenes rarely say."""
PREDICATE_VERBS = words("predicate_verbs")
MODALS = words("modals")
FASTENING = words("fastening")
"""'hold it down', 'keep them together': a particle that makes holding fastening."""
PLEASANT = words("pleasant")
SMELL_FORMS = words("smell_forms")
MODAL_STEMS = words("modal_stems")
"""What the tokenizer leaves of "won't", "can't", "shan't" before "n't"."""
NEED_VERBS = frozenset(w for need in NEEDS for w in need.words if " " not in w) | frozenset(PURPOSE_VERBS)


class PostmodReader(HeadReader):
    """Reads the words after a noun; `noun_phrase` (the parser's) reads the phrases they name."""

    def noun_phrase(self, words: list[str]) -> NounPhrase:
        raise NotImplementedError

    def _postmod_at(self, words: list[str], i: int) -> bool:
        """Whether a modifier after the noun starts at words[i]."""
        word = words[i]
        before = words[i - 1] if i else ""
        if i == 0 and word in DETERMINERS:
            return False
        if word in RELATIVE_PRONOUNS or word in {"to", "for", "from"} or longest(words, i, EXCLUSIONS):
            return True
        if word in PREDICATE_VERBS and i > 0 and before not in DETERMINERS | COPULAS:
            return True  # 'that mug is gross': what follows says what the thing is like
        if (
            word in PRONOUNS
            and i + 1 < len(words)
            and words[i + 1] in MODALS | COPULAS | frozenset(PURPOSE_VERBS)
        ):
            return word != "one" or i > 0
        if longest(words, i, MADE_OF) or longest(words, i, POSITION_PHRASES) > 1:
            return True
        n = longest(words, i, PREPOSITIONS)
        return n > 0 and before not in DETERMINERS and (n > 1 or word not in {"left", "right"})


    def _postmods(
        self, words: list[str], *, negated: bool
    ) -> tuple[list[Modifier], tuple[Axis, Direction] | None, list[str]]:
        mods: list[Modifier] = []
        unresolved: list[str] = []
        side: tuple[Axis, Direction] | None = None
        i = 0
        while i < len(words):
            word, rest = words[i], words[i + 1 :]
            exclusion = longest(words, i, EXCLUSIONS)
            if word in {"and", ",", "also", "please"} or (word == "for" and rest[:1] in (["me"], ["us"])):
                i += 2 if word == "for" else 1
            elif word in NEGATIONS and exclusion == 0:
                negated, i = not negated, i + 1
            elif exclusion or (negated and word in DETERMINERS | VAGUE_HEADS):
                said = " ".join(words[i:])
                items = self._listed(words[i + exclusion :])
                mods.extend(ExclusionMod(said, self.noun_phrase(item)) for item in items)
                negated, i = False, len(words)
            elif word in RELATIVE_PRONOUNS or word in PREDICATE_VERBS:
                more_mods, more_side, more = self._clause(rest if word in RELATIVE_PRONOUNS else words[i:],
                                                          negated)
                mods.extend(more_mods)
                unresolved.extend(more)
                side = side or more_side
                i = len(words)
            elif (dimension := self._dimension(words, i)) is not None:
                mods.append(dimension[0])
                i += dimension[1]
            elif word == "from" and (n := longest(rest, 1 if rest[:1] == ["the"] else 0, FROM_SIDES)):
                skip = 1 if rest[:1] == ["the"] else 0
                side = FROM_SIDES[" ".join(rest[skip : skip + n])]
                i += 1 + skip + n
            elif (
                (word in {"to", "for"} or word in PRONOUNS)
                and not longest(words, i, POSITION_PHRASES)
                and not (longest(words, i, PREPOSITIONS))
            ):
                end = next(
                    (
                        j
                        for j in range(i + 1, len(words))
                        if words[j] in RELATIVE_PRONOUNS | NEGATIONS or longest(words, j, EXCLUDING)
                    ),
                    len(words),
                )
                mod = self._purpose(words[i:end])
                if mod is None and _for_whom(words[i:end]):
                    pass  # 'a condiment for my hot dog': what it is for, not which one
                elif mod is None:
                    unresolved.extend(words[i:end])
                else:
                    mods.append(replace(mod, negated=negated))
                negated, i = False, end
            elif n := longest(words, i, MADE_OF):
                values, more = self._premods(words[i + n :])
                mods.extend(replace(v, negated=negated) if isinstance(v, ValueMod) else v for v in values)
                unresolved.extend(more)
                i = len(words)
            else:
                n_prep, n_pos = longest(words, i, PREPOSITIONS), longest(words, i, POSITION_PHRASES)
                if n_prep and n_pos == 0 and i + n_prep == len(words):
                    i += n_prep  # 'the box they're all in': the clause's gap is the thing itself
                elif n_prep and (n_prep > n_pos or (n_prep == n_pos and i + n_prep < len(words))):
                    end = _purpose_at(words, i + n_prep + 1)  # 'without caffeine | to drink'
                    if words[i + n_prep : i + n_prep + 1] in (["here"], ["there"]):
                        end = i + n_prep + 1  # 'on here | still hot': where the user looks, then more
                    if words[i + n_prep + 1 : i + n_prep + 2] and words[i + n_prep + 1] in RELATIVE_PRONOUNS \
                            and words[i + n_prep] not in DETERMINERS | VAGUE_HEADS:
                        end = i + n_prep + 1  # 'something with chocolate | that's not in a bag': a bare
                        # noun after the preposition takes no clause; the clause is the thing's
                    coloured = self._in_colour(words[i : i + n_prep], words[i + n_prep : end], negated)
                    mods.extend(coloured if coloured is not None
                                else [self._relation(words[i : i + n_prep], words[i + n_prep : end], negated)])
                    negated, i = False, end
                elif n_pos:
                    said = " ".join(words[i : i + n_pos])
                    target = POSITION_PHRASES[said]
                    mods.append(MiddleMod(said) if target is None else ExtremeMod(said, *target))
                    i += n_pos
                elif word in ADVERBS_BEFORE_STATES and i + 1 < len(words):
                    i += 1  # 'on here still hot'
                elif i > 0 and words[i - 1] in {"here", "there"} | ADVERBS_BEFORE_STATES \
                        and (late := self._adjective(word, negated)) is not None \
                        and not isinstance(late, RELATIVE_KINDS):
                    mods.append(late)  # an adjective after a place: 'anything on here hot'
                    negated, i = False, i + 1
                else:
                    unresolved.append(word)
                    i += 1
        return mods, side, unresolved

    def _listed(self, words: list[str]) -> list[list[str]]:
        """'the white, black or navy', 'red or blue': a list of describing words after what
        leaves out is one thing left out each; anything else is one phrase."""
        joins = {",", "or", "nor", "and"}
        content = [w for w in words if w not in joins and w not in DETERMINERS]
        if len(content) > 1 and set(words) & joins and all(self._is_modifier(w) for w in content):
            return [[w] for w in content]
        return [words]

    def _in_colour(self, prep: list[str], words: list[str], negated: bool) -> list[Modifier] | None:
        """'in any colour other than yellow', 'in a colour but black', 'in red': what the
        colour phrase says is said of the thing itself; 'other' only points at the rest."""
        if prep != ["in"] or not words:
            return None
        kept = [w for j, w in enumerate(words)
                if w not in {"other", "another"} or words[j + 1 : j + 2] == ["than"]]
        ref = self.noun_phrase(kept)
        colour = ref.head.said in COLOUR_NOUNS or (ref.head.kind == "vague" and not ref.head.said)
        said_of_colour = all(isinstance(m, ExclusionMod) or (isinstance(m, ValueMod) and m.kind == "color")
                             for m in ref.modifiers)
        if not colour or not ref.modifiers or ref.unresolved or not said_of_colour:
            return None
        return [_negate(m) if negated and isinstance(m, ValueMod) else m for m in ref.modifiers]

    def _dimension(self, words: list[str], i: int) -> tuple[Modifier, int] | None:
        """'in the bottom layer', 'from the front row', 'on the left side': (modifier, words used)."""
        if words[i] not in {"in", "on", "at", "from"}:
            return None
        j = i + 2 if words[i + 1 : i + 2] == ["the"] else i + 1
        if j + 1 >= len(words):
            return None
        position, noun = words[j], singular_dimension(words[j + 1])
        if noun not in DIMENSIONS:
            return None
        said = " ".join(words[i : j + 2])
        if position in POSITION_WORDS:
            return ExtremeMod(said, *POSITION_WORDS[position]), j + 2 - i
        if position in MIDDLE_WORDS:
            return MiddleMod(said, DIMENSIONS[noun]), j + 2 - i
        return None

    def _clause(
        self, words: list[str], negated: bool
    ) -> tuple[list[Modifier], tuple[Axis, Direction] | None, list[str]]:
        """What follows 'that'/'which': '(does not) come in a can', 'is blue', 'has caffeine'."""
        if len(words) > 1 and words[0] in SMELL_FORMS and words[1] in PLEASANT:
            return [ConceptMod(" ".join(words[:2]), "fragrant", negated)], None, []  # 'smells lovely'
        having = False
        i = 0
        while i < len(words) and (words[i] in COPULAS or words[i] in NEGATIONS or words[i] in MODAL_STEMS
                                  or words[i] in MODAL_AUX):  # 'that'll cut it
            if words[i] in NEGATIONS:
                negated = not negated
            having = having or words[i] in {"has", "have", "had", "contains", "contain", "holds", "hold"}
            i += 1
        rest = words[i:]
        if not rest:
            return [], None, []
        if rest[0] in CHANGE_VERBS:
            return [], None, []  # 'is getting cold': a change, not which one
        effect = self._effect(rest, negated)
        if effect is not None:
            return [effect], None, []
        if rest[0] in PRONOUNS or rest[0] in PURPOSE_VERBS:
            mod = self._purpose(rest)
            return ([] if mod is None else [replace(mod, negated=negated)]), None, ([] if mod else rest)
        if having:
            return [self._relation(["with"], rest, negated)], None, []
        if rest[0] in DETERMINERS or rest[0] in self.vocabulary.ids:
            ref = self.noun_phrase(rest)
            said = " ".join(rest)
            return [ExclusionMod(f"not {said}", ref) if negated else RelationMod(said, "is", ref)], None, []
        if negated and (kind := self._names_a_kind(rest)) is not None:
            return [ExclusionMod(f"not {' '.join(rest)}", kind)], None, []  # 'a drink that isn't juice'
        cut = next((j for j in range(len(rest)) if self._postmod_at(rest, j) and j > 0), len(rest))
        if self._postmod_at(rest, 0):
            cut = 0
        adjectives, unresolved = self._premods(rest[:cut])
        if negated:
            unresolved += [f"not {m.said}" for m in adjectives if isinstance(m, RELATIVE_KINDS)]
        mods: list[Modifier] = [_negate(m) if negated else m for m in adjectives]
        post, side, more = self._postmods(rest[cut:], negated=negated)
        return [*mods, *post], side, unresolved + more

    def _names_a_kind(self, words: list[str]) -> NounPhrase | None:
        """'(isn't) juice', '(is not) sugar': a bare noun after the copula names a kind of thing,
        the phrase for it, when knowledge or the scene knows it and nothing else is said."""
        if not words or any(w in PREPOSITION_WORDS or w in NEGATIONS for w in words):
            return None
        ref = self.noun_phrase(words)
        known = ref.head.kind in ("category", "concept") or (
            ref.head.kind == "noun" and self.knowledge.household.knows(ref.head.said))
        return ref if known and not ref.modifiers and not ref.unresolved else None

    def _done_with(self, words: list[str]) -> tuple[Modifier, ...]:
        """What a relative clause says was done with the thing: a thing put into, poured
        out of or set on it is what it holds ('I poured the coffee into'); a use names a
        purpose ('I cut the bread with'); anything else ('you used for the bread', 'I was
        reading') is history the scene cannot show, which leaves no one out."""
        rest, skipped, modal = list(words), "", False
        while rest and rest[0] in CLAUSE_AUX:
            skipped, rest = rest[0], rest[1:]
            modal = modal or skipped in MODAL_AUX
        if skipped and (not rest or rest[0] in PREPOSITION_WORDS):
            rest = [skipped, *rest]  # 'I can have without caffeine': 'have' is the verb
        if not rest:
            return ()
        verb, body = rest[0], rest[1:]
        for end in () if modal else HOLDING_ENDS:  # 'I can pour it into' is a use, not a history
            size = len(end.split())
            if len(body) > size and body[-size:] == end.split():
                held = [w for w in body[:-size] if w not in AMOUNT_WORDS - {"of"}]
                if held and (held[0] in DETERMINERS | POSSESSIVES or len(held) <= 2):
                    return (RelationMod(" ".join(rest), "has", self.noun_phrase(held)),)
        if verb in PURPOSE_VERBS:
            purpose = self._purpose(rest)
            return () if purpose is None else (purpose,)
        mods, _, _ = self._postmods(body, negated=False) if body else ([], None, [])
        return tuple(mods)

    def _effect(self, words: list[str], negated: bool) -> ConceptMod | None:
        """'(won't) keep me up', 'will wake me up': what the thing does to the speaker is a
        need the household file meets by a property (caffeinated), said of the thing."""
        if not ({"me", "us"} & set(words)):
            return None
        said = " ".join(words)
        for need in NEEDS:
            if len(need.want) == 1 and not need.after and any(f" {p} " in f" {said} " for p in need.words
                                                              if {"me", "us"} & set(p.split())):
                return ConceptMod(said, need.want[0], negated)
        return None

    def _purpose(self, words: list[str]) -> ConceptMod | None:
        """'to eat', 'I can write with', 'for cutting': the first purpose verb names the concept.
        'to eat my cereal with' asks for what one eats with, not for food: a need says what."""
        for at, word in enumerate(words):
            if word in PURPOSE_VERBS and words[at + 1 : at + 2] not in (["me"], ["us"]):  # not 'keep me going'
                concept = PURPOSE_VERBS[word]
                if concept in CONSUMED and words[-1] in INSTRUMENT_ENDS and len(words) > 2:
                    return None
                if concept in TOOL_USES and words[-1] in GROUND_ENDS and len(words) > at + 2:
                    return None  # 'I can chop these onions on', 'to scribble a note on': where, not with
                if concept == "container" and set(words[at + 1 :]) & FASTENING:
                    return None  # 'to hold the gauze down' fastens it; it does not hold it inside
                return ConceptMod(" ".join(words), concept)
        return None

    def _relation(self, prep: list[str], words: list[str], negated: bool) -> Modifier:
        relation = PREPOSITIONS[" ".join(prep)]
        if relation == "has-not":
            relation, negated = "has", not negated
        if relation == "has":
            for tail in WITH_TAILS:
                if len(words) > len(tail) and tuple(words[-len(tail) :]) == tail:
                    words = words[: -len(tail)]
                    break
            if words[:1] and words[0] in NEGATIONS:
                words, negated = words[1:], not negated
            nouns = [w for w in words if w not in DETERMINERS and w not in AMOUNT_WORDS]
            if len(nouns) == 1 and nouns[0] in PROPERTY_NOUNS:
                return ConceptMod(" ".join([*prep, *words]), PROPERTY_NOUNS[nouns[0]], negated)
        said = " ".join([*prep, *words])
        if relation == "has" and words and words[-1] in PART_NOUNS:
            # 'the screwdriver with the flat tip': parts the scene does not list; nothing left out
            return RelationMod(said, "part", NounPhrase(" ".join(words), Head("", "vague")))
        if "other" in words and all(w in DETERMINERS | {"other", "one", "ones"} for w in words):
            return RelationMod(said, relation, NounPhrase("", Head("", "vague")), negated, other=True)
        ref = self.noun_phrase(words)
        return RelationMod(said, relation, ref, negated)


def _purpose_at(words: list[str], start: int) -> int:
    """Where a purpose ('to drink', 'for cutting') starts at or after `start`, else the end."""
    for j in range(start, len(words) - 1):
        if words[j] in {"to", "for"} and words[j + 1] in NEED_VERBS:
            return j
    return len(words)


def _for_whom(words: list[str]) -> bool:
    """'for my hot dog', 'for the kids', 'for my old fashioned': a purpose named by a noun
    phrase, which says what the thing is for but leaves out none that fit the head."""
    if len(words) == 2 and words[0] == "for":  # 'the book for maths', not 'for cutting'
        return words[1] not in PURPOSE_VERBS and not words[1].endswith("ing")
    return len(words) > 2 and words[0] == "for" and words[1] in POSSESSIVES | {"the", "a", "an", "this", "that"}



def singular_dimension(word: str) -> str:
    return word[:-1] if word.endswith("s") and word[:-1] in DIMENSIONS else word


def _negate(mod: Modifier) -> Modifier:
    """`mod` negated where negation means something (values, concepts, relations)."""
    if isinstance(mod, ValueMod | ConceptMod | RelationMod):
        return replace(mod, negated=not mod.negated)
    return mod
