"""Modifiers after a request's noun, read in order: relations and positions (`prepositional`),
relative clauses (`that_clauses`), purposes (`purposes`), exclusions ('but not the gin')
and the positions said by phrase ('on the left')."""

from __future__ import annotations

from dataclasses import replace

from whichone.language.grounding import purposes
from whichone.language.grounding.concepts import PURPOSE_VERBS
from whichone.language.grounding.premods import ADVERBS_BEFORE_STATES
from whichone.language.grounding.purposes import NEED_VERBS
from whichone.language.grounding.query import (
    RELATIVE_KINDS,
    ExclusionMod,
    ExtremeMod,
    MiddleMod,
    Modifier,
    ValueMod,
)
from whichone.language.grounding.request_words import EXCLUSIONS, PREPOSITIONS, longest
from whichone.language.grounding.that_clauses import ClauseReader
from whichone.language.grounding.wordlists import words
from whichone.language.lexicon import (
    COPULAS,
    DETERMINERS,
    FROM_SIDES,
    MADE_OF,
    NEGATIONS,
    POSITION_PHRASES,
    PRONOUNS,
    RELATIVE_PRONOUNS,
    VAGUE_HEADS,
    Axis,
    Direction,
)

__all__ = ["NEED_VERBS", "PostmodReader"]

EXCLUDING = tuple(e for e in EXCLUSIONS if e != "not")
PREDICATE_VERBS = words("predicate_verbs")
MODALS = words("modals")


class PostmodReader(ClauseReader):
    """Reads the words after a noun; `noun_phrase` (the parser's) reads the phrases they name."""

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
                mod = purposes.purpose(words[i:end])
                if mod is None and purposes.for_whom(words[i:end]):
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
                    end = purposes.purpose_at(words, i + n_prep + 1)  # 'without caffeine | to drink'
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
