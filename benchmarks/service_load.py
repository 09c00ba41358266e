"""Throughput of `whichone serve`: sessions per second and request latency under load.

    python benchmarks/service_load.py [--clients 50 200] [--workers 1 2] [--pool 2] [--duration 15]
                                      [--heavy 0 3]

For each number of server processes (`--workers`) it starts a server on 127.0.0.1 with a
fresh database, then for each number of concurrent clients runs robot stacks that each
drive whole sessions (create, answer each question with the target's option until
delivered) on the example scenes in objects mode. Traffic goes only to 127.0.0.1 and is
bounded: a run stops after `--duration` seconds or `--max-sessions` sessions. Prints
sessions/s, requests/s, p50/p99 request latency, errors (non-2xx/409 replies) and the
CPU the load generator itself used (it shares the machine with the server). `--heavy K`
adds K clients that post 4,000-character descriptions (text mode) the whole time; the
figures stay those of the light sessions, to show what heavy work costs them.
A benchmark, not a test: the figures depend on the machine and what else runs on it.
"""

from __future__ import annotations

import argparse
import asyncio
import statistics
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import httpx
from rich.console import Console
from rich.table import Table

from whichone.scene_io import load_scene, object_to_data
from whichone.service.launch import Served

ROOT = Path(__file__).resolve().parents[1]
SCENES = ("plum-pyramid", "four-cups", "book-stack", "snack-table")
MAX_STEPS = 40


@dataclass
class Tally:
    latencies: list[float] = field(default_factory=list)
    sessions: int = 0
    wrong: int = 0
    errors: dict[int, int] = field(default_factory=dict)
    transport: dict[str, int] = field(default_factory=dict)


def episodes() -> list[tuple[dict[str, Any], str]]:
    out = []
    for name in SCENES:
        scene = load_scene(ROOT / "examples" / f"{name}.yaml")
        objects = [object_to_data(o) for o in scene.objects]
        request = scene.requests[0]
        for target in request.targets:
            out.append(({"request": request.text, "scene": {"objects": objects},
                         "candidates": list(request.targets)}, target))
    return out


async def timed(http: httpx.AsyncClient, tally: Tally, method: str, path: str,
                **kwargs: Any) -> httpx.Response | None:
    started = time.perf_counter()
    try:
        reply = await http.request(method, path, **kwargs)
    except httpx.TransportError as error:  # e.g. a keep-alive connection the server had just closed
        name = type(error).__name__
        tally.transport[name] = tally.transport.get(name, 0) + 1
        return None
    tally.latencies.append(time.perf_counter() - started)
    if reply.status_code >= 300 and reply.status_code != 409:
        tally.errors[reply.status_code] = tally.errors.get(reply.status_code, 0) + 1
    return reply


async def robot(http: httpx.AsyncClient, tally: Tally, work: list[tuple[dict[str, Any], str]], start: int,
                stop_at: float, budget: list[int]) -> None:
    i = start
    while time.monotonic() < stop_at and budget[0] > 0:
        budget[0] -= 1
        body, target = work[i % len(work)]
        i += 7
        created = await timed(http, tally, "POST", "/sessions", json=body)
        if created is None or created.status_code != 201:
            continue
        view = created.json()
        for _ in range(MAX_STEPS):
            if view["status"] != "asking" or time.monotonic() > stop_at + 30:
                break
            label = next(o["label"] for o in view["question"]["options"] if target in o["members"])
            reply = await timed(http, tally, "POST", f"/sessions/{view['id']}/answers",
                                json={"text": label, "turn": view["turn"]})
            if reply is None or reply.status_code != 200:
                break
            view = reply.json()
        if view["status"] == "done":
            tally.sessions += 1
            tally.wrong += view["delivered"] != target


async def heavy(http: httpx.AsyncClient, tally: Tally, stop_at: float) -> None:
    body = {"request": "bring me a cup", "scene": {"description": long_description(4_000)}}
    while time.monotonic() < stop_at:
        reply = await timed(http, tally, "POST", "/sessions", json=body)
        if reply is None:
            await asyncio.sleep(0.1)


def long_description(chars: int) -> str:
    colours, things = ("red", "blue", "green", "yellow"), ("cup", "plate", "bowl", "book", "box")
    parts: list[str] = []
    while sum(len(p) + 1 for p in parts) < chars:
        i = len(parts)
        parts.append(f"There is a {colours[i % 4]} {things[(i // 4) % 5]} on the table.")
    return " ".join(parts)[:chars]


async def load(url: str, clients: int, duration: float, max_sessions: int,
               heavy_clients: int = 0) -> tuple[Tally, float]:
    tally, work, ignored = Tally(), episodes(), Tally()
    size = clients + heavy_clients
    limits = httpx.Limits(max_connections=size, max_keepalive_connections=size)
    async with httpx.AsyncClient(base_url=url, timeout=120.0, limits=limits) as http:
        started = time.monotonic()
        budget = [max_sessions]
        await asyncio.gather(*(robot(http, tally, work, c, started + duration, budget) for c in range(clients)),
                             *(heavy(http, ignored, started + duration) for _ in range(heavy_clients)))
        return tally, time.monotonic() - started


def percentile(values: list[float], q: float) -> float:
    if not values:
        return float("nan")
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--clients", type=int, nargs="+", default=[50, 200])
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--pool", type=int, default=2, help="worker processes per server process")
    parser.add_argument("--duration", type=float, default=15.0, help="seconds per run (default 15)")
    parser.add_argument("--max-sessions", type=int, default=3000, help="sessions per run at most")
    parser.add_argument("--heavy", type=int, nargs="+", default=[0],
                        help="clients posting 4,000-character descriptions alongside (default 0)")
    args = parser.parse_args()

    table = Table(title=f"whichone serve on 127.0.0.1, objects mode, {args.duration:g} s per run, "
                        f"pool {args.pool} per process")
    for column in ("processes", "clients", "heavy", "sessions", "sessions/s", "requests/s", "p50 ms", "p99 ms",
                   "errors", "wrong", "client CPU"):
        table.add_column(column, justify="right")
    with tempfile.TemporaryDirectory() as folder:
        for workers in args.workers:
            served = Served(Path(folder) / f"w{workers}.db", Path(folder) / f"w{workers}.log",
                            ("--workers", str(workers), "--pool", str(args.pool)), cwd=ROOT)
            served.start()
            try:
                for clients, heavy_clients in [(c, h) for c in args.clients for h in args.heavy]:
                    cpu = time.process_time()
                    tally, took = asyncio.run(load(served.url, clients, args.duration, args.max_sessions,
                                                   heavy_clients))
                    cpu = time.process_time() - cpu
                    table.add_row(str(workers), str(clients), str(heavy_clients), str(tally.sessions),
                                  f"{tally.sessions / took:.1f}",
                                  f"{len(tally.latencies) / took:.1f}",
                                  f"{1000 * statistics.median(tally.latencies):.0f}",
                                  f"{1000 * percentile(tally.latencies, 0.99):.0f}",
                                  ", ".join([f"{n}x{code}" for code, n in sorted(tally.errors.items())]
                                            + [f"{n}x{name}" for name, n in sorted(tally.transport.items())])
                                  or "0",
                                  str(tally.wrong), f"{100 * cpu / took:.0f}%")
            finally:
                served.stop()
    Console(width=130).print(table)


if __name__ == "__main__":
    main()
