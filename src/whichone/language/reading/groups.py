"""Object groups: what a reader makes of a description before any coordinate exists.

One flat schema for both readers: the rules reader builds these groups itself, the model
reader asks a language model for them (the docstrings and field descriptions below are
the text the model reads). `whichone.language.reading.expand` turns groups into objects with
positions. A group never nests another: relations name other groups by id.

`check_groups` finds what does not add up (a relation to an unknown group, 2 + 2 values
for 3 objects, a 3 by 3 grid of 8); `repair_groups` drops exactly those parts, so that
a model's answer that is partly wrong still yields the part that is right.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from pydantic import BaseModel, Field, model_validator

Arrangement = Literal["single", "row", "column", "grid", "stack", "pile", "pyramid", "scattered"]
RelationKind = Literal["on", "under", "in", "next_to", "left_of", "right_of", "behind", "in_front_of"]
Place = Literal["left", "right", "front", "back", "front-left", "front-right", "back-left", "back-right"]

MAX_COUNT = 500
"""More objects than this in one group is a misreading, not a table scene."""


class Layer(BaseModel):
    """One layer of a pyramid (bottom layer first): a block of rows by columns."""

    rows: int = Field(ge=1, le=50, description="rows in this layer, front to back")
    columns: int = Field(ge=1, le=50, description="objects in each row of this layer, left to right")


class GroupAttribute(BaseModel):
    """One attribute of the objects of a group (colour, size, material...)."""

    name: str = Field(
        min_length=1,
        max_length=40,
        description="attribute name in lower case: color, size, material, pattern, state, brand, flavor ...",
    )
    values: list[str] = Field(
        default_factory=list,
        max_length=MAX_COUNT,
        description="one value shared by every object of the group, or the values in the group's order "
        "(row: left to right; column: front to back; grid: front row first, each row left to right; "
        "stack: bottom to top; pyramid: bottom layer first); an empty string = not said for that object",
    )
    counts: list[int] = Field(
        default_factory=list,
        max_length=MAX_COUNT,
        description="how many objects have each value (same length as values), e.g. 2 blue and 2 green: "
        "values [blue, green], counts [2, 2]; empty when one value holds for all or one value per object",
    )
    in_order: bool = Field(
        default=True,
        description="true when the description says which object has which value; false when it only "
        "says how many have each value",
    )
    all_different: bool = Field(
        default=False,
        description="true when the description only says the objects differ ('of different sizes') "
        "without naming the values; values stays empty",
    )


class GroupRelation(BaseModel):
    """Where a group is relative to another group."""

    kind: RelationKind = Field(
        description="on: rests on the target; under: the target rests on it; in: inside the target; "
        "next_to, left_of, right_of, behind (further from the viewer), in_front_of (nearer)"
    )
    target: str = Field(min_length=1, max_length=40, description="id of the other group")
    index: int | None = Field(
        default=None,
        ge=1,
        le=MAX_COUNT,
        description="only one object of the target group: its number in that group's order, from 1; "
        "empty = the group as a whole",
    )


class ObjectGroup(BaseModel):
    """Objects of one kind that the description mentions together ("four cups", "a red book")."""

    id: str = Field(min_length=1, max_length=40, description="a short id for this group, unique: g1, g2, ...")
    category: str = Field(
        min_length=1,
        max_length=60,
        description="what one of them is called, singular, lower case, no colour: plum, cup, chocolate bar",
    )
    count: int = Field(ge=1, le=MAX_COUNT, description="how many objects the group holds")
    arrangement: Arrangement = Field(
        default="single",
        description="single (one object); row (side by side, left to right); column (one behind the "
        "other); grid (rows by columns); stack (one on top of the other); pile; pyramid; scattered",
    )
    rows: int | None = Field(
        default=None, ge=1, le=50, description="grid: rows front to back; pyramid: rows of its bottom layer"
    )
    columns: int | None = Field(
        default=None, ge=1, le=50, description="grid: objects per row; pyramid: columns of its bottom layer"
    )
    layers: list[Layer] = Field(
        default_factory=list, max_length=20, description="pyramid given layer by layer, bottom layer first"
    )
    attributes: list[GroupAttribute] = Field(default_factory=list, max_length=12)
    relations: list[GroupRelation] = Field(default_factory=list, max_length=12)
    place: Place | None = Field(
        default=None, description="where on the table, when said without naming another group"
    )


class SceneGroupsData(BaseModel):
    """Every group of objects on the table, as a flat list; relations refer to group ids."""

    groups: list[ObjectGroup] = Field(default_factory=list, max_length=40)


class SceneGroups(SceneGroupsData):
    """Every group of objects on the table, as a flat list; relations refer to group ids."""

    @model_validator(mode="after")
    def _consistent(self) -> SceneGroups:
        problems = check_groups(self.groups)
        if problems:
            raise ValueError("; ".join(p.message for p in problems))
        return self


@dataclass(frozen=True)
class GroupProblem:
    """Something in a group that does not add up. `contradiction`: the text's numbers clash."""

    group: str
    part: str
    message: str
    contradiction: bool


def check_groups(groups: list[ObjectGroup]) -> list[GroupProblem]:
    """Every problem of the groups, in order; [] when they can be expanded as they are."""
    problems: list[GroupProblem] = []
    seen: set[str] = set()
    counts = {g.id: g.count for g in groups}
    for group in groups:
        if group.id in seen:
            problems.append(GroupProblem(group.id, "id", f"group id {group.id!r} is used twice", False))
        seen.add(group.id)
    for group in groups:
        problems.extend(_check_shape(group))
        for index, attribute in enumerate(group.attributes):
            problem = _check_attribute(group, attribute)
            if problem:
                problems.append(GroupProblem(group.id, f"attributes.{index}", problem, True))
        for index, relation in enumerate(group.relations):
            if relation.target == group.id:
                message = f"group {group.id!r} has a relation {relation.kind!r} to itself"
                problems.append(GroupProblem(group.id, f"relations.{index}", message, False))
            elif relation.target not in seen:
                message = (
                    f"group {group.id!r}: relation {relation.kind!r} names unknown group {relation.target!r}"
                )
                problems.append(GroupProblem(group.id, f"relations.{index}", message, False))
            elif relation.index is not None and relation.index > counts[relation.target]:
                message = (
                    f"group {group.id!r}: relation {relation.kind!r} names object {relation.index} of group "
                    f"{relation.target!r}, which has {counts[relation.target]}"
                )
                problems.append(GroupProblem(group.id, f"relations.{index}", message, False))
    return problems


def _check_shape(group: ObjectGroup) -> list[GroupProblem]:
    out: list[GroupProblem] = []
    name = f"group {group.id!r} ({group.count} {group.category})"
    if (
        group.arrangement == "grid"
        and group.rows
        and group.columns
        and group.rows * group.columns != group.count
    ):
        message = f"{name}: a {group.rows} by {group.columns} grid holds {group.rows * group.columns}"
        out.append(GroupProblem(group.id, "grid", message, True))
    if group.layers:
        total = sum(layer.rows * layer.columns for layer in group.layers)
        if total != group.count:
            out.append(GroupProblem(group.id, "layers", f"{name}: its layers hold {total}", True))
    if group.arrangement == "pyramid" and not group.layers and group.rows and group.columns:
        total = sum(layer.rows * layer.columns for layer in pyramid_layers(group.rows, group.columns))
        if total != group.count:
            message = f"{name}: a pyramid on a {group.rows} by {group.columns} base holds {total}"
            out.append(GroupProblem(group.id, "grid", message, True))
    if group.arrangement == "single" and group.count != 1:
        out.append(GroupProblem(group.id, "arrangement", f"{name}: 'single' with more than one object", False))
    return out


def _check_attribute(group: ObjectGroup, attribute: GroupAttribute) -> str | None:
    name = f"group {group.id!r} ({group.count} {group.category}), attribute {attribute.name!r}"
    values, counts = attribute.values, attribute.counts
    if counts:
        if len(counts) != len(values):
            return f"{name}: {len(values)} values but {len(counts)} counts"
        if any(c < 1 for c in counts):
            return f"{name}: counts must be at least 1"
        if sum(counts) > group.count:
            return f"{name}: values given for {sum(counts)} objects, but the group has {group.count}"
    elif len(values) > 1 and len(values) != group.count:
        return f"{name}: {len(values)} values for {group.count} objects"
    return None


def pyramid_layers(rows: int, columns: int) -> list[Layer]:
    """The layers of a pyramid on a rows x columns base, each one smaller by one each way.

    A base one row deep is a flat pyramid (cans against a wall): 3, 2, 1 in one plane.
    """
    if rows == 1 or columns == 1:
        length = max(rows, columns)
        return [Layer(rows=1, columns=length - k) for k in range(length)]
    return [Layer(rows=rows - k, columns=columns - k) for k in range(min(rows, columns))]


def repair_groups(groups: list[ObjectGroup], problems: list[GroupProblem]) -> list[ObjectGroup]:
    """The groups without the parts that `problems` names (duplicate-id groups are dropped)."""
    by_group: dict[str, set[str]] = {}
    for problem in problems:
        by_group.setdefault(problem.group, set()).add(problem.part)
    out: list[ObjectGroup] = []
    kept: set[str] = set()
    for group in groups:
        parts = by_group.get(group.id, set())
        if group.id in kept:
            continue  # the second group of a duplicate id
        kept.add(group.id)
        update: dict[str, object] = {}
        if "grid" in parts:
            update.update(rows=None, columns=None)
        if "layers" in parts:
            update["layers"] = []
        if "arrangement" in parts:
            update["arrangement"] = "row"
        bad_attributes = {int(p.split(".")[1]) for p in parts if p.startswith("attributes.")}
        if bad_attributes:
            update["attributes"] = [a for i, a in enumerate(group.attributes) if i not in bad_attributes]
        bad_relations = {int(p.split(".")[1]) for p in parts if p.startswith("relations.")}
        if bad_relations:
            update["relations"] = [r for i, r in enumerate(group.relations) if i not in bad_relations]
        out.append(group.model_copy(update=update) if update else group)
    return out
