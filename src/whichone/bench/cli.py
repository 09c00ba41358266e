"""`whichone bench`: its arguments and what it runs."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from rich.progress import Progress

from whichone.bench.plot import write_plot
from whichone.bench.report import to_json
from whichone.bench.runner import BenchConfig, run_bench
from whichone.bench.table import print_report
from whichone.errors import InputError
from whichone.planners import registered
from whichone.planners.base import DEFAULT_MAX_CANDIDATES


def add_parser(commands: Any) -> None:
    bench = commands.add_parser(
        "bench", help="run every planner on scene files with a simulated user and print figures")
    bench.add_argument("paths", nargs="+", metavar="PATH", help="scene files or folders of them")
    bench.add_argument("--mode", choices=("objects", "text"), default="objects")
    bench.add_argument("--planner", action="extend", nargs="+", metavar="NAME", default=None,
                       help="planners to run (default: every registered one that needs no model)")
    bench.add_argument("--answers", choices=("options", "free"), default="options")
    bench.add_argument("--max-options", type=int, default=3, metavar="K")
    bench.add_argument("--grounding", choices=("oracle", "rules", "model"), default=None,
                       help="how the robot finds the candidates: oracle = the request's targets "
                            "(objects mode only; default there), rules (default in text mode), model")
    bench.add_argument("--reader", choices=("rules", "model"), default=None,
                       help="text mode: who reads the description (default: model with --llm, else rules)")
    bench.add_argument("--llm", default="none", metavar="SPEC",
                       help="none | local[:PATH] | openai:MODEL@URL")
    bench.add_argument("--jobs", type=int, default=1, metavar="N")
    bench.add_argument("--seed", type=int, default=0)
    bench.add_argument("--time-budget", type=float, default=2.0, metavar="SECONDS")
    bench.add_argument("--max-candidates", type=int, default=DEFAULT_MAX_CANDIDATES, metavar="N",
                       help="an episode with more candidates fails as an input error "
                            f"(default: {DEFAULT_MAX_CANDIDATES})")
    bench.add_argument("--json", type=Path, metavar="OUT", help="write every figure and episode")
    bench.add_argument("--plot", type=Path, metavar="OUT.png", help="bar chart per scene")


MODEL_PLANNERS = ("llm-zeroshot", "llm-fewshot")


def run(args: argparse.Namespace) -> int:
    names = [spec.name for spec in registered()]
    planners = args.planner or [n for n in names if n not in MODEL_PLANNERS or args.llm != "none"]
    unknown = [p for p in planners if p not in names]
    if unknown:
        raise InputError(f"unknown planner {unknown[0]!r}; known: {', '.join(names)}")
    if args.max_options < 2:
        raise InputError(f"--max-options must be at least 2, got {args.max_options}")
    if args.jobs < 1:
        raise InputError(f"--jobs must be at least 1, got {args.jobs}")
    if args.max_candidates < 1:
        raise InputError(f"--max-candidates must be at least 1, got {args.max_candidates}")
    language = "rules" if args.llm == "none" else "model"
    grounding = args.grounding or ("oracle" if args.mode == "objects" else language)
    config = BenchConfig(planners=tuple(planners), mode=args.mode, answers=args.answers,
                         max_options=args.max_options, grounding=grounding, llm=args.llm,
                         reader=args.reader or language,
                         seed=args.seed, time_budget=args.time_budget,
                         max_candidates=args.max_candidates)
    with Progress(transient=True) as progress:
        task = progress.add_task("episodes", total=None)
        result = run_bench(args.paths, config, jobs=args.jobs,
                           progress=lambda done, total: progress.update(task, completed=done,
                                                                         total=total))
    if not result.records:
        raise InputError("no episode ran: " + "; ".join(result.skipped or ["no scene files"]))
    data = to_json(result)
    print_report(data)
    if args.json is not None:
        try:
            args.json.parent.mkdir(parents=True, exist_ok=True)
            args.json.write_text(json.dumps(data, indent=2), encoding="utf-8")
        except OSError as exc:
            raise InputError(f"{args.json}: cannot write: {exc.strerror}") from None
    if args.plot is not None:
        try:
            args.plot.parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise InputError(f"{args.plot}: cannot create its folder: {exc.strerror}") from None
        write_plot(data, args.plot)
    return 0
