"""How well a read scene matches a scene file's ground truth (for the reading benchmark and tests).

Read objects carry the reader's own ids, so they are first matched to ground-truth
objects: within each category, both sides are sorted by (layer, front-to-back level,
left-to-right level, height) and paired in that order. Levels group coordinates within
the 2 cm tolerance the question space uses, so the same arrangement yields the same order
whatever the spacing. Then:

- count accuracy: sum over categories of min(read, truth), over max(read total, truth total);
  1.0 exactly when the multiset of categories is right;
- attribute recall: ground-truth attribute values reproduced, over all ground-truth values
  (unmatched truth objects count as misses; attributes the text never states count too);
  attribute precision: read values that are right, over all read values. Categorical values
  must be equal; ordinal values must have the same rank among the matched objects of the
  category. For a feature in `assumed_features` (placement assumed, not read) the values
  are compared as a multiset per category, since any consistent assignment is right;
- position agreement: over pairs of matched objects and each of x, y and layer, the share
  of pairs whose order (<, = within 2 cm, >) is the same in both;
- support recall and precision: `rests_on` and `in` links between matched objects;
- exact count and exact categories: whether the number of objects, and the multiset of
  categories, are exactly the truth's.

Both scenes are first put in one form for containers of something uncounted (docs/scenes.md's
`category: jar` with `contents: honey`): an object of category C with `container: J`
becomes a J holding C, and an X alone `in` a J, with nothing on it, becomes J's contents
where the description says "J of X" ("a pot of soup"). Nothing else is rewritten.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, replace
from itertools import combinations

from whichone.features.levels import DEFAULT_TOLERANCE
from whichone.features.values import FeatureContext, arrangement_order
from whichone.language.reading.result import ReadScene
from whichone.scene import AttributeValue, Scene, SceneObject


@dataclass(frozen=True)
class ReadingScore:
    """The figures of one read scene against its ground truth."""

    read_objects: int
    true_objects: int
    count_accuracy: float
    attribute_recall: float
    attribute_precision: float
    position_agreement: float
    support_recall: float
    support_precision: float
    matched: tuple[tuple[str, str], ...]  # (read id, truth id)
    count_exact: bool = False
    categories_exact: bool = False


def match(read: Scene, truth: Scene) -> list[tuple[SceneObject, SceneObject]]:
    """Pairs (read, truth) of the same category, in the same place of the same arrangement."""
    read_keys = arrangement_order(read)
    true_keys = arrangement_order(truth)
    pairs: list[tuple[SceneObject, SceneObject]] = []
    for category in sorted({o.category for o in read.objects} & {o.category for o in truth.objects}):
        mine = sorted((o for o in read.objects if o.category == category), key=lambda o: read_keys[o.id])
        theirs = sorted((o for o in truth.objects if o.category == category), key=lambda o: true_keys[o.id])
        pairs.extend(zip(mine, theirs, strict=False))
    return pairs


def score(reading: ReadScene, truth: Scene) -> ReadingScore:
    """Compare what a reader read with the ground truth of the same scene."""
    read = canonical(reading.scene)
    truth = canonical(truth)
    pairs = match(read, truth)
    read_counts = Counter(o.category for o in read.objects)
    true_counts = Counter(o.category for o in truth.objects)
    overlap = sum(min(read_counts[c], true_counts[c]) for c in true_counts)
    total = max(len(read.objects), len(truth.objects))
    count_accuracy = overlap / total if total else 1.0
    right, true_total, read_total = _attributes(pairs, truth, read, reading.assumed_features)
    support = _support(pairs, read, truth)
    return ReadingScore(
        read_objects=len(read.objects),
        true_objects=len(truth.objects),
        count_accuracy=count_accuracy,
        attribute_recall=right / true_total if true_total else 1.0,
        attribute_precision=right / read_total if read_total else 1.0,
        position_agreement=position_agreement(pairs, read, truth),
        support_recall=support[0],
        support_precision=support[1],
        matched=tuple((a.id, b.id) for a, b in pairs),
        count_exact=len(read.objects) == len(truth.objects),
        categories_exact=read_counts == true_counts,
    )


def canonical(scene: Scene) -> Scene:
    """`scene` with containers of something uncounted as one object holding `contents`."""
    text = " ".join(scene.description.lower().split())
    objects = list(scene.objects)
    holding: dict[str, list[SceneObject]] = {}
    for obj in objects:
        if obj.inside:
            holding.setdefault(obj.inside, []).append(obj)
    supporting = {t for o in objects for t in o.rests_on}
    by_id = {o.id: o for o in objects}
    folded: dict[str, str] = {}  # container id -> contents
    dropped: set[str] = set()
    for container_id, inside in holding.items():
        container = by_id.get(container_id)
        if container is None or len(inside) != 1 or "contents" in container.attributes:
            continue
        content = inside[0]
        if content.id in supporting or content.id in holding or content.attributes:
            continue
        if f"{container.category} of {content.category}" in text:
            folded[container_id] = content.category
            dropped.add(content.id)
    out = []
    for obj in objects:
        if obj.id in dropped:
            continue
        attributes = dict(obj.attributes)
        category = obj.category
        held = attributes.pop("container", None)
        if isinstance(held, str):
            attributes["contents"], category = category, held
        if obj.id in folded:
            attributes["contents"] = folded[obj.id]
        if category != obj.category or attributes != dict(obj.attributes):
            obj = replace(obj, category=category, attributes=attributes)
        out.append(obj)
    return replace(scene, objects=tuple(out)) if len(out) != len(objects) or out != objects else scene



def _attributes(
    pairs: Sequence[tuple[SceneObject, SceneObject]], truth: Scene, read: Scene, assumed: frozenset[str]
) -> tuple[int, int, int]:
    """(right values, truth values, read values) over the matched pairs."""
    true_total = sum(len(o.attributes) for o in truth.objects)
    read_total = sum(len(o.attributes) for o in read.objects)
    right = 0
    categories = {b.category for _, b in pairs}
    for category in categories:
        group = [(a, b) for a, b in pairs if b.category == category]
        keys = {k for _, b in group for k in b.attributes}
        for key in keys:
            numeric = any(not isinstance(b.attributes.get(key, ""), str) for _, b in group)
            feature = f"{'ordinal' if numeric else 'attr'}:{key}"
            mine = _ranked([a.attributes.get(key) for a, _ in group], numeric)
            theirs = _ranked([b.attributes.get(key) for _, b in group], numeric)
            if feature in assumed:
                common = Counter(v for v in mine if v is not None) & Counter(v for v in theirs if v is not None)
                right += sum(common.values())
            else:
                right += sum(1 for m, t in zip(mine, theirs, strict=True) if m is not None and m == t)
    return right, true_total, read_total


def _ranked(values: list[AttributeValue | None], numeric: bool) -> list[AttributeValue | None]:
    """Ordinal values as dense ranks (1 = smallest) among those given; others as they are."""
    if not numeric:
        return [v if isinstance(v, str) else None for v in values]
    distinct = sorted({float(v) for v in values if v is not None and not isinstance(v, str)})
    return [None if v is None or isinstance(v, str) else distinct.index(float(v)) + 1 for v in values]


def position_agreement(pairs: Sequence[tuple[SceneObject, SceneObject]], read: Scene, truth: Scene) -> float:
    """Share of (pair of matched objects, axis) whose order is the same in both scenes."""
    return sum(axis_agreement(pairs, read, truth, axis) for axis in ("x", "y", "layer")) / 3


def axis_agreement(
    pairs: Sequence[tuple[SceneObject, SceneObject]], read: Scene, truth: Scene, axis: str
) -> float:
    """Like `position_agreement`, for one axis: 'x', 'y' or 'layer'."""
    if len(pairs) < 2:
        return 1.0
    read_context, true_context = FeatureContext(read), FeatureContext(truth)
    agree = checked = 0
    for (a1, b1), (a2, b2) in combinations(pairs, 2):
        if axis == "layer":
            mine = _order(read_context.layer(a1), read_context.layer(a2), 0.5)
            theirs = _order(true_context.layer(b1), true_context.layer(b2), 0.5)
        else:
            k = "xy".index(axis)
            mine = _order(a1.position[k], a2.position[k], DEFAULT_TOLERANCE)
            theirs = _order(b1.position[k], b2.position[k], DEFAULT_TOLERANCE)
        checked += 1
        agree += mine == theirs
    return agree / checked


def _order(a: float, b: float, tolerance: float) -> int:
    if abs(a - b) <= tolerance + 1e-9:
        return 0
    return -1 if a < b else 1


def _support(
    pairs: Sequence[tuple[SceneObject, SceneObject]], read: Scene, truth: Scene
) -> tuple[float, float]:
    to_truth = {a.id: b.id for a, b in pairs}
    read_links = {
        (to_truth[o.id], to_truth.get(t, "?"), kind)
        for o in read.objects
        if o.id in to_truth
        for kind, targets in (("on", o.rests_on), ("in", (o.inside,) if o.inside else ()))
        for t in targets
    }
    true_links = {
        (o.id, t, kind)
        for o in truth.objects
        for kind, targets in (("on", o.rests_on), ("in", (o.inside,) if o.inside else ()))
        for t in targets
    }
    found = read_links & true_links
    recall = len(found) / len(true_links) if true_links else 1.0
    precision = len(found) / len(read_links) if read_links else 1.0
    return recall, precision
