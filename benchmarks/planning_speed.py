"""Planning time of `optimal` and `greedy` on generated scenes of growing size.

    python benchmarks/planning_speed.py [--sizes 10 30 60 200 1000] [--seeds 3] [--max-options 3]

Prints, per size and layout, the median planning time over the seeds, the expected
questions, and whether `optimal` proved its tree optimal within its time budget.
A benchmark, not a test: the figures depend on the machine.
"""

from __future__ import annotations

import argparse
import statistics
import time

from rich.console import Console
from rich.table import Table

from whichone.generate import LAYOUTS, generate_scene
from whichone.planners import Problem, make


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[10, 30, 60, 200, 1000])
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--max-options", type=int, default=3)
    parser.add_argument("--time-budget", type=float, default=2.0)
    parser.add_argument("--layouts", nargs="+", default=list(LAYOUTS), choices=LAYOUTS)
    args = parser.parse_args()

    table = Table(title=f"planning time, max {args.max_options} options, median of {args.seeds} seeds")
    for column in ("objects", "layout", "optimal ms", "optimal E[q]", "proven", "greedy ms",
                   "greedy E[q]"):
        table.add_column(column, justify="right")
    for size in args.sizes:
        for layout in args.layouts:
            times: dict[str, list[float]] = {"optimal": [], "greedy": []}
            questions: dict[str, list[float]] = {"optimal": [], "greedy": []}
            proven = 0
            for seed in range(args.seeds):
                scene = generate_scene(seed, size, layout)
                problem = Problem(scene, scene.requests[0].targets, args.max_options,
                                  time_budget=args.time_budget)
                for name in ("optimal", "greedy"):
                    started = time.perf_counter()
                    plan = make(name).plan(problem)
                    times[name].append(1000 * (time.perf_counter() - started))
                    questions[name].append(plan.expected_questions)
                    if name == "optimal":
                        proven += plan.proven_optimal
            table.add_row(
                str(size), layout,
                f"{statistics.median(times['optimal']):.1f}",
                f"{statistics.mean(questions['optimal']):.3f}",
                f"{proven}/{args.seeds}",
                f"{statistics.median(times['greedy']):.1f}",
                f"{statistics.mean(questions['greedy']):.3f}",
            )
    Console().print(table)


if __name__ == "__main__":
    main()
