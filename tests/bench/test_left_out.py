"""Options mode reports episodes whose target grounding left out as their own failure kind."""

from __future__ import annotations

from pathlib import Path

from whichone.bench.runner import GROUNDING_LEFT_OUT, BenchConfig, run_bench

SCENE = """
name: left-out
description: a cola can, a jar of pickles and an apple
requests:
  - text: a cola
    targets: [jar-1]
  - text: an apple
    targets: [apple-1]
objects:
  - {id: cola-1, category: can, brand: pepsi, position: [-0.1, 0.4, 0.06], color: blue}
  - {id: jar-1, category: jar, contents: pickles, position: [0.0, 0.4, 0.06], color: red}
  - {id: apple-1, category: apple, position: [0.1, 0.4, 0.04], color: red}
"""


def test_grounding_left_the_target_out_is_its_own_failure(tmp_path: Path) -> None:
    path = tmp_path / "left-out.yaml"
    path.write_text(SCENE, encoding="utf-8")
    config = BenchConfig(planners=("optimal",), grounding="rules", answers="options")
    records = {r.request: r for r in run_bench([path], config).records}
    assert records["an apple"].success
    lost = records["a cola"]  # a scene file that calls pickles a cola: grounding knows better
    assert not lost.success and lost.failure is not None
    assert lost.failure.startswith(GROUNDING_LEFT_OUT) and "cola" in lost.failure
    oracle = run_bench([path], BenchConfig(planners=("optimal",), grounding="oracle"))
    assert all(r.success for r in oracle.records)
