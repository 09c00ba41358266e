"""The `whichone` command line. Exit codes: 0 ok, 2 bad input, 1 internal error."""

from __future__ import annotations

import argparse
import json
import sys
import traceback
from collections.abc import Sequence
from pathlib import Path

from whichone.bench import cli as bench_cli
from whichone.dialogue import commands as chat_cli
from whichone.errors import InputError, RequestError
from whichone.planners import Plan, Problem, make, registered
from whichone.render.dot import write_dot
from whichone.render.json_out import plan_to_json
from whichone.render.text import render_text
from whichone.scene import Request, Scene
from whichone.scene_io import load_scene, scene_files
from whichone.service import commands as serve_cli


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected 0 or more, got {value}")
    return value


def _max_options(text: str) -> int:
    value = _positive_int(text)
    if value < 2:
        raise argparse.ArgumentTypeError(f"a question needs at least 2 options, got {value}")
    return value


def _seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected seconds, got {text!r}") from None
    if not value > 0:
        raise argparse.ArgumentTypeError(f"expected a positive number of seconds, got {text}")
    return value


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="whichone",
        description="Find out which object a person means, with as few questions as possible.",
    )
    parser.add_argument("--debug", action="store_true", help="show tracebacks of internal errors")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    plan = commands.add_parser("plan", help="plan the questions for one request of a scene file")
    plan.add_argument("scene", metavar="SCENE_FILE", help="a scene file (.yaml, .yml or .json)")
    which = plan.add_mutually_exclusive_group(required=True)
    which.add_argument("--request", metavar="TEXT", help="the request, as written in the file")
    which.add_argument("--request-index", metavar="N", type=_positive_int,
                       help="the request's position in the file, from 0")
    _planning_options(plan)
    plan.add_argument("--format", choices=("text", "json"), default="text")
    plan.add_argument("--dot", metavar="FILE", type=Path,
                      help="also write the tree as Graphviz (.dot; .svg/.png/.pdf when 'dot' exists)")

    commands.add_parser("planners", help="list the registered planners")

    demo = commands.add_parser("demo", help="plan every request of every scene file given")
    demo.add_argument("paths", nargs="*", default=["examples"], metavar="PATH",
                      help="scene files or folders (default: examples)")
    _planning_options(demo)
    bench_cli.add_parser(commands)
    chat_cli.add_chat_parser(commands)
    serve_cli.add_serve_parser(commands)
    return parser


def _planning_options(parser: argparse.ArgumentParser) -> None:
    names = [spec.name for spec in registered()]
    parser.add_argument("--planner", default="optimal", metavar="NAME",
                        help=f"one of: {', '.join(names)} (default: optimal)")
    parser.add_argument("--max-options", type=_max_options, default=3, metavar="K",
                        help="most options one question may offer (default: 3)")
    parser.add_argument("--time-budget", type=_seconds, default=2.0, metavar="SECONDS",
                        help="exact search time before the optimal planner completes greedily")


def find_request(scene: Scene, source: str, text: str | None, index: int | None) -> Request:
    """The request chosen by its text (as written in the file) or by its index."""
    listing = "; ".join(f"[{i}] {r.text!r}" for i, r in enumerate(scene.requests))
    if index is not None:
        if index >= len(scene.requests):
            raise RequestError(f"{source}: --request-index {index} is out of range; the file has "
                               f"{len(scene.requests)} request(s): {listing}")
        return scene.requests[index]
    wanted = " ".join((text or "").lower().split())
    for request in scene.requests:
        if " ".join(request.text.lower().split()) == wanted:
            return request
    raise RequestError(
        f"{source}: no request {text!r} in the file (objects mode takes the candidates from a "
        f"request's targets); the file has: {listing}"
    )


def plan_request(scene: Scene, request: Request, args: argparse.Namespace) -> Plan:
    problem = Problem(scene=scene, candidates=request.targets, max_options=args.max_options,
                      request=request.text, time_budget=args.time_budget)
    return make(args.planner).plan(problem)


def cmd_plan(args: argparse.Namespace) -> int:
    scene = load_scene(args.scene)
    request = find_request(scene, args.scene, args.request, args.request_index)
    plan = plan_request(scene, request, args)
    if args.dot is not None:
        write_dot(plan, args.dot, request.text)
    if args.format == "json":
        print(json.dumps(plan_to_json(plan, request.text), indent=2))
    else:
        print(render_text(plan, request.text))
    return 0


def cmd_planners(args: argparse.Namespace) -> int:
    specs = registered()
    width = max(len(s.name) for s in specs)
    for spec in specs:
        print(f"{spec.name:<{width}}  {spec.description}")
    return 0


def cmd_demo(args: argparse.Namespace) -> int:
    files = scene_files(args.paths)
    if not files:
        raise InputError(f"no scene files in {', '.join(args.paths)}")
    for path in files:
        scene = load_scene(path)
        for request in scene.requests:
            plan = plan_request(scene, request, args)
            print(f"== {scene.name} ({path})")
            print(render_text(plan, request.text))
            print()
    return 0


COMMANDS = {"plan": cmd_plan, "planners": cmd_planners, "demo": cmd_demo, "bench": bench_cli.run,
            "chat": chat_cli.run_chat, "serve": serve_cli.run_serve}


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return COMMANDS[args.command](args)
    except InputError as exc:
        print(f"whichone: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        return 0
    except Exception as exc:  # the edge of the program: report a bug, not a traceback
        if args.debug:
            traceback.print_exc()
        print(f"whichone: internal error: {type(exc).__name__}: {exc} "
              "(run with --debug for the traceback; please report it)", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
