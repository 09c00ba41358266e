"""The study's method as planners: a language model writes the plan and the tree itself.

`llm-zeroshot` sends the instructions and templates; `llm-fewshot` adds the worked
example (both in `whichone.planners.study_prompts`). The model's flat node list is checked
against the scene (`tree_problems`) inside the schema's validator, so the backend re-asks
with what was wrong, at most its `max_attempts` times, then gives up.

A failed plan (the model never gave a sound tree) is a `Plan`, never an exception:

- ``plan.extra["failed"]`` holds the reason, and ``notes`` say the model's plan failed;
- its tree is what could be built from the model's last answer: questions whose options
  keep the ids the model listed (`IdsIn`), leaves that deliver only where one candidate
  is left; a leaf still holding several candidates (a merged group) has no actions, so an
  episode reaching it fails ("delivered nothing") and its candidates are not own leaves;
- when nothing could be built (no JSON, no single root), the root is one such leaf with
  every candidate.

`root=None` keeps its meaning, "nothing fits" (no candidates; the model is not asked).
Transport and configuration errors of the backend (`BackendError`, `BackendConfigError`)
are not the model's plan failing and propagate. `study_score` gives the study's own figures.

`Plan.extra` keys: ``failed`` (only on a failed plan), ``model_plan`` (the model's last
parsed node list, as JSON data), and the model use of this one plan when the backend keeps
`BackendStats`: ``model_calls``, ``prompt_tokens``, ``completion_tokens``, ``tokens``,
``cache_hits``, ``unmetered`` (see `BackendStats`).
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Self

from pydantic import ConfigDict, ValidationError, model_validator

from whichone.errors import BackendRetryError, PlanningError, RequestError
from whichone.features.question import IdsIn, Option, Question
from whichone.llm.backend import Backend, stats_of, strip_fence
from whichone.planners.base import Problem, register
from whichone.planners.study_prompts import ActionPlan, Node, study_messages
from whichone.planners.tree import Action, Plan, PlanNode, check_plan, walk
from whichone.scene import Scene

FAILED = "failed"
"""`Plan.extra` key of a failed plan's reason."""
FEATURE = "llm"
"""`Question.feature` of the model's questions (their options mean `IdsIn`)."""
MAX_SHOWN = 6
"""Structural problems fed back to the model at once."""


def tree_problems(answer: ActionPlan, scene: Scene, candidates: Sequence[str], max_options: int) -> list[str]:
    """What makes the model's node list not a sound tree over `candidates` ([] if sound)."""
    nodes = answer.nodes
    if not nodes:
        return ["the list of nodes is empty"]
    problems: list[str] = []
    by_id: dict[int, Node] = {}
    for node in nodes:
        if node.id in by_id:
            problems.append(f"two nodes have id {node.id}")
        by_id.setdefault(node.id, node)
    roots = [n.id for n in nodes if n.parent is None]
    if len(roots) != 1:
        problems.append(f"exactly one node must have parent null (the root), not {len(roots)}")
    children: dict[int, list[Node]] = {i: [] for i in by_id}
    for node in nodes:
        if node.parent is None:
            continue
        if node.parent == node.id:
            problems.append(f"node {node.id} is its own parent")
        elif node.parent not in by_id:
            problems.append(f"node {node.id}: parent {node.parent} is not the id of any node")
        else:
            children[node.parent].append(node)
    for node in nodes:
        named = [*node.objects, *(m.object for m in node.move_away), *([node.deliver] if node.deliver else [])]
        unknown = sorted({o for o in named if o not in scene.by_id})
        if unknown:
            problems.append(f"node {node.id}: {_ids(unknown)} is not an object id of the scene")
        twice = sorted(o for o, k in Counter(node.objects).items() if k > 1)
        if twice:
            problems.append(f"node {node.id} lists {_ids(twice)} twice")
    if problems:
        return problems
    root = by_id[roots[0]]
    missing = [c for c in candidates if c not in root.objects]
    extra = [o for o in root.objects if o not in candidates]
    if missing:
        problems.append(f"the root (node {root.id}) leaves out the candidates {_ids(missing)}")
    if extra:
        problems.append(f"the root (node {root.id}) holds {_ids(extra)}, which are not candidates")
    reached = {root.id}
    stack = [root.id]
    while stack:
        for child in children[stack.pop()]:
            if child.id not in reached:
                reached.add(child.id)
                stack.append(child.id)
    for node in nodes:
        if node.id not in reached:
            problems.append(f"node {node.id} cannot be reached from the root (its parents form a cycle)")
        problems.extend(_node_problems(node, children[node.id], max_options))
    return problems


def _ids(ids: Sequence[str]) -> str:
    return ", ".join(map(repr, ids))


def _node_problems(node: Node, kids: list[Node], max_options: int) -> list[str]:
    where = f"node {node.id}"
    if not kids:
        if node.question:
            return [f"{where} asks {node.question!r} but no node answers it (give one child per answer)"]
        if len(node.objects) != 1:
            return [f"{where} is a leaf with {len(node.objects)} objects ({', '.join(node.objects)}); a leaf "
                    "holds exactly one (ask another question to split them)"]
        out = []
        if node.deliver is not None and node.deliver != node.objects[0]:
            out.append(f"{where} holds {node.objects[0]!r} but delivers {node.deliver!r}")
        if any(m.object == node.objects[0] for m in node.move_away):
            out.append(f"{where} moves away {node.objects[0]!r}, the object it delivers")
        return out
    out = []
    if not node.question:
        out.append(f"{where} has child nodes but no question")
    if node.deliver is not None:
        out.append(f"{where} asks a question, so it delivers nothing (deliver must be null)")
    if len(kids) < 2:
        out.append(f"{where}: a question needs at least two answers, it has {len(kids)}")
    if len(kids) > max_options:
        out.append(f"{where}: a question may have at most {max_options} answers, it has {len(kids)}")
    answers = Counter((k.answer or "").strip().lower() for k in kids)
    if answers.get("", 0):
        out.append(f"{where}: a child node has no answer")
    out.extend(f"{where}: two answers are both {a!r}" for a, n in answers.items() if a and n > 1)
    owner: dict[str, int] = {}
    for kid in kids:
        if not kid.objects:
            out.append(f"node {kid.id} holds no objects")
        for obj in kid.objects:
            if obj not in node.objects:
                out.append(f"node {kid.id} holds {obj!r}, which its parent node {node.id} does not")
            elif obj in owner:
                out.append(f"{obj!r} is in both node {owner[obj]} and node {kid.id}; "
                           "each answer keeps other objects")
            owner.setdefault(obj, kid.id)
    lost = [o for o in node.objects if o not in owner]
    if lost:
        out.append(f"{where}: no answer keeps {', '.join(map(repr, lost))}")
    return out


def checked_schema(scene: Scene, candidates: Sequence[str], max_options: int) -> type[ActionPlan]:
    """`ActionPlan` whose validation also runs `tree_problems`, so the backend re-asks on them.

    Its JSON schema is `ActionPlan`'s exactly (same title and text), so cache keys and
    what the model reads do not depend on the scene.
    """
    wanted = tuple(candidates)

    class CheckedActionPlan(ActionPlan):
        __doc__ = ActionPlan.__doc__
        model_config = ConfigDict(title=ActionPlan.__name__)

        @model_validator(mode="after")
        def _sound_tree(self) -> Self:
            problems = tree_problems(self, scene, wanted, max_options)
            if problems:
                more = len(problems) - MAX_SHOWN
                shown = problems[:MAX_SHOWN] + ([f"and {more} more"] if more > 0 else [])
                raise ValueError("the nodes do not form a sound tree: " + "; ".join(shown))
            return self

    return CheckedActionPlan


def build_root(
    answer: ActionPlan | None, scene: Scene, candidates: Sequence[str], max_options: int
) -> PlanNode:
    """Our tree from the model's nodes, as far as they can be walked.

    For a sound answer this is a tree `check_plan` accepts. For any other: the root keeps
    the candidates it lists; a child keeps those of its parent's it lists that no earlier
    sibling took (the simulated user picks the first option that fits, too) and is dropped
    when none are left; unreachable nodes (cycles, dangling parents) are left out. A node
    with more than `max_options` answers, or a leaf that does not settle on one candidate,
    deliver it and move away only real objects, becomes an unresolved leaf: no actions.
    """
    unresolved = PlanNode(candidates=tuple(candidates))
    roots = [n for n in answer.nodes if n.parent is None] if answer is not None else []
    if answer is None or len(roots) != 1:
        return unresolved
    children: dict[int, list[Node]] = {}
    for node in answer.nodes:
        if node.parent is not None and node.parent != node.id:
            children.setdefault(node.parent, []).append(node)
    start = tuple(c for c in candidates if c in roots[0].objects) or tuple(candidates)
    seen = {id(roots[0])}
    order: list[tuple[Node, tuple[str, ...], list[tuple[Node, tuple[str, ...]]], bool]] = []
    stack: list[tuple[Node, tuple[str, ...]]] = [(roots[0], start)]
    while stack:
        node, here = stack.pop()
        kids = []
        taken: set[str] = set()
        for kid in children.get(node.id, []):
            kept = tuple(c for c in here if c in kid.objects and c not in taken)
            if id(kid) not in seen and kept:
                seen.add(id(kid))
                taken.update(kept)
                kids.append((kid, kept))
        forbidden = len(kids) > max_options  # nothing is asked or delivered here
        order.append((node, here, [] if forbidden else kids, forbidden))
        stack.extend([] if forbidden else kids)
    built: dict[int, PlanNode] = {}
    for node, here, kids, forbidden in reversed(order):  # children before parents
        if not kids:
            built[id(node)] = PlanNode(here, actions=() if forbidden else _leaf_actions(node, here, scene))
            continue
        options = tuple(
            Option((kid.answer or "").strip() or f"answer {i}", frozenset(kept), IdsIn(kept))
            for i, (kid, kept) in enumerate(kids, 1)
        )
        question = Question(FEATURE, (node.question or "").strip() or "(the model asked nothing here)", options)
        built[id(node)] = PlanNode(here, question, tuple(built[id(kid)] for kid, _ in kids))
    return built[id(order[0][0])]


def _leaf_actions(node: Node, here: tuple[str, ...], scene: Scene) -> tuple[Action, ...]:
    """The model's steps where it settles on the one candidate left; else none (unresolved)."""
    if len(here) != 1 or len(node.objects) != 1 or node.deliver not in (None, here[0]):
        return ()
    if any(m.object not in scene.by_id or m.object == here[0] for m in node.move_away):
        return ()
    moves = tuple(Action("move away", m.object, m.reason or "it is in the way") for m in node.move_away)
    return (*moves, Action("deliver", here[0], node.reason or "it is the one left"))


def lenient_parse(raw: str) -> ActionPlan | None:
    """The model's last output as nodes without the tree checks, or None if it is not that."""
    try:
        return ActionPlan.model_validate_json(strip_fence(raw))
    except ValidationError:
        return None


@dataclass(frozen=True)
class StudyScore:
    """The study's figures for one plan: own leaves and the mean depth they are reached at."""

    candidates: int
    own_leaves: int
    mean_depth: float | None

    @property
    def leaf_share(self) -> float:
        """Share of candidates that end as their own leaf (delivered there); 1 when none."""
        return self.own_leaves / self.candidates if self.candidates else 1.0


def study_score(plan: Plan) -> StudyScore:
    """Own leaves: leaves holding one candidate that deliver it. Mean depth is over those.

    A merged group (a leaf with several candidates) or a failed plan's unresolved root
    counts as no own leaf for any of its candidates; for a sound plan `mean_depth` equals
    `plan.expected_questions`.
    """
    depths = []
    if plan.root is not None:
        for node, depth in walk(plan.root):
            delivers = bool(node.actions) and node.actions[-1].action == "deliver"
            if node.is_leaf and len(node.candidates) == 1 and delivers \
                    and node.actions[-1].object == node.candidates[0]:
                depths.append(depth)
    mean = sum(depths) / len(depths) if depths else None
    return StudyScore(len(plan.candidates), len(depths), mean)


class StudyPlanner:
    """Ask a language model for the plan, as the study did; zero-shot or few-shot."""

    def __init__(self, name: str, few_shot: bool, backend: Backend) -> None:
        self.name = name
        self.few_shot = few_shot
        self.backend = backend

    def __repr__(self) -> str:
        return f"StudyPlanner({self.name!r}, backend={self.backend!r})"

    def plan(self, problem: Problem) -> Plan:
        started = time.perf_counter()
        if not problem.candidates:
            return Plan(self.name, (), problem.max_options, None,
                        notes=("nothing in the scene fits the request",))
        stats = stats_of(self.backend)
        before = stats.snapshot() if stats is not None else None
        messages = study_messages(problem.scene, problem.request, problem.candidates,
                                  few_shot=self.few_shot, max_options=problem.max_options)
        schema = checked_schema(problem.scene, problem.candidates, problem.max_options)
        failed: str | None = None
        answer: ActionPlan | None
        try:
            answer = self.backend.complete(messages, schema)
        except BackendRetryError as error:
            failed = f"no sound plan in {error.attempts} attempt(s): {error.last_error}"
            answer = lenient_parse(error.last_output)
        root = build_root(answer, problem.scene, problem.candidates, problem.max_options)
        extra: dict[str, object] = {}
        if answer is not None:
            extra["model_plan"] = answer.model_dump(mode="json")
        result = Plan(self.name, problem.candidates, problem.max_options, root)
        if failed is None:
            try:
                check_plan(result)
            except PlanningError as error:  # tree_problems missed a rule: report, do not crash
                failed = f"the plan breaks the tree rules: {error}"
        if failed is not None:
            extra[FAILED] = failed
        if stats is not None and before is not None:
            used = stats.since(before)
            extra.update(model_calls=used.generations, prompt_tokens=used.prompt_tokens,
                         completion_tokens=used.completion_tokens, tokens=used.total_tokens,
                         cache_hits=used.cache_hits, unmetered=used.unmetered)
        notes = [f"the model's plan failed: {failed}"] if failed else []
        return Plan(
            planner=self.name, candidates=problem.candidates, max_options=problem.max_options, root=root,
            notes=tuple(notes), planning_seconds=time.perf_counter() - started, extra=extra,
        )


def _factory(name: str, few_shot: bool) -> Callable[..., StudyPlanner]:
    def build(backend: Backend | None = None) -> StudyPlanner:
        if backend is None:
            raise RequestError(
                f"planner {name!r} asks a language model for its plan: give one with --llm "
                "(local, local:PATH or openai:MODEL@URL)"
            )
        return StudyPlanner(name, few_shot, backend)

    return build


register("llm-zeroshot", "the study's zero-shot prompting: a language model writes the plan (needs --llm)",
         _factory("llm-zeroshot", few_shot=False))
register("llm-fewshot", "the study's few-shot prompting, with one worked example (needs --llm)",
         _factory("llm-fewshot", few_shot=True))
