"""Start `whichone serve` as a child process on 127.0.0.1 and wait until it answers.

For the service's tests and its load benchmark, which drive a real server process.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import httpx

STARTUP_S = 90.0


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


class NotStarted(RuntimeError):
    """The server process exited or did not answer /health in time; the log's tail says why."""


@dataclass
class Served:
    """One `whichone serve` process; `kill()` stops it hard (SIGKILL), `stop()` with SIGTERM."""

    db: Path
    log: Path
    args: tuple[str, ...] = ()
    port: int = field(default_factory=free_port)
    process: subprocess.Popen[bytes] | None = None
    starts: int = 0
    token: str | None = None
    cwd: Path | None = None

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    def client(self, token: str | None = None, timeout: float = 30.0, **kwargs: object) -> httpx.Client:
        chosen = token if token is not None else self.token
        headers = {"Authorization": f"Bearer {chosen}"} if chosen else {}
        return httpx.Client(base_url=self.url, timeout=timeout, headers=headers, **kwargs)  # type: ignore[arg-type]

    def start(self, wait_for_workers: bool = True) -> None:
        command = [sys.executable, "-m", "whichone.cli", "serve", "--host", "127.0.0.1",
                   "--port", str(self.port), "--db", str(self.db), *self.args]
        with self.log.open("ab") as sink:
            self.process = subprocess.Popen(command, stdout=sink, stderr=subprocess.STDOUT, cwd=self.cwd)
        self.starts += 1
        deadline = time.monotonic() + STARTUP_S
        while time.monotonic() < deadline and self.process.poll() is None:
            try:
                health = httpx.get(self.url + "/health", timeout=1.0)
                if health.status_code == 200 and (not wait_for_workers or health.json()["workers"]["idle"] > 0):
                    return
            except httpx.TransportError:
                pass
            time.sleep(0.1)
        self.stop()
        raise NotStarted(f"the service did not start:\n{self.log.read_text(errors='replace')[-3000:]}")

    def kill(self) -> None:
        if self.process is not None:
            os.kill(self.process.pid, signal.SIGKILL)
            self.process.wait(timeout=10)

    def stop(self) -> None:
        if self.process is not None and self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait(timeout=10)
