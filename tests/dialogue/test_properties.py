"""Simulated users on generated scenes: label answers, paraphrases, two answers at once, contradictions.

Each episode is bounded (at most MAX_TURNS answers), and hypothesis runs a bounded
number of examples with no deadline (planning time varies with the machine).
"""

from __future__ import annotations

import random

from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from whichone.dialogue import Engine, EngineConfig, Session
from whichone.features.question import Option, Question, RankRange, ValueIn
from whichone.generate import LAYOUTS, generate_scene
from whichone.planners import Plan, Problem, make
from whichone.planners.tree import PlanNode
from whichone.scene import Scene, SceneObject

MAX_TURNS = 60
SETTINGS = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
PARAPHRASE = {
    ("axis:x", "low"): "the one on the left", ("axis:x", "high"): "the one on the right",
    ("axis:y", "low"): "the one nearest to me", ("axis:y", "high"): "the one furthest from me",
    ("layer", "low"): "the one at the bottom", ("layer", "high"): "the top one",
    ("ordinal:size", "low"): "the small one", ("ordinal:size", "high"): "the big one",
}


def problem(seed: int, n: int, layout: str, k: int) -> tuple[Scene, tuple[str, ...], Plan]:
    scene = generate_scene(seed, n, layout)
    rng = random.Random(seed)
    ids = [o.id for o in scene.objects]
    candidates = tuple(rng.sample(ids, max(2, min(n, round(0.8 * n))))) if n > 1 else tuple(ids)
    plan = make("optimal").plan(Problem(scene, candidates, max_options=k, time_budget=30.0))
    return scene, candidates, plan


def engine(k: int) -> Engine:
    return Engine(config=EngineConfig(max_options=k, time_budget=30.0))


def holding(question: Question, target: str) -> Option:
    return next(o for o in question.options if target in o.members)


def child(node: PlanNode, option: Option) -> PlanNode:
    return next(c for c in node.children if frozenset(c.candidates) == option.members)


def self_describing(question: Question, option: Option) -> bool:
    """Labels a person can say out of context (not "another colour", "this one", regions)."""
    kind = question.feature.partition(":")[0]
    if kind in ("point", "region", "basic_color"):
        return False
    return not (isinstance(option.meaning, ValueIn) and len(option.meaning.values) > 1)


NOUNS = {"axis:x": "column", "axis:y": "row", "layer": "layer"}


def out_of_context(question: Question, option: Option) -> str:
    """A label as said without its question: "middle" needs its noun ("the middle 2 rows")."""
    label = option.label
    noun = NOUNS.get(question.feature)
    if noun is not None and "middle" in label.split() and noun not in label:
        return f"{label} {noun}s" if any(c.isdigit() for c in label) else f"{label} {noun}"
    if question.feature.startswith("ordinal:") and "middle" in label.split():
        return f"{label} by {question.feature.partition(':')[2]}"
    return label


def paraphrase(question: Question, option: Option) -> str:
    meaning = option.meaning
    if isinstance(meaning, RankRange) and meaning.first == meaning.last:
        end = "low" if meaning.first == 0 else "high" if meaning.last == meaning.levels - 1 else None
        if end is not None and (meaning.feature, end) in PARAPHRASE:
            return PARAPHRASE[(meaning.feature, end)]
    if isinstance(meaning, ValueIn) and len(meaning.values) == 1 and question.feature.startswith("attr:"):
        return f"the {meaning.values[0]} one please"
    return f"I'd like {option.label}, please"


def run(session: Session, answer_for: object) -> int:
    asked = 0
    for _ in range(MAX_TURNS):
        if session.finished:
            return asked
        if session.state.status == "confirm_restart":
            session.answer("no, let's go on")  # the robot offers to start over: decline
            continue
        question = session.question
        assert question is not None
        asked += 1
        session.answer(answer_for(question))  # type: ignore[operator]
    raise AssertionError(f"no delivery after {MAX_TURNS} answers")


@SETTINGS
@given(seed=st.integers(0, 10_000), n=st.integers(1, 24), layout=st.sampled_from(LAYOUTS), k=st.integers(2, 4))
@example(seed=3, n=14, layout="pyramid", k=3)
@example(seed=5, n=12, layout="stacks", k=2)
def test_label_answers_take_exactly_the_planned_questions(seed: int, n: int, layout: str, k: int) -> None:
    scene, candidates, plan = problem(seed, n, layout, k)
    shared = engine(k)
    for target in candidates:
        session = Session(shared.start(scene, "one of them", candidates), shared)
        asked = run(session, lambda q, t=target: holding(q, t).label)
        assert session.actions[-1].object == target
        assert [a.object for a in session.actions[:-1]] == list(scene.blockers(target))
        assert asked == plan.depths[target]


@SETTINGS
@given(seed=st.integers(0, 10_000), n=st.integers(2, 24), layout=st.sampled_from(LAYOUTS), k=st.integers(2, 4),
       style=st.sampled_from(("paraphrase", "two at once")))
@example(seed=3, n=14, layout="pyramid", k=3, style="two at once")
@example(seed=11, n=14, layout="grid", k=3, style="paraphrase")
@example(seed=624, n=22, layout="line", k=3, style="two at once")  # "one of the middle 2 sizes"
@example(seed=4994, n=18, layout="line", k=3, style="two at once")
def test_free_answers_reach_the_target_within_the_planned_depth(
    seed: int, n: int, layout: str, k: int, style: str
) -> None:
    scene, candidates, plan = problem(seed, n, layout, k)
    shared = engine(k)
    assert plan.root is not None
    for target in candidates:
        session = Session(shared.start(scene, "one of them", candidates), shared)
        node = plan.root
        combined = 0

        def answer(question: Question, target: str = target) -> str:
            nonlocal node, combined
            option = holding(question, target)
            said = paraphrase(question, option) if style == "paraphrase" else option.label
            if style == "two at once" and node.question is not None and node.question == question:
                below = child(node, option)
                if below.question is not None:
                    nxt = holding(below.question, target)
                    if self_describing(below.question, nxt):
                        said = f"{option.label}, {out_of_context(below.question, nxt)}"
                        node = child(below, nxt)
                        combined += 1
                        return said
                node = below
            return said

        asked = run(session, answer)
        assert session.actions[-1].object == target
        assert asked <= plan.depths[target]
        # Each answer that settled two questions saved exactly one: the plan was followed.
        assert asked == plan.depths[target] - combined


@SETTINGS
@given(seed=st.integers(0, 10_000), n=st.integers(2, 16), layout=st.sampled_from(LAYOUTS), k=st.integers(2, 4),
       rate=st.floats(0.2, 1.0))
@example(seed=1, n=10, layout="line", k=2, rate=1.0)
def test_a_user_who_contradicts_themselves_never_gets_a_wrong_object(
    seed: int, n: int, layout: str, k: int, rate: float
) -> None:
    scene, candidates, _ = problem(seed, n, layout, k)
    shared = engine(k)
    rng = random.Random(seed)
    for target in candidates:
        session = Session(shared.start(scene, "one of them", candidates), shared)
        mine = scene.get(target)
        contradicted = 0
        just_did = False

        def answer(question: Question, target: str = target, session: Session = session,
                   mine: SceneObject = mine) -> str:
            nonlocal contradicted, just_did
            left = [scene.get(i) for i in session.state.remaining]
            # A value some earlier candidate had, that nothing left (so not the target) has.
            ruled_out = sorted({v for c in session.state.initial for v in scene.get(c).categorical().values()}
                               - {v for o in left for v in o.categorical().values()}
                               - set(mine.categorical().values()))
            if ruled_out and not just_did and rng.random() < rate:
                contradicted += 1
                just_did = True
                return f"the {rng.choice(ruled_out)} one"
            just_did = False
            return holding(question, target).label

        run(session, answer)
        assert session.actions[-1].object == target
        assert sum(t.kind == "contradiction" for t in session.turns) == contradicted
