"""Heavy requests against a real server: each ends within its deadline (a plan or a 503),
/health stays quick meanwhile, and SIGTERM during one exits within the grace period."""

from __future__ import annotations

import signal
import threading
import time
from collections.abc import Callable

import httpx

from whichone.service.launch import Served

COLOURS = ("red", "blue", "green", "yellow", "white", "black")
THINGS = ("cup", "plate", "bowl", "book", "apple", "box")
HEALTH_LIMIT_S = 0.2
SLACK_S = 2.0  # transport and scheduling on a busy 2-core machine


def long_description(chars: int) -> str:
    """About `chars` characters naming many objects, a few of each kind."""
    parts: list[str] = []
    i = 0
    while sum(len(p) + 1 for p in parts) < chars:
        parts.append(f"There is a {COLOURS[i % 6]} {THINGS[(i // 6) % 6]} on the table.")
        i += 1
    return " ".join(parts)[:chars]


class HealthWatch:
    """Polls /health on its own connection until stopped; keeps the slowest answer."""

    def __init__(self, url: str) -> None:
        self.url = url
        self.times: list[float] = []
        self.codes: list[int] = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        with httpx.Client(base_url=self.url, timeout=5.0) as http:
            while not self._stop.is_set():
                started = time.perf_counter()
                self.codes.append(http.get("/health").status_code)
                self.times.append(time.perf_counter() - started)
                self._stop.wait(0.05)

    def __enter__(self) -> HealthWatch:
        self._thread.start()
        return self

    def __exit__(self, *_: object) -> None:
        self._stop.set()
        self._thread.join(timeout=10)


def test_long_descriptions_answer_within_the_deadline_while_health_stays_quick(
    start_service: Callable[..., Served],
) -> None:
    deadline_s = 6.0
    served = start_service("--request-timeout", str(deadline_s))
    http = served.client(timeout=60.0)
    with HealthWatch(served.url) as watch:
        for chars in (8_000, 20_000):
            started = time.perf_counter()
            reply = http.post("/sessions", json={"request": "bring me a cup",
                                                 "scene": {"description": long_description(chars)}})
            took = time.perf_counter() - started
            print(f"{chars} characters: {reply.status_code} in {took:.2f} s")
            assert reply.status_code in (201, 503), reply.text
            assert took < deadline_s + SLACK_S, (chars, took)
            if reply.status_code == 201:
                assert reply.json()["question"] is not None  # a plan: its first question
            else:
                assert reply.headers["retry-after"] and "deadline" in reply.json()["detail"]
        # a light request still works after the heavy ones
        assert http.get("/sessions").status_code == 200
    print(f"health: {len(watch.times)} checks, slowest {1000 * max(watch.times):.0f} ms")
    assert len(watch.times) > 10 and set(watch.codes) == {200}
    assert max(watch.times) < HEALTH_LIMIT_S, sorted(watch.times)[-5:]


def test_work_past_the_deadline_is_stopped_with_503(start_service: Callable[..., Served]) -> None:
    served = start_service("--request-timeout", "0.5", "--pool", "1")
    http = served.client(timeout=30.0)
    started = time.perf_counter()
    reply = http.post("/sessions", json={"request": "bring me a cup",
                                         "scene": {"description": long_description(20_000)}})
    assert reply.status_code == 503, reply.text
    assert reply.headers["retry-after"] == "1"
    assert "deadline of 0.5 s (--request-timeout)" in reply.json()["detail"]
    assert time.perf_counter() - started < 0.5 + SLACK_S
    # The worker was replaced: a light request succeeds once it is up.
    for _ in range(100):
        small = http.post("/sessions", json={"request": "a cup",
                                             "scene": {"description": "There is a red cup."}})
        if small.status_code != 503:
            break
        time.sleep(0.2)
    assert small.status_code == 201, small.text


def test_sigterm_during_a_long_request_exits_within_the_grace_period(
    start_service: Callable[..., Served],
) -> None:
    grace_s = 1.0
    served = start_service("--grace", str(grace_s), "--request-timeout", "60")
    outcome: list[object] = []

    def post() -> None:
        try:
            with served.client(timeout=60.0) as http:
                heavy = {"request": "bring me a cup", "scene": {"description": long_description(20_000)}}
                outcome.append(http.post("/sessions", json=heavy).status_code)
        except httpx.TransportError as error:
            outcome.append(error)

    poster = threading.Thread(target=post)
    poster.start()
    time.sleep(0.5)  # the request is in flight
    assert served.process is not None
    served.process.send_signal(signal.SIGTERM)
    started = time.perf_counter()
    served.process.wait(timeout=grace_s + 15)
    took = time.perf_counter() - started
    print(f"SIGTERM to exit: {took:.2f} s (grace {grace_s:g} s); the client saw {outcome}")
    poster.join(timeout=30)
    assert took < grace_s + SLACK_S + 1.0, took
    assert outcome  # the client got an answer or a closed connection, not a hang
    assert not isinstance(outcome[0], int) or outcome[0] in (201, 503), outcome


def test_light_sessions_go_on_while_heavy_descriptions_are_read(start_service: Callable[..., Served]) -> None:
    """Heavy work may hold all workers but one: three long descriptions at once leave a
    worker for the light requests (objects mode), which finish while the heavy ones run."""
    served = start_service("--pool", "2", "--request-timeout", "20")
    heavy_done: list[float] = []

    def heavy() -> None:
        with served.client(timeout=60.0) as http:
            http.post("/sessions", json={"request": "bring me a cup",
                                         "scene": {"description": long_description(20_000)}})
            heavy_done.append(time.perf_counter())

    cups = [{"id": "c", "category": "cup", "position": [0, 0.4, 0.05], "color": "red"},
            {"id": "d", "category": "cup", "position": [0.2, 0.4, 0.05], "color": "blue"}]
    posters = [threading.Thread(target=heavy) for _ in range(3)]
    for poster in posters:
        poster.start()
    time.sleep(0.3)  # the heavy ones hold their workers
    light_done = []
    with served.client(timeout=60.0) as http:
        for i in range(5):
            created = http.post("/sessions", json={"id": f"light{i}", "request": "a cup",
                                                   "scene": {"objects": cups}, "candidates": ["c", "d"]})
            assert created.status_code == 201, created.text
            answered = http.post(f"/sessions/light{i}/answers", json={"text": "red", "turn": 0})
            assert answered.status_code == 200 and answered.json()["delivered"] == "c", answered.text
            light_done.append(time.perf_counter())
    for poster in posters:
        poster.join(timeout=120)
    assert len(heavy_done) == 3
    assert max(light_done) < min(heavy_done)  # the light sessions waited for none of the heavy work


def many_objects(n: int) -> list[dict[str, object]]:
    """`n` cups and bowls of a few colours at scattered places: seconds of planning."""
    return [{"id": f"o{i}", "category": THINGS[i % 3], "color": COLOURS[(i * 7) % 6],
             "position": [(i * 37 % 101) / 100, (i * 53 % 97) / 100, 0.1 * (i % 3)], "size": (i * 31 % 89) / 89}
            for i in range(n)]


def test_light_sessions_go_on_while_large_posted_scenes_are_planned(
    start_service: Callable[..., Served],
) -> None:
    """A posted scene of many objects is heavy work too: two at once leave a worker for the
    light requests, which finish while the large ones are still being planned."""
    served = start_service("--pool", "2", "--request-timeout", "20")
    heavy_done: list[float] = []

    def heavy() -> None:
        with served.client(timeout=60.0) as http:
            http.post("/sessions", json={"request": "a cup", "max_options": 8,
                                         "scene": {"objects": many_objects(1000)}})
            heavy_done.append(time.perf_counter())

    cups = [{"id": "c", "category": "cup", "position": [0, 0.4, 0.05], "color": "red"},
            {"id": "d", "category": "cup", "position": [0.2, 0.4, 0.05], "color": "blue"}]
    posters = [threading.Thread(target=heavy) for _ in range(2)]
    for poster in posters:
        poster.start()
    time.sleep(0.5)  # the large scenes are posted and being planned
    light_done = []
    with served.client(timeout=60.0) as http:
        for i in range(3):
            created = http.post("/sessions", json={"id": f"light{i}", "request": "a cup",
                                                   "scene": {"objects": cups}, "candidates": ["c", "d"]})
            assert created.status_code == 201, created.text
            light_done.append(time.perf_counter())
    for poster in posters:
        poster.join(timeout=120)
    assert len(heavy_done) == 2
    assert max(light_done) < min(heavy_done)
