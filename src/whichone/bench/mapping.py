"""Map the robot's objects (text mode: the ones it read) onto the ground truth's, explicitly.

The judge needs to know which true object the robot delivered and moved, so every read
object is paired with at most one true object, in stages, each over what is still
unpaired:

1. same category, compared as lemmas, case-insensitive ("Plums" is "plum");
2. categories that are WordNet synonyms (share a noun sense), when WordNet is installed;
3. one category is the other's head noun and its other words are an attribute value of
   the other object ("orange juice" is the "juice" whose colour is orange);
4. a container of something uncounted, by either name: the truth writes "a bottle of
   water" as one object (`category: water` with `container: bottle`, or `category:
   bottle` with `contents: water`) where a reader may read two; the read container maps
   to the true object its contents map to, or else by the second name. Read inside a
   container, a true object's `brand` is a second name too ("a can of Coke").

Within each stage and kind, a value stated on exactly one object of each side pairs
those two first (the one orange dinosaur is the orange dinosaur); the rest are sorted
alike and paired in that order, and only when the counts agree: with three cups read
and four true, nothing says which is which, so none is paired and `notes` says why.
The sort key is first the attributes both sides state for every object of the kind,
with the same values (categorical values as they are, numbers as ranks), leaving out
the features the reader assumed rather than read; then the order within the
arrangement (layer, then front to back, then left to right, coordinates within 2 cm
being one level). So "a big red car at the front left" is the big red car even where
the reader's layout puts it second from the front. A read object left unpaired maps to
nothing; delivering it is a failure of its own.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from functools import lru_cache

from whichone.features.question import IsObject
from whichone.features.values import arrangement_order
from whichone.language.wordnet import WordNet, open_wordnet
from whichone.scene import Scene, SceneObject

CONTAINER_KEYS = ("container",)
"""Attributes of a true object naming the container it comes in ("water" in a "bottle")."""
CONTENTS_KEYS = ("contents",)
"""Attributes of a true object naming what it holds ("bottle" of "water")."""
BRAND_KEYS = ("brand",)
"""Attributes that name what a container holds when a reader reads it as contents ("a can of Coke")."""


@dataclass(frozen=True)
class TruthMap:
    """Robot id -> true id, the robot ids that map to nothing, and why some were not paired."""

    pairs: Mapping[str, str]
    unmapped: tuple[str, ...] = ()
    notes: tuple[str, ...] = ()

    def truth(self, robot_id: str) -> str | None:
        return self.pairs.get(robot_id)

    def gesture_picks(self, meaning: IsObject, ids: Iterable[str]) -> frozenset[str]:
        """The true objects among `ids` that a gesture picks: the one the robot object pointed
        at maps to ('this one'), or every other ('another one'), as a person sees what a finger
        points at. The simulated user answers by it and the judge replays by it."""
        pointed = self.truth(meaning.object)
        return frozenset(i for i in ids if (i == pointed) == meaning.holds)

    @staticmethod
    def identity(scene: Scene) -> TruthMap:
        """Objects mode: the robot sees the truth's own ids."""
        return TruthMap({o.id: o.id for o in scene.objects})


def lemma(phrase: str, wordnet: WordNet | None = None) -> str:
    """The phrase lower-cased, spaced once, its last word in the singular ("Chocolate Bars")."""
    words = phrase.lower().replace("-", " ").replace("_", " ").split()
    if not words:
        return ""
    words[-1] = _singular(words[-1], wordnet)
    return " ".join(words)


def _singular(word: str, wordnet: WordNet | None) -> str:
    if wordnet is not None:
        base = wordnet.singular_form(word)
        if base:
            return base
    if len(word) > 4 and word.endswith("ies"):
        return word[:-3] + "y"
    if len(word) > 3 and word.endswith(("ches", "shes", "xes", "sses")):
        return word[:-2]
    if len(word) > 3 and word.endswith("s") and not word.endswith(("ss", "us", "is")):
        return word[:-1]
    return word


@lru_cache(maxsize=1)
def _wordnet() -> WordNet | None:
    found = open_wordnet()
    return found if isinstance(found, WordNet) else None


def synonyms(a: str, b: str, wordnet: WordNet | None) -> bool:
    """Whether two category phrases share a WordNet noun sense."""
    if wordnet is None:
        return False
    mine = {s.name for s in wordnet.senses(a)}
    return bool(mine) and bool(mine & {s.name for s in wordnet.senses(b)})


def map_objects(robot: Scene, truth: Scene, assumed: frozenset[str] = frozenset(),
                wordnet: WordNet | bool = True) -> TruthMap:
    """Pair the robot's objects with the truth's. `assumed`: features whose values the
    reader assumed ("attr:color", "ordinal:size"), not evidence of which is which;
    `wordnet` True opens the installed one (none installed: synonyms are not compared)."""
    net = _wordnet() if wordnet is True else (wordnet or None)
    return _Mapper(robot, truth, net, assumed).run()


class _Mapper:
    def __init__(self, robot: Scene, truth: Scene, wordnet: WordNet | None, assumed: frozenset[str]) -> None:
        self.robot, self.truth, self.wordnet, self.assumed = robot, truth, wordnet, assumed
        self.pairs: dict[str, str] = {}
        self.taken: set[str] = set()  # true ids paired in stages 1-3
        self.notes: list[tuple[str, tuple[str, ...]]] = []  # why, and the robot ids it is about
        self.robot_order = arrangement_order(robot)
        self.truth_order = arrangement_order(truth)

    def run(self) -> TruthMap:
        self.stage(self.lemma_keys, self.lemma_keys)
        self.synonym_stage()
        self.stage(self.head_keys, self.head_keys)
        self.stage(self.compound_head, self.bare_noun)
        self.stage(self.bare_noun, self.compound_head)
        self.container_stage()
        unmapped = tuple(o.id for o in self.robot.objects if o.id not in self.pairs)
        notes = [note for note, about in self.notes if set(about) & set(unmapped)]  # still true
        return TruthMap(dict(self.pairs), unmapped, tuple(dict.fromkeys(notes)))

    def lemma_keys(self, obj: SceneObject) -> list[str]:
        return [lemma(obj.category, self.wordnet)]

    def head_keys(self, obj: SceneObject) -> list[str]:
        """"orange juice" gives "juice|orange"; so does a "juice" whose colour is orange."""
        words = self.words(obj)
        if not words:
            return []
        keys = [f"{words[-1]}|{' '.join(words[:-1])}"] if len(words) > 1 else []
        keys.extend(f"{' '.join(words)}|{value.lower()}" for value in obj.categorical().values())
        return keys

    def compound_head(self, obj: SceneObject) -> list[str]:
        """"coffee mug" gives "mug"; a one-word category gives nothing. "ball of wool" gives
        "wool", its other name, as the container stage pairs "a bottle of water" by either."""
        words = self.words(obj)
        return [words[-1]] if len(words) > 1 else []

    def bare_noun(self, obj: SceneObject) -> list[str]:
        """A one-word category ("mug"); a compound gives nothing."""
        words = self.words(obj)
        return words if len(words) == 1 else []

    def words(self, obj: SceneObject) -> list[str]:
        """The words of an object's category, the last in the singular."""
        return lemma(obj.category, self.wordnet).split()

    def free_robot(self) -> list[SceneObject]:
        return [o for o in self.robot.objects if o.id not in self.pairs]

    def free_truth(self) -> list[SceneObject]:
        return [o for o in self.truth.objects if o.id not in self.taken]

    def stage(self, robot_keys: Callable[[SceneObject], Iterable[str]],
              truth_keys: Callable[[SceneObject], Iterable[str]]) -> None:
        """Group both sides by key and pair each group in arrangement order, counts agreeing."""
        mine = _group(self.free_robot(), robot_keys)
        theirs = _group(self.free_truth(), truth_keys)
        for key in sorted(set(mine) & set(theirs)):
            self.pair(key, [o for o in mine[key] if o.id not in self.pairs],
                      [o for o in theirs[key] if o.id not in self.taken])

    def pair(self, key: str, mine: Sequence[SceneObject], theirs: Sequence[SceneObject],
             take: bool = True) -> None:
        if not mine or not theirs:
            return
        if len(mine) != len(theirs):
            self.notes.append((f"{len(mine)} {key!r} read but {len(theirs)} in the truth: not paired",
                               tuple(o.id for o in mine)))
            return
        anchors = _unique_values(mine, theirs, self.assumed)
        mine = [o for o in mine if o.id not in anchors]
        theirs = [o for o in theirs if o.id not in anchors.values()]
        mine_keys, their_keys = _attribute_keys(mine, theirs, self.assumed)
        ordered_mine = sorted(mine, key=lambda o: (mine_keys[o.id], self.robot_order[o.id]))
        ordered_theirs = sorted(theirs, key=lambda o: (their_keys[o.id], self.truth_order[o.id]))
        ordered = ((a.id, b.id) for a, b in zip(ordered_mine, ordered_theirs, strict=True))
        for a_id, b_id in [*anchors.items(), *ordered]:
            self.pairs[a_id] = b_id
            if take:
                self.taken.add(b_id)

    def synonym_stage(self) -> None:
        """Kinds named differently on each side: paired when exactly one read kind is alike."""
        if self.wordnet is None:
            return
        mine = _group(self.free_robot(), self.lemma_keys)
        theirs = _group(self.free_truth(), self.lemma_keys)
        for true_key in sorted(theirs):
            alike = [k for k in sorted(mine) if synonyms(k, true_key, self.wordnet)]
            if len(alike) == 1:
                self.pair(f"{alike[0]}/{true_key}", mine.pop(alike[0]), theirs[true_key])

    def container_stage(self) -> None:
        """A thing and its container read apart, one object in the truth: both map to it.

        The truth's other name of an object is its `container` or `contents`, and for
        something read inside a container, its `brand` too ("a can of Coke": the reader's
        coke in a can is the truth's can whose brand is coke)."""
        second: dict[str, list[SceneObject]] = {}  # the other name -> true objects with it
        branded: dict[str, list[SceneObject]] = {}
        for obj in self.truth.objects:
            for key in (*CONTAINER_KEYS, *CONTENTS_KEYS, *BRAND_KEYS):
                name = obj.attributes.get(key)
                if isinstance(name, str):
                    into = branded if key in BRAND_KEYS else second
                    into.setdefault(lemma(name, self.wordnet), []).append(obj)
        if not second and not branded:
            return
        self.through_neighbours()
        inside = [o for o in self.free_robot() if o.inside is not None]
        for table, objects in ((second, self.free_robot()), (branded, inside)):
            mine = _group([o for o in objects if o.id not in self.pairs], self.lemma_keys)
            for key in sorted(set(mine) & set(table)):
                named = {t for r, t in self.pairs.items() if self.lemma_keys(self.robot.get(r)) == [key]}
                self.pair(key, mine[key], [t for t in table[key] if t.id not in named], take=False)
        self.through_neighbours()

    def through_neighbours(self) -> None:
        """A free read container (or content) whose content (or container) maps to a true
        object that goes by its name maps there too."""
        for obj in self.free_robot():
            key = lemma(obj.category, self.wordnet)
            near = [*self.robot.contents(obj.id), *([obj.inside] if obj.inside else [])]
            mapped = {self.pairs[n] for n in near if n in self.pairs}
            fits = {t for t in mapped if key in self.names(self.truth.get(t))}
            if len(fits) == 1:
                self.pairs[obj.id] = fits.pop()

    def names(self, obj: SceneObject) -> set[str]:
        """A true object's category and its other names (container, contents)."""
        other = [obj.attributes.get(k) for k in (*CONTAINER_KEYS, *CONTENTS_KEYS)]
        return {lemma(name, self.wordnet) for name in (obj.category, *other) if isinstance(name, str)}


def _unique_values(mine: Sequence[SceneObject], theirs: Sequence[SceneObject], assumed: frozenset[str]
                   ) -> dict[str, str]:
    """Pairs that a stated value settles: the one orange dinosaur read is the one orange
    dinosaur of the truth, even where the others state no colour."""
    anchors: dict[str, str] = {}
    keys = sorted({k for o in (*mine, *theirs) for k, v in o.attributes.items() if isinstance(v, str)})
    for key in keys:
        if f"attr:{key}" in assumed:
            continue
        stated = {str(o.attributes[key]).lower() for o in mine if isinstance(o.attributes.get(key), str)}
        for value in sorted(stated):
            a = [o.id for o in mine if str(o.attributes.get(key, "")).lower() == value]
            b = [o.id for o in theirs if str(o.attributes.get(key, "")).lower() == value]
            if len(a) == len(b) == 1 and a[0] not in anchors and b[0] not in anchors.values():
                anchors[a[0]] = b[0]
    return anchors


def _attribute_keys(mine: Sequence[SceneObject], theirs: Sequence[SceneObject], assumed: frozenset[str]
                    ) -> tuple[dict[str, tuple[str, ...]], dict[str, tuple[str, ...]]]:
    """Per object, the values of the attributes that can tell the objects of a kind apart
    on both sides alike: stated on every object of both sides, not assumed, and with the
    same values (categorical: the same multiset; numeric: as many distinct values, as ranks)."""
    if not mine or not theirs:
        return {}, {}
    shared = set.intersection(*(set(o.attributes) for o in (*mine, *theirs)))
    usable: list[tuple[str, bool]] = []
    for key in sorted(shared):
        numeric = [not isinstance(o.attributes[key], str) for o in (*mine, *theirs)]
        if any(numeric) and not all(numeric):
            continue
        if f"{'ordinal' if numeric[0] else 'attr'}:{key}" in assumed:
            continue
        if numeric[0]:
            if len({o.attributes[key] for o in mine}) == len({o.attributes[key] for o in theirs}):
                usable.append((key, True))
        elif sorted(str(o.attributes[key]).lower() for o in mine) == sorted(
                str(o.attributes[key]).lower() for o in theirs):
            usable.append((key, False))
    return _keys(mine, usable), _keys(theirs, usable)


def _keys(objects: Sequence[SceneObject], usable: Sequence[tuple[str, bool]]) -> dict[str, tuple[str, ...]]:
    ranks = {key: sorted({float(o.attributes[key]) for o in objects}) for key, numeric in usable if numeric}
    return {o.id: tuple(f"{ranks[key].index(float(o.attributes[key])):06d}" if numeric
                        else str(o.attributes[key]).lower() for key, numeric in usable) for o in objects}


def _group(objects: Iterable[SceneObject], keys: Callable[[SceneObject], Iterable[str]]
           ) -> dict[str, list[SceneObject]]:
    out: dict[str, list[SceneObject]] = {}
    for obj in objects:
        for key in dict.fromkeys(keys(obj)):
            out.setdefault(key, []).append(obj)
    return out

