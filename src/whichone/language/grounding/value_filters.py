"""Filters by attribute value and by concept: 'the red cup', 'something full', 'a drink
that is not alcoholic'. An object the scene says nothing of stays, unsure."""

from __future__ import annotations

from whichone.features.colors import basic_color
from whichone.language.grounding.concepts import ADJECTIVE_CONCEPTS, CONCEPTS, CONTENT_KEYS, Concept
from whichone.language.grounding.evaluator_base import EvaluatorBase
from whichone.language.grounding.object_words import denied_value
from whichone.language.grounding.outcome import Outcome, join_words, plural
from whichone.language.grounding.query import NAME_KEYS, ValueMod, first_words, name_forms, value_key
from whichone.language.lexicon import ATTRIBUTE_KINDS, MATERIAL_ADJECTIVES
from whichone.language.reading.wordlists import lines
from whichone.scene import SceneObject


class ValueFilters(EvaluatorBase):
    """Keeps the objects whose values or concepts fit; the others go with the reason."""

    def value_filter(self, mod: ValueMod, out: Outcome, noun: str) -> None:
        objs = self.objects(out.ids)
        wanted = value_key(mod.value)
        # A value read as negated ('not empty', 'not chipped') never names the state itself.
        said = {o.id: {k: v for k, v in o.categorical().items() if denied_value(value_key(v)) is None}
                for o in objs}
        matches = [o.id for o in objs if wanted in {value_key(v) for v in said[o.id].values()}
                   or any(k.lower() in NAME_KEYS and wanted in name_forms(frozenset((value_key(v),)))
                          for k, v in said[o.id].items())  # 'the Crayolas', 'the Pellegrino'
                   or any(value_key(v).endswith(f" {wanted}") for v in said[o.id].values())
                   or any(value_key(v).startswith(f"{wanted} ") for k, v in said[o.id].items()
                          if k.lower() in CONTENT_KEYS
                          or (k.lower() == "brand" and wanted in first_words(frozenset((value_key(v),)))))]
        denied = {o.id for o in objs
                  if any(denied_value(value_key(v)) == wanted for v in o.categorical().values())}
        if denied and not mod.negated:  # 'the empty cup': the cup said to be not empty is not it
            out.keep([i for i in out.ids if i not in denied], lambda i: f"it is not {mod.said}")
            objs = [o for o in objs if o.id not in denied]
            if not objs:
                out.steps.append(f"{mod.said}: none")
                out.empty_reason = f"no {noun or 'thing'} here is {mod.said}"
                return
        # 'lemon' fits 'contents: lemon slices'; 'the jack' fits 'brand: jack daniel's'
        if not matches and (mod.kind == "material" or wanted in MATERIAL_ADJECTIVES):
            # terracotta is clay, oak is wood; 'wood' and 'wooden' name the same material
            made, stuff = self.knowledge.household.made_of, MATERIAL_ADJECTIVES.get(wanted, wanted)
            matches = [o.id for o in objs if any(
                (m := MATERIAL_ADJECTIVES.get(value_key(v), value_key(v))) == stuff or made(m, stuff)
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
        opposites = STATE_OPPOSITES[mod.value]
        kept: list[str] = []
        for obj in objs:
            values = {value_key(v) for v in obj.categorical().values()}
            holds = any(k.lower() in CONTENT_KEYS for k in obj.categorical()) \
                or bool(self.scene.contents(obj.id))
            if values & opposites or (mod.value == "empty" and holds):
                continue
            kept.append(obj.id)
            if not (mod.value == "full" and holds):
                why = f"the scene does not say whether {self.thing(obj.id)} is {mod.said}"
                out.unsure.setdefault(obj.id, why)
        out.keep(kept, lambda i: f"it is {self._state_of(i, opposites)}" if mod.value != "empty"
                 else "it holds something")
        if kept:
            out.steps.append(f"may be {mod.said}: {self.listing(kept)}")
            out.doubts.append(f"no {noun or 'object'} here is said to be {mod.said}")
        else:
            out.empty_reason = f"no {noun or 'object'} here is {mod.said}"

    def _state_of(self, object_id: str, states: frozenset[str]) -> str:
        """Which of `states` the scene gives the object ('closed' of closed and sealed)."""
        values = {value_key(v) for v in self.scene.get(object_id).categorical().values()}
        return " and ".join(sorted(values & states)) or " or ".join(sorted(states))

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


def _state_opposites() -> dict[str, frozenset[str]]:
    """Each state with every state it rules out, both ways, from the reader's list of
    opposites (`reading/_data/antonyms.txt`), so the two never disagree."""
    out: dict[str, set[str]] = {}
    for line in lines("antonyms"):
        first, _, second = line.partition(" ")
        out.setdefault(first, set()).add(second.strip())
        out.setdefault(second.strip(), set()).add(first)
    return {state: frozenset(others) for state, others in out.items()}


STATE_OPPOSITES = _state_opposites()
"""States that rule each other out: a mug said to be dirty may still be full, not clean;
one said to be warm or hot is not cold."""
