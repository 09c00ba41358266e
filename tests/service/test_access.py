"""Tokens, owners and the Host header against a real server; the start-up refusals of the CLI."""

from __future__ import annotations

import argparse
import sqlite3
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import httpx
import pytest

from whichone.errors import InputError
from whichone.service.commands import add_serve_parser, config_from
from whichone.service.config import fingerprint
from whichone.service.launch import Served

ROOT = Path(__file__).resolve().parents[2]
CUPS = [{"id": "c", "category": "cup", "position": [0, 0.4, 0.05], "color": "red"},
        {"id": "d", "category": "cup", "position": [0.2, 0.4, 0.05], "color": "blue"}]


def body(session_id: str | None = None, request: str = "a cup") -> dict[str, object]:
    out: dict[str, object] = {"request": request, "scene": {"objects": CUPS}, "candidates": ["c", "d"]}
    if session_id is not None:
        out["id"] = session_id
    return out


def test_tokens_owners_and_hosts(start_service: Callable[..., Served]) -> None:
    served = start_service("--token", "alpha", "--token", "beta", "--allowed-host", "robot.lan")
    anonymous, wrong = served.client(), served.client(token="gamma")
    alpha, beta = served.client(token="alpha"), served.client(token="beta")

    refused = anonymous.get("/sessions")
    assert refused.status_code == 401 and refused.headers["www-authenticate"] == "Bearer"
    assert "Authorization" in refused.json()["detail"]
    assert wrong.post("/sessions", json=body("mine")).status_code == 401
    health = anonymous.get("/health")
    assert health.status_code == 200 and health.json()["store"] == "ok"  # health needs no token
    assert "store_path" not in health.json() and str(served.db) not in health.text  # nor where its file is

    assert alpha.post("/sessions", json=body("mine")).status_code == 201
    assert alpha.post("/sessions", json=body("mine")).status_code == 200  # the id is an idempotency key
    # beta's "mine" is its own session, even with another body; alpha's stays out of reach
    for path in ("/sessions/mine", "/sessions/mine/question", "/sessions/mine/transcript"):
        assert beta.get(path).status_code == 404, path
    assert beta.post("/sessions/mine/answers", json={"text": "red", "turn": 0}).status_code == 404
    assert beta.delete("/sessions/mine").status_code == 404
    assert beta.post("/sessions", json=body("mine", "the cup")).status_code == 201
    assert alpha.get("/sessions/mine").json()["request"] == "a cup"
    assert beta.get("/sessions/mine").json()["request"] == "the cup"

    for i in range(4):
        assert alpha.post("/sessions", json=body(f"more{i}")).status_code == 201
    pages, after = [], None
    for _ in range(10):
        page = alpha.get("/sessions", params={"limit": 2, **({"after": after} if after else {})}).json()
        pages.append([s["id"] for s in page["sessions"]])
        after = page["next"]
        if after is None:
            break
    assert pages == [["mine", "more0"], ["more1", "more2"], ["more3"]]
    assert [s["id"] for s in beta.get("/sessions").json()["sessions"]] == ["mine"]

    # The Host header: the bound name, loopback names, --allowed-host; nothing else.
    foreign = httpx.get(served.url + "/sessions", headers={"Host": "rebound.example"}, timeout=10)
    assert foreign.status_code == 421 and "rebound.example" in foreign.json()["detail"]
    for host in ("localhost:1", "robot.lan:8000", "ROBOT.lan"):
        assert httpx.get(served.url + "/health", headers={"Host": host}, timeout=10).status_code == 200, host
    assert httpx.get(served.url + "/health", headers={"Host": "other.lan"}, timeout=10).status_code == 421


def test_idle_sessions_expire_and_are_swept(start_service: Callable[..., Served]) -> None:
    served = start_service("--idle-expiry", "1")
    http = served.client()
    assert http.post("/sessions", json=body("brief")).status_code == 201
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline:
        time.sleep(0.5)
        with sqlite3.connect(served.db) as db:
            rows = db.execute("SELECT COUNT(*) FROM owned_sessions").fetchone()[0]
        if rows == 0:
            break
    assert rows == 0  # swept from the file
    assert http.get("/sessions/brief").status_code == 404


def parse(*argv: str) -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    add_serve_parser(parser.add_subparsers())
    return parser.parse_args(["serve", *argv])


def test_tokens_come_from_flags_files_and_the_environment(tmp_path: Path) -> None:
    tokens = tmp_path / "tokens"
    tokens.write_text("# robot arms\nfile-one\n\nfile-two\n")
    config = config_from(parse("--db", str(tmp_path / "s.db"), "--token", "flag", "--token-file", str(tokens)),
                         {"WHICHONE_TOKEN": "env"})
    assert set(config.token_hashes) == {fingerprint(t) for t in ("flag", "file-one", "file-two", "env")}
    assert config.owner("file-two") == fingerprint("file-two")[:32] and config.owner("nope") is None
    with pytest.raises(InputError, match=r"--token-file .*missing"):
        config_from(parse("--db", str(tmp_path / "s.db"), "--token-file", str(tmp_path / "missing")), {})


def serve_exit(*argv: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "whichone.cli", "serve", *argv], capture_output=True,
                          text=True, timeout=60, cwd=ROOT)


def test_unsafe_or_unusable_starts_are_refused_with_exit_2(tmp_path: Path) -> None:
    open_bind = serve_exit("--host", "0.0.0.0", "--db", str(tmp_path / "s.db"))
    assert open_bind.returncode == 2 and "--insecure" in open_bind.stderr, open_bind.stderr
    missing = tmp_path / "no-such-folder" / "s.db"
    bad_db = serve_exit("--db", str(missing))
    assert bad_db.returncode == 2 and str(missing) in bad_db.stderr, bad_db.stderr
    assert "internal error" not in bad_db.stderr
    folder = serve_exit("--db", str(tmp_path))
    assert folder.returncode == 2 and "is a folder" in folder.stderr, folder.stderr


def test_host_names_a_wildcard_bind_accepts() -> None:
    from whichone.service.config import ServiceConfig

    open_bind = ServiceConfig(db="s.db", host="0.0.0.0")
    assert open_bind.host_allowed("robot.lan:8000") and open_bind.host_allowed("10.0.0.5")
    listed = ServiceConfig(db="s.db", host="0.0.0.0", allowed_hosts=("robot.lan",))
    assert listed.host_allowed("robot.lan:8000") and listed.host_allowed("localhost:8000")
    assert not listed.host_allowed("rebound.example") and not listed.host_allowed("10.0.0.5")
    loopback = ServiceConfig(db="s.db", host="127.0.0.1")
    assert loopback.host_allowed("[::1]:8000") and not loopback.host_allowed("127.0.0.1.rebound.example")
