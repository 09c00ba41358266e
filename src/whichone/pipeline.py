"""From words to a plan: read the scene, ground the request, plan the questions.

The one path that the CLI, the benchmark's text mode and the Python API share, so that
they read, ground and plan the same way. Objects mode skips the reading.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Protocol, TypeVar, cast

from pydantic import ValidationError

from whichone.errors import SceneError
from whichone.features.space import placement_features
from whichone.planners import Plan, Planner, Problem, make
from whichone.planners.base import DEFAULT_MAX_CANDIDATES
from whichone.scene import AttributeValue, Request, Scene, SceneObject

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

    A value is assumed only of which of several objects of a kind has it: the only object of
    its kind (the one mug, "of tea") keeps what was read of it.

    A reader names "a flathead screwdriver" by its compound; a person asks for "the
    flathead" or "the wine one", as they would of a screwdriver whose kind is flathead.
    """
    names = {f.partition(":")[2] for f in read.assumed_features if f.startswith(("attr:", "ordinal:"))}
    kinds = Counter(o.category for o in read.scene.objects)
    objects = tuple(_as_grounded(o, names if kinds[o.category] > 1 else set()) for o in read.scene.objects)
    if objects == read.scene.objects:
        return read.scene
    return replace(read.scene, objects=objects)


KIND = "kind"
"""The attribute a compound category's modifier becomes ("flathead" of "flathead screwdriver")."""


_Found = TypeVar("_Found", covariant=True)
_Grounded = TypeVar("_Grounded")


class GroundsRequests(Protocol[_Found]):
    """Anything with the grounders' `ground(request, scene)`."""

    def ground(self, request: str, scene: Scene) -> _Found: ...


MAX_ASSUMED_TRIES = 12
"""At most this many assumed values are tried per request (each is one more grounding)."""


@dataclass(frozen=True)
class _Assumed:
    """The objects of one kind whose `key` grounding does not see, and the values the reader
    gave that kind: whichever each object has is one of them."""

    category: str
    key: str
    ids: frozenset[str]
    values: tuple[AttributeValue, ...]

    def given(self, scene: Scene, value: AttributeValue) -> Scene:
        objects = tuple(replace(o, attributes={**o.attributes, self.key: value}) if o.id in self.ids else o
                        for o in scene.objects)
        return replace(scene, objects=objects)


def ground_read(grounder: GroundsRequests[_Found], request: str, read: ReadScene) -> _Found:
    """Ground `request` on the reading as grounding sees it, keeping what an assumed value hides.

    Without the values the reader assumed, "a glass of red wine" finds no glass of red wine
    among four glasses read as "two of red wine and two of white": nothing fits, though two
    of them are what was asked for. Each object whose value was assumed may have any of the
    values the text gave its kind, so it is tried with each: one that fits with any stays a
    candidate, unsure, and the questions find which. None is excluded for fitting with none:
    the reader may have left a value of the kind unread ("the other one" is broken).
    """
    seen = grounding_scene(read)
    found = _with_assumed(grounder, request, read, seen, grounder.ground(request, seen))
    return _with_unread(grounder, request, seen, found)


def _with_assumed(grounder: GroundsRequests[_Grounded], request: str, read: ReadScene, seen: Scene,
                  found: _Grounded) -> _Grounded:
    """`found`, with each object kept that fits under a value the reader assumed of its kind."""
    from whichone.language.grounding import Grounding, ObjectVerdict

    if seen is read.scene or not isinstance(found, Grounding):
        return found
    kept = set(found.candidates)
    may: dict[str, str] = {}
    tries = 0
    for assumed in _assumed(read.scene, seen):
        if tries + len(assumed.values) > MAX_ASSUMED_TRIES:
            break
        tries += len(assumed.values)
        for value in assumed.values:
            other = grounder.ground(request, assumed.given(seen, value))
            fits = set(other.candidates if isinstance(other, Grounding) else ()) & assumed.ids
            for object_id in sorted(fits - kept):
                may.setdefault(object_id, f"the {assumed.key} of each {assumed.category} was assumed, "
                                          f"not read: it may be {value}")
    if not may:
        return found
    candidates = tuple(o.id for o in read.scene.objects if o.id in kept or o.id in may)
    verdicts = tuple(ObjectVerdict(v.id, "unsure", may[v.id]) if v.id in may else v for v in found.verdicts)
    said = (found.reason, *dict.fromkeys(may.values()))
    reason = "; ".join(r for r in said if r and not r.startswith("nothing fits"))
    widened = replace(found, candidates=candidates, verdicts=verdicts, reason=reason, confident=False)
    return cast(_Grounded, widened)


def _with_unread(grounder: GroundsRequests[_Grounded], request: str, seen: Scene,
                 found: _Grounded) -> _Grounded:
    """Where nothing fits, the containers that may hold what the request names, which the
    description mentions and the reader did not read as an object (`whichone.unread_holders`)."""
    from whichone.language.grounding import Grounding, ObjectVerdict, RulesGrounder
    from whichone.unread_holders import unread_holders

    if not isinstance(found, Grounding) or found.candidates:
        return found
    rules = grounder if isinstance(grounder, RulesGrounder) else getattr(grounder, "fallback", None)
    if not isinstance(rules, RulesGrounder):
        return found
    nouns = [p.head.said for p in rules.parse(request, seen).phrases if p.head.kind == "noun"]
    may = unread_holders(seen, nouns)
    if not may:
        return found
    candidates = tuple(o.id for o in seen.objects if o.id in may)
    verdicts = tuple(ObjectVerdict(v.id, "unsure", may[v.id]) if v.id in may else v for v in found.verdicts)
    said = (found.reason.removeprefix("nothing fits").removeprefix(": "), *dict.fromkeys(may.values()))
    reason = "; ".join(r for r in said if r)
    widened = replace(found, candidates=candidates, verdicts=verdicts, reason=reason, confident=False)
    return cast(_Grounded, widened)


def _assumed(read: Scene, seen: Scene) -> list[_Assumed]:
    """For each kind and key whose values grounding does not see, the objects of that kind
    that do not show the key ("one of the glasses is empty": any of them may be) and the
    values the reader gave the kind."""
    values: dict[tuple[str, str], list[AttributeValue]] = {}
    for mine, shown in zip(read.objects, seen.objects, strict=True):
        for key in sorted(mine.attributes.keys() - shown.attributes.keys()):
            found = values.setdefault((mine.category, key), [])
            if mine.attributes[key] not in found:
                found.append(mine.attributes[key])
    found_in = [(category, key, frozenset(o.id for o in seen.objects
                                          if o.category == category and key not in o.attributes), given)
                for (category, key), given in values.items()]
    return [_Assumed(category, key, ids, tuple(given)) for category, key, ids, given in found_in]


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
             read: ReadScene | None = None, confirm: bool = True) -> GroundedPlan:
    """Ground `request` on `scene`'s objects and plan over the candidates found. With `confirm`
    (the default), the plan is the one the dialogue runs: a lone candidate grounding could not
    judge is asked about before it is delivered ("Is it this one?"), and a no goes on over what
    grounding left out (`whichone.planners.confirm`). The benchmark's robot passes False, as its
    dialogue asks that itself."""
    from whichone.language.grounding import make_grounder
    from whichone.planners.confirm import asks_first

    grounder = make_grounder(settings.grounder, backend)
    grounding = ground_read(grounder, request, read) if read else grounder.ground(request, scene)
    problem = _problem(scene, grounding, request, settings, read)
    planner = build_planner(settings.planner, backend)
    plan = planner.plan(problem)
    if confirm:
        plan = asks_first(plan, problem, getattr(grounding, "excluded", ()), planner)
    return GroundedPlan(scene, grounding, plan, read)


def _problem(scene: Scene, grounding: Grounding, request: str, settings: PlanSettings,
             read: ReadScene | None) -> Problem:
    return Problem(
        scene=scene,
        candidates=grounding.candidates,
        max_options=settings.max_options,
        request=request,
        time_budget=settings.time_budget,
        avoid=read.assumed_features | placement_features(read.scene) if read else frozenset(),
        max_candidates=settings.max_candidates,
        unsure=frozenset(grounding.unsure),
    )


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
