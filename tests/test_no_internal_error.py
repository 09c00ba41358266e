"""No planner and no renderer raises anything but the library's input errors (issue 12).

Generated scenes of 1 to 2,000 objects, every layout, 2..4 options, with a time budget so
small that the optimal planner's fallback runs too. Examples are few and mostly small;
fixed big cases cover the thousands.
"""

from __future__ import annotations

import json

from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from whichone.errors import InputError
from whichone.generate import LAYOUTS, generate_scene
from whichone.planners import Problem, make
from whichone.render.dot import render_dot
from whichone.render.json_out import plan_to_json
from whichone.render.text import render_text

PLANNERS = ("optimal", "greedy", "enumeration", "attr")
sizes = st.one_of(st.integers(1, 40), st.integers(1, 40), st.integers(41, 200))


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 10_000), n=sizes, layout=st.sampled_from(LAYOUTS), k=st.integers(2, 4),
       rate=st.sampled_from([0.0, 0.5, 1.0]), one_kind=st.booleans())
@example(seed=1, n=2000, layout="mixed", k=3, rate=0.5, one_kind=False)
@example(seed=2, n=2000, layout="scatter", k=2, rate=0.0, one_kind=True)
@example(seed=3, n=2000, layout="stacks", k=2, rate=0.0, one_kind=True)
def test_planners_and_renderers_raise_only_input_errors(
    seed: int, n: int, layout: str, k: int, rate: float, one_kind: bool,
) -> None:
    scene = generate_scene(seed, n, layout, categories=["marble"] if one_kind else None,
                           attribute_rate=rate)
    targets = scene.requests[0].targets
    for name in PLANNERS:
        try:
            plan = make(name).plan(Problem(scene, targets, max_options=k, time_budget=0.05))
            text = render_text(plan, "give me one")
            dot = render_dot(plan, "give me one")
            data = json.loads(json.dumps(plan_to_json(plan, "give me one"), indent=1))
        except InputError:
            continue  # refused with a message: allowed
        assert len(plan.depths) == n
        assert text.count("deliver ") == n and dot.count("deliver ") == n
        assert len([node for node in data["nodes"] if node["question"] is None]) == n
