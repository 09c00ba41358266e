"""Which word of a noun phrase is its head, and what kind of head: a scene category ('the
chocolate bars'), an object id, a concept ('a drink'), a household noun, a brand of two
words ('the red bull'), a compound WordNet knows ('duct tape'), or none ('the blue one')."""

from __future__ import annotations

from whichone.features.colors import basic_color
from whichone.language.grounding.concepts import (
    ADJECTIVE_CONCEPTS,
    HEAD_CONCEPTS,
    PACKAGE_HEADS,
    PROPERTY_NOUNS,
)
from whichone.language.grounding.knowledge import same_category
from whichone.language.grounding.premods import PremodReader
from whichone.language.grounding.query import Head, Modifier, NounPhrase, RelationMod, ValueMod
from whichone.language.grounding.relations import GROUP_KINDS, GROUPS
from whichone.language.grounding.wordlists import words
from whichone.language.lexicon import (
    DETERMINERS,
    MATERIAL_ADJECTIVES,
    MIDDLE_WORDS,
    NUMBER_WORDS,
    ORDINAL_WORDS,
    PATTERN_ADJECTIVES,
    POSITION_WORDS,
    STATE_ADJECTIVES,
    VAGUE_HEADS,
    phrase_key,
    word_forms,
)

MEASURE_WORDS = words("measure_words")
THING_WORDS = words("thing_words")
"""'the gauge thing', 'that remote thingy': a vague noun after a noun that names the thing."""
"""'a pair of scissors', 'a slice of cake': the noun after 'of' is the thing."""


class HeadReader(PremodReader):
    """Finds a noun phrase's head among one scene's words and the household's."""

    def _thing_at(self, words: list[str], i: int) -> bool:
        """A household thing or a scene value starts at words[i] ('ketchup or mustard')."""
        for n in range(min(3, len(words) - i), 0, -1):
            said = " ".join(words[i : i + n])
            if self.knowledge.household.knows(said) or said in self.vocabulary.values:
                return True
        return False

    def _category_at(self, words: list[str], i: int) -> bool:
        return i < len(words) and any(same_category(words[i], c) for c in self.vocabulary.categories)

    def _group_noun(self, word: str) -> bool:
        """'tower', 'stack', 'pile', 'row': a group of objects the scene lists no object for."""
        return (GROUPS.get(word) in GROUP_KINDS
                and not any(same_category(word, c) for c in self.vocabulary.categories))

    def _head_and_premods(self, words: list[str]) -> tuple[Head, list[Modifier], list[str]]:
        content = [
            w for w in words if w not in DETERMINERS and w not in NUMBER_WORDS - {"one"} and not w.isdigit()
        ]
        if len(content) > 1 and content[-1] in THING_WORDS and not self._is_modifier(content[-2]) \
                and (self._category_suffix(content[:-1]) or self.knowledge.household.knows(content[-2])):
            content = content[:-1]  # 'that gauge thing', 'the charger thingy': the noun before names it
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
            elif before and after and self._holder_of_objects(before[-1], after):
                # 'the bowl of limes' where the bowl and the limes are objects: the bowl, holding them
                held = NounPhrase(" ".join(after), self._noun_head(after))
                extra.append(RelationMod(f"with {' '.join(after)}", "has", held))
                content = before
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

    def _holder_of_objects(self, holder: str, held: list[str]) -> bool:
        """'bowl' in 'the bowl of limes' when the scene lists both as objects (not a can of
        cola, which is one object): the container is the thing asked for."""
        return holder in PACKAGE_HEADS and self._category_suffix([holder]) == 1 \
            and self._category_suffix(held) == len(held)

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
