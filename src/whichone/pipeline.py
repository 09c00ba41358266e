"""From words to a plan: read the scene, ground the request, plan the questions.

The one path that the CLI, the benchmark's text mode and the Python API share, so that
they read, ground and plan the same way. Objects mode skips the reading.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

from pydantic import ValidationError

from whichone.errors import SceneError
from whichone.features.space import placement_features
from whichone.planners import Plan, Planner, Problem, make
from whichone.planners.base import DEFAULT_MAX_CANDIDATES
from whichone.scene import Request, Scene, SceneObject

if TYPE_CHECKING:
    from whichone.language.grounding import Grounding
    from whichone.language.reading import ReadScene
    from whichone.llm.backend import Backend


@dataclass(frozen=True)
class PlanSettings:
    """How to read, ground and plan; the defaults need no model and no network."""

    planner: str = "optimal"
    max_options: int = 3
    time_budget: float = 2.0
    reader: str = "rules"
    grounder: str = "rules"
    max_candidates: int = DEFAULT_MAX_CANDIDATES


@dataclass(frozen=True)
class GroundedPlan:
    """A plan with what it stands on: the scene (read or given) and the grounding."""

    scene: Scene
    grounding: Grounding
    plan: Plan
    read: ReadScene | None = None  # None in objects mode


def read_scene(description: str, settings: PlanSettings, backend: Backend | None = None) -> ReadScene:
    from whichone.language.reading import make_reader

    try:
        return make_reader(settings.reader, backend).read(description)
    except ValidationError as error:  # a value the reader's own models refuse, e.g. a count
        raise reader_refusal(error) from None


def grounding_scene(read: ReadScene) -> Scene:
    """The read scene as grounding should see it: without the attribute values the reader
    assumed, and with a compound category's modifier as the object's kind.

    "Two blue and two green cups" says nothing of which is which: grounding "the blue
    cup" on an assumed placement would be a confident guess. Without those values the
    request keeps every cup, says it could not tell, and the questions find the one.

    A reader names "a flathead screwdriver" by its compound; a person asks for "the
    flathead" or "the wine one", as they would of a screwdriver whose kind is flathead.
    """
    names = {f.partition(":")[2] for f in read.assumed_features if f.startswith(("attr:", "ordinal:"))}
    objects = tuple(_as_grounded(o, names) for o in read.scene.objects)
    if objects == read.scene.objects:
        return read.scene
    return replace(read.scene, objects=objects)


KIND = "kind"
"""The attribute a compound category's modifier becomes ("flathead" of "flathead screwdriver")."""


def _as_grounded(obj: SceneObject, assumed: set[str]) -> SceneObject:
    attributes = {k: v for k, v in obj.attributes.items() if k not in assumed}
    modifier, _, head = obj.category.rpartition(" ")
    if modifier and head and KIND not in attributes and not _names_food(modifier):
        attributes[KIND] = modifier
    if attributes == dict(obj.attributes):
        return obj
    return replace(obj, attributes=attributes)


def _names_food(modifier: str) -> bool:
    """Whether a compound's modifier names a food or drink: a wine glass, a butter knife or a tea
    towel is for it, not of its kind, and "some wine" or "the butter" does not mean it."""
    from whichone.language.reading.senses import first_lexnames

    return first_lexnames(modifier.split()[-1])[:1] == ("noun.food",)


def plan_for(scene: Scene, request: str, settings: PlanSettings, backend: Backend | None = None,
             read: ReadScene | None = None) -> GroundedPlan:
    """Ground `request` on `scene`'s objects and plan over the candidates found."""
    from whichone.language.grounding import make_grounder

    grounder = make_grounder(settings.grounder, backend)
    grounding = grounder.ground(request, grounding_scene(read) if read else scene)
    problem = Problem(
        scene=scene,
        candidates=grounding.candidates,
        max_options=settings.max_options,
        request=request,
        time_budget=settings.time_budget,
        avoid=read.assumed_features | placement_features(read.scene) if read else frozenset(),
        max_candidates=settings.max_candidates,
        unsure=frozenset(grounding.unsure),
    )
    return GroundedPlan(scene, grounding, build_planner(settings.planner, backend).plan(problem), read)


def build_planner(name: str, backend: Backend | None = None) -> Planner:
    """The planner registered as `name`; the model-driven ones (`llm-*`) get the backend."""
    return make(name, backend=backend) if name.startswith("llm-") else make(name)


def plan_targets(scene: Scene, request: Request, settings: PlanSettings,
                 backend: Backend | None = None) -> Plan:
    """Objects mode with known candidates: the request's `targets` are what fits."""
    problem = Problem(scene=scene, candidates=request.targets, max_options=settings.max_options,
                      request=request.text, time_budget=settings.time_budget,
                      max_candidates=settings.max_candidates)
    return build_planner(settings.planner, backend).plan(problem)


def plan_from_text(description: str, request: str, settings: PlanSettings | None = None,
                   backend: Backend | None = None) -> GroundedPlan:
    """Text mode: only the description and the request, never any ground truth."""
    settings = settings or PlanSettings()
    read = read_scene(description, settings, backend)
    return plan_for(read.scene, request, settings, backend, read)


def reader_refusal(error: ValidationError) -> SceneError:
    """The reader's validation error as an input error naming what was read and the limit."""
    problems, fields = [], []
    for item in error.errors():
        field = ".".join(str(p) for p in item["loc"]) or "value"
        fields.append(field)
        found = item.get("input")
        shown = repr(found)[:80]
        if isinstance(found, int) and not isinstance(found, bool) and abs(found) >= 10 ** 15:
            digits = len(str(abs(found))) if found.bit_length() < 14_000 else "4000+"
            shown = f"a {digits}-digit number of"
        limit = item.get("ctx", {}).get("le")
        if field == "count" and limit is not None:
            problems.append(f"a count of {shown} objects is more than the {limit} a description may hold")
        else:
            problems.append(f"{shown}: {item['msg']}")
    return SceneError("description", ", ".join(dict.fromkeys(fields)), "; ".join(problems))
