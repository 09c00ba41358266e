"""The prompts of the language layer's scene reader, in one place.

The schema (`whichone.language.reading.groups.SceneGroups`) carries the field-by-field
instructions; these messages say what the task is, give the frame and one short worked
example. Kept short: small local models have a 2,048-token context.
"""

from __future__ import annotations

import json

from whichone.language.reading.groups import GroupAttribute, GroupRelation, ObjectGroup, SceneGroups
from whichone.llm.backend import Message

SCENE_READER_SYSTEM = """\
You read a description of objects on a table and list them as groups, as JSON.
A group is objects of one kind mentioned together ("four cups", "a red book").
Give each group an id (g1, g2, ...), its category (singular noun, no colour), how many
objects it holds, how they are arranged (row, column, grid with rows and columns, stack,
pile, pyramid with its layers, single, scattered) and their attributes. When the text
says which object has which value, list the values in the group's order (left to right,
front to back, bottom to top) with in_order true; when it only says how many have each
value, give counts and in_order false. Relations name other groups by id: on, under, in,
next_to, left_of, right_of, behind, in_front_of. Add nothing the text does not say."""

EXAMPLE_DESCRIPTION = (
    "Three books lie in a stack: a red book at the bottom, a green one on it and a blue one on top. "
    "Two cups stand to their right, one blue and one white."
)
EXAMPLE_ANSWER = SceneGroups(
    groups=[
        ObjectGroup(
            id="g1",
            category="book",
            count=3,
            arrangement="stack",
            attributes=[GroupAttribute(name="color", values=["red", "green", "blue"])],
        ),
        ObjectGroup(
            id="g2",
            category="cup",
            count=2,
            arrangement="row",
            attributes=[GroupAttribute(name="color", values=["blue", "white"], counts=[1, 1], in_order=False)],
            relations=[GroupRelation(kind="right_of", target="g1")],
        ),
    ]
)


def scene_reader_messages(description: str) -> list[Message]:
    """The conversation that asks a model for the object groups of `description`."""
    example = json.dumps(EXAMPLE_ANSWER.model_dump(exclude_defaults=True), separators=(",", ":"))
    return [
        Message("system", SCENE_READER_SYSTEM),
        Message("user", f"Description: {EXAMPLE_DESCRIPTION}"),
        Message("assistant", example),
        Message("user", f"Description: {' '.join(description.split())}"),
    ]
