"""Evaluate a parsed request on a scene: which objects fit, and why, in words.

The head gives the starting set; absolute modifiers (values, concepts, relations,
exclusions) filter it; relative ones (larger, leftmost, second from the left, middle)
then compare among what is left, as docs/scenes.md says ordinal attributes are compared.
Every step leaves a sentence for the reason; anything that could not be decided leaves
a doubt, which makes the grounding unconfident.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field

from whichone.features.colors import basic_color
from whichone.features.levels import DEFAULT_TOLERANCE, cluster_levels
from whichone.language.grounding.concepts import (
    ADJECTIVE_CONCEPTS,
    CONCEPTS,
    CONTENT_KEYS,
    HEAD_CONCEPTS,
    PACKAGE_HEADS,
    Concept,
)
from whichone.language.grounding.knowledge import Knowledge, Verdict, key_forms, same_category
from whichone.language.grounding.query import (
    NAME_KEYS,
    RELATIVE_KINDS,
    ConceptMod,
    ExclusionMod,
    ExtremeMod,
    Head,
    MiddleMod,
    Modifier,
    NounPhrase,
    OrdinalMod,
    RankMod,
    RelationMod,
    ValueMod,
    first_words,
    value_key,
)
from whichone.language.grounding.relations import (
    flat_distance,
    in_a_group,
    on_the_surface,
    related,
    unstated_relation,
)
from whichone.language.grounding.request_words import POINTERS
from whichone.language.lexicon import ATTRIBUTE_KINDS, DETERMINERS, IRREGULAR_PLURALS, Axis
from whichone.scene import Scene, SceneObject

_AXIS_INDEX = {"x": 0, "y": 1, "z": 2}
_AXIS_NAMES = {"x": "left to right", "y": "front to back", "z": "bottom to top"}
_SIDE_WORDS = {("x", "min"): "left", ("x", "max"): "right", ("y", "min"): "front", ("y", "max"): "back",
               ("z", "min"): "bottom", ("z", "max"): "top"}  # fmt: skip


@dataclass
class Outcome:
    """What one noun phrase selects, the reason steps, and what is not sure."""

    ids: list[str]
    steps: list[str] = field(default_factory=list)
    unresolved: list[str] = field(default_factory=list)
    doubts: list[str] = field(default_factory=list)
    empty_reason: str = ""
    unsure: dict[str, str] = field(default_factory=dict)
    """Kept ids the grounder could not judge, with why."""
    excluded: dict[str, str] = field(default_factory=dict)
    """Ids left out, with the reason knowledge gave."""

    def keep(self, kept: Sequence[str], why: Callable[[str], str]) -> None:
        """Narrow `ids` to `kept`, recording why each one dropped."""
        left = set(kept)
        for i in self.ids:
            if i not in left:
                self.excluded.setdefault(i, why(i))
        self.ids = [i for i in self.ids if i in left]


def join_words(items: Sequence[str]) -> str:
    """'a', 'a and b', 'a, b and c'."""
    items = list(items)
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]


def plural(word: str) -> str:
    """A category's plural for reasons ('glass' -> 'glasses', 'grapes' stays)."""
    irregular = {single: many for many, single in IRREGULAR_PLURALS.items()}
    head, _, last = word.rpartition(" ")
    if last in irregular:
        return f"{head} {irregular[last]}".strip()
    if word.endswith(("ss", "x", "ch", "sh")):
        return word + "es"
    if word.endswith("s"):
        return word
    if word.endswith("y") and word[-2:-1] not in "aeiou":
        return word[:-1] + "ies"
    return word + "s"


class Evaluator:
    """Grounds noun phrases on one scene with one `Knowledge`."""

    def __init__(self, scene: Scene, knowledge: Knowledge) -> None:
        self.scene = scene
        self.knowledge = knowledge
        self._wordnet_noted = False

    def objects(self, ids: Iterable[str]) -> list[SceneObject]:
        return [self.scene.get(i) for i in ids]

    def listing(self, ids: Sequence[str]) -> str:
        """Ids when few, else how many of which categories."""
        if not ids:
            return "none"
        if len(ids) <= 6:
            return join_words(list(ids))
        cats = list(dict.fromkeys(self.scene.get(i).category for i in ids))
        return f"{len(ids)} " + join_words([plural(c) for c in cats])

    @staticmethod
    def _plain_head(obj: SceneObject, noun: str) -> bool:
        """The object's category is the compound's head ('towel' for 'beach towel') and the
        scene says no kind of it that would tell it apart."""
        parts = noun.split()
        return (len(parts) > 1 and bool(key_forms(obj.category) & key_forms(parts[-1]))
                and not any(k.lower() in NAME_KEYS for k in obj.categorical()))

    def thing(self, object_id: str) -> str:
        """An object as a reason names it: 'a bottle of gin', 'a Sharpie marker', 'a cup'."""
        obj = self.scene.get(object_id)
        named = self.knowledge.words_of(obj, self.scene)
        held = [v for v in named.contents if v not in obj.category.lower()]
        if held:
            return f"{_a(obj.category)} of {held[0]}"
        brand = next((v for k, v in obj.categorical().items() if k.lower() == "brand"), None)
        return f"{_a(brand)} {obj.category}" if brand else _a(obj.category)

    def categories(self, ids: Sequence[str]) -> str:
        return join_words(list(dict.fromkeys(self.scene.get(i).category for i in ids)))

    def note_wordnet(self, out: Outcome) -> None:
        """Say once, as a doubt, that WordNet is missing and only the word list was used."""
        missing = self.knowledge.missing()
        if missing and not self._wordnet_noted:
            self._wordnet_noted = True
            out.doubts.append(f"{missing}; only the built-in word list was used")

    # -- phrases ---------------------------------------------------------------------------------

    def phrase(self, np: NounPhrase) -> Outcome:
        out = self.head(np.head, bool(np.modifiers))
        out.unresolved.extend(np.unresolved)
        absolute = [m for m in np.modifiers if not isinstance(m, RELATIVE_KINDS)]
        relative = [m for m in np.modifiers if isinstance(m, RELATIVE_KINDS)]
        for mod in [*absolute, *relative]:
            if not out.ids:
                break
            self.modifier(mod, out, np.head)
        return out

    def head(self, head: Head, modified: bool) -> Outcome:
        everything = [o.id for o in self.scene.objects]
        if head.kind == "vague":
            if modified:
                return Outcome(everything)
            return Outcome(
                everything,
                [f"any object ({len(everything)})"],
                doubts=["the request names nothing in particular, so every object fits"],
            )
        if head.kind == "unknown":
            out = Outcome(list(everything), [f"could not tell what {head.said!r} asks for"])
            for i in everything:
                out.unsure[i] = f"could not tell what {head.said!r} asks for"
            out.doubts.append(f"could not tell what {head.said!r} asks for, so every object may be meant")
            return out
        if head.kind == "object":
            out = Outcome(everything, [f"{join_words(head.ids)} by name"])
            out.keep(head.ids, lambda i: f"{i} is not {join_words(head.ids)}")
            return out
        if head.kind == "category":
            kinds = {o.id for o in self.scene.objects
                     if o.category not in head.categories and self.kind_by_knowledge(o, head.said)}
            ids = [o.id for o in self.scene.objects if o.category in head.categories or o.id in kinds]
            cats = join_words([c if len(ids) == 1 else plural(c) for c in head.categories] or [head.said])
            listed = f": {join_words(ids)}" if len(ids) <= 6 else ""
            out = Outcome(everything, [f"{len(ids)} {cats}{listed}"])
            out.keep(ids, lambda i: f"{self.thing(i)} is not {_a(head.said)}")
            return out
        if head.kind == "concept":
            concept = CONCEPTS[head.concept]
            out = Outcome(list(everything))
            out.keep(self.concept_filter(everything, head.concept, False, out),
                     lambda i: out.excluded.get(i, f"{self.scene.get(i).category} is not {concept.called(1)}"))
            if out.ids:
                verb = "is" if len(out.ids) == 1 else "are"
                out.steps.append(f"{self.categories(out.ids)} {verb} {concept.called(len(out.ids))}")
            else:
                out.empty_reason = f"nothing here is {concept.called(1)}"
            return out
        return self.noun_head(head.said, everything)

    def kind_by_knowledge(self, obj: SceneObject, noun: str) -> bool:
        """Whether knowledge makes `obj` one of what `noun` names though its category is
        another: a tennis ball is a toy where the scene also holds a 'squeaky toy', a teacup
        is a cup. The household file, the concept the noun names, then WordNet."""
        if self.knowledge.household_kind(obj, noun, self.scene):
            return True
        concept = HEAD_CONCEPTS.get(noun)
        if concept is not None:
            return self.knowledge.in_concept(obj, CONCEPTS[concept], self.scene).value is True
        verdict = self.knowledge.kind_of(obj, noun, self.scene)
        return verdict.value is True and verdict.source == "wordnet"

    def noun_head(self, noun: str, everything: list[str]) -> Outcome:
        """A noun that is no category here: a kind of thing by WordNet, or a word we do not know."""
        out = Outcome(list(everything))
        known = self.knowledge.knows_word(noun)
        if known is False:
            out.unresolved.append(noun)
            for i in everything:
                out.unsure[i] = f"I do not know the word {noun!r}, so I could not tell whether it is one"
            out.doubts.append(f"I do not know the word {noun!r}")
            return out
        verdicts = {i: self.knowledge.kind_of(self.scene.get(i), noun, self.scene) for i in everything}
        for i in everything:
            if verdicts[i].value is False and verdicts[i].source == "wordnet" and self._plain_head(
                self.scene.get(i), noun
            ):  # a plain towel may be the beach towel; an electrical tape is no duct tape
                verdicts[i] = Verdict.unknown()
            if verdicts[i].value is False and self.knowledge.may_hold(self.scene.get(i), noun, self.scene):
                verdicts[i] = Verdict.unknown()  # a jar whose contents are not given may hold the cumin
        wanted = key_forms(noun)
        packed = {
            i
            for i in everything
            if wanted & PACKAGE_HEADS
            and any(key_forms(p) & wanted for p in self.knowledge.words_of(self.scene.get(i)).packages)
        }
        for i in everything:
            if verdicts[i].value is None and i not in packed:
                out.unsure[i] = f"could not tell whether {self.thing(i)} is {_a(noun)}"
        out.keep([i for i in everything if verdicts[i].value is not False or i in packed],
                 lambda i: f"{self.thing(i)} is not {_a(noun)} ({verdicts[i].source})")
        if known is None:
            out.unresolved.append(noun)
            self.note_wordnet(out)
        elif self.knowledge.missing() and not self.knowledge.knows_in_word_list(noun):
            self.note_wordnet(out)
        kinds = [i for i in out.ids if i not in packed and i not in out.unsure]
        if kinds:
            out.steps.append(
                f"{self.categories(kinds)} {'is a kind' if len(kinds) == 1 else 'are kinds'} of {noun}"
            )
        if packed:
            out.steps.append(f"{self.categories(sorted(packed, key=everything.index))} come in a {noun}")
        if not out.ids:
            out.empty_reason = f"nothing here is {'an' if noun[:1] in 'aeiou' else 'a'} {noun}"
        return out

    # -- modifiers -------------------------------------------------------------------------------

    def modifier(self, mod: Modifier, out: Outcome, head: Head) -> None:
        before = list(out.ids)
        noun = head.said if head.kind not in ("vague", "object") else ""
        if isinstance(mod, ValueMod):
            self.value_filter(mod, out, noun)
        elif isinstance(mod, ConceptMod):
            concept = CONCEPTS[mod.concept]
            called_one = ("not " if mod.negated else "") + concept.called(1)
            out.keep(self.concept_filter(out.ids, mod.concept, mod.negated, out),
                     lambda i: out.excluded.get(i, f"{self.scene.get(i).category} is not {called_one}"))
            if out.ids:
                called = ("not " if mod.negated else "") + concept.called(len(out.ids))
                out.steps.append(f"{self.categories(out.ids)} {'is' if len(out.ids) == 1 else 'are'} {called}")
            else:
                called = ("not " if mod.negated else "") + concept.called(1)
                out.empty_reason = f"no {noun} here is {called}" if noun else f"nothing here is {called}"
        elif isinstance(mod, RelationMod):
            self.relation_filter(mod, out, noun)
        elif isinstance(mod, ExclusionMod):
            ref = self.phrase(mod.ref)
            out.unresolved.extend(ref.unresolved)
            out.doubts.extend(ref.doubts)
            sure = set(i for i in ref.ids if i not in ref.unsure)
            if out.ids and all(i in sure for i in out.ids):
                # "a pencil, but not the mechanical one" never asks for none of the pencils: the
                # exception was misread, so recall first keeps them all and the planner asks
                out.doubts.append(f"{mod.said!r} would leave out every candidate; all are kept")
            else:
                out.keep([i for i in out.ids if i not in sure],
                         lambda i: f"the request leaves out {mod.ref.said}")
                out.steps.append(f"{mod.said}: {self.listing(out.ids)}")
        elif isinstance(mod, OrdinalMod):
            self.ordinal_filter(mod, out)
        elif isinstance(mod, ExtremeMod):
            levels = self.levels(out.ids, mod.axis)
            pick = 0 if mod.direction == "min" else max(levels.values())
            out.keep([i for i in out.ids if levels[i] == pick], lambda i: f"it is not {_the(mod.said)}")
            out.steps.append(f"{_the(mod.said)}: {self.listing(out.ids)}")
        elif isinstance(mod, MiddleMod):
            self.middle_filter(mod, out)
        elif isinstance(mod, RankMod):
            self.rank_filter(mod, out)
        positive = isinstance(mod, OrdinalMod) and mod.word.degree == "positive"
        if (
            out.ids
            and before == out.ids
            and isinstance(mod, RELATIVE_KINDS)
            and len(before) > 1
            and not positive
        ):
            out.doubts.append(f"{mod.said!r} does not tell the {len(before)} candidates apart")

    def value_filter(self, mod: ValueMod, out: Outcome, noun: str) -> None:
        objs = self.objects(out.ids)
        wanted = value_key(mod.value)
        matches = [o.id for o in objs if wanted in {value_key(v) for v in o.categorical().values()}
                   or any(value_key(v).endswith(f" {wanted}") for v in o.categorical().values())
                   or any(value_key(v).startswith(f"{wanted} ") for k, v in o.categorical().items()
                          if k.lower() in CONTENT_KEYS
                          or (k.lower() == "brand" and wanted in first_words(frozenset((value_key(v),)))))]
        # 'lemon' fits 'contents: lemon slices'; 'the jack' fits 'brand: jack daniel's'
        if not matches and mod.kind == "material":  # terracotta is clay, oak is wood
            matches = [o.id for o in objs if any(self.knowledge.household.made_of(value_key(v), wanted)
                                                 for v in o.categorical().values())]
        if not mod.negated and matches and mod.said in ADJECTIVE_CONCEPTS:
            matches = self._unmarked(mod, objs, matches, out)
        # 'water' also fits 'contents: sparkling water', 'red' fits 'dark red'.
        if not matches and mod.kind == "color":
            base = basic_color(wanted)
            matches = [o.id for o in objs if base in {basic_color(v) for v in o.categorical().values()}]
        if mod.negated:
            out.keep([i for i in out.ids if i not in set(matches)], lambda i: f"it is {mod.said}")
            out.steps.append(f"not {mod.said}: {self.listing(out.ids)}")
            if not out.ids:
                out.empty_reason = f"every {noun} is {mod.said}"
            return
        if matches:
            out.keep(matches, lambda i: f"it is not {mod.said}")
            out.steps.append(f"{mod.said}: {self.listing(matches)}")
            return
        keys = ATTRIBUTE_KINDS.get(mod.kind or "", ())
        if keys and not any(k in o.attributes for o in objs for k in keys):
            for o in objs:
                out.unsure.setdefault(o.id, f"the scene does not say whether {self.thing(o.id)} is {mod.said}")
            out.unresolved.append(mod.said)
            out.doubts.append(f"the scene says nothing about the {mod.kind} of the {plural(noun)}")
            return
        if mod.kind == "state" and mod.value in STATE_OPPOSITES:
            self._state_unsure(mod, objs, out, noun)
            return
        said_of = {o.category for o in objs if any(k in o.attributes for k in keys)}
        unstated = [o.id for o in objs if keys and not any(k in o.attributes for k in keys)
                    and (noun or o.category in said_of)]
        if unstated:  # no cup here is said to be red: a cup whose colour is not given may be
            for i in unstated:
                out.unsure.setdefault(i, f"the scene does not say whether {self.thing(i)} is {mod.said}")
            out.keep(unstated, lambda i: f"it is not {mod.said}")
            out.doubts.append(f"no {noun or 'object'} here is said to be {mod.said}; "
                              f"{self.listing(unstated)} may be")
            return
        out.keep([], lambda i: f"it is not {mod.said}")
        out.empty_reason = f"no {noun} here is {mod.said}"

    def _state_unsure(self, mod: ValueMod, objs: list[SceneObject], out: Outcome, noun: str) -> None:
        """No object is said to be `full`: states are not exclusive (a dirty mug may be full),
        so only the opposite state (empty), or for full and empty what it is said to hold,
        rules one out; the others stay, unsure."""
        opposite = STATE_OPPOSITES[mod.value]
        kept: list[str] = []
        for obj in objs:
            values = {value_key(v) for v in obj.categorical().values()}
            holds = any(k.lower() in CONTENT_KEYS for k in obj.categorical()) \
                or bool(self.scene.contents(obj.id))
            if opposite in values or (mod.value == "empty" and holds):
                continue
            kept.append(obj.id)
            if not (mod.value == "full" and holds):
                why = f"the scene does not say whether {self.thing(obj.id)} is {mod.said}"
                out.unsure.setdefault(obj.id, why)
        out.keep(kept, lambda i: f"it is {STATE_OPPOSITES[mod.value]}" if mod.value != "empty"
                 else "it holds something")
        if kept:
            out.steps.append(f"may be {mod.said}: {self.listing(kept)}")
            out.doubts.append(f"no {noun or 'object'} here is said to be {mod.said}")
        else:
            out.empty_reason = f"no {noun or 'object'} here is {mod.said}"

    def _unmarked(self, mod: ValueMod, objs: list[SceneObject], matches: list[str], out: Outcome) -> list[str]:
        """'a cold drink' where the scene marks some things `temperature: cold`: an object
        without that attribute is not thereby not cold; what knowledge says of it decides
        (a milkshake is cold), and where it cannot say, the object stays, unsure."""
        wanted = value_key(mod.value)
        keys = {k for o in objs if o.id in matches
                for k, v in o.categorical().items() if value_key(v) == wanted}
        concept, positive = (mod.said, True) if mod.said in CONCEPTS else ADJECTIVE_CONCEPTS[mod.said]
        kept = list(matches)
        for obj in objs:
            if obj.id in matches or not keys:
                continue
            values = self.knowledge.words_of(obj, self.scene).values
            if positive and values & CONCEPTS[concept].markers and not values & CONCEPTS[concept].anti_markers:
                kept.append(obj.id)  # 'state: chilled' is cold too
                continue
            if any(k in obj.attributes for k in keys):
                continue
            verdict = self.knowledge.in_concept(obj, CONCEPTS[concept], self.scene)
            if verdict.value is positive:
                kept.append(obj.id)  # unknown ones stay out: the scene marks the ones that are
        return [o.id for o in objs if o.id in set(kept)]

    def concept_filter(self, ids: list[str], name: str, negated: bool, out: Outcome) -> list[str]:
        concept = CONCEPTS[name]
        kept: list[str] = []
        unsure: list[str] = []
        for i in ids:
            verdict = self.knowledge.in_concept(self.scene.get(i), concept, self.scene)
            if negated and concept.consumable and verdict.value is False and self._inedible(i):
                # 'something non-alcoholic' asks for food or drink: a jigger is neither
                out.excluded.setdefault(i, f"{self.thing(i)} is neither food nor drink")
                continue
            if verdict.value is None:
                unsure.append(i)
                kept.append(i)
                out.unsure.setdefault(i, f"could not tell whether {self.thing(i)} is {concept.called(1)}")
            elif verdict.value != negated:
                kept.append(i)
            else:
                said = "is" if verdict.value else "is not"
                out.excluded.setdefault(i, f"{self.thing(i)} {said} {concept.called(1)} ({verdict.source})")
        self.note_wordnet(out)
        marked = [i for i in kept if i not in unsure and self._marked(i, concept)]
        if unsure and marked and not concept.closed_list and not negated:
            # The scene says which ones are (state: dirty); the others it would have marked too.
            for i in unsure:
                out.unsure.pop(i, None)
                out.excluded.setdefault(i, f"the scene marks {join_words(marked)} as {concept.called(1)}, "
                                           f"and not this {self.scene.get(i).category}")
            kept = [i for i in kept if i not in set(unsure)]
            unsure = []
        if unsure:
            cats = self.categories(unsure)
            verb = "is" if "," not in cats and " and " not in cats else "are"
            out.doubts.append(f"could not tell whether {cats} {verb} {concept.called(len(unsure))}")
        return kept

    def _inedible(self, object_id: str) -> bool:
        """Knowledge says the object is neither food nor drink."""
        obj = self.scene.get(object_id)
        return all(self.knowledge.in_concept(obj, CONCEPTS[c], self.scene).value is False
                   for c in ("edible", "drinkable"))

    def _marked(self, object_id: str, concept: Concept) -> bool:
        """Whether one of the object's attribute values marks it as in `concept`."""
        return bool(self.knowledge.words_of(self.scene.get(object_id), self.scene).values & concept.markers)

    def relation_filter(self, mod: RelationMod, out: Outcome, noun: str) -> None:
        if mod.relation == "part":  # 'with the flat tip': the scene lists no parts, so none is left out
            out.doubts.append(f"the scene does not say what {mod.ref.said!r} is like, "
                              f"so {mod.said!r} leaves none out")
            return
        if mod.other:  # 'the board underneath the other one': the others of the same kind
            self.other_filter(mod, out)
            return
        if on_the_surface(self.scene, mod):
            return
        if mod.ref.head.kind == "vague" and not mod.ref.modifiers and set(mod.ref.said.split()) & POINTERS:
            # 'the mug next to it': what 'it' is was said before, where the scene cannot show it
            for i in out.ids:
                out.unsure.setdefault(i, f"the scene does not say what {mod.ref.said!r} is")
            out.doubts.append(f"could not tell what {mod.ref.said!r} is, so {mod.said!r} leaves none out")
            return
        if in_a_group(self.scene, mod):
            for i in out.ids:
                out.unsure.setdefault(i, f"the scene does not say whether {self.thing(i)} is {mod.said}")
            out.doubts.append(f"the scene lists no {mod.ref.head.said}, so {mod.said!r} leaves none out")
            return
        ref = self.phrase(mod.ref)
        out.unresolved.extend(ref.unresolved)
        out.doubts.extend(ref.doubts)
        sure = [i for i in ref.ids if i not in ref.unsure] or ref.ids  # the ones known to be what is named
        refs = self.objects(sure)
        ref_ids = set(sure)
        tol = DEFAULT_TOLERANCE
        keep: list[str] = []
        if mod.relation == "is":
            keep = [i for i in out.ids if i in ref_ids]
        elif mod.relation == "near":
            others = [i for i in out.ids if i not in ref_ids]
            beside = [i for i in others if not self._stacked_on(i, ref_ids)]
            if beside:  # what rests on or in the laptop is on it, not next to it
                for i in others:
                    if i not in beside:
                        out.excluded.setdefault(i, f"{self.thing(i)} is on or in it, not {mod.said}")
                others = beside
            dist = {i: min((flat_distance(self.scene.get(i), r) for r in refs), default=None) for i in others}
            known = [d for d in dist.values() if d is not None]
            # Recall first: the nearest, and any about as near (within half as far again).
            reach = 1.5 * min(known) + tol if known else 0.0
            keep = [i for i, d in dist.items() if d is not None and d <= reach] if known else []
        else:
            for i in out.ids:
                obj = self.scene.get(i)
                packed = mod.relation == "in" and self.packaged_in(obj, mod)
                topped = mod.relation == "has" and self.has_value(obj, mod)
                if packed or topped or (i not in ref_ids and related(self.scene, obj, mod, refs)):
                    keep.append(i)
        if not keep and not mod.negated and unstated_relation(self.scene, mod, ref.ids, ref.unsure):
            for i in out.ids:
                out.unsure.setdefault(i, f"the scene does not say whether {self.thing(i)} is {mod.said}")
            out.doubts.append(f"the scene does not say which {noun or 'object'} is {mod.said}; all are kept")
            return
        if mod.negated:
            keep = [i for i in out.ids if i not in set(keep)]
        out.keep(keep, lambda i: f"it is {'' if mod.negated else 'not '}{mod.said}")
        out.steps.append(f"{'not ' if mod.negated else ''}{mod.said}: {self.listing(keep)}")
        if not keep:
            ref_said = " ".join(w for w in mod.ref.said.split() if w not in DETERMINERS)
            noun = noun or "object"
            there = f"there is no {ref_said}" if not ref.ids else f"no {noun} is {mod.said}"
            out.empty_reason = there if not mod.negated else f"every {noun} is {mod.said}"

    def _stacked_on(self, object_id: str, ref_ids: set[str]) -> bool:
        """Whether the object rests on or is inside one of `ref_ids` (directly)."""
        obj = self.scene.get(object_id)
        return obj.inside in ref_ids or any(r in ref_ids for r in obj.rests_on)

    def other_filter(self, mod: RelationMod, out: Outcome) -> None:
        """Each candidate against the other candidates ('the cup on the other one')."""
        kin = self.objects(out.ids)
        keep = [o.id for o in kin if related(self.scene, o, mod, [r for r in kin if r.id != o.id])]
        if mod.negated:
            keep = [i for i in out.ids if i not in set(keep)]
        out.keep(keep, lambda i: f"it is {'' if mod.negated else 'not '}{mod.said}")
        out.steps.append(f"{'not ' if mod.negated else ''}{mod.said}: {self.listing(keep)}")
        if not keep:
            out.empty_reason = f"none is {mod.said}"

    def has_value(self, obj: SceneObject, mod: RelationMod) -> bool:
        """'the one with the marshmallows' also fits `topping: marshmallows` or `contents: ...`."""
        said = mod.ref.head.said
        if mod.ref.head.kind == "vague":  # 'the orange juice' read as a value of the scene's
            values = [m.value for m in mod.ref.modifiers if isinstance(m, ValueMod) and not m.negated]
            wanted = frozenset(k for v in values for k in key_forms(value_key(v)))
        elif mod.ref.head.kind == "unknown" or not said:
            return False
        else:
            wanted = key_forms(said)
        return bool(wanted) and any(key_forms(value_key(v)) & wanted or _names_part(value_key(v), wanted)
                                    for v in obj.categorical().values())

    def packaged_in(self, obj: SceneObject, mod: RelationMod) -> bool:
        """'in a can' also fits a 'cola can', a 'can of cola' or `container: can`."""
        if mod.ref.head.kind == "vague" or not mod.ref.head.said:
            return False
        wanted = key_forms(mod.ref.head.said)
        if same_category(mod.ref.head.said, obj.category):
            return True  # 'a glass of red' is the wine glass that holds it
        named = self.knowledge.words_of(obj, self.scene)
        return any(key_forms(p) & wanted for p in named.packages)

    def ordinal_filter(self, mod: OrdinalMod, out: Outcome) -> None:
        objs = self.objects(out.ids)
        key = next((k for k in mod.word.keys if any(k in o.ordinal() for o in objs)), None)
        if key is None:
            out.unresolved.append(mod.said)
            out.doubts.append(f"the scene gives no {mod.word.keys[0]} to tell which is {mod.said}")
            return
        have = [o for o in objs if key in o.ordinal()]
        values = sorted({o.ordinal()[key] for o in have}, reverse=mod.word.direction == "max")
        count = 1 if mod.word.degree != "positive" else max(1, len(values) // 2)
        chosen = set(values[:count])
        out.keep([o.id for o in have if o.ordinal()[key] in chosen], lambda i: f"it is not the {mod.said}")
        out.steps.append(f"the {mod.said} by {key}: {self.listing(out.ids)}")

    def levels(self, ids: Sequence[str], axis: Axis) -> dict[str, int]:
        values = [self.scene.get(i).position[_AXIS_INDEX[axis]] for i in ids]
        return dict(zip(ids, cluster_levels(values, DEFAULT_TOLERANCE), strict=True))

    def middle_filter(self, mod: MiddleMod, out: Outcome) -> None:
        best: tuple[int, Axis] = (0, "x")
        for axis in ("x", "y", "z") if mod.axis is None else (mod.axis,):
            count = len(set(self.levels(out.ids, axis).values()))
            if count > best[0]:
                best = (count, axis)
        count, axis = best
        levels = self.levels(out.ids, axis)
        middle = {(count - 1) // 2, count // 2}
        out.keep([i for i in out.ids if levels[i] in middle], lambda i: f"it is not {_the(mod.said)}")
        along = f" ({_AXIS_NAMES[axis]})" if mod.axis is None else ""
        out.steps.append(f"{_the(mod.said)}{along}: {self.listing(out.ids)}")

    def rank_filter(self, mod: RankMod, out: Outcome) -> None:
        if mod.side is None:
            out.unresolved.append(mod.said)
            out.doubts.append(f"{mod.said!r} needs a side to count from ('from the left')")
            return
        axis, direction = mod.side
        levels = self.levels(out.ids, axis)
        count = max(levels.values()) + 1
        if mod.rank > count:
            out.keep([], lambda i: f"there is no {mod.said} from the {_SIDE_WORDS[(axis, direction)]}")
            out.empty_reason = f"there are only {count} from the {_SIDE_WORDS[(axis, direction)]}"
            return
        pick = mod.rank - 1 if direction == "min" else count - mod.rank
        out.keep([i for i in out.ids if levels[i] == pick], lambda i: f"it is not the {mod.said}")
        out.steps.append(f"the {mod.said} from the {_SIDE_WORDS[(axis, direction)]}: {self.listing(out.ids)}")


STATE_OPPOSITES = {"full": "empty", "empty": "full", "open": "closed", "closed": "open", "opened": "unopened",
                   "unopened": "opened", "hot": "cold", "cold": "hot", "warm": "cold", "clean": "dirty",
                   "dirty": "clean", "new": "old", "old": "new", "wet": "dry", "dry": "wet", "ripe": "unripe",
                   "unripe": "ripe", "fresh": "stale", "stale": "fresh", "broken": "working", "lit": "unlit",
                   "unlit": "lit", "sealed": "open"}  # fmt: skip
"""States that rule each other out: a mug said to be dirty may still be full, not clean."""


def _names_part(value: str, wanted: frozenset[str]) -> bool:
    """'tea' names 'tea bags' and 'mint tea': the value's first or last word."""
    words = value.split()
    return len(words) > 1 and bool((key_forms(words[0]) | key_forms(words[-1])) & wanted)


def _a(noun: str) -> str:
    """'an apple', 'a cup'; plurals and mass nouns read well enough with the article."""
    return f"{'an' if noun[:1].lower() in 'aeiou' else 'a'} {noun}"


def _the(said: str) -> str:
    """'the leftmost' for an adjective, 'on the left' as said for a phrase."""
    return said if " " in said else f"the {said}"
