"""The HTTP JSON API (FastAPI): create a session, read its question, answer, get the actions.

Handlers are plain functions run in FastAPI's thread pool. Every change to a session is
read-modify-write under a per-session lock, and the store's version check refuses a
write that another process made stale (it is then retried), so concurrent requests to
one session are applied one after another. An answer may carry the turn it replies to;
a retried answer whose turn has passed is refused with 409 rather than applied twice.
"""

# No `from __future__ import annotations`: FastAPI reads the handlers' annotations at
# runtime, and the FastAPI types are imported inside create_app (an optional extra).
import hashlib
import threading
import uuid
from typing import Any

from whichone.dialogue import sources
from whichone.dialogue.engine import Engine
from whichone.dialogue.state import OptionRecord, SessionState
from whichone.dialogue.transcript import transcript
from whichone.errors import (
    BackendConfigError,
    InputError,
    NotAvailableError,
    RequestError,
    SceneError,
    SessionError,
)
from whichone.scene_io import scene_from_data
from whichone.service.models import (
    ActionsView,
    Answer,
    CreateSession,
    QuestionView,
    SessionSummary,
    SessionView,
    view,
)
from whichone.service.store import SessionStore, StaleError, Stored

WRITE_ATTEMPTS = 5
INSTALL = "pip install 'whichone[serve]'"


class Sessions:
    """The service's logic over a store and an engine, without HTTP."""

    def __init__(self, store: SessionStore, engine: Engine) -> None:
        self.store = store
        self.engine = engine
        self._locks: dict[str, threading.Lock] = {}
        self._guard = threading.Lock()

    def lock(self, session_id: str) -> threading.Lock:
        with self._guard:
            return self._locks.setdefault(session_id, threading.Lock())

    def view(self, stored: Stored) -> SessionView:
        question = self.engine.question(stored.state)
        shown = None
        if question is not None:
            shown = QuestionView(text=stored.state.message, feature=question.feature,
                                 options=[OptionRecord(label=o.label, members=sorted(o.members))
                                          for o in question.options])
        return view(stored.id, stored.state, shown)

    def get(self, session_id: str) -> Stored:
        stored = self.store.get(session_id)
        if stored is None:
            raise LookupError(session_id)
        return stored

    def create(self, body: CreateSession) -> tuple[Stored, bool]:
        """The new session (True), or the existing one of that id with the same body (False)."""
        session_id = body.id or uuid.uuid4().hex
        fingerprint = hashlib.sha256(body.model_dump_json(exclude={"id"}).encode()).hexdigest()
        with self.lock(session_id):
            existing = self.store.get(session_id)
            if existing is None:
                created = self.store.create(session_id, fingerprint, self._start(body))
                if created is not None:
                    return created, True
                existing = self.get(session_id)
        if existing.fingerprint != fingerprint:
            raise SessionError(f"id: a session {session_id!r} already exists with another request or scene")
        return existing, False

    def _start(self, body: CreateSession) -> SessionState:
        scene_in = body.scene
        if scene_in.objects is not None:
            data = {"name": scene_in.name, "description": scene_in.description or "objects from perception",
                    "requests": [{"text": body.request, "targets": []}],
                    "objects": scene_in.objects}
            scene = scene_from_data(data, source="scene")
            found = sources.from_objects(scene, body.request, body.candidates, None)
            return self.engine.start(found.scene, body.request, found.candidates, grounding=found.reason,
                                     max_options=body.max_options)
        if body.candidates is not None:
            raise RequestError("candidates: only for objects mode; in text mode the request is grounded")
        found = sources.from_text(scene_in.description or "", body.request, sources.default_reader(),
                                  sources.default_grounder())
        return self.engine.start(found.scene, body.request, found.candidates, mode="text",
                                 grounding=found.reason, unread=found.unread,
                                 excluded=sorted(found.assumed_features), max_options=body.max_options)

    def answer(self, session_id: str, body: Answer) -> Stored:
        with self.lock(session_id):
            for _ in range(WRITE_ATTEMPTS):
                stored = self.get(session_id)
                if body.turn is not None and body.turn != len(stored.state.turns):
                    raise SessionError(f"turn: the session has taken {len(stored.state.turns)} answer(s), "
                                       f"not {body.turn}; read its question again")
                state = self.engine.answer(stored.state, body.text)
                try:
                    return self.store.update(stored, state)
                except StaleError:
                    continue  # another process wrote first: read again and re-apply
        raise SessionError(f"session {session_id!r} is changing too fast to answer; try again")


def create_app(store: SessionStore, engine: Engine | None = None) -> Any:
    """The FastAPI application (docs at /docs, schema at /openapi.json)."""
    try:
        from fastapi import FastAPI, HTTPException, Request, Response
        from fastapi.exceptions import RequestValidationError
        from fastapi.responses import JSONResponse
    except ImportError as error:
        raise NotAvailableError(f"the service needs FastAPI ({error}); install with: {INSTALL}") from None

    sessions = Sessions(store, engine or Engine())
    app = FastAPI(
        title="whichone",
        description="Find out which object a person means with few questions; clear its blockers; deliver it.",
        version="0.1.0",
    )

    @app.exception_handler(RequestValidationError)
    def invalid(_: Request, error: RequestValidationError) -> JSONResponse:
        problems = [f"{'.'.join(str(p) for p in e['loc'])}: {e['msg']}" for e in error.errors()]
        fields = [".".join(str(p) for p in e["loc"]) for e in error.errors()]
        return JSONResponse(status_code=422, content={"detail": "; ".join(problems), "fields": fields})

    @app.exception_handler(InputError)
    def refused(_: Request, error: InputError) -> JSONResponse:
        status = 400
        if isinstance(error, SessionError):
            status = 409
        elif isinstance(error, SceneError | RequestError | BackendConfigError):
            status = 422
        elif isinstance(error, NotAvailableError):
            status = 501
        return JSONResponse(status_code=status, content={"detail": str(error)})

    def found(session_id: str) -> Stored:
        try:
            return sessions.get(session_id)
        except LookupError:
            raise HTTPException(404, f"no session {session_id!r}") from None

    @app.get("/health")
    def health() -> dict[str, str]:
        return {"status": "ok"}

    @app.post("/sessions", response_model=SessionView, status_code=201)
    def create_session(body: CreateSession, response: Response) -> SessionView:
        stored, new = sessions.create(body)
        if not new:
            response.status_code = 200
        return sessions.view(stored)

    @app.get("/sessions", response_model=list[SessionSummary])
    def list_sessions() -> list[SessionSummary]:
        return [SessionSummary(id=s.id, status=s.state.status, request=s.state.request,
                               turns=len(s.state.turns), created=s.created, updated=s.updated)
                for s in store.list()]

    @app.get("/sessions/{session_id}", response_model=SessionView)
    def get_session(session_id: str) -> SessionView:
        return sessions.view(found(session_id))

    @app.get("/sessions/{session_id}/question", response_model=QuestionView)
    def get_question(session_id: str) -> QuestionView:
        shown = sessions.view(found(session_id))
        if shown.question is None:
            raise HTTPException(409, f"session {session_id!r} is {shown.status}: no question pending")
        return shown.question

    @app.post("/sessions/{session_id}/answers", response_model=SessionView)
    def post_answer(session_id: str, body: Answer) -> SessionView:
        found(session_id)
        return sessions.view(sessions.answer(session_id, body))

    @app.get("/sessions/{session_id}/actions", response_model=ActionsView)
    def get_actions(session_id: str) -> ActionsView:
        state = found(session_id).state
        if state.status not in ("done", "nothing_fits"):
            raise HTTPException(409, f"session {session_id!r} is still {state.status}: no actions yet")
        return ActionsView(status=state.status, delivered=state.delivered, actions=state.actions,
                           message=state.message)

    @app.get("/sessions/{session_id}/transcript")
    def get_transcript(session_id: str) -> dict[str, Any]:
        return transcript(found(session_id).state)

    @app.delete("/sessions/{session_id}", status_code=204, response_class=Response)
    def delete_session(session_id: str) -> None:
        if not store.delete(session_id):
            raise HTTPException(404, f"no session {session_id!r}")

    return app
