"""What the grounder knows about words: category matches, concepts, kinds of things.

Word lists first (`lexicon`, `concepts`), WordNet second, when it is installed.
WordNet is opened lazily, on the first question the word lists cannot answer, so exact
category requests never pay for loading it. Every answer is a `Verdict` that says where
it came from, so the grounder can tell the user when it only had the word list.
"""

from __future__ import annotations

from whichone.language.grounding.concepts import CONCEPTS, Concept
from whichone.language.grounding.household_judge import HouseholdJudge
from whichone.language.grounding.object_words import (
    KNOWN_WORDS,
    ObjectWords,
    Verdict,
    denied_value,
    key_forms,
    list_keys,
    same_category,
)
from whichone.language.grounding.wordlists import mapping
from whichone.language.grounding.wordnet_senses import (
    REQUEST_LEXNAMES,
    domain_sense,
    domain_senses,
    head_sense,
    head_senses,
    wordnet_verdict,
)
from whichone.language.lexicon import phrase_key
from whichone.language.wordnet import Sense, WordNet, WordNetMissing
from whichone.scene import Scene, SceneObject

__all__ = ["Knowledge", "ObjectWords", "Verdict", "key_forms", "same_category"]

_DOMAIN_GROUPS = mapping("domain_groups")
"""WordNet domains whose members are never kinds of each other's: a food is no tool. Not
substances: WordNet files a gel as a substance and a lotion as an artifact."""

HELD_LEXNAMES = frozenset(("noun.food", "noun.substance"))
"""What a container may hold without the scene naming its kind (coffee, not black coffee)."""


class Knowledge(HouseholdJudge):
    """Word lists, the household file and (lazily) WordNet, judging objects against concepts
    and kinds. `use_wordnet=False` forces the word list alone."""

    def phrase_in(self, phrase: str, concept: Concept) -> Verdict:
        """Whether a thing called `phrase` belongs to `concept`: word list, then WordNet.

        The word list is taken as complete for the words it holds: one it files only under
        other concepts is not in this one when WordNet cannot say.
        """
        keys = key_forms(phrase)
        members, non_members = list_keys(concept)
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
            closed = concept.closed_list and keys & KNOWN_WORDS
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
        denied = {d for v in obj.categorical().values() if (d := denied_value(v)) is not None}
        if named.values & concept.anti_markers or denied & concept.markers:
            return Verdict(False, "words")  # 'state: not dirty' is no dirty mug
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
        if verdicts[0].value is not None:
            # a compound WordNet judges whole ('diaper cream', a toiletry) is not judged again
            # by WordNet on its head alone ('cream', a food); the word lists still speak
            verdicts = [v for i, v in enumerate(verdicts)
                        if not (0 < i < len(named.own) and v.source == "wordnet")]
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
        if self._more_general(obj, noun, scene) or self._holds_more_general(obj, noun, scene):
            return Verdict.unknown()  # a bottle of water may be the still water asked for
        by_wordnet = self._wordnet_kind(obj, noun, scene)
        if by_wordnet.value is None and self._not_even_parent(obj, noun, scene):
            return Verdict(False, "wordnet")
        if by_wordnet.value is None and self._known_to_household(obj, scene) and (
            key_forms(noun) & {phrase_key(n) for n in self.household.entries}
        ):
            return Verdict(False, "household")  # both known to the household file, and not linked
        return by_wordnet

    def _not_even_parent(self, obj: SceneObject, noun: str, scene: Scene | None) -> bool:
        """A noun WordNet lacks ('power bank', 'Pepto-Bismol') that the household file knows
        is a kind of its parent there (a charger, a stomach medicine): a thing of another
        domain than that parent's, and by WordNet no kind of it, is none of the noun either
        (a can of beans, a food, is no charger, so no power bank). Within one domain WordNet's
        taxonomy of tools and utensils is too narrow to say no. Only ever a no."""
        loaded = self.wordnet
        if isinstance(loaded, WordNetMissing) or _wordnet_nouns(loaded, noun) \
                or self._holds_unknown(obj, scene):
            return False
        entry = next((k for k in sorted(key_forms(noun)) if self.household.knows(k)), "")
        parents = [(k, _group(domain_sense(loaded, k))) for k in self.household.kinds(entry)[1:]
                   if _wordnet_nouns(loaded, k)]  # the nearest WordNet files in a domain
        parent, group = next(((k, g) for k, g in parents if g is not None), ("", None))
        if group is None:
            return False
        named = self.words_of(obj, scene)
        senses = [domain_sense(loaded, p) or head_sense(loaded, p) for p in named.contents or named.own[:1]]
        domains = {_group(s) for s in senses}
        if None in domains or group in domains:
            return False
        return self._wordnet_kind(obj, parent, scene).value is False

    def _holds_more_general(self, obj: SceneObject, noun: str, scene: Scene | None) -> bool:
        """What the object holds is, by WordNet, a kind above the food or drink asked for: a
        mug of coffee may hold the black coffee asked for; the scene does not say which."""
        loaded = self.wordnet
        contents = self.words_of(obj, scene).contents
        if isinstance(loaded, WordNetMissing) or not contents:
            return False
        asked = [s for s in loaded.senses(noun) if s.lexname in HELD_LEXNAMES]
        above = set().union(*(loaded.closure(s.name) for s in asked)) - {s.name for s in asked}
        held = [domain_sense(loaded, p) for p in contents]
        return bool(above) and all(h is not None and h.name in above for h in held)

    def _wordnet_kind(self, obj: SceneObject, noun: str, scene: Scene | None) -> Verdict:
        loaded = self.wordnet
        if isinstance(loaded, WordNetMissing):
            return Verdict.unknown()
        wanted = {s.name for s in loaded.senses(noun) if s.lexname in REQUEST_LEXNAMES}
        if not wanted:  # a compound WordNet lacks ('measuring spoon'): it cannot say
            return Verdict.unknown()
        named = self.words_of(obj, scene)
        wanted_keys = key_forms(noun)

        def closed_compound(phrase: str, keys: frozenset[str]) -> Verdict | None:
            """A one-word compound ending in the noun asked for ('shoebox', 'lunchbox') is a
            kind of it where WordNet lacks the word or has any sense that is one (None: no
            such compound, or WordNet says it is none)."""
            word = phrase.lower()
            if " " in word or not any(len(word) > len(k) + 2 and word.endswith(k) for k in keys):
                return None
            senses = loaded.senses(word)
            if not senses:
                return Verdict(True, "words")
            return Verdict(True, "wordnet") if any(loaded.closure(s.name) & wanted for s in senses) else None

        def judge(phrase: str, depth: int = 0, backoff: bool = True) -> Verdict:
            if len(phrase.split()) > 1 and key_forms(phrase.split()[-1]) & wanted_keys:
                return Verdict(True, "words")  # 'acrylic paint' is a paint
            closed = closed_compound(phrase, wanted_keys)
            if closed is not None:
                return closed  # 'shoebox' is a box ('hourglass' is judged as any word)
            senses, backed = domain_senses(loaded, phrase), False
            parents = self.household.kinds(phrase.replace("-", " "))[1:2] if depth < 3 else ()
            if not senses and parents:  # 'gauze pads' are gauze: the file knows what WordNet lacks
                by_parent = judge(parents[0], depth + 1)
                if by_parent.value is not None:
                    return by_parent
            if not senses and backoff:
                senses, backed = head_senses(loaded, phrase), True
            if not senses:
                return Verdict.unknown()
            verdict = wordnet_verdict(loaded, senses, wanted, wanted_keys, backed)
            if verdict.value is False and parents:  # gauze is fabric to WordNet; a bandage to the file
                by_parent = judge(parents[0], depth + 1)
                return by_parent if by_parent.value else verdict
            return verdict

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



def _wordnet_nouns(loaded: WordNet, noun: str) -> bool:
    """Whether WordNet has a sense of `noun` that may name a tabletop thing."""
    return any(s.lexname in REQUEST_LEXNAMES for s in loaded.senses(noun))


def _group(sense: Sense | None) -> str | None:
    """The domain group of a sense (see `_DOMAIN_GROUPS`), None where it has none."""
    return None if sense is None else _DOMAIN_GROUPS.get(sense.lexname)
