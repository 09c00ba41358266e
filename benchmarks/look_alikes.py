"""Planning time for candidates that only pointing can tell apart, by the hundred and thousand.

    python benchmarks/look_alikes.py [--sizes 600 1000 2000] [--time-budget 2]

Objects mode: identical marbles on one spot. Text mode: a description the reader lays out
in a row it assumed ("500 marbles, 100 marbles."), so positions may not be asked. Prints,
per size, mode and planner, the planning time, the time to read and ground (text mode),
the expected and most questions and whether the tree is proven optimal.
A benchmark, not a test: the figures depend on the machine.
"""

from __future__ import annotations

import argparse
import time

from rich.console import Console
from rich.table import Table

from whichone.pipeline import PlanSettings, plan_from_text
from whichone.planners import Problem, make
from whichone.scene import Request, Scene, SceneObject

PLANNERS = ("optimal", "greedy", "enumeration", "attr")


def heap(n: int) -> Scene:
    objects = tuple(SceneObject(id=f"m{i:04d}", category="marble", position=(0.0, 0.0, 0.01))
                    for i in range(n))
    return Scene(name=f"heap-{n}", description=f"{n} marbles", objects=objects,
                 requests=(Request("a marble", tuple(o.id for o in objects)),))


def description(n: int) -> str:
    """n marbles in groups of at most 500, the most one group of the current reader holds."""
    groups = [500] * (n // 500) + ([n % 500] if n % 500 else [])
    words = [f"{g} marbles" for g in groups]
    return (", ".join(words[:-1]) + " and " + words[-1] if len(words) > 1 else words[0]) + "."


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[600, 1000, 2000])
    parser.add_argument("--time-budget", type=float, default=2.0)
    args = parser.parse_args()
    table = Table(title=f"look-alikes, time budget {args.time_budget:g} s")
    for column in ("candidates", "mode", "planner", "planning s", "reading s", "mean q", "max q", "proven"):
        table.add_column(column, justify="right")
    for n in args.sizes:
        scene = heap(n)
        for planner in PLANNERS:
            started = time.perf_counter()
            plan = make(planner).plan(Problem(scene, scene.requests[0].targets, time_budget=args.time_budget))
            table.add_row(str(n), "objects", planner, f"{time.perf_counter() - started:.2f}", "",
                          f"{plan.expected_questions:.1f}", str(plan.max_questions), str(plan.proven_optimal))
        for planner in PLANNERS:
            started = time.perf_counter()
            grounded = plan_from_text(description(n), "a marble",
                                      PlanSettings(planner=planner, time_budget=args.time_budget))
            total = time.perf_counter() - started
            plan = grounded.plan
            table.add_row(str(len(plan.candidates)), "text", planner, f"{plan.planning_seconds:.2f}",
                          f"{total - plan.planning_seconds:.2f}", f"{plan.expected_questions:.1f}",
                          str(plan.max_questions), str(plan.proven_optimal))
    Console(width=120).print(table)


if __name__ == "__main__":
    main()
