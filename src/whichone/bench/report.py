"""Figures from episode records: per planner, overall and per scene; the study's Table 1.

"Improvement %" of planner P over baseline B is (mean_B - mean_P) / mean_B x 100, the
study's measure of how many fewer questions P asks; `vs_optimal_pct` is how many more
questions than `optimal` a planner asks on the same episodes.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass
from typing import Any

from whichone.bench.runner import BenchResult, EpisodeRecord
from whichone.bench.users import LABEL_MISFIT

BASELINES = ("enumeration", "attr", "greedy", "optimal")


@dataclass(frozen=True)
class Figures:
    episodes: int
    success_rate: float
    mean_questions: float
    max_questions: int
    leaf_share: float
    seconds_per_episode: float
    model_calls_per_episode: float
    tokens_per_episode: float
    label_misfits: int = 0
    """Episodes that ended because no option's words (or several) held the target."""
    internal_errors: int = 0  # episodes that a bug ended (reading, planning or playing raised)


def figures(records: Sequence[EpisodeRecord]) -> Figures:
    n = len(records)
    if n == 0:
        return Figures(0, 0.0, 0.0, 0, 0.0, 0.0, 0.0, 0.0, 0)
    return Figures(
        episodes=n,
        success_rate=sum(r.success for r in records) / n,
        mean_questions=sum(r.questions for r in records) / n,
        max_questions=max(r.questions for r in records),
        leaf_share=sum(r.leaf_share for r in records) / n,
        seconds_per_episode=sum(r.seconds for r in records) / n,
        model_calls_per_episode=sum(r.model_calls for r in records) / n,
        tokens_per_episode=sum(r.tokens for r in records) / n,
        label_misfits=sum(r.failure == LABEL_MISFIT for r in records),
        internal_errors=sum(r.internal_error for r in records),
    )


def by_planner(records: Iterable[EpisodeRecord]) -> dict[str, list[EpisodeRecord]]:
    out: dict[str, list[EpisodeRecord]] = {}
    for record in records:
        out.setdefault(record.planner, []).append(record)
    return out


def by_scene(records: Iterable[EpisodeRecord]) -> dict[str, list[EpisodeRecord]]:
    out: dict[str, list[EpisodeRecord]] = {}
    for record in records:
        out.setdefault(record.scene, []).append(record)
    return out


def improvement(mean: float, baseline: float) -> float | None:
    """(baseline - mean) / baseline x 100; None when the baseline asks nothing."""
    if baseline == 0:
        return None
    return 100.0 * (baseline - mean) / baseline


def excess(mean: float, optimum: float) -> float:
    """How many % more questions than the optimum (0 when both ask nothing)."""
    if optimum == 0:
        return 0.0 if mean == 0 else float("inf")
    return 100.0 * (mean - optimum) / optimum


def to_json(result: BenchResult) -> dict[str, Any]:
    """The `--json` document: the figures, the improvement table and every episode."""
    config = result.config
    planners = by_planner(result.records)
    overall = {name: figures(records) for name, records in planners.items()}
    optimal = overall.get("optimal")
    out: dict[str, Any] = {
        "mode": config.mode,
        "answers": config.answers,
        "max_options": config.max_options,
        "grounding": config.grounding,
        "llm": config.llm,
        "planners": {},
        "improvement_pct": {},
        "skipped": list(result.skipped),
        "language": {scene: _rounded(asdict(scores)) for scene, scores in result.language.items()},
        "episodes": [asdict(r) for r in result.records],
    }
    for name, records in planners.items():
        fig = overall[name]
        entry: dict[str, Any] = _rounded(asdict(fig))
        entry["vs_optimal_pct"] = None if optimal is None else _round(
            excess(fig.mean_questions, optimal.mean_questions))
        entry["scenes"] = {
            scene: _rounded({k: v for k, v in asdict(figures(rs)).items()
                             if k in ("episodes", "success_rate", "mean_questions", "max_questions",
                                      "internal_errors")})
            for scene, rs in by_scene(records).items()
        }
        out["planners"][name] = entry
        out["improvement_pct"][name] = {
            base: _round(improvement(fig.mean_questions, overall[base].mean_questions))
            for base in BASELINES if base in overall and base != name
        }
    return out


def _round(value: float | None) -> float | None:
    return None if value is None else round(value, 4)


def _rounded(data: dict[str, Any]) -> dict[str, Any]:
    return {k: round(v, 4) if isinstance(v, float) else v for k, v in data.items()}
