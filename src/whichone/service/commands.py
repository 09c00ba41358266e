"""`whichone serve`: its arguments, the checks made before binding, and what it runs."""

from __future__ import annotations

import argparse
import json
import logging
import math
import os
from pathlib import Path
from typing import Any

from whichone.errors import InputError, NotAvailableError, StoreError
from whichone.llm.registry import SPEC_USAGE, backend_from_spec
from whichone.planners.base import DEFAULT_MAX_CANDIDATES
from whichone.service.config import ServiceConfig, fingerprint, is_loopback
from whichone.service.limits import Limits

TOKEN_ENV = "WHICHONE_TOKEN"


def add_serve_parser(commands: Any) -> None:
    serve = commands.add_parser("serve", help="run the HTTP JSON service for robot stacks")
    serve.add_argument("--host", default="127.0.0.1",
                       help="address to bind (default 127.0.0.1); any other needs a token or --insecure")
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
    work = serve.add_argument_group("work and time")
    work.add_argument("--workers", type=int, default=1, metavar="N",
                      help="HTTP server processes sharing the database (default 1)")
    work.add_argument("--pool", type=int, default=2, metavar="N",
                      help="worker processes per server process that read, ground and plan (default 2)")
    work.add_argument("--request-timeout", type=float, default=10.0, metavar="S",
                      help="deadline of one request in seconds; past it 503 with Retry-After (default 10)")
    work.add_argument("--grace", type=float, default=10.0, metavar="S",
                      help="on SIGTERM, how long in-flight requests may finish (default 10)")
    work.add_argument("--idle-expiry", type=float, default=86_400.0, metavar="S",
                      help="a session idle this long is deleted (default 86400: a day)")
    access = serve.add_argument_group("access")
    access.add_argument("--token", action="append", default=[], metavar="TOKEN",
                        help="require 'Authorization: Bearer TOKEN'; repeat for one token per client "
                             f"(also --token-file and ${TOKEN_ENV})")
    access.add_argument("--token-file", type=Path, action="append", default=[], metavar="FILE",
                        help="tokens, one per line ('#' lines and blank lines skipped)")
    access.add_argument("--allowed-host", action="append", default=[], metavar="NAME",
                        help="a name the Host header may carry, besides the bound address (and loopback "
                             "names for a loopback bind); repeatable")
    access.add_argument("--insecure", action="store_true",
                        help="allow binding a non-loopback address without a token")
    limits = serve.add_argument_group("limits (a request beyond one gets a 4xx naming it)")
    default = Limits()
    limits.add_argument("--max-body", type=int, default=default.body_bytes, metavar="BYTES",
                        help=f"request body size (default {default.body_bytes}; 413 beyond)")
    limits.add_argument("--max-description", type=int, default=default.description_chars, metavar="CHARS",
                        help=f"scene description length (default {default.description_chars})")
    limits.add_argument("--max-objects", type=int, default=default.objects, metavar="N",
                        help=f"objects in a scene, posted or read from text (default {default.objects})")
    limits.add_argument("--max-string", type=int, default=default.string_chars, metavar="CHARS",
                        help=f"ids, categories, attribute names and values (default {default.string_chars})")
    limits.add_argument("--max-text", type=int, default=default.text_chars, metavar="CHARS",
                        help=f"a request or an answer (default {default.text_chars})")


def read_tokens(args: argparse.Namespace, environ: dict[str, str]) -> list[str]:
    """Tokens from --token, --token-file and the environment; a bad file is an input error."""
    tokens = [t.strip() for t in args.token]
    for path in args.token_file:
        try:
            lines = Path(path).read_text(encoding="utf-8").splitlines()
        except (OSError, UnicodeDecodeError) as error:
            raise InputError(f"--token-file {path}: cannot read it ({type(error).__name__})") from None
        tokens += [line.strip() for line in lines if line.strip() and not line.strip().startswith("#")]
    if environ.get(TOKEN_ENV, "").strip():
        tokens.append(environ[TOKEN_ENV].strip())
    for token in tokens:
        if not token or any(c.isspace() for c in token) or not token.isprintable():
            raise InputError("--token: a token must be printable text without spaces")
    return tokens


def config_from(args: argparse.Namespace, environ: dict[str, str]) -> ServiceConfig:
    """The service's configuration, refusing unsafe or unusable choices before anything starts."""
    from whichone.service.store import check_db_path

    for name in ("workers", "pool", "max_candidates", "max_body", "max_description", "max_objects",
                 "max_string", "max_text"):
        if getattr(args, name) < 1:
            raise InputError(f"--{name.replace('_', '-')}: must be at least 1, got {getattr(args, name)}")
    for name in ("request_timeout", "grace", "idle_expiry"):
        if not getattr(args, name) > 0:
            raise InputError(f"--{name.replace('_', '-')}: must be a positive number of seconds")
    tokens = read_tokens(args, environ)
    if not tokens and not is_loopback(args.host) and not args.insecure:
        raise InputError(f"--host {args.host}: binding a non-loopback address without a token lets anyone on "
                         "the network drive the robot; give --token (or --token-file, $WHICHONE_TOKEN), "
                         "or --insecure to do it anyway")
    check_db_path(args.db)
    return ServiceConfig(
        db=str(args.db), host=args.host, port=args.port, llm=args.llm, embeddings=args.embeddings,
        max_options=args.max_options, max_candidates=args.max_candidates,
        request_timeout_s=args.request_timeout, grace_s=args.grace,
        pool=args.pool, idle_expiry_s=args.idle_expiry,
        token_hashes=tuple(sorted({fingerprint(t) for t in tokens})),
        allowed_hosts=tuple(h.strip().lower() for h in args.allowed_host),
        limits=Limits(body_bytes=args.max_body, description_chars=args.max_description,
                      objects=args.max_objects, string_chars=args.max_string, text_chars=args.max_text))


def run_serve(args: argparse.Namespace) -> int:
    from whichone.dialogue.chat import build_engine
    from whichone.service.app import CONFIG_ENV, INSTALL, SUPERVISOR_ENV
    from whichone.service.store import SessionStore

    try:
        import uvicorn
    except ImportError as error:
        raise NotAvailableError(f"the service needs uvicorn ({error}); install with: {INSTALL}") from None
    config = config_from(args, dict(os.environ))
    build_engine(backend_from_spec(args.llm), args.embeddings, max_options=args.max_options,
                 max_candidates=args.max_candidates)  # fail early
    try:
        SessionStore(config.db, config.idle_expiry_s)  # make the table now, once
    except StoreError as error:
        raise InputError(f"--db {args.db}: {error.problem}") from None
    logging.basicConfig(level=logging.WARNING, format="whichone: %(levelname)s %(message)s")
    os.environ[CONFIG_ENV] = json.dumps(config.to_json())
    if args.workers > 1:
        os.environ[SUPERVISOR_ENV] = str(os.getpid())
    auth = f"{len(config.token_hashes)} token(s)" if config.token_hashes else "no token"
    print(f"whichone: serving on http://{args.host}:{args.port} (docs at /docs), sessions in {args.db}, "
          f"{args.workers} process(es) x {args.pool} worker(s), {auth}", flush=True)
    uvicorn.run("whichone.service.app:app_from_environment", factory=True, host=args.host, port=args.port,
                workers=args.workers, log_level="warning", timeout_graceful_shutdown=math.ceil(args.grace))
    return 0
