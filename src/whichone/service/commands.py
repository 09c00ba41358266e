"""`whichone serve`: its arguments and what it runs."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from whichone.errors import NotAvailableError
from whichone.llm.registry import SPEC_USAGE, backend_from_spec
from whichone.planners.base import DEFAULT_MAX_CANDIDATES


def add_serve_parser(commands: Any) -> None:
    serve = commands.add_parser("serve", help="run the HTTP JSON service for robot stacks")
    serve.add_argument("--host", default="127.0.0.1")
    serve.add_argument("--port", type=int, default=8000)
    serve.add_argument("--db", type=Path, default=Path("whichone-sessions.db"), metavar="FILE",
                       help="the SQLite file that keeps the sessions (default: whichone-sessions.db)")
    serve.add_argument("--llm", default="none", metavar="SPEC",
                       help=f"language model for answers: {SPEC_USAGE}")
    serve.add_argument("--embeddings", action="store_true", help="use the offline embedding model for answers")
    serve.add_argument("--max-options", type=int, default=3, metavar="K")
    serve.add_argument("--max-candidates", type=int, default=DEFAULT_MAX_CANDIDATES, metavar="N",
                       help="a session with more candidates is refused with 422 "
                            f"(default: {DEFAULT_MAX_CANDIDATES})")


def run_serve(args: argparse.Namespace) -> int:
    from whichone.dialogue.chat import build_engine
    from whichone.service.app import INSTALL, create_app
    from whichone.service.store import SessionStore

    try:
        import uvicorn
    except ImportError as error:
        raise NotAvailableError(f"the service needs uvicorn ({error}); install with: {INSTALL}") from None
    engine = build_engine(backend_from_spec(args.llm), args.embeddings, max_options=args.max_options,
                          max_candidates=args.max_candidates)
    app = create_app(SessionStore(args.db), engine)
    print(f"whichone: serving on http://{args.host}:{args.port} (docs at /docs), sessions in {args.db}",
          flush=True)
    uvicorn.run(app, host=args.host, port=args.port, log_level="warning")
    return 0
