"""What an object is called, holds and is packed in, from its category and attributes;
WordNet opened lazily, on the first question the word lists cannot answer."""

from __future__ import annotations

from pathlib import Path

from whichone.language.grounding.concepts import CONTENT_KEYS, PACKAGE_HEADS
from whichone.language.grounding.household import Household, household
from whichone.language.grounding.object_words import HOLDERS, KNOWN_WORDS, ObjectWords, affirmed, key_forms
from whichone.language.grounding.query import NAME_KEYS
from whichone.language.grounding.wordnet_senses import domain_sense
from whichone.language.wordnet import DEBIAN_WORDNET, Sense, WordNet, WordNetMissing, open_wordnet
from whichone.scene import Scene, SceneObject


class Naming:
    """Word lists plus (lazily) WordNet, and the words an object is known by.
    `use_wordnet=False` forces the word list alone."""

    def __init__(
        self, wordnet_source: Path = DEBIAN_WORDNET, cache: Path | None = None, *, use_wordnet: bool = True
    ) -> None:
        self.wordnet_source = wordnet_source
        self.cache = cache
        self.use_wordnet = use_wordnet
        self._wordnet: WordNet | WordNetMissing | None = None

    @property
    def wordnet(self) -> WordNet | WordNetMissing:
        """The loaded WordNet, or why it is missing; loaded on first use."""
        if self._wordnet is None:
            if self.use_wordnet:
                self._wordnet = open_wordnet(self.wordnet_source, self.cache)
            else:
                self._wordnet = WordNetMissing("WordNet is switched off")
        return self._wordnet

    def missing(self) -> str | None:
        """Why WordNet cannot be used, or None when it can (loads it)."""
        loaded = self.wordnet
        return loaded.message if isinstance(loaded, WordNetMissing) else None

    def knows_word(self, phrase: str) -> bool | None:
        """Whether the phrase is a noun we know (None: not in the word list, and no WordNet)."""
        if key_forms(phrase) & KNOWN_WORDS:
            return True
        loaded = self.wordnet
        if isinstance(loaded, WordNetMissing):
            return None
        return loaded.knows(phrase)

    def knows_in_word_list(self, phrase: str) -> bool:
        return bool(key_forms(phrase) & KNOWN_WORDS)

    def knows_compound(self, phrase: str) -> bool:
        """A multi-word noun the word list or WordNet knows ('box cutter', 'water bottle')."""
        if self.knows_in_word_list(phrase):
            return True
        loaded = self.wordnet
        return not isinstance(loaded, WordNetMissing) and loaded.knows(phrase)

    def domain_sense(self, phrase: str) -> Sense | None:
        """The sense a tabletop object of this name has: the first artifact/food/object/substance sense."""
        loaded = self.wordnet
        return None if isinstance(loaded, WordNetMissing) else domain_sense(loaded, phrase)

    def words_of(self, obj: SceneObject, scene: Scene | None = None) -> ObjectWords:
        """What `obj` is called, holds and is packed in, from its category and attributes.

        A category such as 'cola can' or 'can of cola' names its contents only when the
        scene lists nothing inside the object (else the contents are objects of their own).
        """
        category = " ".join(obj.category.lower().replace("-", " ").split())
        parts = category.split()
        own, contents, packages = [category], [], []
        holds_objects = scene is not None and bool(scene.contents(obj.id))
        if self.household.knows(category) and len(parts) > 1:
            pass  # 'cold pack', 'ice bucket', 'egg carton': a thing of its own, not a package of 'cold'
        elif " of " in f" {category} ":
            before, _, after = category.partition(" of ")
            if before.split() and before.split()[-1] in PACKAGE_HEADS:
                packages.append(before)
                if not holds_objects:
                    contents.append(after)
        elif len(parts) > 1 and parts[-1] in PACKAGE_HEADS | HOLDERS:
            packages.append(parts[-1])
            if not holds_objects and self._names_a_thing(" ".join(parts[:-1])):
                contents.append(" ".join(parts[:-1]))  # 'cola can', not 'sippy cup' or 'travel mug'
        elif len(parts) == 1 and parts[0] in PACKAGE_HEADS:
            packages.append(category)  # 'category: can' with 'contents: cola' comes in a can
        if len(parts) > 1 and not self.knows_in_word_list(category):
            own.append(parts[-1])
        values = [v.lower() for v in obj.categorical().values()]
        contents.extend(v.lower() for k, v in obj.categorical().items() if k.lower() in CONTENT_KEYS)
        packages.extend(values)
        # A value read as negated ('not dirty') is kept whole: its words do not say it is dirty.
        said = affirmed(values)
        markers = frozenset(w for text in (category, *said) for w in (text, *text.replace(",", " ").split()))
        value_words = frozenset(w for text in said for w in (text, *text.replace(",", " ").split()))
        flavours = [v.lower() for k, v in obj.categorical().items() if k.lower() in ("flavor", "flavour")]
        compounds = tuple(f"{f} {c}" for f in flavours for c in contents)  # chocolate + milk
        names = tuple(
            self._kind_name(v.lower(), category) for k, v in obj.categorical().items()
            if k.lower() == "brand" or (k.lower() in NAME_KEYS and self._names_a_kind(v.lower(), category))
        )  # 'kind: phillips' names nothing known; 'kind: hand towel' does, and 'kind: duct' on a tape roll
        names += tuple(  # 'scent: citronella' on a candle: a citronella candle
            joined for v in obj.categorical().values()
            if (joined := f"{v.lower()} {category}") not in names and self.household.knows(joined)
        )
        return ObjectWords(tuple(own), tuple(contents), tuple(packages), markers, names, value_words, compounds)

    def _names_a_kind(self, value: str, category: str) -> bool:
        """Whether a kind value names a known thing, alone or with the category's words."""
        return self.household.knows(value) or self._kind_name(value, category) != value

    def _kind_name(self, value: str, category: str) -> str:
        """A kind value with its category (or the category's first words) when the two name a
        known thing: a knife of kind butter is a butter knife, not butter."""
        joined = f"{value} {category}"
        if self.household.knows(joined):
            return joined
        # a tape roll of kind duct is duct tape: the kind with the word of the category it narrows
        return next((j for w in category.split()[:-1] if self.household.knows(j := f"{value} {w}")), value)

    def _names_a_thing(self, words: str) -> bool:
        """Whether a category's first words name a thing it may hold ('cola', 'salt'), not a
        kind of package ('sippy', 'travel')."""
        if self.household.knows(words) or self.knows_in_word_list(words):
            return True
        loaded = self.wordnet
        if isinstance(loaded, WordNetMissing):
            return True  # without WordNet, as before: the words are taken as contents
        sense = domain_sense(loaded, words)
        return sense is not None and sense.lexname in ("noun.food", "noun.substance", "noun.plant")

    @property
    def household(self) -> Household:
        return household()
