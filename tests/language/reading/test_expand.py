"""The group checks and the expander: numbers that must add up, layouts, placements, ids."""

from __future__ import annotations

import pytest

from whichone.errors import ContradictionError
from whichone.features.values import FeatureContext
from whichone.language.reading.expand import expand
from whichone.language.reading.groups import (
    GroupAttribute,
    GroupRelation,
    Layer,
    ObjectGroup,
    SceneGroups,
    check_groups,
    pyramid_layers,
    repair_groups,
)


def group(**fields: object) -> ObjectGroup:
    return ObjectGroup.model_validate({"id": "g1", "category": "cup", "count": 1, **fields})


def test_check_groups_finds_each_problem() -> None:
    groups = [
        group(count=8, arrangement="grid", rows=3, columns=3),
        group(
            id="g2",
            count=3,
            attributes=[GroupAttribute(name="color", values=["a", "b"], counts=[2, 2])],
            arrangement="row",
        ),
        group(
            id="g3", relations=[GroupRelation(kind="on", target="g9"), GroupRelation(kind="in", target="g3")]
        ),
        group(id="g4", count=5, arrangement="pyramid", layers=[Layer(rows=2, columns=2)]),
        group(id="g5", relations=[GroupRelation(kind="in", target="g1", index=9)]),
    ]
    problems = check_groups(groups)
    messages = " | ".join(p.message for p in problems)
    assert "holds 9" in messages and "values given for 4 objects" in messages
    assert "unknown group 'g9'" in messages and "to itself" in messages and "layers hold 4" in messages
    assert "names object 9" in messages
    assert {p.group for p in problems if p.contradiction} == {"g1", "g2", "g4"}
    repaired = repair_groups(groups, problems)
    assert check_groups(repaired) == []
    assert repaired[2].relations == [] and repaired[1].attributes == []


def test_scene_groups_validator_rejects_inconsistent_answers() -> None:
    with pytest.raises(ValueError, match="unknown group"):
        SceneGroups.model_validate(
            {
                "groups": [
                    {"id": "a", "category": "cup", "count": 1, "relations": [{"kind": "on", "target": "b"}]}
                ]
            }
        )
    with pytest.raises(ValueError, match="count"):
        SceneGroups.model_validate({"groups": [{"id": "a", "category": "cup", "count": 10**15}]})


def test_expand_refuses_contradictions_when_strict() -> None:
    with pytest.raises(ContradictionError, match="3 by 3 grid holds 9"):
        expand([group(count=8, arrangement="grid", rows=3, columns=3)], strict=True)


def test_expand_keeps_the_objects_of_a_clash_and_says_so() -> None:
    read = expand([group(count=8, arrangement="grid", rows=3, columns=3)])
    assert len(read.scene.objects) == 8
    assert len(read.conflicts) == 1 and "3 by 3 grid holds 9" in read.conflicts[0]
    assert read.summary()["conflicts"] == list(read.conflicts)


def test_pyramid_layers_from_a_base() -> None:
    assert [(layer.rows, layer.columns) for layer in pyramid_layers(3, 4)] == [(3, 4), (2, 3), (1, 2)]
    assert [(layer.rows, layer.columns) for layer in pyramid_layers(1, 3)] == [(1, 3), (1, 2), (1, 1)]


def test_rectangular_pyramid_rests_on_the_objects_below() -> None:
    reading = expand([group(category="orange", count=20, arrangement="pyramid", rows=3, columns=4)])
    context = FeatureContext(reading.scene)
    layers = [context.layer(o) for o in reading.scene.objects]
    assert [layers.count(k) for k in range(3)] == [12, 6, 2]
    assert all(len(o.rests_on) == 4 for o in reading.scene.objects if context.layer(o) > 0)


def test_grid_order_is_front_row_first_left_to_right() -> None:
    values = [str(k) for k in range(6)]
    reading = expand(
        [
            group(
                count=6,
                arrangement="grid",
                rows=2,
                columns=3,
                attributes=[GroupAttribute(name="label", values=values)],
            )
        ]
    )
    objects = reading.scene.objects
    assert [o.attributes["label"] for o in sorted(objects, key=lambda o: (o.y, o.x))] == values
    assert reading.assumed_features == frozenset()


def test_grid_without_rows_is_assumed() -> None:
    reading = expand([group(count=12, arrangement="grid")])
    assert len({o.y for o in reading.scene.objects}) == 3
    assert {"axis:x", "axis:y"} <= reading.assumed_features


def test_one_lid_on_each_pot_and_contents_of_one_pot() -> None:
    reading = expand(
        [
            group(category="pot", count=3, arrangement="row"),
            group(
                id="g2",
                category="lid",
                count=3,
                arrangement="row",
                relations=[GroupRelation(kind="on", target="g1")],
            ),
            group(id="g3", category="soup", relations=[GroupRelation(kind="in", target="g1", index=2)]),
        ]
    )
    pots = sorted((o for o in reading.scene.objects if o.category == "pot"), key=lambda o: o.x)
    lids = sorted((o for o in reading.scene.objects if o.category == "lid"), key=lambda o: o.x)
    assert [lid.rests_on for lid in lids] == [(p.id,) for p in pots]
    soup = next(o for o in reading.scene.objects if o.category == "soup")
    assert soup.inside == pots[1].id
    assert reading.scene.blockers(soup.id) == (lids[1].id,)


def test_under_and_loops() -> None:
    reading = expand(
        [
            group(category="box", relations=[GroupRelation(kind="under", target="g2")]),
            group(id="g2", category="cup"),
        ]
    )
    box, cup = reading.scene.objects
    assert cup.rests_on == (box.id,)
    looped = expand(
        [
            group(relations=[GroupRelation(kind="on", target="g2")]),
            group(id="g2", category="box", relations=[GroupRelation(kind="on", target="g1")]),
        ]
    )
    assert any("loop" in u for u in looped.unread)


def test_ids_are_numbered_per_category_across_the_scene() -> None:
    reading = expand(
        [
            group(count=2, arrangement="row"),
            group(id="g2", category="chocolate bar"),
            group(id="g3", count=1, relations=[GroupRelation(kind="behind", target="g1")]),
        ]
    )
    assert [o.id for o in reading.scene.objects] == ["cup-1", "cup-2", "chocolate-bar-1", "cup-3"]


def test_unordered_values_are_assumed_in_order() -> None:
    reading = expand(
        [
            group(
                count=3,
                arrangement="column",
                attributes=[
                    GroupAttribute(name="size", values=["small", "large"], counts=[1, 2], in_order=False)
                ],
            )
        ]
    )
    objects = sorted(reading.scene.objects, key=lambda o: o.y)
    assert [o.attributes["size"] for o in objects] == [2, 4, 4]
    assert reading.assumed_features == {"ordinal:size"}
    assert "from front to back" in reading.assumptions[0]


def test_a_size_is_kept_only_where_there_are_others_of_the_kind() -> None:
    from whichone.language.reading import make_reader

    reading = make_reader("rules").read("A small jug, a big bowl and a small bowl stand in a row.")
    sizes = {o.id: o.attributes.get("size") for o in reading.scene.objects}
    assert sizes["jug-1"] is None
    assert sorted(v for k, v in sizes.items() if k.startswith("bowl")) == [2, 4]  # type: ignore[type-var]
