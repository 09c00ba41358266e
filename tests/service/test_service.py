"""The service as a real process on 127.0.0.1: 50 concurrent sessions through a kill and a
restart, malformed requests, concurrent answers to one session, the OpenAPI docs.

Every loop is bounded by a count and a deadline.
"""

from __future__ import annotations

import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import httpx
import pytest

from whichone.scene_io import load_scene, object_to_data
from whichone.service.launch import Served as Service

ROOT = Path(__file__).resolve().parents[2]

RUN_S = 240.0
MAX_STEPS = 40


def episodes() -> list[tuple[dict[str, Any], str]]:
    """(create body without id, target) for 50 sessions over the example scenes."""
    out = []
    for name in ("plum-pyramid", "four-cups", "book-stack", "snack-table"):
        scene = load_scene(ROOT / "examples" / f"{name}.yaml")
        objects = [object_to_data(o) for o in scene.objects]
        request = scene.requests[0]
        for target in request.targets:
            out.append(({"request": request.text, "scene": {"objects": objects},
                         "candidates": list(request.targets)}, target))
    while len(out) < 50:
        out.append(out[len(out) % 25])
    return out[:50]


class Client:
    """One robot stack driving one session, retrying through the service's restart."""

    def __init__(self, url: str, answered: list[int], lock: threading.Lock) -> None:
        self.http = httpx.Client(base_url=url, timeout=10.0)
        self.answered = answered
        self.lock = lock

    def call(self, method: str, path: str, deadline: float, **kwargs: Any) -> httpx.Response:
        while time.monotonic() < deadline:
            try:
                return self.http.request(method, path, **kwargs)
            except httpx.TransportError:
                time.sleep(0.1)  # the service is down: wait for it to come back
        raise AssertionError(f"{method} {path}: no answer before the deadline")

    def run(self, session_id: str, body: dict[str, Any], target: str, deadline: float) -> dict[str, Any]:
        created = self.call("POST", "/sessions", deadline, json={"id": session_id, **body})
        assert created.status_code in (200, 201), created.text
        for _ in range(MAX_STEPS):
            shown = self.call("GET", f"/sessions/{session_id}", deadline)
            assert shown.status_code == 200, shown.text
            view = shown.json()
            if view["status"] == "done":
                return view
            options = view["question"]["options"]
            label = next(o["label"] for o in options if target in o["members"])
            reply = self.call("POST", f"/sessions/{session_id}/answers", deadline,
                              json={"text": label, "turn": view["turn"]})
            assert reply.status_code in (200, 409), reply.text  # 409: already applied before a restart
            with self.lock:
                self.answered[0] += 1
        raise AssertionError(f"{session_id}: not done after {MAX_STEPS} steps")


def test_fifty_sessions_survive_a_kill_and_restart(service: Service) -> None:
    work = episodes()
    answered, lock = [0], threading.Lock()
    deadline = time.monotonic() + RUN_S
    with ThreadPoolExecutor(max_workers=len(work)) as pool:
        futures = [pool.submit(Client(service.url, answered, lock).run, f"s{i:02d}", body, target, deadline)
                   for i, (body, target) in enumerate(work)]
        while answered[0] < 30 and time.monotonic() < deadline:
            time.sleep(0.02)
        service.kill()
        done_at_kill = sum(f.done() for f in futures)
        time.sleep(0.5)
        service.start()
        views = [f.result(timeout=RUN_S) for f in futures]
    assert service.starts == 2 and done_at_kill < len(work)  # the restart came midway
    for view, (_, target) in zip(views, work, strict=True):
        assert view["delivered"] == target, view
        assert view["actions"][-1] == {**view["actions"][-1], "action": "deliver", "object": target}
    listed = httpx.get(service.url + "/sessions", timeout=10).json()["sessions"]
    assert len(listed) == len(work) and all(s["status"] == "done" for s in listed)
    actions = httpx.get(service.url + "/sessions/s00/actions", timeout=10).json()
    assert actions["delivered"] == work[0][1]


def test_malformed_requests_get_4xx_naming_the_field(shared_service: Service) -> None:
    service = shared_service
    http = httpx.Client(base_url=service.url, timeout=10.0)
    cup = {"id": "c", "category": "cup", "position": [0, 0.4, 0.05]}

    def refused(method: str, path: str, status: int, field: str, **kwargs: Any) -> None:
        response = http.request(method, path, **kwargs)
        assert response.status_code == status, response.text
        assert field in response.json()["detail"], response.text

    refused("POST", "/sessions", 422, "request", json={"scene": {"objects": [cup]}})
    refused("POST", "/sessions", 422, "scene", json={"request": "a cup"})
    refused("POST", "/sessions", 422, "objects[0] (id 'c').position",
            json={"request": "a cup", "scene": {"objects": [{**cup, "position": [0, 1]}]}})
    refused("POST", "/sessions", 422, "max_options",
            json={"request": "a cup", "scene": {"objects": [cup]}, "candidates": ["c"], "max_options": 1})
    refused("POST", "/sessions", 422, "candidates",
            json={"request": "a cup", "scene": {"objects": [cup]}, "candidates": ["nope"]})
    refused("POST", "/sessions", 422, "colour",
            json={"request": "a cup", "scene": {"objects": [cup]}, "colour": "red"})
    refused("POST", "/sessions", 422, "body", content=b"{not json",
            headers={"content-type": "application/json"})
    refused("POST", "/sessions/nope/answers", 404, "nope", json={"text": "red", "turn": 0})
    # limits: each names the field, the size and the flag
    refused("POST", "/sessions", 413, "--max-body",
            json={"request": "a cup", "scene": {"objects": [{**cup, "color": "r" * 10_000_000}]}})
    refused("POST", "/sessions", 422, "scene.objects[0].color: 300 characters, more than the limit of 128",
            json={"request": "a cup", "scene": {"objects": [{**cup, "color": "r" * 300}]}})
    refused("POST", "/sessions", 422, "scene.objects: 1001 objects, more than the limit of 1000",
            json={"request": "a cup", "scene": {"objects": [{**cup, "id": f"c{i}"} for i in range(1001)]}})
    refused("POST", "/sessions", 422, "scene.description: 20001 characters",
            json={"request": "a cup", "scene": {"description": "a" * 20_001}})
    refused("POST", "/sessions", 422, "request: 1001 characters", json={"request": "a" * 1001,
                                                                     "scene": {"objects": [cup]}})
    refused("POST", "/sessions", 422, "y must be within ±1e+06 m, found an integer of 400 digits",
            content=b'{"request": "a cup", "scene": {"objects": [{"id": "c", "category": "cup", '
                    b'"position": [0, ' + b"9" * 400 + b', 0]}]}}',
            headers={"content-type": "application/json"})
    refused("POST", "/sessions", 422, "scene.objects[0].color: holds a character that is not valid Unicode",
            content=b'{"request": "a cup", "scene": {"objects": [{"id": "c", "category": "cup", '
                    b'"position": [0, 0, 0], "color": "\\ud800"}]}}',
            headers={"content-type": "application/json"})
    refused("POST", "/sessions", 422, "x must be a finite number, found inf",
            content=b'{"request": "a cup", "scene": {"objects": [{"id": "c", "category": "cup", '
                    b'"position": [Infinity, 0, 0]}]}}', headers={"content-type": "application/json"})
    refused("GET", "/sessions/%ED%A0%80", 404, "no session")
    refused("POST", "/sessions", 422, "100000 objects",
            json={"request": "a cup", "scene": {"description": "There are 100000 cups in a row."}})
    cups = [cup, {**cup, "id": "d", "position": [0.2, 0.4, 0.05]}]
    created = http.post("/sessions", json={"id": "two", "request": "a cup", "candidates": ["c", "d"],
                                           "scene": {"objects": cups}})
    assert created.status_code == 201, created.text
    refused("POST", "/sessions/two/answers", 422, "text", json={"text": "", "turn": 0})
    refused("POST", "/sessions/two/answers", 422, "turn", json={"text": "left"})  # the turn is required
    refused("POST", "/sessions/two/answers", 409, "turn", json={"text": "left", "turn": 5})
    refused("GET", "/sessions/two/actions", 409, "asking")
    refused("POST", "/sessions", 409, "id", json={"id": "two", "request": "another cup",
                                                  "scene": {"objects": [cup]}, "candidates": ["c"]})
    assert http.delete("/sessions/two").status_code == 204
    refused("GET", "/sessions/two", 404, "two")


def test_concurrent_and_retried_answers_to_one_turn_apply_once(shared_service: Service) -> None:
    service = shared_service
    scene = load_scene(ROOT / "examples" / "plum-pyramid.yaml")
    body = {"id": "busy", "request": "a plum", "candidates": list(scene.requests[0].targets),
            "scene": {"objects": [object_to_data(o) for o in scene.objects]}}
    http = httpx.Client(base_url=service.url, timeout=10.0)
    assert http.post("/sessions", json=body).status_code == 201
    again = http.post("/sessions", json=body)
    assert again.status_code == 200 and again.json()["turn"] == 0  # a retried create is the same session

    def post(_: int) -> httpx.Response:
        with httpx.Client(base_url=service.url, timeout=30.0) as mine:
            return mine.post("/sessions/busy/answers", json={"text": "back row", "turn": 0})

    with ThreadPoolExecutor(max_workers=10) as pool:
        replies = list(pool.map(post, range(10)))
    assert [r.status_code for r in replies] == [200] * 10, [r.text for r in replies]
    views = [r.json() for r in replies]
    assert all(v == views[0] for v in views)  # every retry got the same reply
    view = http.get("/sessions/busy").json()
    assert view["turn"] == 1 and view["candidates_left"] == ["p-b-06", "p-b-07", "p-b-08"]
    assert len(http.get("/sessions/busy/transcript").json()["turns"]) == 1  # applied once
    retried = http.post("/sessions/busy/answers", json={"text": "back row", "turn": 0})
    assert retried.status_code == 200 and retried.headers.get("idempotent-replayed") == "true"
    assert retried.json() == view
    other = http.post("/sessions/busy/answers", json={"text": "front row", "turn": 0})
    assert other.status_code == 409 and "turn 0 was answered 'back row'" in other.json()["detail"]
    assert http.get("/sessions/busy").json()["turn"] == 1


def test_openapi_docs(shared_service: Service) -> None:
    service = shared_service
    schema = httpx.get(service.url + "/openapi.json", timeout=10).json()
    wanted = {"/sessions", "/sessions/{session_id}/answers", "/sessions/{session_id}/actions"}
    assert wanted <= set(schema["paths"])
    answers = schema["paths"]["/sessions/{session_id}/answers"]["post"]
    assert {"401", "404", "409", "413", "421", "422", "502", "503"} <= set(answers["responses"])
    assert "Retry-After" in answers["responses"]["503"]["description"]
    assert "HTTPBearer" in schema["components"]["securitySchemes"]
    assert {"limit", "after"} <= {p["name"] for p in schema["paths"]["/sessions"]["get"]["parameters"]}
    assert "turn" in schema["components"]["schemas"]["Answer"]["required"]
    objects = schema["components"]["schemas"]["SceneInput"]["properties"]["objects"]
    assert "--max-objects" in objects["description"]
    assert httpx.get(service.url + "/docs", timeout=10).status_code == 200


def test_text_mode_session(shared_service: Service) -> None:
    service = shared_service
    scene = load_scene(ROOT / "examples" / "plum-pyramid.yaml")
    created = httpx.post(service.url + "/sessions", timeout=30,
                         json={"request": "bring me a plum", "scene": {"description": scene.description}})
    if created.status_code == 501:
        pytest.skip(f"text mode is not in this build: {created.json()['detail']}")
    assert created.status_code == 201, created.text
    view = created.json()
    assert view["mode"] == "text" and len(view["candidates_left"]) == 14
    answered = httpx.post(f"{service.url}/sessions/{view['id']}/answers", timeout=30,
                          json={"text": "the one on top", "turn": 0}).json()
    assert answered["status"] == "done" and answered["actions"][-1]["action"] == "deliver"


def test_two_server_processes_share_one_database(start_service: Any) -> None:
    served = start_service("--workers", "2", "--pool", "1")
    work = episodes()[:12]
    answered, lock = [0], threading.Lock()
    deadline = time.monotonic() + RUN_S
    with ThreadPoolExecutor(max_workers=len(work)) as pool:
        views = list(pool.map(lambda job: Client(served.url, answered, lock).run(
            f"w{job[0]:02d}", job[1][0], job[1][1], deadline), enumerate(work)))
    assert [v["delivered"] for v in views] == [target for _, target in work]
    listed = httpx.get(served.url + "/sessions", timeout=10).json()["sessions"]
    assert len(listed) == len(work) and all(s["status"] == "done" for s in listed)


def test_none_of_those_brings_back_what_grounding_left_out(shared_service: Service) -> None:
    """Objects mode without candidates: the service grounds the request and keeps what it
    left out, so "none of those" reaches it."""
    objects = [{"id": "coke", "category": "can", "position": [-0.2, 0.4, 0.06], "brand": "coke"},
               {"id": "pepsi", "category": "can", "position": [0.0, 0.4, 0.06], "brand": "pepsi"},
               {"id": "apple", "category": "apple", "position": [0.2, 0.4, 0.04], "color": "red"}]
    created = httpx.post(shared_service.url + "/sessions", timeout=30,
                         json={"request": "a cola", "scene": {"objects": objects}})
    assert created.status_code == 201, created.text
    view = created.json()
    assert view["status"] != "done" and "apple" not in view["candidates_left"]
    answered = httpx.post(f"{shared_service.url}/sessions/{view['id']}/answers", timeout=30,
                          json={"text": "none of those", "turn": view["turn"]}).json()
    assert "apple" in answered["candidates_left"] or answered["actions"][-1]["object"] == "apple"


def test_server_processes_stop_when_their_supervisor_is_killed(start_service: Any) -> None:
    """kill -9 of `serve --workers 2` must not leave its server processes holding the port:
    they stop by themselves, and a restart on the same port and database serves again."""
    served = start_service("--workers", "2", "--pool", "1")
    created = httpx.post(served.url + "/sessions", timeout=30, json={**episodes()[0][0], "id": "kept"})
    assert created.status_code == 201, created.text
    served.kill()
    deadline, answering = time.monotonic() + 30, True
    while answering and time.monotonic() < deadline:
        try:
            httpx.get(served.url + "/health", timeout=1)
            time.sleep(0.2)
        except httpx.TransportError:
            answering = False
    assert not answering, "the server processes kept serving after their supervisor was killed"
    served.start()
    assert served.process is not None and served.process.poll() is None  # the restart holds the port
    assert httpx.get(served.url + "/sessions/kept", timeout=10).status_code == 200
