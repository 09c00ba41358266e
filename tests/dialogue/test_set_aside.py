"""After an answer that settles nothing: what comes back, what is not asked again, and
an unjudged lone candidate that is asked about before it is delivered."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

from whichone.dialogue import Engine
from whichone.dialogue.engine import EngineConfig
from whichone.dialogue.planning import PlanCache
from whichone.dialogue.recovery import signature_of
from whichone.dialogue.state import SessionState
from whichone.errors import RequestError
from whichone.planners import Plan
from whichone.scene import Scene
from whichone.scene_io import parse_scene

DESK = parse_scene("""
name: desk
description: a desk
requests:
  - {text: placeholder, targets: []}
objects:
  - {id: clip-1, category: paper clip, position: [-0.3, 0.3, 0.02]}
  - {id: clip-2, category: paper clip, position: [-0.2, 0.3, 0.02]}
  - {id: clip-3, category: paper clip, position: [-0.1, 0.3, 0.02]}
  - {id: notebook-1, category: notebook, position: [0.1, 0.5, 0.02], color: red}
  - {id: notebook-2, category: notebook, position: [0.2, 0.5, 0.02], color: blue}
  - {id: stapler-1, category: stapler, position: [0.3, 0.3, 0.03]}
""", source="<test>")
CLIPS = ["clip-1", "clip-2", "clip-3"]
OTHERS = ["notebook-1", "notebook-2", "stapler-1"]


def test_naming_the_kind_set_aside_brings_it_back() -> None:
    engine = Engine()
    state = engine.start(DESK, "a paper clip", CLIPS, held_back=OTHERS)
    state = engine.answer(state, "none of those")  # misheard: the clips are set aside
    assert state.remaining == OTHERS
    state = engine.answer(state, "it's a paper clip")
    assert state.turns[-1].kind == "brought_back" and state.status == "asking"
    assert state.remaining == CLIPS
    assert [c.feature for c in state.turns[-1].constraints] == ["category"]
    assert not any(t.in_force for t in state.turns[:-1])


def test_naming_one_object_set_aside_delivers_it() -> None:
    engine = Engine()
    state = engine.start(DESK, "a paper clip", CLIPS, held_back=["notebook-1", "notebook-2"])
    state = engine.answer(state, "none of those")
    state = engine.answer(state, "no, the stapler")
    assert state.status == "done" and state.delivered == "stapler-1"


def answer_none_until_the_end(engine: Engine, state: SessionState) -> SessionState:
    for _ in range(30):
        if state.status == "asking":
            state = engine.answer(state, "none of those")
        elif state.status == "confirm_restart":
            state = engine.answer(state, "yes")
        else:
            break
    return state


def test_a_question_answered_none_of_those_is_never_asked_again() -> None:
    engine = Engine()
    state = answer_none_until_the_end(engine, engine.start(DESK, "a notebook", ["notebook-1", "notebook-2"]))
    assert state.status == "nothing_fits" and state.delivered is None
    assert "cannot find what you mean" in state.message
    asked = [(t.feature, tuple((o.label, tuple(o.members)) for o in t.options))
             for t in state.turns if t.feature]
    assert len(asked) == len(set(asked)) and len(state.turns) < 20


def test_the_reply_it_cannot_use_is_asked_again_once_then_another_question() -> None:
    engine = Engine(config=EngineConfig(failures_before_restart_offer=3))
    state = engine.start(DESK, "a notebook", ["notebook-1", "notebook-2"])
    first = engine.question(state)
    assert first is not None
    state = engine.answer(state, "the purple one")
    assert state.turns[-1].kind == "contradiction" and engine.question(state) == first
    state = engine.answer(state, "purple")
    after = engine.question(state)
    assert after is not None and signature_of(after) != signature_of(first)


def test_a_lone_unsure_candidate_is_confirmed_before_delivery() -> None:
    engine = Engine()
    state = engine.start(DESK, "something to hold papers", ["stapler-1"], held_back=CLIPS, unsure=["stapler-1"])
    asked = engine.question(state)
    assert state.status == "asking" and asked is not None and asked.feature == "point:stapler-1"
    assert "pointing at stapler-1" in state.message
    done = engine.answer(state, "yes, that one")
    assert done.status == "done" and done.delivered == "stapler-1"
    other = engine.answer(state, "no, not that one")
    assert other.status == "asking" and other.remaining == CLIPS


def test_a_lone_judged_candidate_is_delivered_at_once() -> None:
    engine = Engine()
    state = engine.start(DESK, "the stapler", ["stapler-1"], held_back=CLIPS)
    assert state.status == "done" and state.delivered == "stapler-1"



class NoOtherQuestion(PlanCache):
    """A planner that finds no question once any feature is ruled out (as when spent
    pointing questions leave two candidates with nothing else between them)."""

    def plan(self, scene: Scene, scene_key: str, candidates: Sequence[str], excluded: Iterable[str],
             *args: Any, **kwargs: Any) -> Plan:
        if list(excluded):
            raise RequestError(f"no question separates {', '.join(candidates)}")
        return super().plan(scene, scene_key, candidates, excluded, *args, **kwargs)


def test_when_no_other_question_separates_them_it_ends_instead_of_failing() -> None:
    engine = Engine(plans=NoOtherQuestion())
    state = engine.start(DESK, "a notebook", ["notebook-1", "notebook-2"])
    state = engine.answer(state, "none of those")
    assert state.status == "nothing_fits" and "cannot find what you mean" in state.message
