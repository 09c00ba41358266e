"""The question space: every question that splits a set of candidates.

Planners search over candidate sets as bit masks (bit i = candidate i), so this
module works in masks and makes cheap `Split` values; `question()` turns the one
chosen into a `Question` with labels and meanings. Every feature is evaluated
relative to the candidates still in play: levels are re-clustered, values re-counted.

A split has 2..max_options parts, none empty and none holding every candidate.
Families group the features so that a baseline can be restricted to its own space;
`ALL_FAMILIES` is the union the optimal planner searches.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from itertools import compress

from whichone.errors import RequestError
from whichone.features.naming import Namer
from whichone.features.point_ranks import PointRanks
from whichone.features.question import IsObject, Meaning, Option, Question, RankRange, Related, ValueIn
from whichone.features.relations import near_index
from whichone.features.splits import (
    ALL_FAMILIES,
    DEAD_KEPT,
    DERIVED_FEATURES,
    FAMILY_RANK,
    SPATIAL_FEATURES,
    Split,
    bits,
    categorical_splits,
    flags,
    ordered_splits,
    placement_features,
)
from whichone.features.values import FeatureContext
from whichone.phrasing import labels
from whichone.phrasing.questions import plan_question_text
from whichone.scene import TABLE, Scene

# Re-exported: planners and the dialogue import these with the space they describe.
__all__ = ["ALL_FAMILIES", "FAMILY_RANK", "QuestionSpace", "Split", "bits", "placement_features"]


class QuestionSpace:
    """All questions about `candidates` of `scene` with at most `max_options` options."""

    CACHE_LIMIT = 200_000

    def __init__(
        self,
        scene: Scene,
        candidates: Sequence[str],
        max_options: int = 3,
        families: Iterable[str] = ALL_FAMILIES,
        context: FeatureContext | None = None,
        avoid: Iterable[str] = (),
    ) -> None:
        if max_options < 2:
            raise RequestError(f"max_options must be at least 2, got {max_options}")
        unknown = [c for c in candidates if c not in scene.by_id]
        if unknown:
            raise RequestError(f"candidates not in scene {scene.name!r}: {', '.join(unknown)}")
        if len(set(candidates)) != len(candidates):
            raise RequestError("candidates contain duplicates")
        self.scene = scene
        self.context = context or FeatureContext(scene)
        self.ids = tuple(candidates)
        self.objects = tuple(scene.get(c) for c in candidates)
        self.n = len(self.ids)
        self.full = (1 << self.n) - 1
        self.max_options = max_options
        self.families = frozenset(families)
        unknown_families = self.families - ALL_FAMILIES
        if unknown_families:
            raise RequestError(f"unknown feature families: {', '.join(sorted(unknown_families))}")
        # Features whose per-object values were assumed, not read, with what is derived
        # from them: the attr baseline's basic colours are as unknown as the colours.
        given = frozenset(avoid)
        self.avoid = given | {d for d, f in DERIVED_FEATURES.items() if f in given}
        self._names: dict[str, str | None] = {}
        self._namer = Namer(self.context)
        self._categorical: list[tuple[str, int, list[str | None]]] = []
        self._ordered: list[tuple[str, int, list[float | None]]] = []
        self._binary: list[tuple[str, int, int, str]] = []  # feature, rank, mask, anchor name
        self._cache: dict[int, list[Split]] = {}
        self._dead: dict[str, list[int]] = {}  # sets on which a feature has one value at most
        self._unknown: dict[str, int] = {}  # per feature, the candidates it has no value for
        self._pointer = PointRanks(self.objects, self.context)
        self._prepare()

    # -- preparation -------------------------------------------------------------------------

    def name_of(self, object_id: str) -> str | None:
        """A referring expression for a scene object (cached), or None."""
        if object_id not in self._names:
            self._names[object_id] = self._namer.name(self.scene.get(object_id))
        return self._names[object_id]

    def _prepare(self) -> None:
        ctx, objs = self.context, self.objects
        if "category" in self.families:
            self._categorical.append(("category", 0, [o.category for o in objs]))
        if "attribute" in self.families:
            names = sorted({k for o in objs for k in o.categorical()}, key=lambda k: (k != "color", k))
            for sub, name in enumerate(names):
                values = [o.categorical().get(name) for o in objs]
                self._categorical.append((f"attr:{name}", sub, values))
        if "relation" in self.families:
            self._categorical.append(("support", 0, [self._support(o.id) for o in objs]))
        if "basic_color" in self.families:
            self._categorical.append(("basic_color", 0, [ctx.value(o, "basic_color")  # type: ignore[misc]
                                                        for o in objs]))
        if "region" in self.families:
            self._categorical.append(("region", 0, [ctx.region(o) for o in objs]))
        if "ordinal" in self.families:
            for sub, name in enumerate(sorted({k for o in objs for k in o.ordinal()})):
                self._ordered.append((f"ordinal:{name}", sub, [o.ordinal().get(name) for o in objs]))
        if "spatial" in self.families:
            for sub, feature in enumerate(SPATIAL_FEATURES):
                numbers: list[float | None] = []
                for o in objs:
                    value = ctx.value(o, feature)
                    numbers.append(value if isinstance(value, float) else None)
                self._ordered.append((feature, sub, numbers))
        if "relation" in self.families:
            self._prepare_relations()
        if self.avoid:
            self._categorical = [c for c in self._categorical if c[0] not in self.avoid]
            self._ordered = [c for c in self._ordered if c[0] not in self.avoid]
            self._binary = [c for c in self._binary if c[0] not in self.avoid]
        features: list[tuple[str, Sequence[object]]] = [
            *((f, v) for f, _, v in self._categorical), *((f, v) for f, _, v in self._ordered)]
        for feature, known in features:
            # A feature cannot be asked of a set holding a candidate it says nothing about;
            # one with a single value never splits. Both are found here once, not per set.
            self._unknown[feature] = sum(1 << i for i, value in enumerate(known) if value is None)
            self._one_value(feature, known, self.full)
        self._twins = self._twin_classes()

    def _twin_classes(self) -> list[int]:
        """Masks of candidates that every feature treats alike (two or more each).

        Swapping two such twins maps every question onto a question, so pointing at one
        costs exactly what pointing at the other does: a search needs only one of them.
        """
        classes: dict[tuple[object, ...], int] = {}
        for i in range(self.n):
            key = (tuple(values[i] for _, _, values in self._categorical),
                   tuple(numbers[i] for _, _, numbers in self._ordered),
                   tuple(under_mask >> i & 1 for _, _, under_mask, _ in self._binary))
            classes[key] = classes.get(key, 0) | (1 << i)
        return [mask for mask in classes.values() if mask & (mask - 1)]

    def _support(self, object_id: str) -> str | None:
        support = self.context.support(self.scene.get(object_id))
        if support is None or support == TABLE:
            return support
        return support if self.name_of(support.partition(":")[2]) else None

    def _prepare_relations(self) -> None:
        """"Under X" and "next to X" flags, from the scene's support links and its grid of
        positions: about linear in the scene's size, where comparing every candidate with
        every object was quadratic."""
        objs = self.objects
        under: dict[str, int] = {}
        for i, obj in enumerate(objs):
            for above in self.scene.resting_on(obj.id):  # the candidate is under `above`
                under[above] = under.get(above, 0) | (1 << i)
        in_play = {obj.id: i for i, obj in enumerate(objs)}
        index = near_index(self.context)
        near: dict[str, int] = {}
        for anchor in self.scene.objects:
            # "next to the other cup" would name a candidate by a candidate; "next to" is
            # symmetric, so the anchor's neighbours are the candidates next to it
            if anchor.id in in_play or f"next_to:{anchor.id}" in self.avoid:
                continue
            mask = sum(1 << in_play[other] for other in index.near(anchor.id) if other in in_play)
            if mask:
                near[anchor.id] = mask
        for anchor in self.scene.objects:
            if anchor.id in under and self.name_of(anchor.id):
                self._binary.append((f"under:{anchor.id}", 0, under[anchor.id], self.name_of(anchor.id) or ""))
            if anchor.id in near and self.name_of(anchor.id):
                self._binary.append((f"next_to:{anchor.id}", 1, near[anchor.id], self.name_of(anchor.id) or ""))

    # -- generation --------------------------------------------------------------------------

    def splits(
        self, mask: int, size_costs: Sequence[int] | None = None, below: int | None = None,
        distinct: bool = True, one_pointing: bool = False,
    ) -> list[Split]:
        """Every distinct question that splits the candidates in `mask`.

        Questions that split the same way are one: the most natural is kept. With
        `size_costs` (a cost per part size) and `below`, only splits whose
        n + sum(size_costs[|part|]) stays below `below` are made: a search's bound
        prunes before any split is built, and of candidates that every feature treats alike
        only the first is pointed at (the others cost the same). Unpruned results are cached
        per mask.
        `distinct=False` keeps every question, twins included (to list them all).
        `one_pointing=True` makes only the first pointing question (at the lowest
        candidate): for a chooser that ranks questions by their part sizes and rank, every
        pointing question ties, so one stands for all, and a set of a thousand candidates
        does not make a thousand of them at every step.
        """
        if mask & (mask - 1) == 0:
            return []
        if not distinct:
            return list(self._generate(mask, [0] * (self.n + 1), 1 << 62))
        if one_pointing:
            return self._distinct(self._generate(mask, [0] * (self.n + 1), 1 << 62, one_pointing=True))
        pruned = size_costs is not None and below is not None
        if not pruned:
            cached = self._cache.get(mask)
            if cached is not None:
                return cached
        if mask & (mask - 1) == 0:
            return []
        costs = size_costs if size_costs is not None else [0] * (self.n + 1)
        limit = below if below is not None else 1 << 62
        result = self._distinct(self._generate(mask, costs, limit, twins=pruned))
        if not pruned:
            if len(self._cache) >= self.CACHE_LIMIT:
                self._cache.clear()
            self._cache[mask] = result
        return result

    @staticmethod
    def _distinct(generated: Iterable[Split]) -> list[Split]:
        found: dict[frozenset[int], Split] = {}
        for split in generated:
            key = frozenset(split.parts)
            kept = found.get(key)
            if kept is None or split.rank < kept.rank:
                found[key] = split
        return list(found.values())

    def _generate(
        self, mask: int, costs: Sequence[int], below: int, one_pointing: bool = False,
        twins: bool = False,
    ) -> Iterator[Split]:
        index: list[int] | None = None
        n = mask.bit_count()
        k = self.max_options
        dead, unknown = self._dead, self._unknown
        for feature, sub, values in self._categorical:
            seen = dead.get(feature)  # inline: this runs for every set a search visits
            if mask & unknown[feature] or (seen and any(not mask & ~d for d in seen)):
                continue
            index = index if index is not None else list(bits(mask))
            yield from categorical_splits(feature, sub, values, index, mask, k, costs, below, self._mark_dead)
        for feature, sub, numbers in self._ordered:
            seen = dead.get(feature)
            if mask & unknown[feature] or (seen and any(not mask & ~d for d in seen)):
                continue
            index = index if index is not None else list(bits(mask))
            tolerance = self.context.tolerance if feature.startswith("axis:") else None
            yield from ordered_splits(feature, sub, numbers, index, mask, k, costs, below, tolerance,
                                      self._mark_dead)
        relation = FAMILY_RANK["relation"]
        for feature, sub, under_mask, _ in self._binary:
            inside = under_mask & mask
            if inside and inside != mask:
                size = inside.bit_count()
                if n + costs[size] + costs[n - size] < below:
                    yield Split(feature, (inside, mask & ~inside), (True, False), 0,
                                (relation, sub, 0, 2))
        if "pointing" in self.families and n + costs[1] + costs[n - 1] < below:
            rank = (FAMILY_RANK["pointing"], 0, 0, 2)
            if one_pointing:
                index = [(mask & -mask).bit_length() - 1]
            elif twins and self._twins:  # one pointing question per class of twins: the first
                drop = 0
                for twin_mask in self._twins:
                    present = twin_mask & mask
                    drop |= present & (present - 1)  # all but the lowest
                if drop:
                    index = list(bits(mask & ~drop))
            for i in index if index is not None else bits(mask):
                bit = 1 << i
                yield Split(f"point:{self.ids[i]}", (bit, mask ^ bit), (True, False), 0, rank)

    # -- features that cannot split ----------------------------------------------------------

    def _is_dead(self, feature: str, mask: int) -> bool:
        """Whether `feature` was seen to hold one value at most on a superset of `mask`."""
        return any(not mask & ~seen for seen in self._dead.get(feature, ()))

    def _mark_dead(self, feature: str, mask: int) -> None:
        """Remember that `feature` has one value at most on `mask`, so on every subset too."""
        kept = [seen for seen in self._dead.get(feature, ()) if seen & ~mask]
        kept.append(mask)
        self._dead[feature] = kept[-DEAD_KEPT:]

    def _one_value(self, feature: str, values: Sequence[object], mask: int) -> bool:
        """Whether the known values of `feature` on `mask` are all one (unknowns aside)."""
        if self._is_dead(feature, mask):
            return True
        first: object = None
        for i in bits(mask):
            value = values[i]
            if value is None:
                continue
            if first is None:
                first = value
            elif value != first:
                return False
        self._mark_dead(feature, mask)
        return True

    def only_pointing(self, mask: int) -> bool:
        """Whether pointing is the only question left for `mask` and for every subset of it.

        Then every tree is a chain of "is it this one?" and its cost is known in closed
        form, so no search needs to go down it, however many candidates it holds.
        """
        if "pointing" not in self.families:
            return False
        for feature, _, values in self._categorical:
            if not self._one_value(feature, values, mask):
                return False
        for feature, _, numbers in self._ordered:
            if not self._one_value(feature, numbers, mask):
                return False
        for _, _, under_mask, _ in self._binary:
            inside = under_mask & mask
            if inside and inside != mask:
                return False
        return True

    # -- materialising -----------------------------------------------------------------------

    def members(self, mask: int) -> frozenset[str]:
        return frozenset(compress(self.ids, flags(mask)))

    def ids_of(self, mask: int) -> tuple[str, ...]:
        """The ids in `mask`, in candidate order."""
        return tuple(compress(self.ids, flags(mask)))

    def question(self, split: Split) -> Question:
        """The `Question` (labels, text, meanings) for a split chosen by a planner."""
        feature = split.feature
        in_play = sum(split.parts)
        # One unit per question: levels are objects when each holds one candidate.
        objects = split.levels == in_play.bit_count()
        options: list[Option] = []
        for part, spec in zip(split.parts, split.spec, strict=True):
            label, meaning = self._label(split, part, spec, objects)
            options.append(Option(label=label, members=self.members(part), meaning=meaning))
        kind, _, name = feature.partition(":")
        text = plan_question_text(feature, [o.label for o in options], pointed=name if kind == "point" else "")
        return Question(feature=feature, text=text, options=tuple(options))

    def _label(self, split: Split, part: int, spec: object, objects: bool) -> tuple[str, Meaning]:
        feature = split.feature
        kind, _, rest = feature.partition(":")
        if kind in ("under", "next_to"):
            name = self.name_of(rest) or rest
            word = "under" if kind == "under" else "next to"
            holds = bool(spec)
            relation: Meaning = Related(relation=kind, anchor=rest, holds=holds,  # type: ignore[arg-type]
                                        anchor_category=self.scene.get(rest).category)
            return (f"{word} {name}" if holds else f"not {word} {name}"), relation
        if kind == "point":
            obj = self.scene.get(rest)
            ranks = self._pointer.ranks(sum(split.parts), self.ids.index(rest))
            meaning = IsObject(object=rest, position=obj.position, holds=bool(spec), ranks=ranks)
            return ("this one" if spec else "another one"), meaning
        if isinstance(spec, tuple) and spec and isinstance(spec[0], int):
            first, last = int(spec[0]), int(spec[1])
            run = RankRange(feature=feature, first=first, last=last, levels=split.levels)
            if kind == "ordinal":
                return labels.number_run_label(rest, first, last, split.levels, objects), run
            return labels.axis_run_label(feature, first, last, split.levels, objects), run
        values = tuple(str(v) for v in spec) if isinstance(spec, tuple) else (str(spec),)
        meaning_in = ValueIn(feature=feature, values=values)
        if len(values) > 1:
            return labels.other_label(feature), meaning_in
        return self._value_label(feature, values[0]), meaning_in

    def _value_label(self, feature: str, value: str) -> str:
        if feature != "support":
            return value
        if value == TABLE:
            return "on the table"
        relation, _, anchor = value.partition(":")
        word = "in" if relation == "in" else "on"
        return f"{word} {self.name_of(anchor) or anchor}"
