"""Evaluate a parsed request on a scene: which objects fit, and why, in words.

The head gives the starting set; absolute modifiers (values, concepts, relations,
exclusions) filter it; relative ones (larger, leftmost, second from the left, middle)
then compare among what is left, as docs/scenes.md says ordinal attributes are compared.
Every step leaves a sentence for the reason; anything that could not be decided leaves
a doubt, which makes the grounding unconfident.
"""

from __future__ import annotations

from whichone.features.levels import DEFAULT_TOLERANCE
from whichone.language.grounding.concepts import CONCEPTS, HEAD_CONCEPTS, PACKAGE_HEADS
from whichone.language.grounding.knowledge import Verdict, key_forms, same_category
from whichone.language.grounding.outcome import Outcome, article, is_plural, join_words, plural, the_said
from whichone.language.grounding.place_filters import PlaceFilters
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
    RankMod,
    RelationMod,
    ValueMod,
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
from whichone.language.grounding.value_filters import ValueFilters
from whichone.language.lexicon import DETERMINERS
from whichone.scene import SceneObject


class Evaluator(ValueFilters, PlaceFilters):
    """Grounds noun phrases on one scene with one `Knowledge`."""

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
            plural_one = len(ids) == 1 and all(is_plural(c) for c in head.categories)  # not '1 grapes'
            out = Outcome(everything, [f"{'' if plural_one else f'{len(ids)} '}{cats}{listed}"])
            out.keep(ids, lambda i: f"{self.thing(i)} is not {article(head.said)}")
            return out
        if head.kind == "concept":
            concept = CONCEPTS[head.concept]
            out = Outcome(list(everything))
            out.keep(self.concept_filter(everything, head.concept, False, out),
                     lambda i: out.excluded.get(i, f"{self.scene.get(i).category} is not {concept.called(1)}"))
            if out.ids:
                self.say_which_fit(out, concept.called)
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
                out.unsure[i] = f"could not tell whether {self.thing(i)} is {article(noun)}"
        out.keep([i for i in everything if verdicts[i].value is not False or i in packed],
                 lambda i: f"{self.thing(i)} is not {article(noun)} ({verdicts[i].source})")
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
                negation = "not " if mod.negated else ""
                self.say_which_fit(out, lambda n: negation + concept.called(n))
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
            named = mod.ref.head.kind in ("category", "noun", "object") and not mod.ref.modifiers
            # 'other than the Tylenol', 'not the white one': values the scene states of every
            # candidate leave them all out, and nothing fits (the same as naming them)
            stated = mod.ref.head.kind == "vague" and bool(mod.ref.modifiers) and all(
                isinstance(m, ValueMod) and not m.negated for m in mod.ref.modifiers)
            named = named or stated
            if out.ids and all(i in sure for i in out.ids) and not named:
                # "a pencil, but not the mechanical one" never asks for none of the pencils: the
                # exception was misread, so recall first keeps them all and the planner asks;
                # "some tape, but not the duct tape" where all of it is duct tape asks for none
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
            out.keep([i for i in out.ids if levels[i] == pick], lambda i: f"it is not {the_said(mod.said)}")
            out.steps.append(f"{the_said(mod.said)}: {self.listing(out.ids)}")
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


def _names_part(value: str, wanted: frozenset[str]) -> bool:
    """'tea' names 'tea bags' and 'mint tea': the value's first or last word."""
    words = value.split()
    return len(words) > 1 and bool((key_forms(words[0]) | key_forms(words[-1])) & wanted)
