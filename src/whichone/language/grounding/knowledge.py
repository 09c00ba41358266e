"""What the grounder knows about words: category matches, concepts, kinds of things.

Word lists first (`lexicon`, `concepts`), WordNet second, when it is installed.
WordNet is opened lazily, on the first question the word lists cannot answer, so exact
category requests never pay for loading it. Every answer is a `Verdict` that says where
it came from, so the grounder can tell the user when it only had the word list.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Literal

from whichone.language.grounding.concepts import (
    CONCEPTS,
    CONTENT_KEYS,
    HEAD_CONCEPTS,
    PACKAGE_HEADS,
    Concept,
)
from whichone.language.grounding.household import Household, household
from whichone.language.grounding.query import NAME_KEYS
from whichone.language.lexicon import SYNONYMS, phrase_key, synonym_keys, word_forms
from whichone.language.wordnet import DEBIAN_WORDNET, Sense, WordNet, WordNetMissing, open_wordnet
from whichone.scene import Scene, SceneObject

DOMAIN_LEXNAMES = ("noun.artifact", "noun.food", "noun.object", "noun.substance")
"""Where the sense of a tabletop category is looked for first ('plum' the fruit, not the tree)."""
LIVING_LEXNAMES = ("noun.plant", "noun.animal")
REQUEST_LEXNAMES = frozenset((*DOMAIN_LEXNAMES, *LIVING_LEXNAMES, "noun.Tops"))
"""Senses of a request noun that may name a kind of tabletop thing."""

Source = Literal["words", "household", "wordnet", "unknown"]
SEALED = frozenset(
    ("can", "bottle", "carton", "box", "jar", "flask", "thermos", "tin", "packet", "bag", "pouch", "tub",
     "pack", "package", "tube", "sachet")
)
"""Packages perception cannot see into: with no contents given, what they hold is unknown."""
HOLDERS = frozenset(
    ("shaker", "cellar", "mill", "grinder", "dispenser", "dish", "holder", "caddy", "rack", "stand", "boat",
     "bucket", "cruet", "canister", "crock")
)
"""Heads of a category that hold what its first words name: 'pass the salt' means the salt shaker."""



@dataclass(frozen=True)
class Verdict:
    """Yes, no or unknown (None), and what decided it."""

    value: bool | None
    source: Source

    @staticmethod
    def unknown() -> Verdict:
        return Verdict(None, "unknown")


@dataclass(frozen=True)
class ObjectWords:
    """The words an object is known by: what it is, what it holds, what package it is in."""

    own: tuple[str, ...]
    contents: tuple[str, ...]
    packages: tuple[str, ...]
    markers: frozenset[str]
    names: tuple[str, ...] = ()
    """Brand and kind values: more names for what it is."""
    values: frozenset[str] = frozenset()
    """The words of its attribute values alone (not its category)."""
    compounds: tuple[str, ...] = ()
    """A flavour with what it flavours ('chocolate milk'): evidence for, never against."""


def key_forms(phrase: str) -> frozenset[str]:
    """Keys of `phrase` with its last word in every form it may have ('glasses': glasses, glass)."""
    parts = phrase.lower().replace("-", " ").split()
    if not parts:
        return frozenset()
    return frozenset(" ".join([*parts[:-1], form]) for form in word_forms(parts[-1]))


def same_category(said: str, category: str) -> bool:
    """Whether `said` names `category`: plurals, synonyms, or the head of a compound ('car', 'toy car')."""
    said_keys, cat_keys = key_forms(said), key_forms(category)
    if said_keys & cat_keys:
        return True
    said_syn = set().union(*(synonym_keys(k) for k in said_keys)) if said_keys else set()
    if said_syn & set().union(*(synonym_keys(k) for k in cat_keys)):
        return True
    cat_words = category.lower().split()
    return len(said.split()) == 1 and len(cat_words) > 1 and bool(word_forms(cat_words[-1]) & said_keys)


_KNOWN_WORDS = (
    frozenset(phrase_key(p) for concept in CONCEPTS.values() for p in (*concept.members, *concept.non_members))
    | frozenset(phrase_key(p) for group in SYNONYMS for p in group)
    | frozenset(HEAD_CONCEPTS)
    | PACKAGE_HEADS
    | frozenset(phrase_key(n) for n in household().entries)
)


@lru_cache(maxsize=64)
def _list_keys(concept: Concept) -> tuple[frozenset[str], frozenset[str]]:
    """The concept's members and non-members as phrase keys."""
    members = frozenset(phrase_key(m) for m in concept.members) | concept.members
    return members, frozenset(phrase_key(m) for m in concept.non_members) | concept.non_members


class Knowledge:
    """Word lists plus (lazily) WordNet. `use_wordnet=False` forces the word list alone."""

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
        if key_forms(phrase) & _KNOWN_WORDS:
            return True
        loaded = self.wordnet
        if isinstance(loaded, WordNetMissing):
            return None
        return loaded.knows(phrase)

    def knows_in_word_list(self, phrase: str) -> bool:
        return bool(key_forms(phrase) & _KNOWN_WORDS)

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
        markers = frozenset(w for text in (category, *values) for w in (text, *text.replace(",", " ").split()))
        value_words = frozenset(w for text in values for w in (text, *text.replace(",", " ").split()))
        flavours = [v.lower() for k, v in obj.categorical().items() if k.lower() in ("flavor", "flavour")]
        compounds = tuple(f"{f} {c}" for f in flavours for c in contents)  # chocolate + milk
        names = tuple(
            self._kind_name(v.lower(), category) for k, v in obj.categorical().items()
            if k.lower() == "brand" or (k.lower() in NAME_KEYS and self.household.knows(v.lower()))
        )  # 'kind: phillips' names nothing known; 'kind: hand towel' does
        names += tuple(  # 'scent: citronella' on a candle: a citronella candle
            joined for v in obj.categorical().values()
            if (joined := f"{v.lower()} {category}") not in names and self.household.knows(joined)
        )
        return ObjectWords(tuple(own), tuple(contents), tuple(packages), markers, names, value_words, compounds)

    def _kind_name(self, value: str, category: str) -> str:
        """A kind value with its category when the two name a known thing: a knife of kind
        butter is a butter knife, not butter."""
        joined = f"{value} {category}"
        return joined if self.household.knows(joined) else value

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

    def household_names(self, obj: SceneObject, scene: Scene | None, *, contents: bool = True) -> list[str]:
        """The household entries an object is known by: category, its head, brand, kind, contents."""
        named = self.words_of(obj, scene)
        phrases = [*named.own, *named.names, *(named.contents if contents else ()),
                   *(named.compounds if contents else ())]
        found: list[str] = []
        for said in phrases:
            brand = said in named.names
            phrase = said if brand else _before_with(said)  # 'tea with honey' is tea
            keys = [phrase, phrase.replace("-", " "), *sorted(key_forms(phrase))]
            heads = [] if brand else [k for k in _head_keys(phrase) if self.household.knows(k)]
            mods = [k for k in _modifier_keys(phrase) if self.household.knows(k)]
            more = [*heads[:1], *mods] if heads else []
            if not brand and _head_keys(phrase) and set(_head_keys(phrase)) & (PACKAGE_HEADS | PORTIONS):
                more = [*mods, *more]  # 'sugar packets', 'sweetener sachets': what is packed decides
            for key in keys + more:  # 'melatonin gummies': gummies, and melatonin, both known
                if self.household.knows(key):
                    if key not in found:
                        found.append(key)
                    if key in keys:
                        break
        return _most_specific(self.household, found)

    def household_kind(self, obj: SceneObject, noun: str, scene: Scene | None = None) -> bool:
        """Whether the household file makes `obj` a kind of `noun` (a pepsi is a cola)."""
        wanted = key_forms(noun)
        return any(
            key_forms(kind) & wanted
            for name in self.household_names(obj, scene)
            for kind in self.household.kinds(name)
        )

    def household_verdict(self, obj: SceneObject, concept: Concept, scene: Scene | None) -> Verdict | None:
        """What the household file says of `obj` and `concept`: yes when any name has it."""
        names = self.household_names(obj, scene)
        said = [self.household.has(n, concept.name) for n in names]
        if True in said or any(concept.name in self.household.kinds(n)[1:] for n in names):
            return Verdict(True, "household")  # has it, or is a kind of it (a beaker is a container)
        inner = self.inner(obj, scene)
        if inner:  # a bottle of something: what it holds decides, and all of it must be known
            known = [self._names_of(p, obj, scene) for p in inner]
            if all(known) and all(self.household.has(k[0], concept.name) is False for k in known):
                return Verdict(False, "household")
            if not all(known):
                return None
        if concept.consumable and names and all(
            self.household.has(n, "edible") is False and self.household.has(n, "drinkable") is False
            for n in names
        ) and not self._holds_unknown(obj, scene):
            return Verdict(False, "household")
        if False in said and not self._holds_unknown(obj, scene, concept):
            return Verdict(False, "household")
        entry = self.household.data.properties.get(concept.name)
        if entry is not None and entry.closed and names and not self._holds_unknown(obj, scene):
            return Verdict(False, "household")  # a lamp is known, and not among what moisturises
        return None

    def _holds_unknown(self, obj: SceneObject, scene: Scene | None, concept: Concept | None = None) -> bool:
        """A closed package whose contents the scene does not give, and whose brand is not
        known: what it holds cannot be judged (a tin of something)."""
        if concept is not None and not concept.through_contents:
            return False
        named = self.words_of(obj, scene)
        if named.contents or (scene is not None and scene.contents(obj.id)):
            return False
        kinds = set(named.own) | {
            k for n in self.household_names(obj, scene, contents=False) for k in self.household.kinds(n)
        }
        if not kinds & SEALED:
            return False
        return not any(self.household.knows(n.replace("-", " ")) for n in named.names)

    def may_hold(self, obj: SceneObject, noun: str, scene: Scene | None) -> bool:
        """Whether `obj` is a closed package whose contents are not given and `noun` is a food
        or substance it may hold: 'some cinnamon' may be in a jar nobody said the contents of."""
        if not self._holds_unknown(obj, scene):
            return False
        known = self.household.knows(noun) and (
            self.household.has(noun, "edible") or self.household.has(noun, "drinkable")
        )
        sense = None if known else self.domain_sense(noun)
        return known or (sense is not None and sense.lexname in ("noun.food", "noun.substance", "noun.plant"))

    def phrase_in(self, phrase: str, concept: Concept) -> Verdict:
        """Whether a thing called `phrase` belongs to `concept`: word list, then WordNet.

        The word list is taken as complete for the words it holds: one it files only under
        other concepts is not in this one when WordNet cannot say.
        """
        keys = key_forms(phrase)
        members, non_members = _list_keys(concept)
        if keys & members:
            return Verdict(True, "words")
        if keys & non_members:
            return Verdict(False, "words")
        loaded = self.wordnet
        sense = None if isinstance(loaded, WordNetMissing) else (
            domain_sense(loaded, phrase) or head_sense(loaded, phrase)
        )
        if sense is None or isinstance(loaded, WordNetMissing):
            # A word the lists file under other concepts only ('box cutter' is not food).
            closed = concept.closed_list and keys & _KNOWN_WORDS
            return Verdict(False, "words") if closed else Verdict.unknown()
        if concept.lexnames and sense.lexname not in concept.lexnames:
            return Verdict(False, "wordnet")
        if not concept.anchors:
            return Verdict.unknown()
        above = loaded.closure(sense.name)
        if above & concept.excluded:
            return Verdict(False, "wordnet")
        return Verdict(bool(above & concept.anchors), "wordnet")

    def in_concept(self, obj: SceneObject, concept: Concept, scene: Scene | None = None) -> Verdict:
        """Whether `obj` belongs to `concept`: markers, then its names, contents and package."""
        if concept.any_of:
            parts = [self.in_concept(obj, CONCEPTS[p], scene) for p in concept.any_of]
            if any(v.value for v in parts):
                return next(v for v in parts if v.value)
            if parts and all(v.value is False for v in parts):
                return Verdict(False, parts[0].source)
            return Verdict.unknown()
        named = self.words_of(obj, scene)
        if named.values & concept.anti_markers:
            return Verdict(False, "words")
        if named.values & concept.markers:
            return Verdict(True, "words")
        known = self.household_verdict(obj, concept, scene)
        if known is not None:
            return known
        if named.markers & concept.anti_markers:
            return Verdict(False, "words")
        if named.markers & concept.markers:
            return Verdict(True, "words")
        if self._holds_unknown(obj, scene, concept):
            return Verdict.unknown()
        phrases = [*named.own, *named.names]
        if concept.through_contents:
            phrases.extend(named.contents)
        if concept.through_package:
            phrases.extend(named.packages)
        verdicts = [self.phrase_in(p, concept) for p in phrases]
        for verdict in verdicts:
            if verdict.value:
                return verdict
        if concept.through_contents and named.contents:
            # A bowl of cashews is as salty as cashews: the bowl says nothing against it.
            held = [self.phrase_in(p, concept) for p in named.contents]
            return held[0] if held and all(v.value is False for v in held) else Verdict.unknown()
        decided = [v for v in verdicts if v.value is not None]
        return decided[0] if decided else Verdict.unknown()

    def kind_of(self, obj: SceneObject, noun: str, scene: Scene | None = None) -> Verdict:
        """Whether `obj` is a kind of `noun` by WordNet ('a container' -> cup, bowl, pot)."""
        if self.household_kind(obj, noun, scene):
            return Verdict(True, "household")
        if self._more_general(obj, noun, scene):
            return Verdict.unknown()  # a bottle of water may be the still water asked for
        by_wordnet = self._wordnet_kind(obj, noun, scene)
        if by_wordnet.value is None and self._known_to_household(obj, scene) and (
            key_forms(noun) & {phrase_key(n) for n in self.household.entries}
        ):
            return Verdict(False, "household")  # both known to the household file, and not linked
        return by_wordnet

    def _more_general(self, obj: SceneObject, noun: str, scene: Scene | None) -> bool:
        """Whether what `obj` is known as is a kind above `noun` (water above still water,
        soda above cola): the scene does not say which kind of it the object is."""
        asked = next((k for k in sorted(key_forms(noun)) if self.household.knows(k)), None)
        if asked is None or any(k.lower() in NAME_KEYS - {"brand"} for k in obj.categorical()):
            return False  # 'kind: electrical' says which tape it is: no duct tape
        above = set(self.household.kinds(asked)[1:]) - set(self.household.data.things[asked].same
                                                           if asked in self.household.data.things else ())
        named = self.words_of(obj, scene)
        if named.contents:  # a kettle of water is what it holds
            names = _most_specific(self.household, [n for p in (*named.contents, *named.names)
                                                    for n in self._names_of(p, obj, scene)])
        else:
            names = self.household_names(obj, scene)
        return bool(names) and all(n in above for n in names) and not _too_general(names)

    def inner(self, obj: SceneObject, scene: Scene | None) -> list[str]:
        """What decides what a package is: its contents, and its brand (a can of Pepsi); an
        object that is no package is what its category says (a Logitech mouse is a mouse)."""
        named = self.words_of(obj, scene)
        own = {k for n in self.household_names(obj, scene, contents=False) for k in self.household.kinds(n)}
        package = bool(named.contents) or bool(set(named.own) & PACKAGE_HEADS) or "container" in own
        return [*named.contents, *named.names] if package else list(named.contents)

    def _known_to_household(self, obj: SceneObject, scene: Scene | None) -> bool:
        """Whether the household file knows what `obj` is: what it holds, else the object itself."""
        named = self.words_of(obj, scene)
        inner = list(named.contents) or self.inner(obj, scene)
        if inner:
            return all(self._names_of(p, obj, scene) for p in inner)
        return bool(self.household_names(obj, scene, contents=False))

    def _names_of(self, phrase: str, obj: SceneObject, scene: Scene | None) -> list[str]:
        """The household entries one of `obj`'s inner words names: a content as a compound
        ('roasted pistachios' -> pistachios), a brand only as it is ('jolly jumpers' is no jumper)."""
        if phrase in self.words_of(obj, scene).names:
            return [k for k in (phrase, phrase.replace("-", " ")) if self.household.knows(k)][:1]
        return self.household_names(_named(phrase), None)

    def _wordnet_kind(self, obj: SceneObject, noun: str, scene: Scene | None) -> Verdict:
        loaded = self.wordnet
        if isinstance(loaded, WordNetMissing):
            return Verdict.unknown()
        wanted = {s.name for s in loaded.senses(noun) if s.lexname in REQUEST_LEXNAMES}
        if not wanted:
            return Verdict.unknown()
        named = self.words_of(obj, scene)
        wanted_keys = key_forms(noun)

        def judge(phrase: str, depth: int = 0, backoff: bool = True) -> Verdict:
            if len(phrase.split()) > 1 and key_forms(phrase.split()[-1]) & wanted_keys:
                return Verdict(True, "words")  # 'acrylic paint' is a paint
            senses, backed = domain_senses(loaded, phrase), False
            if not senses and backoff:
                senses, backed = head_senses(loaded, phrase), True
            if not senses:  # a brand WordNet lacks: judge what the household file says it is
                parents = self.household.kinds(phrase.replace("-", " "))[1:2] if depth < 3 else ()
                return judge(parents[0], depth + 1) if parents else Verdict.unknown()
            return wordnet_verdict(loaded, senses, wanted, wanted_keys, backed)

        own = [judge(p) for p in named.own]
        inner = [judge(p, backoff=p in named.contents) for p in self.inner(obj, scene)]
        names = [judge(p, backoff=False) for p in named.names]  # a brand is no compound
        for verdict in (*own, *inner, *names):
            if verdict.value:
                return verdict
        held = [judge(p) for p in named.contents]
        if held:  # a bottle of something: what it holds decides (a brand it does not know, never)
            return held[0] if all(v.value is False for v in held) else Verdict.unknown()
        if inner:
            return inner[0] if all(v.value is False for v in inner) else Verdict.unknown()
        decided = [v for v in own if v.value is not None]
        return decided[0] if decided else Verdict.unknown()


PORTIONS = frozenset(("packet", "packets", "sachet", "sachets", "cube", "cubes", "pod", "pods", "stick",
                      "sticks", "capsule", "capsules", "tablet", "tablets", "pill", "pills", "bar", "bars",
                      "slice", "slices"))
"""Heads that say how a thing comes, not what it is ('sugar cubes', 'coffee pods')."""


ROOT_KINDS = frozenset(("food", "drink", "container", "tool", "device", "toiletry", "office supply",
                        "tableware", "utensil", "cleaning supply", "medicine", "first aid supply", "toy",
                        "kitchen tool", "craft supply", "appliance", "snack", "soft drink", "hot drink",
                        "alcoholic drink"))
"""Kinds so broad that being one says nothing of being a narrower one: a can (a container)
is not thereby maybe a cola."""


def _too_general(names: Iterable[str]) -> bool:
    return any(n in ROOT_KINDS for n in names)


def _before_with(phrase: str) -> str:
    """'tea with honey', 'water with lemon': what it is comes before 'with'."""
    before, sep, _ = phrase.partition(" with ")
    return before if sep and before.strip() else phrase


def _most_specific(household_: Household, names: list[str]) -> list[str]:
    """The names without those another one is a kind of: a can of cola branded Diet Coke
    is a diet cola, so 'cola' (which is sweet) no longer speaks for it."""
    kinds = {n: set(household_.kinds(n)[1:]) for n in names}
    return [n for n in names if not any(n in kinds[m] for m in names if m != n)]


def _named(phrase: str) -> SceneObject:
    """A bare object called `phrase`, to look a content or brand up by name."""
    return SceneObject("_", phrase, (0.0, 0.0, 0.0))


def _head_keys(phrase: str) -> list[str]:
    """A compound's head word in its forms ('baby carrots' -> carrots, carrot): a kind of
    the head, unless the compound itself is known (which the caller tries first)."""
    parts = phrase.lower().replace("-", " ").split()
    return sorted(word_forms(parts[-1])) if len(parts) > 1 else []


def _modifier_keys(phrase: str) -> list[str]:
    """A compound's first words, which often name what it holds ('melatonin gummies')."""
    parts = phrase.lower().replace("-", " ").split()
    return [" ".join(parts[:-1])] if len(parts) > 1 else []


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
    modifier is a kind of first: a 'bread roll' is the roll that is bread, not a film roll."""
    parts = phrase.lower().replace("-", " ").split()
    if len(parts) < 2 or wordnet.knows(phrase):
        return ()
    senses = tuple(s for s in wordnet.senses(parts[-1]) if s.lexname in DOMAIN_LEXNAMES)
    modifier = {s.name for s in wordnet.senses(" ".join(parts[:-1]))}
    kin = tuple(s for s in senses if wordnet.closure(s.name) & modifier)
    return (*kin, *(s for s in senses if s not in kin))


def head_sense(wordnet: WordNet, phrase: str) -> Sense | None:
    """For a compound WordNet lacks ('wall anchors', 'chili flakes'), its head's sense, when
    that is an artifact or food: a modifier narrows a thing, it does not change what it is.
    Living senses are not taken ('gummy worms' are no worms)."""
    parts = phrase.lower().replace("-", " ").split()
    if len(parts) < 2 or wordnet.knows(phrase):
        return None
    for sense in wordnet.senses(parts[-1]):
        if sense.lexname in DOMAIN_LEXNAMES:
            return sense
    return None


def domain_sense(wordnet: WordNet, phrase: str) -> Sense | None:
    """The first artifact/food/object/substance sense of `phrase`, else its first plant/animal one."""
    senses = wordnet.senses(phrase) or (wordnet.senses(phrase.replace("-", " ")) if "-" in phrase else ())
    for group in (DOMAIN_LEXNAMES, LIVING_LEXNAMES):
        for sense in senses:
            if sense.lexname in group:
                return sense
    return None
