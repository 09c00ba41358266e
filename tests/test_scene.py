"""The scene model: objects, lookups and blockers (docs/scenes.md, "Blockers")."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from whichone.scene import Scene, SceneObject
from whichone.scene_io import load_scene, parse_scene, scene_from_data, scene_to_data

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def example(name: str) -> Scene:
    return load_scene(EXAMPLES / f"{name}.yaml")


def obj(
    oid: str,
    z: float = 0.0,
    rests_on: tuple[str, ...] = (),
    inside: str | None = None,
    **attributes: Any,
) -> SceneObject:
    return SceneObject(oid, "thing", (0.0, 0.0, z), rests_on, inside, attributes)


def scene(*objects: SceneObject) -> Scene:
    return Scene("test-scene", "a test scene", objects)


# --- SceneObject and lookups ---------------------------------------------------------------

def test_object_coordinates_and_attributes() -> None:
    o = SceneObject("a", "cup", (0.1, 0.2, 0.3), attributes={"color": "red", "size": 2,
                                                            "weight": 0.5})
    assert (o.x, o.y, o.z) == (0.1, 0.2, 0.3)
    assert o.categorical() == {"color": "red"}
    assert o.ordinal() == {"size": 2.0, "weight": 0.5}
    assert SceneObject("b", "cup", (0, 0, 0)).attributes == {}


def test_lookups_on_book_stack() -> None:
    s = example("book-stack")
    assert s.get("lid-1").category == "lid"
    assert set(s.by_id) == {o.id for o in s.objects}
    assert s.resting_on("book-red") == ("book-green",)
    assert s.resting_on("book-blue") == ()
    assert s.resting_on("pot-1") == ("lid-1",)
    assert s.contents("pot-1") == ("egg-1",)
    assert s.contents("lid-1") == ()
    with pytest.raises(KeyError):
        s.get("nothing")


def test_resting_on_several() -> None:
    s = example("plum-pyramid")
    assert s.resting_on("p-b-04") == ("p-m-00", "p-m-01", "p-m-02", "p-m-03")
    assert s.resting_on("p-b-00") == ("p-m-00",)
    assert s.resting_on("p-b-01") == ("p-m-00", "p-m-01")
    assert s.resting_on("p-m-02") == ("p-t-00",)


# --- blockers on the examples --------------------------------------------------------------

@pytest.mark.parametrize(
    ("target", "expected"),
    [
        ("book-red", ("book-blue", "book-green")),  # transitive, topmost first
        ("book-green", ("book-blue",)),
        ("book-blue", ()),  # nothing blocks the top book
        ("egg-1", ("lid-1",)),  # the lid on the pot blocks the egg in the pot
        ("pot-1", ("lid-1",)),  # the egg inside is not a blocker of the pot
        ("lid-1", ()),
    ],
)
def test_book_stack_blockers(target: str, expected: tuple[str, ...]) -> None:
    assert example("book-stack").blockers(target) == expected


@pytest.mark.parametrize(
    ("target", "expected"),
    [
        # The middle plum of the bottom layer carries all four middle-layer plums.
        ("p-b-04", ("p-t-00", "p-m-00", "p-m-01", "p-m-02", "p-m-03")),
        ("p-b-00", ("p-t-00", "p-m-00")),  # a corner carries one
        ("p-b-08", ("p-t-00", "p-m-03")),
        ("p-b-01", ("p-t-00", "p-m-00", "p-m-01")),  # an edge carries two
        ("p-b-05", ("p-t-00", "p-m-01", "p-m-03")),
        ("p-m-00", ("p-t-00",)),
        ("p-m-03", ("p-t-00",)),
        ("p-t-00", ()),
    ],
)
def test_plum_pyramid_blockers(target: str, expected: tuple[str, ...]) -> None:
    assert example("plum-pyramid").blockers(target) == expected


@pytest.mark.parametrize(
    ("target", "expected"),
    [
        ("apple-1", ("toothbrush-1",)),
        ("toothbrush-1", ()),
        ("cup-1", ()),  # the grapes inside do not block the cup
        ("grapes-1", ()),  # an open cup: nothing rests on it
        ("choc-1", ()),
    ],
)
def test_snack_table_blockers(target: str, expected: tuple[str, ...]) -> None:
    assert example("snack-table").blockers(target) == expected


@pytest.mark.parametrize("name", ["four-cups", "twenty-blocks"])
def test_flat_scenes_have_no_blockers(name: str) -> None:
    s = example(name)
    assert all(s.blockers(o.id) == () for o in s.objects)


# --- blockers on hand-made scenes ---------------------------------------------------------

def test_blockers_in_nested_containers() -> None:
    # A box with a lid holds a pot with a lid that holds an egg: both lids block the egg.
    s = scene(
        obj("box", 0.1),
        obj("box-lid", 0.3, rests_on=("box",)),
        obj("pot", 0.1, inside="box"),
        obj("pot-lid", 0.2, rests_on=("pot",), inside="box"),
        obj("egg", 0.05, inside="pot"),
    )
    assert s.blockers("egg") == ("box-lid", "pot-lid")
    assert s.blockers("pot") == ("box-lid", "pot-lid")
    assert s.blockers("box") == ("box-lid",)
    assert s.blockers("pot-lid") == ("box-lid",)


def test_blockers_follow_structure_before_height() -> None:
    """A blocker comes before what it rests on even when the file gives it a lower z."""
    s = scene(
        obj("bottom", 0.5),
        obj("middle", 0.9, rests_on=("bottom",)),
        obj("top", 0.1, rests_on=("middle",)),
        obj("side", 0.2, rests_on=("bottom",)),
    )
    order = s.blockers("bottom")
    assert set(order) == {"middle", "top", "side"}
    assert order.index("top") < order.index("middle")
    # Among free objects the higher goes first: top (0.1) is free, side (0.2) is free.
    assert order == ("side", "top", "middle")


def test_blockers_tie_broken_by_id() -> None:
    s = scene(obj("base"), obj("b", 0.1, ("base",)), obj("a", 0.1, ("base",)))
    assert s.blockers("base") == ("a", "b")


def test_blockers_reached_twice_are_listed_once() -> None:
    # A diamond: top rests on left and right, which both rest on base.
    s = scene(
        obj("base"),
        obj("left", 1, ("base",)),
        obj("right", 1, ("base",)),
        obj("top", 2, ("left", "right")),
    )
    assert s.blockers("base") == ("top", "left", "right")
    assert s.blockers("left") == ("top",)


def test_object_in_a_container_it_rests_on_is_not_a_blocker() -> None:
    """`in: pot` with `rests_on: pot`: the egg travels with the pot; it blocks neither."""
    s = parse_scene(
        "name: t\ndescription: d\nrequests: [{text: t, targets: [egg]}]\nobjects:\n"
        "  - {id: pot, category: pot, position: [0, 0, 0.06]}\n"
        "  - {id: lid, category: lid, position: [0, 0, 0.12], rests_on: pot}\n"
        "  - {id: egg, category: egg, position: [0, 0, 0.03], in: pot, rests_on: pot}\n"
        "  - {id: egg-2, category: egg, position: [0, 0, 0.05], in: pot, rests_on: egg}\n"
    )
    assert s.blockers("pot") == ("lid",)
    assert s.blockers("egg") == ("lid", "egg-2")
    assert s.blockers("egg-2") == ("lid",)


def test_object_is_never_its_own_blocker() -> None:
    """Inside a pot and resting on something that rests on the pot."""
    s = scene(
        obj("pot", 0.06),
        obj("rack", 0.02, ("pot",)),
        obj("egg", 0.04, ("rack",), "pot"),
    )
    assert s.blockers("egg") == ()  # not itself, and not the rack it lies on
    assert s.blockers("pot") == ("rack",)  # the rack, but not the egg inside
    assert s.blockers("rack") == ("egg",)


def test_topmost_first_on_any_subset() -> None:
    s = example("book-stack")
    assert s.topmost_first(["book-red", "book-blue", "book-green"]) == (
        "book-blue", "book-green", "book-red"
    )
    assert s.topmost_first(["book-red", "lid-1"]) == ("lid-1", "book-red")
    assert s.topmost_first([]) == ()


def test_topmost_first_sees_through_objects_left_out() -> None:
    """`top` rests on `bottom` only through `middle`; heights in the file say otherwise."""
    s = scene(obj("bottom", 0.9), obj("middle", 0.5, ("bottom",)), obj("top", 0.1, ("middle",)))
    assert s.topmost_first(["bottom", "top"]) == ("top", "bottom")


def test_blockers_above_contents_keep_their_order() -> None:
    """Found by the property test below: `e` rests on `b` only through `c`, which is inside
    the target and so left out; `e` must still come before `b`."""
    s = scene(
        obj("a"),
        obj("b", rests_on=("a",)),
        obj("c", rests_on=("b",), inside="a"),
        obj("d"),
        obj("e", rests_on=("c",)),
    )
    assert s.blockers("a") == ("e", "b")


# --- property test: random valid scenes ------------------------------------------------------

CATEGORIES = ["cup", "book", "plum", "pot", "lid", "egg", "box cutter"]
COLORS = ["red", "blue", "green", "yes", "on", "off"]  # boolean words must survive as text
coordinates = st.floats(min_value=-1, max_value=1, allow_nan=False, allow_infinity=False)


@st.composite
def scene_data(draw: st.DrawFn) -> dict[str, Any]:
    """A valid scene as plain data: every link points to an earlier-made object (no cycles),
    and the file order is shuffled so that it need not follow the links."""
    count = draw(st.integers(min_value=1, max_value=10))
    ids = draw(st.lists(st.from_regex(r"[a-z][a-z0-9]{0,3}(-[0-9]{1,2})?", fullmatch=True)
                        .filter(lambda s: s != "table"),
                        min_size=count, max_size=count, unique=True))
    objects: list[dict[str, Any]] = []
    for index, oid in enumerate(ids):
        item: dict[str, Any] = {
            "id": oid,
            "category": draw(st.sampled_from(CATEGORIES)),
            "position": [draw(coordinates), draw(coordinates), draw(coordinates)],
        }
        earlier = ids[:index]
        inside = draw(st.none() | st.sampled_from(earlier)) if earlier else None
        if inside is not None:
            item["in"] = inside
        support = draw(st.sampled_from(["absent", "table", "one", "several"]))
        if support == "table" and inside is None:
            item["rests_on"] = "table"
        elif support == "one" and earlier:
            item["rests_on"] = draw(st.sampled_from(earlier))
        elif support == "several" and earlier:
            item["rests_on"] = draw(st.lists(st.sampled_from(earlier), min_size=1, max_size=4,
                                             unique=True))
        if draw(st.booleans()):
            item["color"] = draw(st.sampled_from(COLORS))
        if draw(st.booleans()):
            item["size"] = draw(st.integers(min_value=-5, max_value=50) | coordinates)
        if draw(st.booleans()):
            item["note"] = "generated"
        objects.append(item)
    objects = draw(st.permutations(objects))
    requests = draw(st.lists(
        st.fixed_dictionaries({
            "text": st.sampled_from(["give me a cup", "bring me that", "the red one"]),
            "targets": st.lists(st.sampled_from(ids), unique=True, max_size=count),
        }),
        min_size=1, max_size=3,
    ))
    return {"name": "random-scene", "description": "a random scene", "requests": requests,
            "objects": objects}


def supports(s: Scene, object_id: str) -> set[str]:
    """Everything `object_id` rests on, directly or through a chain."""
    out: set[str] = set()
    stack = [object_id]
    while stack:
        for below in s.get(stack.pop()).rests_on:
            if below not in out:
                out.add(below)
                stack.append(below)
    return out


def expected_blockers(s: Scene, target: str) -> set[str]:
    """docs/scenes.md, computed independently: whatever rests, through any chain of rests_on links,
    on the target or on a container holding it (at any depth); less the target itself, its
    containers and its contents, which travel with it, and what the target rests on."""
    containers: list[str] = []
    current = s.get(target).inside
    while current is not None:
        containers.append(current)
        current = s.get(current).inside
    roots = {target, *containers}
    blockers = {o.id for o in s.objects if supports(s, o.id) & roots}
    contents = {o.id for o in s.objects if o.id != target and _holds(s, target, o.id)}
    return blockers - roots - contents - supports(s, target)


def _holds(s: Scene, container: str, object_id: str) -> bool:
    current = s.get(object_id).inside
    while current is not None:
        if current == container:
            return True
        current = s.get(current).inside
    return False


@settings(max_examples=150, suppress_health_check=[HealthCheck.too_slow])
@given(scene_data())
def test_random_valid_scenes_load(data: dict[str, Any]) -> None:
    s = scene_from_data(data)
    assert [o.id for o in s.objects] == [o["id"] for o in data["objects"]]
    assert len(s.requests) == len(data["requests"])
    for o, raw in zip(s.objects, data["objects"], strict=True):
        assert "note" not in o.attributes
        expected_rests = raw.get("rests_on", "table")
        if expected_rests == "table":
            assert o.rests_on == ()
        elif isinstance(expected_rests, str):
            assert o.rests_on == (expected_rests,)
        else:
            assert o.rests_on == tuple(expected_rests)
        assert o.inside == raw.get("in")
    # Round trips: plain data, YAML text and JSON text all give the same scene.
    assert scene_from_data(scene_to_data(s)) == s
    assert parse_scene(yaml.safe_dump(data)) == s
    assert parse_scene(json.dumps(data), as_json=True) == s


@settings(max_examples=300, suppress_health_check=[HealthCheck.too_slow])
@given(scene_data())
def test_blockers_are_topmost_first_and_only_what_rests_on_it(data: dict[str, Any]) -> None:
    s = scene_from_data(data)
    for target in s.by_id:
        found = s.blockers(target)
        assert len(found) == len(set(found))
        assert target not in found
        assert set(found) == expected_blockers(s, target)
        # Topmost first: nothing in the list comes after an object it rests on.
        position = {b: i for i, b in enumerate(found)}
        for i, b in enumerate(found):
            for below in supports(s, b):
                if below in position:
                    assert position[below] > i, (target, found, b, below)
