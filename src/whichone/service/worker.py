"""The entry of one worker process: build the engine and store, warm the reader, serve.

The fork server imports this module once, so each worker starts with the library loaded.
"""

from __future__ import annotations

import contextlib
import logging
from multiprocessing.connection import Connection

from whichone.dialogue import sources
from whichone.dialogue.chat import build_engine
from whichone.errors import InputError
from whichone.llm.registry import backend_from_spec
from whichone.service.config import ServiceConfig
from whichone.service.sessions import Sessions
from whichone.service.store import SessionStore
from whichone.service.workers import ignore_interrupts, serve_forever

WARM_DESCRIPTION = "There is a red cup and a blue cup on the table."


def main(conn: Connection, config_data: dict[str, object]) -> None:
    ignore_interrupts()
    logging.basicConfig(level=logging.WARNING, format="whichone worker: %(levelname)s %(message)s")
    config = ServiceConfig.from_json(config_data)
    engine = build_engine(backend_from_spec(config.llm), config.embeddings, max_options=config.max_options,
                          max_candidates=config.max_candidates)
    store = SessionStore(config.db, config.idle_expiry_s, config.busy_timeout_s, prepare=False)
    warm()
    conn.send("ready")
    serve_forever(conn, Sessions(store, engine, config.limits))


def warm() -> None:
    """Load the reader and grounder now, not in the first text-mode request's time."""
    with contextlib.suppress(InputError):  # no text mode in this build: its requests will say so
        sources.from_text(WARM_DESCRIPTION, "a cup", sources.default_reader(), sources.default_grounder())
