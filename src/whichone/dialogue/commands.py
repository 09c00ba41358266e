"""`whichone chat`: its arguments and what it runs (the CLI only adds the parser)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from whichone.dialogue import sources
from whichone.dialogue.chat import build_engine, converse
from whichone.dialogue.engine import Engine
from whichone.dialogue.session import Session
from whichone.dialogue.transcript import write_transcript
from whichone.errors import RequestError
from whichone.llm.backend import Backend
from whichone.llm.registry import SPEC_USAGE, backend_from_spec
from whichone.planners.base import DEFAULT_MAX_CANDIDATES
from whichone.scene_io import load_scene


def add_chat_parser(commands: Any) -> None:
    chat = commands.add_parser("chat", help="hold the clarifying conversation at the prompt")
    chat.add_argument("scene", nargs="?", metavar="SCENE_FILE",
                      help="a scene file (read from its description, or its objects with --mode objects)")
    chat.add_argument("--description", metavar="TEXT", help="the scene as a description, instead of a file")
    chat.add_argument("--request", metavar="TEXT", required=True, help="what the person asks for")
    chat.add_argument("--mode", choices=("text", "objects"), default="text",
                      help="text: read the file's description (default); objects: use its objects")
    chat.add_argument("--transcript", metavar="FILE", type=Path, help="save the conversation as JSON")
    chat.add_argument("--llm", default="none", metavar="SPEC",
                      help=f"language model for answers it cannot read and for phrasing: {SPEC_USAGE}")
    chat.add_argument("--embeddings", action="store_true",
                      help="read unclear answers with the offline embedding model (the [embeddings] extra)")
    chat.add_argument("--planner", default="optimal", metavar="NAME")
    chat.add_argument("--max-options", type=int, default=3, metavar="K")
    chat.add_argument("--max-candidates", type=int, default=DEFAULT_MAX_CANDIDATES, metavar="N",
                      help=f"refuse more candidates than this (default: {DEFAULT_MAX_CANDIDATES})")


def _session(args: argparse.Namespace) -> Session:
    if (args.scene is None) == (args.description is None):
        raise RequestError("chat: give a SCENE_FILE or --description TEXT (one of them)")
    backend = backend_from_spec(args.llm)
    engine = build_engine(backend, args.embeddings, max_options=args.max_options, planner=args.planner,
                          max_candidates=args.max_candidates)
    if args.description is not None:
        if args.mode == "objects":
            raise RequestError("chat: --mode objects needs a SCENE_FILE with objects, not --description")
        return _from_text(args.description, args, engine, backend)
    scene = load_scene(args.scene)
    if args.mode == "text":
        return _from_text(scene.description, args, engine, backend)
    wanted = " ".join(args.request.lower().split())
    for request in scene.requests:
        if " ".join(request.text.lower().split()) == wanted:
            return Session.from_objects(scene, args.request, request.targets, engine=engine)
    return Session.from_objects(scene, args.request, None, engine=engine,
                                grounder=sources.default_grounder(backend))


def _from_text(description: str, args: argparse.Namespace, engine: Engine, backend: Backend | None) -> Session:
    return Session.from_text(description, args.request, engine=engine, reader=sources.default_reader(backend),
                             grounder=sources.default_grounder(backend))


def run_chat(args: argparse.Namespace) -> int:
    session = _session(args)
    try:
        converse(session, sys.stdin, sys.stdout)
    finally:
        if args.transcript is not None:
            write_transcript(session.state, args.transcript)
    return 0
