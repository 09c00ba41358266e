"""What every filter of the evaluator shares: the scene, the knowledge, and how a reason
names an object ('a bottle of gin', 'a Sharpie marker')."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence

from whichone.language.grounding.knowledge import Knowledge, key_forms
from whichone.language.grounding.outcome import Outcome, article, join_words, plural
from whichone.language.grounding.query import NAME_KEYS
from whichone.scene import Scene, SceneObject


class EvaluatorBase:
    """The scene and knowledge every filter judges with, and how a reason names objects."""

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
            return f"{article(obj.category)} of {held[0]}"
        brand = next((v for k, v in obj.categorical().items() if k.lower() == "brand"), None)
        return f"{article(brand)} {obj.category}" if brand else article(obj.category)

    def categories(self, ids: Sequence[str]) -> str:
        return join_words(list(dict.fromkeys(self.scene.get(i).category for i in ids)))

    def say_which_fit(self, out: Outcome, called: Callable[[int], str]) -> None:
        """The step 'bag is crunchy', of the objects that fit only: the unsure ones keep their
        candidacy and say why themselves ('could not tell whether a banana is crunchy')."""
        fitting = [i for i in out.ids if i not in out.unsure]
        if fitting:
            verb = "is" if len(fitting) == 1 else "are"
            out.steps.append(f"{self.categories(fitting)} {verb} {called(len(fitting))}")

    def note_wordnet(self, out: Outcome) -> None:
        """Say once, as a doubt, that WordNet is missing and only the word list was used."""
        missing = self.knowledge.missing()
        if missing and not self._wordnet_noted:
            self._wordnet_noted = True
            out.doubts.append(f"{missing}; only the built-in word list was used")

    # -- phrases ---------------------------------------------------------------------------------
