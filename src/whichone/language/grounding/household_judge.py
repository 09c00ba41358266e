"""What the household file says of an object: the entries it is known by, the kinds they
are, the properties they have; a closed package whose contents are not given is not judged."""

from __future__ import annotations

from collections.abc import Iterable

from whichone.language.grounding.concepts import PACKAGE_HEADS, Concept
from whichone.language.grounding.household import Household
from whichone.language.grounding.naming import Naming
from whichone.language.grounding.object_words import SEALED, Verdict, key_forms
from whichone.language.grounding.query import NAME_KEYS
from whichone.language.grounding.wordlists import words
from whichone.language.grounding.wordnet_senses import domain_sense, head_sense
from whichone.language.lexicon import word_forms
from whichone.language.wordnet import WordNetMissing
from whichone.scene import Scene, SceneObject


class HouseholdJudge(Naming):
    """Judges objects by the household file's entries."""

    def household_names(self, obj: SceneObject, scene: Scene | None, *, contents: bool = True) -> list[str]:
        """The household entries an object is known by: category, its head, brand, kind, contents."""
        named = self.words_of(obj, scene)
        phrases = [*named.own, *named.names, *(named.contents if contents else ()),
                   *(named.compounds if contents else ())]
        found: list[str] = []
        held = [e for p in named.contents for e in self._entries_named(p)] if contents else []
        if not named.contents:  # no package: what it is, by its category (a Stanley tape measure)
            own = [e for p in named.own for e in self._entries_named(p)]
            package = any(p.split()[-1] in PACKAGE_HEADS | SEALED for p in named.own if p.split()) or any(
                "container" in self.household.kinds(e) for e in own)
            held = [] if package else own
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
        return _most_specific(self.household, _makers_give_way(self.household, obj, found, held))

    def _entries_named(self, phrase: str) -> list[str]:
        """The entries a content phrase names, as household_names reads it ('chamomile tea bags':
        chamomile tea)."""
        phrase = _before_with(phrase)
        keys = [phrase, phrase.replace("-", " "), *sorted(key_forms(phrase))]
        if set(keys) & PORTIONS:
            return []  # bare 'tablets', 'pills': how it comes; the brand says what it is
        return [k for k in (*keys, *_modifier_keys(phrase)) if self.household.knows(k)][:1]

    def household_kind(self, obj: SceneObject, noun: str, scene: Scene | None = None) -> bool:
        """Whether the household file makes `obj` a kind of `noun` (a pepsi is a cola); a brand
        the object's category or contents speak over still names it ('the Post-its')."""
        wanted = key_forms(noun)
        brands = [v for k, v in obj.categorical().items() if k.lower() == "brand"]
        if any(key_forms(b) & wanted or key_forms(b.replace("-", " ")) & wanted for b in brands):
            return True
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
            contents = self.words_of(obj, scene).contents
            known = [self._names_of(p, obj, scene) for p in inner]
            if contents:  # a brand the file does not know names the maker, not what it holds
                known = [k for p, k in zip(inner, known, strict=True) if k or p in contents]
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
        if entry is not None and entry.ambient and names and self._room_temperature(names, entry.may_have) \
                and not self._holds_unknown(obj, scene):
            return Verdict(False, "household")  # a box of plasters is neither hot nor cold
        if entry is not None and entry.closed and self._known_as_itself(obj, scene) \
                and not self._may_have(names, entry.may_have) and not self._holds_unknown(obj, scene):
            return Verdict(False, "household")  # a lamp is known, and not among what moisturises
        return self._lacked_above(obj, scene, concept) if not names else None

    def _lacked_above(self, obj: SceneObject, scene: Scene | None, concept: Concept) -> Verdict | None:
        """No when the nearest WordNet hypernym the household file knows lacks the property:
        a basket the file does not know is, to WordNet, a container, which cleans nothing
        and is no food. Only ever a no, and only for a thing that holds nothing said."""
        named = self.words_of(obj, scene)
        if named.contents or named.names or (scene is not None and scene.contents(obj.id)) \
                or self._holds_unknown(obj, scene):
            return None
        above = self.household_above(named.own[0])
        if above is None:
            return None
        said = self.household.has(above, concept.name)
        entry = self.household.data.properties.get(concept.name)
        lacks = said is False or (said is None and entry is not None and entry.closed
                                  and not self._may_have([above], entry.may_have))  # the file lists all
        if concept.consumable:
            lacks = lacks or all(self.household.has(above, p) is False for p in ("edible", "drinkable"))
        if entry is not None and entry.ambient:
            lacks = lacks or (said is None and self._room_temperature([above], entry.may_have))
        return Verdict(False, "wordnet") if lacks else None

    def _room_temperature(self, names: list[str], may_have: Iterable[str]) -> bool:
        """Whether things known by `names` are at room temperature: none is food or drink,
        and none is a kind that may be hot or cold without the scene saying (a kettle)."""
        return not self._may_have(names, may_have) and all(
            self.household.has(n, "edible") is not True and self.household.has(n, "drinkable") is not True
            for n in names
        )

    def _may_have(self, names: list[str], may_have: Iterable[str]) -> bool:
        """Whether one of `names` is a kind the file says may have a property unsaid."""
        kinds = set(may_have)
        return bool(kinds) and any(kinds & set(self.household.kinds(n)) for n in names)

    def household_above(self, phrase: str) -> str | None:
        """The household entry nearest above `phrase`'s WordNet sense (its own sense, or its
        head's for a compound WordNet lacks), by the hypernyms' lemmas, nearest first."""
        loaded = self.wordnet
        if isinstance(loaded, WordNetMissing):
            return None
        sense = domain_sense(loaded, phrase) or head_sense(loaded, phrase)
        if sense is None or sense.lexname not in ("noun.artifact", "noun.food", "noun.substance"):
            return None
        ancestors = sorted(loaded.closure(sense.name) - {sense.name},
                           key=lambda a: (-len(loaded.closure(a)), a))  # more above it: nearer
        for ancestor in ancestors:
            for lemma in loaded.lemma_names(ancestor):
                if self.household.knows(lemma.lower()):
                    return lemma.lower()
        return None

    def _known_as_itself(self, obj: SceneObject, scene: Scene | None) -> bool:
        """Whether the household file knows what the object is by its category or what it
        holds, not by its brand alone (a Scotch tape roll is no whisky)."""
        named = self.words_of(obj, scene)
        if named.contents:
            return all(self._names_of(p, obj, scene) for p in named.contents)
        return bool(self.household_names(_named(obj.category), None))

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


PORTIONS = words("portions")
"""Heads that say how a thing comes, not what it is ('sugar cubes', 'coffee pods')."""


ROOT_KINDS = frozenset(("food", "drink", "container", "tool", "device", "toiletry", "office supply",
                        "tableware", "utensil", "cleaning supply", "medicine", "first aid supply", "toy",
                        "kitchen tool", "craft supply", "appliance", "snack", "soft drink", "hot drink",
                        "alcoholic drink"))
"""Kinds so broad that being one says nothing of being a narrower one: a can (a container)
is not thereby maybe a cola."""


def _too_general(names: Iterable[str]) -> bool:
    return any(n in ROOT_KINDS for n in names)


def _makers_give_way(household_: Household, obj: SceneObject, found: list[str], held: list[str]) -> list[str]:
    """Without the brand's entry where what the object holds (or, for no package, what its
    category names) is known and the brand is no kind of it: a brand names its maker, the
    contents or category what this one is (a Twinings box of chamomile tea bags is herbal
    tea, not the Twinings' usual tea; a Stanley tape measure is no Stanley knife; a Diet Coke
    can of cola stays a diet cola, which is a cola)."""
    if not held:
        return found
    brands = {v.lower() for k, v in obj.categorical().items() if k.lower() == "brand"}
    brands |= {b.replace("-", " ") for b in brands}
    return [n for n in found if n not in brands or n in held
            or any(key_forms(h) & key_forms(k) for h in held for k in household_.kinds(n)[1:])]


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

