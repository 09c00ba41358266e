"""A bar chart in the manner of the study's Figure 6: mean questions per scene and planner."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from whichone.errors import InputError


def write_plot(data: dict[str, Any], path: Path) -> Path:
    """Bars of mean questions per scene, one per planner; `optimal` marked with a line."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise InputError(
            f"{path}: plotting needs matplotlib: pip install 'whichone[plot]'"
        ) from None
    planners = list(data["planners"])
    scenes = sorted({s for p in planners for s in data["planners"][p]["scenes"]})
    width = 0.8 / max(1, len(planners))
    figure, axes = plt.subplots(figsize=(max(8.0, 0.9 * len(scenes) + 2), 4.8))
    for i, planner in enumerate(planners):
        values = [data["planners"][planner]["scenes"].get(s, {}).get("mean_questions", 0.0)
                  for s in scenes]
        offsets = [j - 0.4 + width * (i + 0.5) for j in range(len(scenes))]
        axes.bar(offsets, values, width=width, label=planner)
    if "optimal" in data["planners"]:
        best = [data["planners"]["optimal"]["scenes"].get(s, {}).get("mean_questions", 0.0)
                for s in scenes]
        for j, value in enumerate(best):
            axes.hlines(value, j - 0.45, j + 0.45, colors="black", linewidth=1.5,
                        label="optimum" if j == 0 else "_nolegend_")
    axes.set_xticks(range(len(scenes)))
    axes.set_xticklabels(scenes, rotation=35, ha="right")
    axes.set_ylabel("mean questions per episode")
    axes.set_title(f"questions per scene ({data['mode']} mode, {data['answers']} answers, "
                   f"at most {data['max_options']} options)")
    axes.legend(fontsize=8)
    figure.tight_layout()
    try:
        figure.savefig(path, dpi=120)
    except OSError as exc:
        raise InputError(f"{path}: cannot write the plot: {exc.strerror}") from None
    finally:
        plt.close(figure)
    return path
