"""The `whichone` command line. Exit codes: 0 ok, 2 bad input, 1 internal error."""

from __future__ import annotations

import argparse
import json
import sys
import traceback
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from whichone.bench import cli as bench_cli
from whichone.dialogue import commands as chat_cli
from whichone.errors import SCENE_FORMAT_HINT, InputError, RequestError, SceneError
from whichone.pipeline import GroundedPlan, PlanSettings, asking_first, plan_for, plan_from_text, plan_targets
from whichone.planners import Plan, registered
from whichone.planners.base import DEFAULT_MAX_CANDIDATES
from whichone.render.dot import write_dot
from whichone.render.json_out import plan_to_json
from whichone.render.text import render_text
from whichone.scene import Request, Scene
from whichone.scene_io import load_scene, object_to_data, scene_files

if TYPE_CHECKING:
    from whichone.llm.backend import Backend
from whichone.service import commands as serve_cli


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected 0 or more, got {value}")
    return value


def max_candidates_arg(text: str) -> int:
    value = _positive_int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected 1 or more, got {value}")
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

    plan = commands.add_parser(
        "plan", help="plan the questions for a request: of a scene file, or of a description")
    plan.add_argument("scene", nargs="?", metavar="SCENE_FILE",
                      help="a scene file (.yaml, .yml or .json)")
    plan.add_argument("--description", metavar="TEXT",
                      help="the scene in words, instead of a scene file (text mode)")
    which = plan.add_mutually_exclusive_group()
    which.add_argument("--request", metavar="TEXT", help="what the person asks for")
    which.add_argument("--request-index", metavar="N", type=_positive_int,
                       help="the request's position in the scene file, from 0")
    plan.add_argument("--mode", choices=("objects", "text"), default=None,
                      help="objects: plan over the file's objects and the request's targets; "
                           "text: read only the description and the request (default: objects for "
                           "a scene file, text for --description)")
    plan.add_argument("--show-scene", action="store_true", help="print the objects as read")
    _planning_options(plan)
    _language_options(plan)
    plan.add_argument("--format", choices=("text", "json"), default="text")
    plan.add_argument("--dot", metavar="FILE", type=Path,
                      help="also write the tree as Graphviz (.dot; .svg/.png/.pdf when 'dot' exists)")

    commands.add_parser("planners", help="list the registered planners")

    demo = commands.add_parser(
        "demo", help="read every scene file's description, ground each request and plan")
    demo.add_argument("paths", nargs="*", default=["examples"], metavar="PATH",
                      help="scene files or folders (default: examples)")
    demo.add_argument("--mode", choices=("objects", "text"), default="text",
                      help="text (default): from the description and request words only; "
                           "objects: over the file's objects and targets")
    _planning_options(demo)
    _language_options(demo)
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
    parser.add_argument("--max-candidates", type=max_candidates_arg, default=DEFAULT_MAX_CANDIDATES,
                        metavar="N", help="refuse to plan for more candidates than this "
                                          f"(an input error; default: {DEFAULT_MAX_CANDIDATES})")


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
        f"request's targets; add --grounding rules to ground it on the file's objects instead); "
        f"the file has: {listing}"
    )


def _language_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--llm", default="none", metavar="SPEC",
                        help="language model: none | local[:PATH] | openai:MODEL@URL (default: none)")
    parser.add_argument("--reader", choices=("rules", "model"), default=None,
                        help="who reads descriptions (default: model with --llm, else rules)")
    parser.add_argument("--grounding", choices=("rules", "model"), default=None,
                        help="who decides what fits a request (default: model with --llm, else rules)")


def _settings(args: argparse.Namespace) -> PlanSettings:
    default = "rules" if args.llm == "none" else "model"
    return PlanSettings(planner=args.planner, max_options=args.max_options,
                        time_budget=args.time_budget, reader=args.reader or default,
                        grounder=args.grounding or default, max_candidates=args.max_candidates)


def _backend(args: argparse.Namespace) -> Backend | None:
    from whichone.llm.cache import DiskCache
    from whichone.llm.registry import BackendOptions, backend_from_spec

    return backend_from_spec(args.llm, BackendOptions(cache=DiskCache()))


def plan_request(scene: Scene, request: Request, args: argparse.Namespace,
                 backend: Backend | None = None) -> Plan:
    """Objects mode: the request's targets from the file are the candidates."""
    return plan_targets(scene, request, _settings(args), backend)


def _text_plan(description: str, request: str, args: argparse.Namespace,
               backend: Backend | None) -> GroundedPlan:
    return plan_from_text(description, request, _settings(args), backend)


def _show_scene(grounded: GroundedPlan) -> str:
    verb = "Read" if grounded.read is not None else "Given"
    lines = [f"{verb} {len(grounded.scene.objects)} objects:"]
    for obj in grounded.scene.objects:
        where = f" on {', '.join(obj.rests_on)}" if obj.rests_on else ""
        where += f" in {obj.inside}" if obj.inside else ""
        attributes = ", ".join(f"{k}={v}" for k, v in obj.attributes.items())
        position = ", ".join(f"{v:.2f}" for v in obj.position)
        lines.append(f"  {obj.id}: {obj.category} at ({position}){where}"
                     + (f" [{attributes}]" if attributes else ""))
    read = grounded.read
    if read is not None:
        lines.extend(f"  not read: {item}" for item in read.unread)
        lines.extend(f"  assumed: {item}" for item in read.assumptions)
        lines.extend(f"  conflict: {item}" for item in read.conflicts)
    lines.append(f"Grounding: {', '.join(grounded.grounding.candidates) or 'nothing fits'} "
                 f"({grounded.grounding.reason})")
    return "\n".join(lines)


def _text_json(grounded: GroundedPlan, request: str) -> dict[str, object]:
    data = plan_to_json(grounded.plan, request)
    data["scene"] = [object_to_data(o) for o in grounded.scene.objects]
    data["unread"] = list(grounded.read.unread) if grounded.read else []
    data["assumptions"] = list(grounded.read.assumptions) if grounded.read else []
    data["reading"] = grounded.read.summary() if grounded.read else None
    data["grounding"] = {"reason": grounded.grounding.reason,
                         "unresolved": list(grounded.grounding.unresolved),
                         "confident": grounded.grounding.confident,
                         "backend_error": grounded.grounding.backend_error,
                         "objects": [v.to_data() for v in getattr(grounded.grounding, "verdicts", ())]}
    return data


def cmd_plan(args: argparse.Namespace) -> int:
    if args.scene is None and args.description is None:
        raise RequestError("plan needs a SCENE_FILE or --description TEXT")
    if args.scene is not None and args.description is not None:
        raise RequestError("give either a SCENE_FILE or --description, not both")
    mode = args.mode or ("objects" if args.scene else "text")
    if args.request is not None and not args.request.strip():
        raise RequestError("--request is empty: say what the person asks for")
    if args.description is not None:
        if not args.description.strip():
            raise RequestError("--description is empty: describe the scene in words")
        if mode == "objects":
            raise RequestError("--mode objects needs a scene file; a description is read in text mode")
        if args.request is None:
            raise RequestError("--description needs --request TEXT")
        description, request_text = args.description, args.request
    else:
        scene = load_scene(args.scene)
        if args.request is None and args.request_index is None:
            raise RequestError("give --request TEXT or --request-index N")
        said = (args.request if args.request is not None
                else find_request(scene, args.scene, None, args.request_index).text)
        if mode == "text":
            request_text, description = said, scene.description
        elif args.grounding is not None:  # objects as from perception: the request is grounded on them
            request_text = said
            backend = _backend(args)
            grounded = plan_for(scene, request_text, _settings(args), backend)
            grounded = asking_first(grounded, request_text, _settings(args), backend)
            _print_plan(grounded.plan, request_text, args, grounded)
            return 0
        else:
            request = find_request(scene, args.scene, args.request, args.request_index)
            plan = plan_request(scene, request, args, _backend(args))
            _print_plan(plan, request.text, args, None)
            return 0
    backend = _backend(args)
    grounded = asking_first(_text_plan(description, request_text, args, backend), request_text,
                            _settings(args), backend)
    _print_plan(grounded.plan, request_text, args, grounded)
    return 0


def _print_plan(plan: Plan, request: str, args: argparse.Namespace,
                grounded: GroundedPlan | None) -> None:
    if args.dot is not None:
        write_dot(plan, args.dot, request)
    if args.format == "json":
        data = _text_json(grounded, request) if grounded else plan_to_json(plan, request)
        print(json.dumps(data, indent=2))
        return
    if grounded is not None and args.show_scene:
        print(_show_scene(grounded))
    print(render_text(plan, request))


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
    backend = _backend(args)
    for path in files:
        scene = load_scene(path)
        print(f"== {scene.name} ({path})")
        if args.mode == "text":
            print(f"Description: {scene.description}")
        for request in scene.requests:
            if args.mode == "text":
                grounded = _text_plan(scene.description, request.text, args, backend)
                print(f"Grounding: {', '.join(grounded.grounding.candidates) or 'nothing fits'}")
                print(render_text(grounded.plan, request.text))
            else:
                print(render_text(plan_request(scene, request, args, backend), request.text))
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
        if isinstance(exc, SceneError):
            print(f"whichone: {SCENE_FORMAT_HINT}", file=sys.stderr)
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
