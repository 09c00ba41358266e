"""The OpenAI-compatible client against small real HTTP servers (stdlib, in a thread).

These pin down the request format, the response-format fallback and the error paths
deterministically; the tests with a real model server are in test_llm_openai_server.py.
"""

from __future__ import annotations

import json
import re
import threading
from collections.abc import Callable, Iterator
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any, Literal

import pytest
from pydantic import BaseModel, Field

from whichone.errors import BackendConfigError, BackendError
from whichone.llm import Message
from whichone.llm.openai_compat import OpenAICompatProvider, openai_backend, strict_schema

Reply = Callable[[dict[str, Any]], tuple[int, str]]


class Colour(BaseModel):
    """Which colour the person means."""

    answer: Literal["red", "green", "blue"] = Field(description="the colour")
    note: str = ""


ASK = [Message("user", "Which colour?")]


def chat(content: str) -> tuple[int, str]:
    return 200, json.dumps({"choices": [{"message": {"role": "assistant", "content": content}}]})


def mode_of(body: dict[str, Any]) -> str:
    fmt = body.get("response_format")
    if fmt is None:
        return "prompt"
    if fmt["type"] == "json_schema":
        return "json_schema"
    return "json_object_schema" if "schema" in fmt else "json_object"


class FakeServer:
    """An HTTP server whose answers a test decides; it records every request body."""

    def __init__(self) -> None:
        self.bodies: list[dict[str, Any]] = []
        self.headers: list[dict[str, str]] = []
        self.reply: Reply = lambda body: chat('{"answer": "red"}')
        outer = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self) -> None:
                length = int(self.headers["Content-Length"])
                body = json.loads(self.rfile.read(length))
                outer.bodies.append(body)
                outer.headers.append({k.lower(): v for k, v in self.headers.items()})
                status, text = outer.reply(body)
                data = text.encode()
                self.send_response(status)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)

            def log_message(self, format: str, *args: Any) -> None:
                """Keep test output quiet."""

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"
        self.thread = threading.Thread(
            target=self.httpd.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True
        )
        self.thread.start()

    def close(self) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()


@pytest.fixture
def server() -> Iterator[FakeServer]:
    fake = FakeServer()
    yield fake
    fake.close()


def test_request_uses_the_common_subset(server: FakeServer) -> None:
    backend = openai_backend("qwen2.5:7b", server.url, max_tokens=7, seed=3)
    assert backend.complete(ASK, Colour).answer == "red"
    (body,) = server.bodies
    assert body["model"] == "qwen2.5:7b"
    assert (body["max_tokens"], body["seed"], body["temperature"], body["stream"]) == (
        7,
        3,
        0.0,
        False,
    )
    fmt = body["response_format"]
    assert fmt["type"] == "json_schema" and fmt["json_schema"]["strict"] is True
    assert fmt["json_schema"]["name"] == "Colour"
    assert fmt["json_schema"]["schema"]["additionalProperties"] is False
    assert fmt["json_schema"]["schema"]["required"] == ["answer", "note"]
    system = body["messages"][0]
    assert system["role"] == "system" and "Which colour the person means." in system["content"]
    assert body["messages"][1] == {"role": "user", "content": "Which colour?"}
    assert "authorization" not in server.headers[0]


def test_schema_can_be_left_out_of_the_prompt(server: FakeServer) -> None:
    openai_backend("m", server.url, schema_in_prompt=False).complete(ASK, Colour)
    assert server.bodies[0]["messages"] == [{"role": "user", "content": "Which colour?"}]


def test_falls_back_and_remembers_the_mode_that_works(server: FakeServer) -> None:
    refused = {"json_schema", "json_object_schema"}
    server.reply = lambda body: (
        (422, '{"detail": "bad response_format"}') if mode_of(body) in refused else chat('{"answer": "blue"}')
    )
    backend = openai_backend("m", server.url)
    assert backend.complete(ASK, Colour).answer == "blue"
    assert [mode_of(b) for b in server.bodies] == [
        "json_schema",
        "json_object_schema",
        "json_object",
    ]
    assert "Which colour the person means." in server.bodies[-1]["messages"][0]["content"]
    backend.complete([Message("user", "Again?")], Colour)
    assert [mode_of(b) for b in server.bodies[3:]] == ["json_object"]


def test_falls_back_to_plain_prompting(server: FakeServer) -> None:
    server.reply = lambda body: (400, "no") if "response_format" in body else chat('{"answer": "green"}')
    backend = openai_backend("m", server.url)
    provider = backend.provider
    assert isinstance(provider, OpenAICompatProvider)
    assert backend.complete(ASK, Colour).answer == "green"
    assert provider.mode == "prompt" and provider.requests_sent == 4


def test_refusal_in_the_last_mode_is_an_error(server: FakeServer) -> None:
    server.reply = lambda body: (400, '{"error": "context too long"}')
    with pytest.raises(BackendError, match=r"HTTP 400.*context too long") as caught:
        openai_backend("m", server.url).complete(ASK, Colour)
    assert server.url in str(caught.value) and "model m" in str(caught.value)


def test_server_error_names_url_and_model(server: FakeServer) -> None:
    server.reply = lambda body: (500, "boom")
    with pytest.raises(BackendError, match=r"/v1/chat/completions \(model mx\): HTTP 500: boom"):
        openai_backend("mx", server.url).complete(ASK, Colour)
    assert len(server.bodies) == 1  # a 500 is not a refused format: no fallback


def test_unauthorized_names_the_variable_never_the_key(
    server: FakeServer, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("WHICHONE_TEST_KEY", "sk-very-secret")
    server.reply = lambda body: (401, '{"error": "invalid key"}')
    with pytest.raises(BackendError) as caught:
        openai_backend("m", server.url, api_key_env="WHICHONE_TEST_KEY").complete(ASK, Colour)
    assert server.headers[0]["authorization"] == "Bearer sk-very-secret"
    assert "$WHICHONE_TEST_KEY" in str(caught.value)
    assert "sk-very-secret" not in str(caught.value)


@pytest.mark.parametrize(
    ("reply", "words"),
    [
        ((200, "<html>"), "not JSON"),
        ((200, '{"choices": []}'), "no choices[0].message"),
        ((200, '{"object": "error"}'), "no choices[0].message"),
    ],
)
def test_malformed_answers_are_backend_errors(server: FakeServer, reply: tuple[int, str], words: str) -> None:
    server.reply = lambda body: reply
    with pytest.raises(BackendError, match=re.escape(words)):
        openai_backend("m", server.url).complete(ASK, Colour)


def test_invalid_content_is_re_asked_over_http(server: FakeServer) -> None:
    answers = iter(['{"answer": "pink"}', '{"answer": "red"}'])
    server.reply = lambda body: chat(next(answers))
    backend = openai_backend("m", server.url)
    assert backend.complete(ASK, Colour).answer == "red"
    last = server.bodies[1]["messages"]
    assert last[-2] == {"role": "assistant", "content": '{"answer": "pink"}'}
    assert "answer" in last[-1]["content"]


def test_refused_connection_is_a_backend_error(closed_port_url: str) -> None:
    url = closed_port_url
    with pytest.raises(BackendError, match="cannot connect") as caught:
        openai_backend("m", url, timeout_s=5).complete(ASK, Colour)
    assert url in str(caught.value) and "model m" in str(caught.value)


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (("", "http://x/v1"), "model name is empty"),
        (("m", "localhost:11434"), "http://"),
    ],
)
def test_bad_construction_is_a_config_error(args: tuple[str, str], words: str) -> None:
    with pytest.raises(BackendConfigError, match=words):
        OpenAICompatProvider(*args)


def test_timeout_must_be_positive() -> None:
    with pytest.raises(BackendConfigError, match="timeout"):
        OpenAICompatProvider("m", "http://x/v1", timeout_s=0)


def test_strict_schema_closes_objects_without_changing_the_input() -> None:
    schema = Colour.model_json_schema()
    strict = strict_schema(schema)
    assert strict["additionalProperties"] is False and strict["required"] == ["answer", "note"]
    assert "additionalProperties" not in schema and schema["required"] == ["answer"]


def test_reported_usage_is_summed_in_the_stats(server: FakeServer) -> None:
    answers = iter(['{"answer": "pink"}', '{"answer": "red"}'])

    def reply(body: dict[str, Any]) -> tuple[int, str]:
        status, text = chat(next(answers))
        data = json.loads(text)
        data["usage"] = {"prompt_tokens": 40 + len(body["messages"]), "completion_tokens": 5,
                         "total_tokens": 0}
        return status, json.dumps(data)

    server.reply = reply
    backend = openai_backend("m", server.url)
    backend.complete(ASK, Colour)
    stats = backend.stats
    # two turns (system + user), then four after the re-ask (answer + complaint added)
    assert (stats.generations, stats.prompt_tokens, stats.completion_tokens) == (2, 42 + 44, 10)
    assert stats.unmetered == 0 and stats.total_tokens == 96
    provider = backend.provider
    assert isinstance(provider, OpenAICompatProvider)
    assert provider.last_usage is not None and provider.last_usage.prompt_tokens == 44


def test_a_server_without_usage_is_unmetered(server: FakeServer) -> None:
    backend = openai_backend("m", server.url)
    backend.complete(ASK, Colour)
    assert (backend.stats.generations, backend.stats.unmetered, backend.stats.total_tokens) == (1, 1, 0)
