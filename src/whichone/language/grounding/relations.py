"""How objects stand to each other in a scene, as requests ask ('the cup on the tray'),
and when the scene is silent on it, so that a relation it never states leaves no one out.
"""

from __future__ import annotations

from collections.abc import Collection, Sequence

from whichone.features.levels import DEFAULT_TOLERANCE
from whichone.language.grounding.concepts import PACKAGE_HEADS
from whichone.language.grounding.knowledge import key_forms
from whichone.language.grounding.query import RelationMod
from whichone.language.reading.wordlists import mapping, words
from whichone.scene import Scene, SceneObject

GROUPS = mapping("arrangement_nouns")
GROUP_KINDS = frozenset(("row", "column", "stack", "pile", "pyramid", "layer"))
"""What an arrangement noun must stand for to name a group of objects ('tower' -> stack)."""
_NOTHING = frozenset(("nothing", "none", "no one"))
"""'with nothing in it' asks for an empty one, never for something the scene does not list."""


def on_the_surface(scene: Scene, mod: RelationMod) -> bool:
    """'anything cold on the table?', 'on the counter': the surface everything stands on,
    where the scene holds no object of that name, leaves nothing out."""
    deictic = mod.ref.said.split()[:1] in (["there"], ["here"])
    if mod.relation in ("on", "in") and not mod.negated and deictic:
        return True  # 'anything sharp on there?', 'a painkiller in here': where the user looks
    head = mod.ref.head.said.split()[-1] if mod.ref.head.said else ""
    if mod.relation != "on" or mod.negated or head not in words("places"):
        return False
    return not any(o.category.split()[-1] == head for o in scene.objects)


def in_a_group(scene: Scene, mod: RelationMod) -> bool:
    """'in the towel pile', 'from the left stack': a group the scene lists no object for, so
    which group each object is in is not stated."""
    head = mod.ref.head.said.split()[-1] if mod.ref.head.said else ""
    if mod.relation not in ("in", "on") or mod.negated or GROUPS.get(head) not in GROUP_KINDS:
        return False
    return not any(o.category.split()[-1] == head for o in scene.objects)


def unstated_relation(
    scene: Scene, mod: RelationMod, ref_ids: Sequence[str], ref_unsure: Collection[str]
) -> bool:
    """Whether the scene is silent on what `mod` asks, so no object can be ruled out by it:
    'with lipstick on' where the scene lists no lipstick (a mark or part, not an object),
    'used on the mirror' where it cannot tell what the mirror is, or 'with the pens' /
    'on the tray' where it states no object in or on another at all."""
    if mod.ref.head.said in _NOTHING or key_forms(mod.ref.head.said) & PACKAGE_HEADS:
        return False  # 'with nothing in it' asks for an empty one; 'in a can' is said by the category
    sure = [i for i in ref_ids if i not in ref_unsure]
    if not sure and mod.relation == "has" and mod.ref.head.kind not in ("vague", "object"):
        return True
    if not sure and not ref_ids and mod.relation in ("on", "in") and not mod.negated \
            and mod.ref.head.kind in ("noun", "unknown"):
        return True  # 'on the tray' where the scene lists no tray: the tray they all stand on
    if not sure:
        return bool(ref_ids)  # 'in the blue bowl' with no blue bowl leaves nothing
    if mod.relation in ("has", "in"):
        return not any(o.inside is not None for o in scene.objects)
    if mod.relation in ("on", "under"):
        return not any(o.rests_on for o in scene.objects)
    return False


def related(scene: Scene, obj: SceneObject, mod: RelationMod, refs: list[SceneObject]) -> bool:
    """Whether `obj` stands to any of `refs` as `mod` says, by the scene's links and positions."""
    tol = DEFAULT_TOLERANCE
    rel = mod.relation
    if rel == "in":  # 'in the stand', 'in the tray': resting on a holder that holds nothing inside
        return any(obj.inside == r.id or (r.id in obj.rests_on and not scene.contents(r.id))
                   for r in refs)
    if rel == "on":
        return any(r.id in obj.rests_on for r in refs)
    if rel == "under":
        return any(obj.id in r.rests_on for r in refs)
    if rel == "has":
        return any(r.inside == obj.id or obj.id in r.rests_on for r in refs)
    if rel == "above":
        return any(obj.id in scene.blockers(r.id) for r in refs)
    axis, sign = {"behind": (1, 1), "front-of": (1, -1), "left-of": (0, -1), "right-of": (0, 1)}[rel]
    return any(sign * (obj.position[axis] - r.position[axis]) > tol for r in refs)


def flat_distance(a: SceneObject, b: SceneObject) -> float:
    return float(((a.x - b.x) ** 2 + (a.y - b.y) ** 2) ** 0.5)
