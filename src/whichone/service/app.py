"""The HTTP JSON API (FastAPI): create a session, read its question, answer, get the actions.

This process does HTTP only: it checks the Host header, the body size, the bearer token
and the configured limits, then hands each operation to a worker process (`workers.py`)
under the request's deadline and relays the reply. Sessions belong to the token that
made them; any other token finds no such session (404), so ids never leak across owners.
"""

# No `from __future__ import annotations`: FastAPI reads the handlers' annotations at
# runtime, and the FastAPI types are imported inside create_app (an optional extra).
import asyncio
import json
import logging
import math
import os
import re
import signal
from collections.abc import AsyncIterator, Awaitable, Callable, MutableMapping
from contextlib import asynccontextmanager
from typing import Annotated, Any

from whichone.errors import LimitError, NotAvailableError, StoreError
from whichone.service.config import ServiceConfig
from whichone.service.limits import check_encodable
from whichone.service.models import (
    SESSION_ID,
    ActionsView,
    Answer,
    CreateSession,
    QuestionView,
    SessionList,
    SessionView,
)
from whichone.service.store import SessionStore
from whichone.service.workers import Overloaded, WorkerPool

INSTALL = "pip install 'whichone[serve]'"
CONFIG_ENV = "WHICHONE_SERVE_CONFIG"
SUPERVISOR_ENV = "WHICHONE_SERVE_SUPERVISOR"  # the pid of the process that runs --workers N servers
LOG = logging.getLogger("whichone.service")
HEALTH_PROBE_S = 0.15
HEAVY_OBJECTS = 100  # a posted scene of more objects is heavy work, like a description

Scope = MutableMapping[str, Any]
Message = MutableMapping[str, Any]
Receive = Callable[[], Awaitable[Message]]
Send = Callable[[Message], Awaitable[None]]
ASGIApp = Callable[[Scope, Receive, Send], Awaitable[None]]

ERRORS: dict[int | str, dict[str, Any]] = {
    400: {"description": "a bad request (no Host header, or an unreadable one)"},
    401: {"description": "no bearer token, or not one the service was started with"},
    404: {"description": "no such session for this token (another token's sessions are not found)"},
    409: {"description": "the session cannot take this step: it is over, or the turn has passed "
                         "with another answer, or its id is taken by another request"},
    413: {"description": "the body is larger than --max-body bytes (default 1000000)"},
    421: {"description": "the Host header names another server (--allowed-host)"},
    422: {"description": "a field is malformed or beyond a limit; `detail` names the field and limit"},
    502: {"description": "the model server failed: 'model server unreachable' or "
                         "'model server refused the request'"},
    503: {"description": "the request passed its deadline (--request-timeout) or the session store "
                         "cannot write (full, read-only, locked); see Retry-After"},
}


class Guard:
    """ASGI middleware: the Host header and the body size, before any routing or parsing."""

    def __init__(self, app: ASGIApp, config: ServiceConfig) -> None:
        self.app = app
        self.config = config

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = {k.decode("latin-1").lower(): v.decode("latin-1") for k, v in scope["headers"]}
        host = headers.get("host")
        if host is None:
            await _send(send, 400, {"detail": "Host: the header is missing"})
            return
        if not self.config.host_allowed(host):
            await _send(send, 421, {"detail": f"Host: {host[:100]!r} is not this server's name; allow it "
                                              "with --allowed-host"})
            return
        limit = self.config.limits
        try:
            declared = int(headers.get("content-length", "0") or 0)
        except ValueError:
            await _send(send, 400, {"detail": "Content-Length: not a number"})
            return
        try:
            limit.check_body(declared)
        except LimitError as error:
            await _send(send, 413, {"detail": str(error)})
            return
        body, more, size = [], True, 0
        while more:
            message = await receive()
            if message["type"] != "http.request":
                return  # the client went away
            chunk = message.get("body", b"")
            size += len(chunk)
            if size > limit.body_bytes:
                await _send(send, 413, {"detail": f"body: more than the limit of {limit.body_bytes} bytes "
                                                  "(--max-body)"})
                return
            body.append(chunk)
            more = message.get("more_body", False)
        whole = b"".join(body)
        sent = False

        async def replay() -> Message:
            nonlocal sent
            if not sent:
                sent = True
                return {"type": "http.request", "body": whole, "more_body": False}
            return await receive()

        await self.app(scope, replay, send)


async def _send(send: Send, status: int, body: Any) -> None:
    """A JSON answer straight from the middleware (before the app has seen the request)."""
    data = json.dumps(body).encode()
    headers = [(b"content-type", b"application/json"), (b"content-length", str(len(data)).encode())]
    await send({"type": "http.response.start", "status": status, "headers": headers})
    await send({"type": "http.response.body", "body": data})


def _heavy(body: Any) -> bool:
    """Whether a request may hold a worker for long: a description to read, or a scene of
    many objects to plan over (a thousand take seconds; two cups take milliseconds)."""
    scene = body.get("scene") if isinstance(body, dict) else None
    if not isinstance(scene, dict):
        return False
    objects = scene.get("objects")
    return scene.get("description") is not None or (isinstance(objects, list) and len(objects) > HEAVY_OBJECTS)


def _printable(text: str) -> str:
    """Text that encodes as UTF-8 (a field name from the body may hold a lone surrogate)."""
    return text.encode("utf-8", "backslashreplace").decode("utf-8")


def create_app(config: ServiceConfig) -> Any:
    """The FastAPI application (docs at /docs, schema at /openapi.json)."""
    try:
        from fastapi import Depends, FastAPI, Query, Request
        from fastapi.exceptions import RequestValidationError
        from fastapi.responses import JSONResponse, Response
        from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer
    except ImportError as error:
        raise NotAvailableError(f"the service needs FastAPI ({error}); install with: {INSTALL}") from None

    pool = WorkerPool(config, config.pool)
    probe = SessionStore(config.db, config.idle_expiry_s, busy_timeout_s=0.1, prepare=False)
    sweeper = SessionStore(config.db, config.idle_expiry_s, config.busy_timeout_s, prepare=False)
    bearer = HTTPBearer(auto_error=False, description="a token given to `whichone serve` with --token, "
                                                      "--token-file or WHICHONE_TOKEN")
    limits, timeout = config.limits, config.request_timeout_s

    async def sweep_forever() -> None:
        interval = max(1.0, min(300.0, config.idle_expiry_s / 4))
        while True:
            await asyncio.sleep(interval)
            try:
                swept = await asyncio.to_thread(sweeper.sweep)
            except StoreError as error:
                LOG.warning("sweeping expired sessions: %s", error)
                continue
            if swept:
                LOG.info("swept %d expired session(s)", swept)

    async def watch_supervisor(pid: int) -> None:
        """One of --workers N server processes stops when the process that started them is
        gone (kill -9): left behind, it would keep the port and serve on unsupervised."""
        while os.getppid() == pid:
            await asyncio.sleep(1.0)
        LOG.warning("the supervising process %d is gone; stopping", pid)
        os.kill(os.getpid(), signal.SIGTERM)

    @asynccontextmanager
    async def lifespan(_: Any) -> AsyncIterator[None]:
        await pool.start()
        tasks = [asyncio.create_task(sweep_forever())]
        supervisor = os.environ.get(SUPERVISOR_ENV, "")
        if supervisor.isdigit() and int(supervisor) == os.getppid():
            tasks.append(asyncio.create_task(watch_supervisor(int(supervisor))))
        try:
            yield
        finally:
            for task in tasks:
                task.cancel()
            await pool.close()

    app = FastAPI(
        title="whichone",
        description="Find out which object a person means with few questions; clear its blockers; deliver "
                    "it. Every request but /health needs `Authorization: Bearer TOKEN` when the service was "
                    "started with tokens. Errors are JSON `{\"detail\": ...}` naming the field and the limit.",
        version="0.2.0",
        lifespan=lifespan,
        responses=ERRORS,
    )
    app.add_middleware(Guard, config=config)

    @app.exception_handler(RequestValidationError)
    def invalid(_: Request, error: RequestValidationError) -> JSONResponse:
        fields = [_printable(".".join(str(p) for p in e["loc"])) for e in error.errors()]
        problems = [f"{where}: {_printable(e['msg'])}" for where, e in zip(fields, error.errors(), strict=True)]
        return JSONResponse(status_code=422,
                            content={"detail": "; ".join(problems)[:2000], "fields": fields[:50]})

    @app.exception_handler(LimitError)
    def beyond(_: Request, error: LimitError) -> JSONResponse:
        return JSONResponse(status_code=error.status, content={"detail": str(error)})

    class Unauthorized(Exception):
        pass

    @app.exception_handler(Unauthorized)
    def unauthorized(_: Request, error: Unauthorized) -> JSONResponse:
        return JSONResponse(status_code=401, content={"detail": str(error)},
                            headers={"WWW-Authenticate": "Bearer"})

    def owner(credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(bearer)]) -> str:
        token = credentials.credentials if credentials is not None else None
        found = config.owner(token)
        if found is None:
            raise Unauthorized("Authorization: give 'Bearer TOKEN' with a token the service was started with"
                               if token is None else "Authorization: the token is not one of this service's")
        return found

    async def dispatch(op: str, who: str, **args: Any) -> Response:
        session_id = args.get("session_id")
        if session_id is not None and not re.fullmatch(SESSION_ID, session_id):
            # no session was ever made with such an id (and it may not even encode)
            return JSONResponse(status_code=404, content={"detail": f"no session {session_id[:64]!r}"})
        body = args.get("body")
        chosen = session_id if session_id is not None else body.get("id") if isinstance(body, dict) else None
        key = f"{who}/{chosen}" if chosen is not None else None
        try:
            heavy = _heavy(body)
            reply = await pool.call(op, who, args, timeout, key, heavy)
        except Overloaded as error:
            return JSONResponse(status_code=503, headers={"Retry-After": str(math.ceil(timeout))}, content={
                "detail": f"{error}: the request was stopped at its deadline of {timeout:g} s "
                          "(--request-timeout); try again later, or with a smaller scene"})
        except asyncio.CancelledError:
            # Only a shutdown past its grace period cancels a request; answered here, the
            # client learns it may retry (uncaught, the server would send a bare 500).
            return JSONResponse(status_code=503, headers={"Retry-After": "5"}, content={
                "detail": "the service is stopping and this request was not finished; try again"})
        if reply.status == 204:
            return Response(status_code=204)
        return JSONResponse(status_code=reply.status, content=reply.body, headers=reply.headers)

    @app.get("/health", responses={503: {"description": "the store cannot take writes now"}})
    async def health() -> JSONResponse:
        """Whether the service and its store can work; answered without waiting on any request."""
        try:
            store = await asyncio.wait_for(asyncio.to_thread(probe.health), HEALTH_PROBE_S)
        except TimeoutError:
            store = "locked"
        body: dict[str, Any] = {"status": "ok" if store == "ok" else "degraded", "store": store,
                                "workers": {"size": pool.size, "alive": pool.alive, "idle": pool.idle}}
        if not config.token_hashes:  # /health needs no token: where the file lies is for clients that have one
            body["store_path"] = config.db
        return JSONResponse(status_code=200 if store == "ok" else 503, content=body)

    @app.post("/sessions", response_model=SessionView, status_code=201,
              responses={200: {"model": SessionView, "description": "the session of that id, made earlier "
                                                                    "by the same request (a retry)"}})
    async def create_session(body: CreateSession, who: str = Depends(owner)) -> Response:
        """Start a session. A client-chosen `id` is an idempotency key among your own sessions."""
        limits.check_text("request", body.request)
        if body.scene.description is not None:
            limits.check_description(body.scene.description)
        if body.scene.objects is not None:
            limits.check_objects(body.scene.objects)
        for i, candidate in enumerate(body.candidates or []):
            limits.check_string(f"candidates[{i}]", candidate)
        limits.check_count("candidates", len(body.candidates or []))
        data = body.model_dump()  # Python values: an infinite number stays one, for the loader to name
        check_encodable(data, "")
        return await dispatch("create", who, body=data)

    @app.get("/sessions", response_model=SessionList)
    async def list_sessions(limit: int = Query(100, ge=1, le=1000, description="most sessions per page"),
                            after: str | None = Query(None, pattern=r"^[0-9]{1,18}$",
                                                      description="the `next` of the previous page"),
                            who: str = Depends(owner)) -> Response:
        """Your own sessions, oldest first, a page at a time."""
        return await dispatch("list", who, limit=limit, after=after)

    @app.get("/sessions/{session_id}", response_model=SessionView)
    async def get_session(session_id: str, who: str = Depends(owner)) -> Response:
        return await dispatch("get", who, session_id=session_id)

    @app.get("/sessions/{session_id}/question", response_model=QuestionView)
    async def get_question(session_id: str, who: str = Depends(owner)) -> Response:
        return await dispatch("question", who, session_id=session_id)

    @app.post("/sessions/{session_id}/answers", response_model=SessionView)
    async def post_answer(session_id: str, body: Answer, who: str = Depends(owner)) -> Response:
        """Answer the pending question; `turn` makes a retry safe (applied once, same reply)."""
        limits.check_text("text", body.text)
        check_encodable(body.text, "text")
        return await dispatch("answer", who, session_id=session_id, body=body.model_dump())

    @app.get("/sessions/{session_id}/actions", response_model=ActionsView)
    async def get_actions(session_id: str, who: str = Depends(owner)) -> Response:
        return await dispatch("actions", who, session_id=session_id)

    @app.get("/sessions/{session_id}/transcript")
    async def get_transcript(session_id: str, who: str = Depends(owner)) -> Response:
        return await dispatch("transcript", who, session_id=session_id)

    @app.delete("/sessions/{session_id}", status_code=204, response_class=Response)
    async def delete_session(session_id: str, who: str = Depends(owner)) -> Response:
        return await dispatch("delete", who, session_id=session_id)

    return app


def app_from_environment() -> Any:
    """The app for each `--workers` process: its configuration comes in an environment variable."""
    return create_app(ServiceConfig.from_json(json.loads(os.environ[CONFIG_ENV])))
