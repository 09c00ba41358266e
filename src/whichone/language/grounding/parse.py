"""Read a request into a query: a head (what kind of thing) and modifiers (which of them).

"bring me the larger blue cup" -> head `cup` (a scene category), modifiers `blue` (a
value) and `larger` (relative, by size); "a drink that doesn't come in a can" -> head
`drink` (a concept) and a negated relation `in a can`. Parsing is lexical and uses the
scene's own words (its categories and attribute values) so that multi-word categories
("chocolate bar") and brands ("milka") are found; every word it cannot place is kept in
`unresolved`, never dropped silently. Evaluation lives in `evaluate`.
"""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import replace

from whichone.features.colors import basic_color
from whichone.language.grounding import clauses, dependency
from whichone.language.grounding.concepts import (
    ADJECTIVE_CONCEPTS,
    HEAD_CONCEPTS,
    NEEDS,
    PACKAGE_HEADS,
    PROPERTY_NOUNS,
    PURPOSE_VERBS,
)
from whichone.language.grounding.knowledge import Knowledge, same_category
from whichone.language.grounding.needs import apply_needs, informative, statement
from whichone.language.grounding.query import (
    RELATIVE_KINDS,
    ConceptMod,
    ExclusionMod,
    ExtremeMod,
    Head,
    MiddleMod,
    Modifier,
    NounPhrase,
    OrdinalMod,
    Query,
    RankMod,
    RelationMod,
    ValueMod,
    Vocabulary,
)
from whichone.language.grounding.relations import GROUP_KINDS, GROUPS
from whichone.language.lexicon import (
    COPULAS,
    DETERMINERS,
    EXCLUSIONS,
    FROM_SIDES,
    LEAD_FILLERS,
    LEAD_VERBS,
    MADE_OF,
    MATERIAL_ADJECTIVES,
    MIDDLE_WORDS,
    NEGATIONS,
    NUMBER_WORDS,
    ORDINAL_WORDS,
    ORDINALS,
    PATTERN_ADJECTIVES,
    POSITION_PHRASES,
    POSITION_WORDS,
    PRONOUNS,
    RELATIVE_PRONOUNS,
    STATE_ADJECTIVES,
    TRAILERS,
    UNRESOLVABLE,
    VAGUE_HEADS,
    Axis,
    Direction,
    phrase_key,
    tokens,
    word_forms,
)
from whichone.language.lexicon import PREPOSITIONS as _PREPOSITIONS

PREPOSITIONS: dict[str, str] = {
    **_PREPOSITIONS, "across": "on", "on top of": "on", "inside of": "in", "up against": "near",
    "against": "near", "beside of": "near", "next door to": "near",
}  # fmt: skip
"""The shared relation words, and a few more a request uses ('lying across the paint can')."""
_PREPOSITION_WORDS = frozenset(w for p in PREPOSITIONS for w in p.split()) | {"to", "for", "of"}

MEASURE_WORDS = frozenset(
    ("pair", "piece", "slice", "bunch", "bit", "handful", "kind", "sort", "type", "couple", "roll", "sheet",
     "stick")
)
_WITH_TAILS = (
    ("to", "it"),
    ("to", "them"),
    ("in", "it"),
    ("inside", "it"),
    ("on", "it"),
    ("on", "top"),
    ("in", "them"),
    ("inside",),
    ("in",),
)
_EXCLUDING = tuple(e for e in EXCLUSIONS if e != "not")
DIMENSIONS: dict[str, Axis] = {
    "layer": "z", "level": "z", "tier": "z", "shelf": "z", "row": "y", "column": "x", "side": "x", "end": "x",
}  # fmt: skip
"""'the bottom layer', 'the front row', 'the middle column': which axis the word counts along."""
WHERE_AUX = frozenset(("'d", "did", "is", "'s", "are", "'re", "has", "have", "'ve", "does", "do"))
GONE_WORDS = frozenset(("go", "gone", "went", "get", "got", "put", "end", "up", "to"))
PLACE_TRAILERS = frozenset(("there", "here", "around", "somewhere", "anywhere", "about"))
MORE_TRAILERS = (
    "would be nice", "would be great", "would be good", "would be lovely", "would be perfect", "would help",
    "in here somewhere", "in here", "around here", "over there", "somewhere", "anywhere", "if you have one",
    "if there is one", "if you can find one", "if you have any", "if there are any", "for a sec",
    "for a second", "real quick", "when you get a chance", "when you can", "over to me", "over to us",
    "to me", "to us", "my way", "this way", "across", "over",
)
"""Words after the request that say nothing about which thing ('a cold beer would be nice')."""
AMOUNT_WORDS = frozenset(("little", "bit", "of", "touch", "dash", "hint", "splash", "lot", "lots", "real"))
"""'with a little sweetness', 'with a bit of a kick': how much, not what."""
LEAD_INS_BEFORE_PREPOSITION = frozenset(
    ("right", "just", "directly", "straight", "immediately", "over", "sitting", "lying", "standing", "resting",
     "placed", "kept", "sat", "located", "stood", "somewhere", "way")
)
"""'right behind the cheese', 'over by the milk', 'sitting in the stand': the preposition says where."""
CONSUMED = frozenset(("edible", "drinkable"))
INSTRUMENT_ENDS = frozenset(("with", "from", "out", "on", "off"))
"""'something to eat it with', 'something to drink out of': the thing is a tool, not food."""
CHANGE_VERBS = frozenset(("getting", "going", "becoming", "turning", "starting", "gone", "got", "gotten"))
"""'that coffee is getting cold': how it is changing, which says nothing about which one."""
PART_NOUNS = frozenset(("tip", "tips", "handle", "handles", "lid", "cap", "top", "blade", "edge", "head", "end",
                        "spout", "strap", "label", "base", "nozzle", "grip", "bristles", "nib"))
"""'with the flat tip', 'with a wooden handle': what a part is like, which scenes rarely say."""
PREDICATE_VERBS = frozenset(("is", "are", "looks", "look", "seems", "seem", "smells", "tastes", "feels"))
POSSESSIVES = frozenset(("my", "your", "our", "his", "her", "their"))
_MODALS = frozenset(("can", "could", "might", "may", "will", "would", "should", "to", "be", "able"))


MOVE_VERBS = frozenset(("slide", "toss", "chuck", "throw", "push", "scoot", "send", "lend", "borrow", "nab",
                        "gimme", "shove"))
"""Verbs that, like 'bring', only say the thing should come to the speaker ('slide the
Logitech over to me'), when the thing follows them."""


ADVERBS_BEFORE_STATES = frozenset(("still", "already", "totally", "completely", "fully", "nearly", "almost",
                                   "quite", "pretty", "slightly", "properly", "all"))
"""Adverbs that only grade the word after them ('still hot', 'nearly empty')."""
FASTENING = frozenset(("down", "together", "place", "shut", "closed", "open", "back", "up", "still"))
"""'hold it down', 'keep them together': a particle that makes holding fastening."""
PLEASANT = frozenset(("nice", "good", "lovely", "great", "amazing", "fresh", "sweet", "wonderful", "nicer"))
MODAL_STEMS = frozenset(("wo", "ca", "sha"))
"""What the tokenizer leaves of "won't", "can't", "shan't" before "n't"."""


def _plain_positions(words: list[str]) -> list[str]:
    """'the very top', 'the very back': 'very' before a position word only stresses it."""
    return [w for i, w in enumerate(words)
            if not (w == "very" and i + 1 < len(words) and (words[i + 1] in POSITION_WORDS
                                                             or words[i + 1] in MIDDLE_WORDS))]


def strip_lead_in(words: list[str]) -> list[str]:
    """Drop 'could you please bring me', 'I'd like', 'where is' and trailing 'please'."""
    out = list(words)
    changed = True
    while out and changed:
        changed = False
        if out[0] in {"please", "hey", "ok", "okay", "robot", "so", "now", "kindly", "just"}:
            out, changed = out[1:], True
        elif len(out) > 1 and out[0] in {"can", "could", "would", "will"} and out[1] in {"you", "i", "we"}:
            out, changed = out[2:], True
        elif (
            out[0] in {"i", "we"} and len(out) > 1 and out[1] in LEAD_FILLERS | LEAD_VERBS | {"'d", "'m", "am"}
        ):
            out, changed = out[1:], True
            while out and out[0] in (LEAD_FILLERS | {"'d", "'m", "am", "to", "have", "want", "need"}) - {"one"}:
                out = out[1:]
        elif out[0] in LEAD_VERBS or (
            out[0] in MOVE_VERBS and len(out) > 1 and out[1] in DETERMINERS | {"me", "us"}
        ):
            out, changed = out[1:], True
            while out and out[0] in {"me", "us", "over", "up", "out", "along", "here", "please"}:
                out = out[1:]
        elif out[:2] in (["where", "is"], ["where", "are"], ["is", "there"], ["are", "there"]):
            out, changed = out[2:], True
        elif out[0] == "where" and len(out) > 2 and out[1] in WHERE_AUX:
            out, changed = out[2:], True  # "where'd the haribo go", "where's my phone gone"
            while len(out) > 1 and out[-1] in GONE_WORDS:
                out = out[:-1]
        elif len(out) > 3 and out[0] in {"do", "does", "did"} and out[1] in {"you", "we", "i", "they"} and (
            out[2] in {"have", "got", "see"}
        ):
            out, changed = out[3:], True  # "do we have an antihistamine", "do you see a pen"
        elif len(out) > 3 and out[0] in {"have", "has"} and out[1] in {"you", "we", "i"} and out[2] == "got":
            out, changed = out[3:], True
        elif len(out) > 1 and out[0] in {"got", "gotta", "gonna"}:
            out, changed = out[1:], True  # "got a coke zero?", "gotta write this down"
        elif len(out) > 1 and out[:2] in (["you", "got"], ["we", "got"], ["any", "chance"]):
            out, changed = out[2:], True
        elif len(out) > 2 and out[0] in {"is", "are"} and out[-1] in PLACE_TRAILERS:
            out, changed = out[1:-1], True  # "is my sleep mask there?"
            while len(out) > 1 and out[-1] in {"on", "in", "over", "up", "down", "around", "out", "under"}:
                out = out[:-1]  # "is anything hot on there?": where the user looks
        elif out[0] == "which" and len(out) > 3 and (which := _which_lead(out)):
            out, changed = out[which:], True  # "which of these is a spirit?", "which one's flammable?"
        elif len(out) > 2 and out[:2] in (["is", "anything"], ["is", "something"], ["are", "any"]):
            out, changed = out[1:], True  # "is anything on here still hot?"
        elif len(out) > 2 and out[0] in {"can", "could", "may"} and out[1] in {"he", "she", "they", "it"}:
            out, changed = out[2:], True  # "can he have a milk-bone?"
            while out and out[0] in {"have", "get", "use", "eat", "drink", "take"}:
                out = out[1:]
    out = _drop_remaining(out)
    changed = True
    while out and changed:
        changed = False
        for tail in (*TRAILERS, *MORE_TRAILERS):
            size = len(tail.split())
            if len(out) > size and out[-size:] == tail.split():
                out, changed = out[:-size], True
    return out


REMAINING_CUES = frozenset(("any", "some", "still", "anything", "much", "many"))
SIDE_LEADS = frozenset(("the", "on", "to", "at", "far", "top", "bottom", "front", "back", "upper", "lower",
                        "middle", "centre", "center", "rear",
                        "from", "your", "my", "its", "their", "his", "her"))


def _which_lead(words: list[str]) -> int:
    """How many words 'which of these is', 'which one's', 'which ones are' take (0: none);
    what follows says what the thing is ('a spirit', 'flammable')."""
    for lead in (("which", "of", "these"), ("which", "of", "those"), ("which", "of", "them"),
                 ("which", "one"), ("which", "ones")):
        n = len(lead)
        if tuple(words[:n]) == lead and len(words) > n + 1 and words[n] in {"is", "are", "'s", "'re"}:
            return n + 1
    return 0


def _drop_remaining(words: list[str]) -> list[str]:
    """'any Oreos left?', 'is there some milk still left': a last 'left' after the noun
    means remaining, not the left side ('the one on the left', 'top left')."""
    if len(words) > 2 and words[-1] == "left" and words[-2] not in SIDE_LEADS \
            and any(w in REMAINING_CUES for w in words[:-1]):
        return words[:-1] if words[-2] != "still" else words[:-2]
    return words


def _longest(words: list[str], i: int, table: Collection[str]) -> int:
    """Length of the longest phrase of `table` starting at words[i], or 0."""
    for n in range(min(4, len(words) - i), 0, -1):
        if " ".join(words[i : i + n]) in table:
            return n
    return 0


class RequestParser:
    """Parses requests against one scene's vocabulary; `knowledge` knows compound nouns."""

    def __init__(self, vocabulary: Vocabulary, knowledge: Knowledge) -> None:
        self.vocabulary = vocabulary
        self.knowledge = knowledge

    def parse(self, text: str) -> Query:
        """The request's clauses that ask for a thing are read; the rest is talk around it
        (`clauses`). Where no clause names a thing, the whole text is read as before, so a
        need stated in any clause ("I spilled a bit") is found."""
        found = clauses.roles(text, _says_how_things_are)
        asks = [c.text for c in found if c.role == "asks"]
        if len(found) > 1 and asks:
            read = _appositions([(c, self._phrases(c)) for c in asks])
            if any(_names_something(p, self.knowledge) for _, phrases in read for p in phrases):
                merged = tuple(p for c, phrases in read for p in apply_needs(c, phrases, self.knowledge,
                                                                               self._noun_head))
                named = tuple(p for p in merged if p.head.kind != "vague" or p.modifiers)
                return Query(text, named or merged)  # a clause that names nothing adds nothing
        said = [c.text for c in found if c.role in ("asks", "states")]
        if len(found) > 1 and said and len(said) < len(found):
            # 'I need to protect my eyes while I solder': the main clauses say the need.
            main = " , ".join(said)
            phrases = apply_needs(main, self._phrases(main), self.knowledge, self._noun_head)
            if any(_names_something(p, self.knowledge) or p.head.kind == "noun" for p in phrases):
                return Query(text, phrases)
        whole = found[0].text if len(found) == 1 else text  # 'a snack, anything but chocolate' joined
        return Query(text, apply_needs(text, self._phrases(whole), self.knowledge, self._noun_head))

    def _phrases(self, text: str) -> tuple[NounPhrase, ...]:
        """The noun phrases of one clause, split at 'or' where an alternative starts."""
        words = _plain_positions(strip_lead_in(tokens(text)))
        if len(words) > 2 and _acts_on(words):
            words = ["something", "to", *words]  # 'I need to open this box': a thing to open it with
        parts: list[list[str]] = [[]]
        for i, word in enumerate(words):
            after = words[i + 1] if i + 1 < len(words) else ""
            if (
                word == "or"
                and parts[-1]
                and (after in DETERMINERS | VAGUE_HEADS or self._category_at(words, i + 1)
                     or self._thing_at(words, i + 1))
            ):
                parts.append([])
            elif not (word == "either" and not parts[-1]):
                parts[-1].append(word)
        return tuple(self.noun_phrase(p) for p in parts if p) or (NounPhrase("", Head("", "vague")),)

    def _thing_at(self, words: list[str], i: int) -> bool:
        """A household thing or a scene value starts at words[i] ('ketchup or mustard')."""
        for n in range(min(3, len(words) - i), 0, -1):
            said = " ".join(words[i : i + n])
            if self.knowledge.household.knows(said) or said in self.vocabulary.values:
                return True
        return False

    def _category_at(self, words: list[str], i: int) -> bool:
        return i < len(words) and any(same_category(words[i], c) for c in self.vocabulary.categories)

    # -- noun phrases ---------------------------------------------------------------------------

    def noun_phrase(self, words: list[str]) -> NounPhrase:
        said = " ".join(words)
        words = _drop_before_prepositions(_free_relative(words))
        if words[:2] == ["full", "of"] and len(words) > 2:
            words = ["something", "with", *words[2:]]  # '(which is) full of sugar'
        relative = _reduced_relative(words)
        if relative is not None:  # 'the thing the teapot's sitting on'
            head_words, relation, ref_words = relative
            inner = self.noun_phrase(head_words)
            ref = self.noun_phrase(ref_words)
            mod = RelationMod(" ".join(words[len(head_words):]), relation, ref)
            return NounPhrase(said, inner.head, (*inner.modifiers, mod), inner.unresolved)
        at = _subject_relative(words)
        if at is not None:  # 'the mug I poured the coffee into', 'that knife you used for the bread'
            inner = self.noun_phrase(words[:at])
            done = self._done_with(words[at + 1 :])
            return NounPhrase(said, inner.head, (*inner.modifiers, *done), inner.unresolved)
        while (
            len(words) > 2
            and words[0] in {"one", "any", "either", "some", "each", "all", "both"}
            and words[1] == "of"
        ):
            words = words[2:]
        cut = next((i for i in range(len(words)) if self._postmod_at(words, i)), len(words))
        head, pre, unresolved = self._head_and_premods(words[:cut])
        post, side, more = self._postmods(words[cut:], negated=False)
        mods = [*reversed(pre), *post]
        if side is not None:
            mods = [replace(m, side=side) if isinstance(m, RankMod) and m.side is None else m for m in mods]
        return NounPhrase(said, head, tuple(mods), tuple(unresolved + more))

    def _postmod_at(self, words: list[str], i: int) -> bool:
        """Whether a modifier after the noun starts at words[i]."""
        word = words[i]
        before = words[i - 1] if i else ""
        if i == 0 and word in DETERMINERS:
            return False
        if word in RELATIVE_PRONOUNS or word in {"to", "for", "from"} or _longest(words, i, EXCLUSIONS):
            return True
        if word in PREDICATE_VERBS and i > 0 and before not in DETERMINERS | COPULAS:
            return True  # 'that mug is gross': what follows says what the thing is like
        if (
            word in PRONOUNS
            and i + 1 < len(words)
            and words[i + 1] in _MODALS | COPULAS | frozenset(PURPOSE_VERBS)
        ):
            return word != "one" or i > 0
        if _longest(words, i, MADE_OF) or _longest(words, i, POSITION_PHRASES) > 1:
            return True
        n = _longest(words, i, PREPOSITIONS)
        return n > 0 and before not in DETERMINERS and (n > 1 or word not in {"left", "right"})

    def _group_noun(self, word: str) -> bool:
        """'tower', 'stack', 'pile', 'row': a group of objects the scene lists no object for."""
        return (GROUPS.get(word) in GROUP_KINDS
                and not any(same_category(word, c) for c in self.vocabulary.categories))

    def _head_and_premods(self, words: list[str]) -> tuple[Head, list[Modifier], list[str]]:
        content = [
            w for w in words if w not in DETERMINERS and w not in NUMBER_WORDS - {"one"} and not w.isdigit()
        ]
        extra: list[Modifier] = []
        unresolved_group: list[str] = []
        at = len(content) - 1 - content[::-1].index("of") if "of" in content else -1
        if at >= 0 and self._category_suffix(content) <= len(content) - at - 1:
            before, after = content[:at], content[at + 1 :]
            if before and after and before[-1] in MEASURE_WORDS:
                content = before[:-1] + after
            elif before and after and self._group_noun(after[-1]):
                unresolved_group = after  # 'the bottom block of the tall tower': a block; which tower
                content = before          # the scene does not say, so none is left out
            elif before and after and before[-1] in PACKAGE_HEADS:
                package = NounPhrase(before[-1], self._noun_head([before[-1]]))
                extra.append(RelationMod(f"in a {before[-1]}", "in", package))
                content = before[:-1] + after
        content = self._singular_value(content)
        if content and content[-1] in self.vocabulary.ids:
            object_id, category = self.vocabulary.ids[content[-1]]
            head = Head(content[-1], "object", (category,), ids=(object_id,))
            pre = [w for w in content[:-1] if not same_category(w, category)]
        elif not content or (content[-1] == "one" and len(content) > 1):
            head, pre = Head(" ".join(content[-1:]), "vague"), content[:-1]
        elif self._value_suffix(content) > 1:  # 'the red bull': a brand of two words
            head, pre = Head("", "vague"), content
        elif self._thing_noun(words, content):
            head, pre = self._noun_head(content[-1:]), content[:-1]
        elif len(content) >= 2 and self._bare_compound(content[-2:]):
            head, pre = Head(" ".join(content[-2:]), "noun"), content[:-2]  # 'duct tape' is a kind of its own
        elif (n := self._category_suffix(content)) > 0:
            said = " ".join(content[-n:])
            cats = tuple(c for c in self.vocabulary.categories if same_category(said, c))
            head, pre = Head(said, "category", cats), content[:-n]
        elif self._is_modifier(content[-1]) and not self._value_noun(content[-1]):
            head, pre = Head("", "vague"), content
        else:
            n = next((n for n in range(min(3, len(content)), 1, -1) if self._compound(content[-n:])), 1)
            head, pre = self._noun_head(content[-n:]), content[:-n]
        mods, unresolved = self._premods(pre)
        unresolved = [*unresolved, *unresolved_group]
        return head, [*extra, *mods], unresolved

    def _singular_value(self, content: list[str]) -> list[str]:
        """'the San Pellegrinos', 'two Snickers bars': a brand said in the plural is the brand."""
        if not content or self._value_suffix(content):
            return content
        for form in sorted(word_forms(content[-1])):
            if form != content[-1] and self._value_suffix([*content[:-1], form]) > 1:
                return [*content[:-1], form]
        return content

    def _bare_compound(self, words: list[str]) -> bool:
        """'duct tape', 'beach towel': a first word that is nothing by itself here (no scene
        word, no adjective, no thing the household file knows) and that WordNet joins with the
        noun into one name. Read as a word on its own it would be dropped, and any tape would do."""
        first = words[0]
        if self._is_modifier(first) or self.knowledge.household.knows(first) or first in DETERMINERS:
            return False
        if any(same_category(first, c) for c in self.vocabulary.categories):
            return False
        return self.knowledge.knows_compound(" ".join(words))

    def _value_suffix(self, content: list[str]) -> int:
        """Length of the longest scene value that ends the words ('red bull'), or 0."""
        for n in range(min(4, len(content)), 0, -1):
            if " ".join(content[-n:]) in self.vocabulary.values:
                return n
        return 0

    def _thing_noun(self, words: list[str], content: list[str]) -> bool:
        """'an orange' names the fruit, not the colour: a/an before a household thing."""
        last = content[-1]
        return (
            len(content) == 1
            and words[:1] in (["a"], ["an"])
            and self.knowledge.household.knows(last)
            and not self.knowledge.household.has(last, "drinkable")
            and last in self.vocabulary.values
        )

    def _category_suffix(self, content: list[str]) -> int:
        for n in range(min(4, len(content)), 0, -1):
            said = " ".join(content[-n:])
            if any(same_category(said, c) for c in self.vocabulary.categories):
                return n
        return 0

    def _compound(self, words: list[str]) -> bool:
        if self.knowledge.household.knows(" ".join(words)):
            return True  # 'hot sauce', 'sparkling water': a thing, not an adjective and a noun
        return not self._is_modifier(words[0]) and self.knowledge.knows_compound(" ".join(words))

    def _noun_head(self, words: list[str]) -> Head:
        said = " ".join(words)
        key = phrase_key(said)
        if said in VAGUE_HEADS:
            return Head(said, "vague")
        concept = HEAD_CONCEPTS.get(said) or HEAD_CONCEPTS.get(key)
        cats = tuple(c for c in self.vocabulary.categories if same_category(said, c))
        if not concept and not cats and not self.knowledge.household.knows(said):
            concept = PROPERTY_NOUNS.get(said)  # 'any booze?', 'anything dairy?': what has it
        if concept:
            return Head(said, "concept", concept=concept)
        return Head(said, "category", cats) if cats else Head(said, "noun")

    def _value_noun(self, word: str) -> bool:
        """A scene value that names a thing ('container: can' -> 'a can'), not an adjective."""
        if word not in self.vocabulary.values or word in ADJECTIVE_CONCEPTS or basic_color(word) is not None:
            return False
        if word in self.vocabulary.names or any(n.startswith(f"{word} ") for n in self.vocabulary.names):
            return False  # a brand that is also a noun ('the crest', 'the baileys', 'the jack')
        adjective = self._adjective(word, False)
        return (adjective is None or (isinstance(adjective, ValueMod) and adjective.kind is None)) and bool(
            self.knowledge.knows_word(word)
        )

    def _is_modifier(self, word: str) -> bool:
        return (
            word in self.vocabulary.values
            or word in MATERIAL_ADJECTIVES
            or basic_color(word) is not None
            or word in ORDINAL_WORDS
            or word in POSITION_WORDS
            or word in MIDDLE_WORDS
            or word in ADJECTIVE_CONCEPTS
            or word in STATE_ADJECTIVES
            or word in PATTERN_ADJECTIVES
            or word.startswith("non-")
        )

    # -- modifiers before the noun --------------------------------------------------------------

    def _premods(self, words: list[str]) -> tuple[list[Modifier], list[str]]:
        mods: list[Modifier] = []
        unresolved: list[str] = []
        negated = False
        i = 0
        while i < len(words):
            word = words[i]
            n = _longest(words, i, self.vocabulary.values)
            if word in {"and", ","} or (word in VAGUE_HEADS and i + 1 < len(words)):
                i += 1
                continue
            if word in NEGATIONS or word == "non":
                negated, i = not negated, i + 1
                continue
            if word in {"neither", "nor"} and i + 1 < len(words):  # 'neither black nor white'
                negated, i = True, i + 1
                continue
            if word in ADVERBS_BEFORE_STATES and i + 1 < len(words) and (
                words[i + 1] in STATE_ADJECTIVES or words[i + 1] in ADJECTIVE_CONCEPTS
            ):  # 'still full', 'still hot': not 'still' water
                i += 1
                continue
            if n:
                said = " ".join(words[i : i + n])
                known = self._adjective(said, negated) if n == 1 else None  # 'blue' is a colour
                kind = known.kind if isinstance(known, ValueMod) and known.value == said else None
                mods.append(ValueMod(said, said, kind, negated))
                i += n
            else:
                mod = self._adjective(word.removeprefix("non-"), negated != word.startswith("non-"))
                if mod is None:
                    unresolved.append(word)
                else:
                    mods.append(mod)
                i += 1
            negated = False
        return mods, unresolved

    def _adjective(self, word: str, negated: bool) -> Modifier | None:
        if word in UNRESOLVABLE:
            return None
        if word in ADJECTIVE_CONCEPTS:
            concept, positive = ADJECTIVE_CONCEPTS[word]
            return ConceptMod(word, concept, negated == positive)
        if word in MATERIAL_ADJECTIVES:
            return ValueMod(word, MATERIAL_ADJECTIVES[word], "material", negated)
        if basic_color(word) is not None:
            return ValueMod(word, word, "color", negated)
        if word in STATE_ADJECTIVES or word in PATTERN_ADJECTIVES:
            return ValueMod(word, word, "state" if word in STATE_ADJECTIVES else "pattern", negated)
        if negated:
            return None
        if word in ORDINAL_WORDS:
            return OrdinalMod(word, ORDINAL_WORDS[word])
        if word in POSITION_WORDS:
            return ExtremeMod(word, *POSITION_WORDS[word])
        if word in MIDDLE_WORDS:
            return MiddleMod(word)
        if word in ORDINALS:
            return RankMod(word, ORDINALS[word])
        return None

    # -- modifiers after the noun ---------------------------------------------------------------

    def _postmods(
        self, words: list[str], *, negated: bool
    ) -> tuple[list[Modifier], tuple[Axis, Direction] | None, list[str]]:
        mods: list[Modifier] = []
        unresolved: list[str] = []
        side: tuple[Axis, Direction] | None = None
        i = 0
        while i < len(words):
            word, rest = words[i], words[i + 1 :]
            exclusion = _longest(words, i, EXCLUSIONS)
            if word in {"and", ",", "also", "please"} or (word == "for" and rest[:1] in (["me"], ["us"])):
                i += 2 if word == "for" else 1
            elif word in NEGATIONS and exclusion == 0:
                negated, i = not negated, i + 1
            elif exclusion or (negated and word in DETERMINERS | VAGUE_HEADS):
                ref = self.noun_phrase(words[i + exclusion :])
                mods.append(ExclusionMod(" ".join(words[i:]), ref))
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
            elif word == "from" and (n := _longest(rest, 1 if rest[:1] == ["the"] else 0, FROM_SIDES)):
                skip = 1 if rest[:1] == ["the"] else 0
                side = FROM_SIDES[" ".join(rest[skip : skip + n])]
                i += 1 + skip + n
            elif (
                (word in {"to", "for"} or word in PRONOUNS)
                and not _longest(words, i, POSITION_PHRASES)
                and not (_longest(words, i, PREPOSITIONS))
            ):
                end = next(
                    (
                        j
                        for j in range(i + 1, len(words))
                        if words[j] in RELATIVE_PRONOUNS | NEGATIONS or _longest(words, j, _EXCLUDING)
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
            elif n := _longest(words, i, MADE_OF):
                values, more = self._premods(words[i + n :])
                mods.extend(replace(v, negated=negated) if isinstance(v, ValueMod) else v for v in values)
                unresolved.extend(more)
                i = len(words)
            else:
                n_prep, n_pos = _longest(words, i, PREPOSITIONS), _longest(words, i, POSITION_PHRASES)
                if n_prep and (n_prep > n_pos or (n_prep == n_pos and i + n_prep < len(words))):
                    end = _purpose_at(words, i + n_prep + 1)  # 'without caffeine | to drink'
                    if words[i + n_prep : i + n_prep + 1] in (["here"], ["there"]):
                        end = i + n_prep + 1  # 'on here | still hot': where the user looks, then more
                    mods.append(self._relation(words[i : i + n_prep], words[i + n_prep : end], negated))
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
        if len(words) > 1 and words[0] in {"smells", "smell", "smelling"} and words[1] in PLEASANT:
            return [ConceptMod(" ".join(words[:2]), "fragrant", negated)], None, []  # 'smells lovely'
        having = False
        i = 0
        while i < len(words) and (words[i] in COPULAS or words[i] in NEGATIONS or words[i] in MODAL_STEMS):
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
        cut = next((j for j in range(len(rest)) if self._postmod_at(rest, j) and j > 0), len(rest))
        if self._postmod_at(rest, 0):
            cut = 0
        adjectives, unresolved = self._premods(rest[:cut])
        if negated:
            unresolved += [f"not {m.said}" for m in adjectives if isinstance(m, RELATIVE_KINDS)]
        mods: list[Modifier] = [_negate(m) if negated else m for m in adjectives]
        post, side, more = self._postmods(rest[cut:], negated=negated)
        return [*mods, *post], side, unresolved + more

    def _done_with(self, words: list[str]) -> tuple[Modifier, ...]:
        """What a relative clause says was done with the thing: a thing put into, poured
        out of or set on it is what it holds ('I poured the coffee into'); a use names a
        purpose ('I cut the bread with'); anything else ('you used for the bread', 'I was
        reading') is history the scene cannot show, which leaves no one out."""
        rest, skipped, modal = list(words), "", False
        while rest and rest[0] in CLAUSE_AUX:
            skipped, rest = rest[0], rest[1:]
            modal = modal or skipped in MODAL_AUX
        if skipped and (not rest or rest[0] in _PREPOSITION_WORDS):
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
                if concept == "container" and set(words[at + 1 :]) & FASTENING:
                    return None  # 'to hold the gauze down' fastens it; it does not hold it inside
                return ConceptMod(" ".join(words), concept)
        return None

    def _relation(self, prep: list[str], words: list[str], negated: bool) -> Modifier:
        relation = PREPOSITIONS[" ".join(prep)]
        if relation == "has-not":
            relation, negated = "has", not negated
        if relation == "has":
            for tail in _WITH_TAILS:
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


SUBJECTS = frozenset(("i", "you", "we", "he", "she", "they"))
CLAUSE_AUX = frozenset(("was", "were", "am", "'m", "'ve", "have", "had", "'d", "just", "already", "did",
                        "still", "always", "usually", "will", "'ll", "can", "could", "is", "'s", "are", "'re",
                        "only", "recently", "earlier"))
"""Words between a relative clause's subject and its verb ('I was just', 'you'd already')."""
OBJECT_PRONOUNS = frozenset(("it", "them", "him", "her", "this", "these", "those"))
NOT_IN_A_HEAD = COPULAS | frozenset(("what", "where", "which", "how", "who", "why", "needs", "need", "want",
                                     "wants", "mine", "yours", "ours", "theirs", "and", "or", "but"))
"""Words no noun phrase before a relative clause holds: a question word, a verb, a clause."""
MODAL_AUX = frozenset(("can", "could", "will", "'ll", "would", "'d", "should", "might", "may"))
HOLDING_ENDS = ("out of", "into", "in", "inside", "from", "onto", "on", "on top of", "off")
"""Prepositions ending a clause about what went into, onto or out of the thing."""


def _free_relative(words: list[str]) -> list[str]:
    """'whatever's got water in it', 'whichever is open': the thing that is so."""
    if not words or words[0] not in {"whatever", "whichever"}:
        return words
    rest = words[1:]
    if rest[:2] in (["'s", "got"], ["has", "got"], ["is", "got"]):
        rest = ["has", *rest[2:]]
    if rest[:1] in (["'s"], ["is"], ["are"], ["has"], ["have"], ["holds"], ["contains"]):
        return ["something", "that", *rest]
    return ["something", *rest]


def _subject_relative(words: list[str]) -> int | None:
    """Where a relative clause without 'that' starts ('the mug | I poured the coffee into',
    'that knife | you used'): a subject pronoun after a noun phrase that starts with a
    determiner and ends in a noun, followed by more words."""
    if len(words) < 3 or words[0] not in DETERMINERS | POSSESSIVES:
        return None
    for j in range(1, len(words) - 1):
        if words[j] in SUBJECTS and words[j - 1] not in DETERMINERS | POSSESSIVES | _PREPOSITION_WORDS:
            # A relative clause has a gap: 'the mug I washed', never 'the mug I washed it'.
            return None if set(words[j + 1 :]) & OBJECT_PRONOUNS else j
        if words[j] in RELATIVE_PRONOUNS or words[j] in _PREPOSITION_WORDS or words[j] in NOT_IN_A_HEAD:
            return None
    return None


NAMING_HEADS = frozenset(("category", "noun", "concept", "object"))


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


def _drop_before_prepositions(words: list[str]) -> list[str]:
    """Drop an intensifier or a posture verb right before a preposition ('right behind')."""
    out = list(words)
    for i in range(len(out) - 2, 0, -1):  # from the right: 'sitting just behind'
        if out[i] in LEAD_INS_BEFORE_PREPOSITION and _longest(out, i + 1, PREPOSITIONS):
            del out[i]
    return out


INVERSE_RELATIONS = {"on": "under", "in": "has", "under": "on", "inside": "has", "behind": "front-of",
                     "beside": "near", "by": "near", "near": "near", "next to": "near"}  # fmt: skip
"""'the thing the teapot is on' is under the teapot; 'the box the pens are in' holds them."""
_COPULA_FORMS = frozenset(("'s", "is", "are", "'re", "was", "were"))


def _reduced_relative(words: list[str]) -> tuple[list[str], str, list[str]] | None:
    """'the thing the teapot's sitting on' -> (['the', 'thing'], 'under', ['the', 'teapot']): a noun,
    then a clause without 'that' whose subject rests on, in or by it, ending in the preposition."""
    for n in (2, 1):
        if len(words) < 5 or " ".join(words[-n:]) not in INVERSE_RELATIONS:
            continue
        body = words[:-n]
        while body and body[-1] in LEAD_INS_BEFORE_PREPOSITION | {"stored", "put", "left"}:
            body = body[:-1]
        if not body or body[-1] not in _COPULA_FORMS:
            continue
        body = body[:-1]
        starts = [i for i in range(1, len(body)) if body[i] in DETERMINERS and body[i - 1] not in DETERMINERS]
        if not starts:
            continue
        at = starts[-1]
        return body[:at], INVERSE_RELATIONS[" ".join(words[-n:])], body[at:]
    return None


def _says_how_things_are(words: list[str], text: str) -> bool:
    """A clause that states a need or a fact rather than asking ('I spilled a bit', 'these
    papers keep falling apart'); by the parse where spaCy is installed."""
    if statement(words, text):
        return True
    arcs = dependency.parse(text)
    return arcs is not None and dependency.states_a_fact(arcs)


NEED_VERBS = frozenset(w for need in NEEDS for w in need.words if " " not in w) | frozenset(PURPOSE_VERBS)


def _purpose_at(words: list[str], start: int) -> int:
    """Where a purpose ('to drink', 'for cutting') starts at or after `start`, else the end."""
    for j in range(start, len(words) - 1):
        if words[j] in {"to", "for"} and words[j + 1] in NEED_VERBS:
            return j
    return len(words)


def _acts_on(words: list[str]) -> bool:
    """'open this box', 'write this number down', 'fix my glasses': a verb of a use or need
    and then the thing it acts on, so the request is for something to do it with."""
    return words[0] in NEED_VERBS and words[1] in {"this", "these", "that", "those", "my", "our", "the", "it"}


def _for_whom(words: list[str]) -> bool:
    """'for my hot dog', 'for the kids', 'for my old fashioned': a purpose named by a noun
    phrase, which says what the thing is for but leaves out none that fit the head."""
    if len(words) == 2 and words[0] == "for":  # 'the book for maths', not 'for cutting'
        return words[1] not in PURPOSE_VERBS and not words[1].endswith("ing")
    return len(words) > 2 and words[0] == "for" and words[1] in POSSESSIVES | {"the", "a", "an", "this", "that"}


def _names_something(phrase: NounPhrase, knowledge: Knowledge) -> bool:
    """Whether a clause's phrase names a thing or a value, so that clause is the request."""
    if informative(phrase, knowledge):
        return True
    return phrase.head.kind != "unknown" and any(
        isinstance(m, ValueMod | ConceptMod)
        or (isinstance(m, RelationMod) and _names_something(m.ref, knowledge))
        for m in phrase.modifiers
    )


def singular_dimension(word: str) -> str:
    return word[:-1] if word.endswith("s") and word[:-1] in DIMENSIONS else word


def _negate(mod: Modifier) -> Modifier:
    """`mod` negated where negation means something (values, concepts, relations)."""
    if isinstance(mod, ValueMod | ConceptMod | RelationMod):
        return replace(mod, negated=not mod.negated)
    return mod
