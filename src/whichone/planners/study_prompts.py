"""The study's prompting method, in our words: instructions, templates, one worked example.

Everything a model reads for the `llm-zeroshot` and `llm-fewshot` planners is here: the
schema it fills (pydantic models; their docstrings and field descriptions are text the
model sees), the system instructions with the three actions and the two templates, the
scene as words, and the few-shot example (a toothbrush on an apple and two chocolate
bars, "something to eat"), which is itself checked against the schema by the tests.

The study's plan repeats keys (``<ask>``...) and nests without bound, which JSON and
grammar-constrained servers cannot take, so the model writes ONE flat list of nodes with
parent ids: each node is a step of the action plan and a group of the decision tree.

The model is told the candidates (grounding is a step every planner shares), so that it is
compared with the other planners on the same candidates; it still sees every object, as
it must move away what rests on the one it delivers.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from pydantic import BaseModel, Field

from whichone.llm.backend import Message
from whichone.scene import Scene, SceneObject


class MoveAway(BaseModel):
    """A `<move away> <object>` step."""

    object: str = Field(description="id of the object to move away")
    reason: str = Field(description="why it must go first")


class Node(BaseModel):
    """A step of the plan and a group of the tree: an `<ask>` with one child node per answer,
    or a leaf that moves away what is on its object, then delivers it."""

    id: int = Field(description="unique number; the root is 0")
    parent: int | None = Field(description="id of the node whose question this answers; root: null")
    answer: str | None = Field(description="the answer to the parent's question leading here; root: null")
    objects: list[str] = Field(description="ids of the objects still possible here; a leaf has one")
    question: str | None = Field(description="<ask> this question here; leaf: null")
    reason: str = Field(description="why ask this, or why deliver this object")
    move_away: list[MoveAway] = Field(default_factory=list, description="leaf: topmost first; else []")
    deliver: str | None = Field(default=None, description="leaf: <deliver> this object id; else null")


class ActionPlan(BaseModel):
    """The action plan and the decision tree as one flat list of nodes, parents first."""

    nodes: list[Node]


INSTRUCTIONS = """\
You plan for a household robot at a table. A person asked for something and several \
objects fit. Find out which one they mean with as few questions as possible, clear away \
what rests on it, and hand it over. Never hand over an object while another could still \
be the one they mean.

Three actions, each with a reason:
- <ask> <question>: one branch per possible answer; 2 to {max_options} answers ("bottom, \
middle or top layer?"), each question counts once. Ask what a person can see: kind, \
colour, size, material, place (left/right, front/back, rows, columns, layers that follow \
from the positions even if never named), what it rests on or is in.
- <move away> <object>: an object resting on (or covering) the one to deliver, topmost first.
- <deliver> <object>: the one object left.

Template 1, the action plan:
{{"<ask>": "<question>", "reason": "<why>",
 "<answer 1>": {{"<move away>": "<object>", "reason": "<why>", "<deliver>": "<object>", "reason": "<why>"}},
 "<answer 2>": {{"<ask>": "<question>", "reason": "<why>", ...}}}}
Template 2, the decision tree, groups of candidates down to single objects:
{{"<request>": ["<object>", {{"<answer>": ["<object>", "<object>"]}}]}}

JSON cannot repeat keys, so write both as ONE flat list of nodes, each a step of the plan \
and a group of the tree:
{{"nodes": [
 {{"id": 0, "parent": null, "answer": null, "objects": ["<every candidate>"], "question": "<question>", \
"reason": "<why>", "move_away": [], "deliver": null}},
 {{"id": 1, "parent": 0, "answer": "<answer 1>", "objects": ["<object>"], "question": null, \
"reason": "<why>", "move_away": [{{"object": "<object>", "reason": "<why>"}}], "deliver": "<object>"}},
 {{"id": 2, "parent": 0, "answer": "<answer 2>", "objects": ["<object>", "<object>"], ...}}, ...]}}
The root holds every candidate. A question's children split its objects: each object in \
exactly one child. A leaf (no question) holds one object and delivers it. Use only the \
object ids given."""

EXAMPLE_SCENE = Scene(
    name="study-example",
    description="A toothbrush lies on top of an apple. Next to the apple are two chocolate bars.",
    objects=(
        SceneObject("apple-7", "apple", (-0.10, 0.30, 0.04), attributes={"color": "red"}),
        SceneObject("toothbrush-7", "toothbrush", (-0.10, 0.30, 0.09), rests_on=("apple-7",),
                    attributes={"color": "white"}),
        SceneObject("bar-7", "chocolate bar", (0.08, 0.30, 0.01)),
        SceneObject("bar-8", "chocolate bar", (0.20, 0.30, 0.01)),
    ),
)
EXAMPLE_REQUEST = "give me something to eat"
EXAMPLE_CANDIDATES = ("apple-7", "bar-7", "bar-8")
EXAMPLE_PLAN = ActionPlan(nodes=[
    Node(id=0, parent=None, answer=None, objects=list(EXAMPLE_CANDIDATES),
         question="Would you like the apple or a chocolate bar?",
         reason="the apple and the two chocolate bars are food; their kind splits them"),
    Node(id=1, parent=0, answer="the apple", objects=["apple-7"], question=None,
         reason="the apple is the only object left",
         move_away=[MoveAway(object="toothbrush-7", reason="the toothbrush lies on the apple")],
         deliver="apple-7"),
    Node(id=2, parent=0, answer="a chocolate bar", objects=["bar-7", "bar-8"],
         question="The chocolate bar on the left or the one on the right?",
         reason="the two bars look alike; only their places tell them apart"),
    Node(id=3, parent=2, answer="the left one", objects=["bar-7"], question=None,
         reason="the left bar is the only object left", deliver="bar-7"),
    Node(id=4, parent=2, answer="the right one", objects=["bar-8"], question=None,
         reason="the right bar is the only object left", deliver="bar-8"),
])
"""The worked example: a vague request, generalised over kinds, with occlusion."""


PLACES = ("Objects (places: left or right of the table's middle, back from its near edge, up from its "
          "top; a number attribute only compares objects):")


def _cm(metres: float) -> int:
    return round(abs(metres) * 100)


def place_words(obj: SceneObject) -> str:
    """Where an object is, in words relative to the table (see `PLACES`)."""
    x = "middle" if _cm(obj.x) == 0 else f"{_cm(obj.x)} cm {'left' if obj.x < 0 else 'right'}"
    y = f"{_cm(obj.y)} cm {'back' if obj.y >= 0 else 'front'}"
    return f"{x}, {y}, {_cm(obj.z)} cm up"


def object_words(obj: SceneObject, scene: Scene) -> str:
    """One object as a line: id, kind, attributes, place, and what it rests on or is in."""
    parts = [f"{obj.id}: {obj.category}"]
    parts.extend(f"{key} {value}" for key, value in obj.attributes.items())
    parts.append(place_words(obj))
    if obj.inside is not None:
        parts.append(f"inside {obj.inside}")
    if obj.rests_on:
        parts.append("on " + " and ".join(obj.rests_on))
    elif obj.inside is None:
        parts.append("on the table")
    above = scene.resting_on(obj.id)
    if above:
        parts.append("under " + " and ".join(above))
    return "; ".join(parts)


def scene_words(scene: Scene, request: str, candidates: Sequence[str]) -> str:
    """The user turn: description (text mode), objects, request and the candidates."""
    lines = []
    if scene.description.strip():
        lines += ["Description: " + " ".join(scene.description.split()), ""]
    lines.append(PLACES)
    lines.extend("- " + object_words(obj, scene) for obj in scene.objects)
    lines += ["", f"Request: {request!r}" if request else "Request: (not given)",
              "Candidates (the objects that fit the request): " + ", ".join(candidates)]
    return "\n".join(lines)


def study_messages(
    scene: Scene, request: str, candidates: Sequence[str], *, few_shot: bool, max_options: int
) -> list[Message]:
    """The conversation sent to the model: zero-shot, or with the worked example first.

    The example shows a description only when the scene has one (text mode), so that it
    looks like the real question.
    """
    messages = [Message("system", INSTRUCTIONS.format(max_options=max_options))]
    if few_shot:
        example = EXAMPLE_SCENE if scene.description.strip() else replace(EXAMPLE_SCENE, description="")
        messages += [
            Message("user", scene_words(example, EXAMPLE_REQUEST, EXAMPLE_CANDIDATES)),
            Message("assistant", EXAMPLE_PLAN.model_dump_json()),
        ]
    messages.append(Message("user", scene_words(scene, request, candidates)))
    return messages
