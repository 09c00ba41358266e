"""The benchmark's terminal output: the figures, the improvement table, per-scene means."""

from __future__ import annotations

import sys
from typing import Any

from rich.console import Console
from rich.table import Table

from whichone.errors import SCENE_FORMAT_HINT

MAX_ERRORS_SHOWN = 10


def _pct(value: float | None) -> str:
    return "—" if value is None else f"{value:+.2f}%"


def print_report(data: dict[str, Any], console: Console | None = None) -> None:
    console = console or Console(width=None if sys.stdout.isatty() else 150)
    planners = data["planners"]
    title = (f"{data['mode']} mode, {data['answers']} answers, at most {data['max_options']} "
             f"options, grounding: {data['grounding']}")
    main = Table(title=title)
    for column in ("planner", "episodes", "success", "mean q", "max q", "vs optimal",
                   "leaf share", "s/episode", "model calls", "tokens", "label misfits",
                   "internal errors"):
        main.add_column(column, justify="right")
    for name, fig in planners.items():
        main.add_row(name, str(fig["episodes"]), f"{100 * fig['success_rate']:.1f}%",
                     f"{fig['mean_questions']:.3f}", str(fig["max_questions"]),
                     _pct(fig["vs_optimal_pct"]), f"{100 * fig['leaf_share']:.1f}%",
                     f"{fig['seconds_per_episode']:.4f}", f"{fig['model_calls_per_episode']:.2f}",
                     f"{fig['tokens_per_episode']:.0f}", str(fig.get("label_misfits", 0)),
                     str(fig.get("internal_errors", 0)))
    console.print(main)
    broken = [e for e in data.get("episodes", []) if e.get("internal_error")]
    for episode in broken[:MAX_ERRORS_SHOWN]:
        console.print(f"[red]internal error[/red] {episode['planner']} on {episode['scene']} "
                      f"request {episode['request_index']}: {episode['failure']}")
    if len(broken) > MAX_ERRORS_SHOWN:
        console.print(f"[red]... and {len(broken) - MAX_ERRORS_SHOWN} more internal errors[/red] "
                      "(every episode is in --json)")

    bases = sorted({b for row in data["improvement_pct"].values() for b in row})
    if bases:
        table = Table(title="improvement % (fewer questions than the baseline; the study's Table 1)")
        table.add_column("planner")
        for base in bases:
            table.add_column(f"vs {base}", justify="right")
        for name, row in data["improvement_pct"].items():
            table.add_row(name, *(_pct(row.get(base)) if base != name else "" for base in bases))
        console.print(table)

    scenes = sorted({s for fig in planners.values() for s in fig["scenes"]})
    per_scene = Table(title="mean questions per scene (success %)")
    per_scene.add_column("scene")
    for name in planners:
        per_scene.add_column(name, justify="right")
    for scene in scenes:
        cells = []
        for name in planners:
            fig = planners[name]["scenes"].get(scene)
            cells.append("—" if fig is None else
                         f"{fig['mean_questions']:.2f} ({100 * fig['success_rate']:.0f}%)")
        per_scene.add_row(scene, *cells)
    console.print(per_scene)
    if data.get("language"):
        language = Table(title="text mode: reading (object count, attributes) and grounding on what was read")
        for column in ("scene", "count", "attr recall", "attr precision", "grounding P", "grounding R"):
            language.add_column(column, justify="right")
        rows = data["language"]
        for scene, fig in sorted(rows.items()):
            language.add_row(scene, *(f"{fig[k]:.2f}" for k in (
                "count_accuracy", "attribute_recall", "attribute_precision", "grounding_precision",
                "grounding_recall")))
        keys = ("count_accuracy", "attribute_recall", "attribute_precision", "grounding_precision",
                "grounding_recall")
        language.add_row("mean", *(f"{sum(f[k] for f in rows.values()) / len(rows):.2f}" for k in keys))
        console.print(language)
    for problem in data["skipped"]:
        console.print(f"[yellow]skipped[/yellow] {problem}")
    if data["skipped"]:
        console.print(f"({SCENE_FORMAT_HINT})")
