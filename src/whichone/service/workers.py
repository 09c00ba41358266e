"""A bounded pool of worker processes that do the service's CPU-heavy work under a deadline.

Reading a description, grounding, preparing the question space and planning are pure
Python: a thread cannot be stopped, and it holds the interpreter the event loop needs.
So they run in separate processes, one request at a time each. A request that passes
its deadline has its process killed and replaced, so its work really stops; the client
gets 503 and the other requests go on. The event loop only waits on pipes, which keeps
`/health` and light requests answering while heavy ones run.

Processes come from a fork server (a clean interpreter with the service preloaded), not
from forking the server itself: its threads and listening socket stay behind.
"""

from __future__ import annotations

import asyncio
import logging
import multiprocessing
import signal
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from multiprocessing.connection import Connection
from multiprocessing.process import BaseProcess
from typing import Any

from whichone.service.config import ServiceConfig
from whichone.service.sessions import Reply, Sessions, refusal

LOG = logging.getLogger("whichone.service")
STARTUP_S = 120.0
AFFINITY_SIZE = 10_000


class Overloaded(Exception):
    """The request could not be done within its deadline (no worker free, or too slow)."""


@dataclass(eq=False)
class Worker:
    process: BaseProcess
    conn: Connection


class WorkerPool:
    """`size` processes; `call` runs one operation on a free one within a deadline."""

    def __init__(self, config: ServiceConfig, size: int) -> None:
        self.config = config
        self.size = size
        self._ctx = multiprocessing.get_context("forkserver")
        self._ctx.set_forkserver_preload(["whichone.service.worker"])
        self._free: list[Worker] = []
        self._heavy = 0  # heavy operations running
        self.heavy_limit = max(1, size - 1)
        self._changed: asyncio.Condition | None = None
        # The worker that last served a session: it has the session's scene and plans cached.
        self._served: OrderedDict[str, Worker] = OrderedDict()
        self._workers: set[Worker] = set()
        self._tasks: set[asyncio.Task[None]] = set()
        self._closing = False

    @property
    def idle(self) -> int:
        return len(self._free)

    @property
    def alive(self) -> int:
        return len(self._workers)

    async def start(self) -> None:
        self._changed = asyncio.Condition()
        for _ in range(self.size):
            self._replace()

    def _replace(self) -> None:
        if self._closing:
            return
        task = asyncio.get_running_loop().create_task(self._spawn_logged())
        self._tasks.add(task)
        task.add_done_callback(self._tasks.discard)

    async def _spawn_logged(self) -> None:
        try:
            await self._spawn()
        except Exception:  # a bug in starting a worker must not shrink the pool silently
            LOG.exception("starting a worker process failed; trying again")
            await asyncio.sleep(1.0)
            self._replace()

    async def _spawn(self) -> None:
        from whichone.service.worker import main

        parent, child = self._ctx.Pipe()
        process = self._ctx.Process(target=main, args=(child, self.config.to_json()), daemon=True)
        await asyncio.to_thread(process.start)
        child.close()
        worker = Worker(process, parent)
        self._workers.add(worker)
        try:
            await asyncio.wait_for(_readable(parent), STARTUP_S)
            ready = parent.recv()
        except (TimeoutError, EOFError, OSError) as error:
            LOG.error("a worker process did not start (%s); starting another", type(error).__name__)
            await self._kill(worker)
            await asyncio.sleep(1.0)
            self._replace()
            return
        if ready != "ready" or self._closing:
            await self._kill(worker)
            return
        await self._release(worker)

    async def _acquire(self, key: str | None, timeout: float, heavy: bool) -> Worker:
        """A free worker, the one that last served `key` when it is free. Heavy work may
        hold all workers but one, which stays for light requests."""
        if self._changed is None:
            raise Overloaded("the service is starting")

        def ready() -> bool:
            return bool(self._free) and (not heavy or self._heavy < self.heavy_limit)

        async with self._changed:
            await asyncio.wait_for(self._changed.wait_for(ready), timeout)
            if heavy:
                self._heavy += 1
            preferred = self._served.get(key) if key is not None else None
            if preferred is not None and preferred in self._free:
                self._free.remove(preferred)
                return preferred
            return self._free.pop()

    async def _release(self, worker: Worker) -> None:
        if self._changed is None:
            return
        async with self._changed:
            self._free.append(worker)
            self._changed.notify_all()

    async def _heavy_done(self) -> None:
        if self._changed is None:
            return
        async with self._changed:
            self._heavy -= 1
            self._changed.notify_all()

    def _remember(self, key: str | None, worker: Worker) -> None:
        if key is None:
            return
        self._served[key] = worker
        self._served.move_to_end(key)
        while len(self._served) > AFFINITY_SIZE:
            self._served.popitem(last=False)

    async def call(self, op: str, owner: str, args: dict[str, Any], timeout: float,
                   key: str | None = None, heavy: bool = False) -> Reply:
        """Run `op` on a worker within `timeout` seconds; `key` (owner and session) keeps a
        session on the worker that has it cached, where that worker is free; `heavy` marks
        work that may take long (reading a description), kept off the last free worker."""
        loop = asyncio.get_running_loop()
        deadline = loop.time() + timeout
        try:
            worker = await self._acquire(key, timeout, heavy)
        except TimeoutError:
            raise Overloaded(f"all {self.size} workers stayed busy") from None
        try:
            return await self._run(worker, op, owner, args, deadline - loop.time(), key)
        finally:
            if heavy:
                await self._heavy_done()

    async def _run(self, worker: Worker, op: str, owner: str, args: dict[str, Any], timeout: float,
                   key: str | None) -> Reply:
        loop = asyncio.get_running_loop()
        deadline = loop.time() + timeout
        try:
            worker.conn.send((op, owner, args))
            await asyncio.wait_for(_readable(worker.conn), max(0.0, deadline - loop.time()))
            reply: Reply = worker.conn.recv()
        except TimeoutError:
            await self._retire(worker)
            raise Overloaded("the work took longer than the deadline") from None
        except (EOFError, OSError) as error:
            await self._retire(worker)
            if self._closing:  # stopped by the shutdown, after the grace period
                return refusal(503, "the service is stopping; try again", **{"Retry-After": "5"})
            LOG.error("a worker process stopped during %s (%s)", op, type(error).__name__)
            return refusal(500, "internal error: a worker process stopped; please report it")
        except asyncio.CancelledError:  # the client went away or the server stops
            await self._retire(worker)
            raise
        if key is None and op == "create" and reply.status in (200, 201) and isinstance(reply.body, dict):
            key = f"{owner}/{reply.body.get('id')}"  # a new session's id is known only now
        self._remember(key, worker)
        await self._release(worker)
        return reply

    async def _retire(self, worker: Worker) -> None:
        await self._kill(worker)
        self._replace()

    async def _kill(self, worker: Worker) -> None:
        self._workers.discard(worker)
        for key in [k for k, w in self._served.items() if w is worker]:
            del self._served[key]
        worker.conn.close()
        if worker.process.is_alive():
            worker.process.kill()
        await asyncio.to_thread(worker.process.join, 5.0)

    async def close(self) -> None:
        self._closing = True
        for task in list(self._tasks):
            task.cancel()
        for worker in list(self._workers):
            await self._kill(worker)


def _readable(conn: Connection) -> asyncio.Future[None]:
    """A future done when `conn` has data (or its other end closed)."""
    loop = asyncio.get_running_loop()
    done: asyncio.Future[None] = loop.create_future()
    fd = conn.fileno()

    def ready() -> None:
        if not done.done():
            done.set_result(None)

    loop.add_reader(fd, ready)
    done.add_done_callback(_remover(loop, fd))
    return done


def _remover(loop: asyncio.AbstractEventLoop, fd: int) -> Callable[[asyncio.Future[None]], None]:
    def remove(_: asyncio.Future[None]) -> None:
        loop.remove_reader(fd)

    return remove


def ignore_interrupts() -> None:
    """Workers leave Ctrl-C and SIGTERM handling to the server, which stops them itself."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def serve_forever(conn: Connection, sessions: Sessions) -> None:
    """A worker's loop: one operation at a time until the server closes the pipe."""
    while True:
        try:
            op, owner, args = conn.recv()
        except (EOFError, OSError):
            return
        try:
            reply = sessions.run(op, owner, args)
        except Exception:  # the process edge: a bug, reported as one, and the worker goes on
            LOG.exception("internal error in %s", op)
            reply = refusal(500, "internal error; please report it")
        try:
            conn.send(reply)
        except (BrokenPipeError, OSError):
            return
