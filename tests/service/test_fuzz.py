"""Random and mutated requests to every route of a real server: none may get a 5xx, except
a deliberate 503 (deadline or store) with Retry-After, and the connection stays usable."""

from __future__ import annotations

import copy
import json
import os
import random
from collections.abc import Callable
from pathlib import Path
from typing import Any

import httpx

from whichone.scene_io import load_scene, object_to_data
from whichone.service.launch import Served

ROOT = Path(__file__).resolve().parents[2]
SEED = int(os.environ.get("WHICHONE_FUZZ_SEED", "20261215"))  # explicit, and changeable to hunt further
ROUNDS = int(os.environ.get("WHICHONE_FUZZ_ROUNDS", "400"))
TOKEN = "fuzz-token"

WEIRD: list[Any] = [
    None, True, False, 0, -1, 1.5, -0.0, 10 ** 400, -(10 ** 400), 1e308, "", " ", "x" * 5000,
    "\u0000", "\ud7ff\u202e", "\ud800", {"\udfff": 1}, float("inf"), float("-inf"),
    "NaN", "Infinity", [], {}, [[[[[]]]]], {"a": {"b": {"c": {}}}},
    [0, 0], [0, 0, 0, 0], ["a", "b", "c"], "table", "there are 100000 cups", 2 ** 63, -(2 ** 63) - 1,
]
RAW: list[bytes] = [
    b"", b"{", b"[", b"null", b"nan", b"{\"request\": NaN}", b"{\"a\":" * 2000, b"\xff\xfe\x00",
    b"{\"request\": \"a cup\", \"scene\": {\"objects\": [{\"id\": \"c\", \"category\": \"cup\", "
    b"\"position\": [0, " + b"9" * 5000 + b", 0]}]}}",
    b"{\"text\": \"red\", \"turn\": " + b"9" * 5000 + b"}",
    b"[" * 5000 + b"]" * 5000,
]


def valid_bodies() -> list[dict[str, Any]]:
    scene = load_scene(ROOT / "examples" / "four-cups.yaml")
    objects = [object_to_data(o) for o in scene.objects]
    return [
        {"request": "a cup", "scene": {"objects": objects}, "candidates": list(scene.requests[0].targets)},
        {"request": "a cup", "scene": {"objects": objects}},
        {"request": "bring me a cup", "scene": {"description": "There is a red cup and a blue cup."}},
        {"request": "bring me a cup", "scene": {"description": "There are 100000 cups in a row."}},
        {"text": "the red one", "turn": 0},
        {"text": "left", "turn": 1},
    ]


def paths(value: Any, prefix: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    found = [prefix]
    if isinstance(value, dict):
        for key, item in value.items():
            found += paths(item, (*prefix, key))
    elif isinstance(value, list):
        for i, item in enumerate(value):
            found += paths(item, (*prefix, i))
    return found


def mutate(body: Any, rng: random.Random) -> Any:
    body = copy.deepcopy(body)
    for _ in range(rng.randint(1, 3)):
        where = rng.choice(paths(body))
        if not where:
            return copy.deepcopy(rng.choice(WEIRD))
        parent = body
        for step in where[:-1]:
            parent = parent[step]
        last = where[-1]
        roll = rng.random()
        if roll < 0.6:
            parent[last] = copy.deepcopy(rng.choice(WEIRD))
        elif roll < 0.8 and isinstance(parent, dict):
            del parent[last]
        elif isinstance(parent, dict):
            key = rng.choice(["extra", "id", "turn", "max_options", "name", "candidates", "\ud800"])
            parent[key] = copy.deepcopy(rng.choice(WEIRD))
    return body


def test_no_request_gets_a_5xx(start_service: Callable[..., Served]) -> None:
    served = start_service("--token", TOKEN, "--max-body", "200000", token=TOKEN)
    rng = random.Random(SEED)
    bodies = valid_bodies()
    http = served.client(timeout=60.0)
    created = http.post("/sessions", json={**bodies[0], "id": "known"})
    assert created.status_code == 201, created.text
    ids = ["known", "nope", "", "x" * 300, "%00", "..", "known/answers", "ü"]
    routes = [("POST", "/sessions"), ("GET", "/sessions"), ("GET", "/sessions/{id}"),
              ("GET", "/sessions/{id}/question"), ("POST", "/sessions/{id}/answers"),
              ("GET", "/sessions/{id}/actions"), ("GET", "/sessions/{id}/transcript"),
              ("DELETE", "/sessions/{id}"), ("GET", "/health"), ("GET", "/openapi.json"),
              ("PUT", "/sessions"), ("GET", "/nowhere")]
    seen: dict[int, int] = {}
    for round_ in range(ROUNDS):
        method, template = rng.choice(routes)
        path = template.replace("{id}", rng.choice(ids) if rng.random() < 0.8 else "known")
        headers: dict[str, str] = {}
        roll = rng.random()
        if roll < 0.1:
            headers["Authorization"] = rng.choice(["", "Bearer", "Bearer wrong", "Basic eA==",
                                                   "Bearer " + "x" * 9000])
        content: bytes | None = None
        if method in ("POST", "PUT"):
            kind = rng.random()
            if kind < 0.15:
                content = rng.choice(RAW)
            elif kind < 0.9:
                content = json.dumps(mutate(rng.choice(bodies), rng)).encode()
            else:
                content = bytes(rng.getrandbits(8) for _ in range(rng.randint(0, 300)))
            headers["Content-Type"] = rng.choice(["application/json"] * 4 + ["text/plain", ""])
        params = {"limit": rng.choice(["0", "5", "-1", "x", "100000"]),
                  "after": rng.choice(["", "3", "abc", "9" * 40])} if template == "/sessions" and \
            method == "GET" else None
        try:
            reply = http.request(method, path, content=content, headers=headers, params=params)
        except httpx.TransportError as error:
            raise AssertionError(f"round {round_}: {method} {path}: the connection broke ({error})") from None
        seen[reply.status_code] = seen.get(reply.status_code, 0) + 1
        if reply.status_code >= 500:
            sent = content[:300] if content else b""
            assert reply.status_code == 503 and "retry-after" in reply.headers, \
                f"round {round_}: {method} {path} {sent!r}: {reply.status_code} {reply.text}"
        if reply.status_code >= 400 and reply.headers.get("content-type", "").startswith("application/json"):
            assert reply.json().get("detail"), reply.text
    assert http.get("/sessions/known").status_code in (200, 404)  # still serving on the same connection
    assert sum(n for code, n in seen.items() if code < 300) > 10 and sum(
        n for code, n in seen.items() if 400 <= code < 500) > 100, seen
    assert "Traceback" not in served.log.read_text(errors="replace")
