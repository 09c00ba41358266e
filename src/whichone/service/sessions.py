"""The service's logic over a store and an engine, without HTTP: what a worker process runs.

Every operation takes the caller's owner and returns a `Reply` (status, JSON body,
headers), so it can cross a process boundary; errors become replies here, by kind:
input 4xx, a missing or foreign session 404, a store fault 503, a model-server fault 502
with its category only (the detail goes to the log). Concurrent writers are ordered by
the store's version check: an update that lost the race re-reads and applies again.
"""

from __future__ import annotations

import hashlib
import logging
import uuid
from dataclasses import dataclass, field
from typing import Any

from whichone.dialogue import sources
from whichone.dialogue.engine import Engine
from whichone.dialogue.state import OptionRecord, SessionState
from whichone.dialogue.transcript import transcript
from whichone.errors import (
    BackendConfigError,
    BackendError,
    DescriptionError,
    InputError,
    LimitError,
    NotAvailableError,
    RequestError,
    SceneError,
    SessionError,
    StoreError,
)
from whichone.scene_io import scene_from_data
from whichone.service.limits import Limits
from whichone.service.models import (
    ActionsView,
    Answer,
    CreateSession,
    QuestionView,
    SessionList,
    SessionSummary,
    view,
)
from whichone.service.store import SessionStore, StaleError, Stored

LOG = logging.getLogger("whichone.service")
WRITE_ATTEMPTS = 5
STORE_RETRY_AFTER_S = 5


@dataclass(frozen=True)
class Reply:
    status: int
    body: Any = None
    headers: dict[str, str] = field(default_factory=dict)


def refusal(status: int, detail: str, **headers: str) -> Reply:
    return Reply(status, {"detail": detail}, headers)


class Missing(Exception):
    """No session of that id for this owner (another owner's is just as missing)."""


class Sessions:
    def __init__(self, store: SessionStore, engine: Engine, limits: Limits | None = None) -> None:
        self.store = store
        self.engine = engine
        self.limits = limits or Limits()

    def run(self, op: str, owner: str, args: dict[str, Any]) -> Reply:
        """One operation by name; never raises for anything a client sent."""
        try:
            return getattr(self, f"op_{op}")(owner, **args)  # type: ignore[no-any-return]
        except Missing as missing:
            return refusal(404, f"no session {str(missing)[:64]!r}")
        except StoreError as error:
            LOG.warning("%s", error)
            return refusal(503, str(error), **{"Retry-After": str(STORE_RETRY_AFTER_S)})
        except BackendError as error:
            LOG.warning("model server: %s", error)
            return refusal(502, error.category)
        except InputError as error:
            return refusal(_status(error), str(error))

    # -- reading -----------------------------------------------------------------------------

    def _get(self, owner: str, session_id: str) -> Stored:
        stored = self.store.get(owner, session_id)
        if stored is None:
            raise Missing(session_id)
        return stored

    def _view(self, stored: Stored) -> dict[str, Any]:
        question = self.engine.question(stored.state)
        shown = None
        if question is not None:
            shown = QuestionView(text=stored.state.message, feature=question.feature,
                                 options=[OptionRecord(label=o.label, members=sorted(o.members))
                                          for o in question.options])
        return view(stored.id, stored.state, shown).model_dump(mode="json")

    def op_get(self, owner: str, session_id: str) -> Reply:
        return Reply(200, self._view(self._get(owner, session_id)))

    def op_question(self, owner: str, session_id: str) -> Reply:
        shown = self._view(self._get(owner, session_id))
        if shown["question"] is None:
            return refusal(409, f"session {session_id!r} is {shown['status']}: no question pending")
        return Reply(200, shown["question"])

    def op_actions(self, owner: str, session_id: str) -> Reply:
        state = self._get(owner, session_id).state
        if state.status not in ("done", "nothing_fits"):
            return refusal(409, f"session {session_id!r} is still {state.status}: no actions yet")
        return Reply(200, ActionsView(status=state.status, delivered=state.delivered, actions=state.actions,
                                      message=state.message).model_dump(mode="json"))

    def op_transcript(self, owner: str, session_id: str) -> Reply:
        return Reply(200, transcript(self._get(owner, session_id).state))

    def op_list(self, owner: str, limit: int, after: str | None) -> Reply:
        page = self.store.list(owner, limit, after)
        listed = SessionList(sessions=[SessionSummary(id=s.id, status=s.state.status, request=s.state.request,
                                                      turns=len(s.state.turns), created=s.created,
                                                      updated=s.updated) for s in page.sessions],
                             next=page.next)
        return Reply(200, listed.model_dump(mode="json"))

    def op_delete(self, owner: str, session_id: str) -> Reply:
        if not self.store.delete(owner, session_id):
            raise Missing(session_id)
        return Reply(204)

    # -- writing -----------------------------------------------------------------------------

    def op_create(self, owner: str, body: dict[str, Any]) -> Reply:
        """The new session (201), or the owner's existing one of that id with the same body (200)."""
        request = CreateSession.model_validate(body)
        session_id = request.id or uuid.uuid4().hex
        fingerprint = hashlib.sha256(request.model_dump_json(exclude={"id"}).encode()).hexdigest()
        existing = self.store.get(owner, session_id) if request.id else None
        if existing is None:
            created = self.store.create(owner, session_id, fingerprint, self._start(request))
            if created is not None:
                return Reply(201, self._view(created))
            existing = self._get(owner, session_id)  # made meanwhile by a retry of this request
        if existing.fingerprint != fingerprint:
            raise SessionError(f"id: a session {session_id!r} already exists with another request or scene")
        return Reply(200, self._view(existing))

    def _start(self, body: CreateSession) -> SessionState:
        scene_in = body.scene
        if scene_in.objects is not None:
            data = {"name": scene_in.name, "description": scene_in.description or "objects from perception",
                    "requests": [{"text": body.request, "targets": []}],
                    "objects": scene_in.objects}
            scene = scene_from_data(data, source="scene")
            found = sources.ground_objects(scene, body.request, body.candidates, None)
            return self.engine.start(found.scene, body.request, found.candidates, grounding=found.reason,
                                     max_options=body.max_options, held_back=found.held_back,
                                     unsure=found.unsure)
        if body.candidates is not None:
            raise RequestError("candidates: only for objects mode; in text mode the request is grounded")
        found = sources.from_text(scene_in.description or "", body.request, sources.default_reader(),
                                  sources.default_grounder())
        if len(found.scene.objects) > self.limits.objects:
            raise LimitError("scene.description", f"reads as {len(found.scene.objects)} objects, more than "
                                                  f"the limit of {self.limits.objects} (--max-objects)")
        return self.engine.start(found.scene, body.request, found.candidates, mode="text",
                                 grounding=found.reason, unread=found.unread,
                                 excluded=sorted(found.assumed_features), max_options=body.max_options,
                                 held_back=found.held_back, unsure=found.unsure)

    def op_answer(self, owner: str, session_id: str, body: dict[str, Any]) -> Reply:
        """Apply an answer to the turn it names, once: a retry of that turn gets the same
        reply, another answer to a turn that has passed gets 409."""
        answer = Answer.model_validate(body)
        for _ in range(WRITE_ATTEMPTS):
            stored = self._get(owner, session_id)
            taken = len(stored.state.turns)
            if answer.turn < taken:
                if stored.state.turns[answer.turn].answer == answer.text:
                    return Reply(200, self._view(stored), {"Idempotent-Replayed": "true"})
                given = stored.state.turns[answer.turn].answer
                raise SessionError(f"turn: turn {answer.turn} was answered {given[:100]!r} already, and the "
                                   f"session has taken {taken} answer(s); read its question again")
            if answer.turn > taken:
                raise SessionError(f"turn: the session has taken {taken} answer(s), not {answer.turn}; "
                                   "read its question again")
            state = self.engine.answer(stored.state, answer.text)
            try:
                return Reply(200, self._view(self.store.update(stored, state)))
            except StaleError:
                continue  # another writer got there first: read again
        raise SessionError(f"session {session_id!r} is changing too fast to answer; try again")


def _status(error: InputError) -> int:
    if isinstance(error, LimitError):
        return error.status
    if isinstance(error, SessionError):
        return 409
    if isinstance(error, SceneError | RequestError | DescriptionError | BackendConfigError):
        return 422  # a description the reader refuses (not English, a count past its limit) too
    if isinstance(error, NotAvailableError):
        return 501
    return 400
