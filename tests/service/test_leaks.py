"""A model server's failure reaches clients as a category only; the detail goes to the log."""

from __future__ import annotations

from collections.abc import Callable

from whichone.service.launch import Served, free_port

CUPS = [{"id": "c", "category": "cup", "position": [0, 0.4, 0.05], "color": "red"},
        {"id": "d", "category": "cup", "position": [0.2, 0.4, 0.05], "color": "blue"}]


def test_an_unreachable_model_server_is_named_only_as_such(start_service: Callable[..., Served]) -> None:
    url = f"http://127.0.0.1:{free_port()}/v1/secret-path"  # nothing listens there
    served = start_service("--llm", f"openai:tiny-model@{url}")
    http = served.client(timeout=60.0)
    created = http.post("/sessions", json={"id": "s", "request": "a cup", "scene": {"objects": CUPS},
                                           "candidates": ["c", "d"]})
    assert created.status_code == 201, created.text
    # An answer the rules cannot read goes to the model tier, which fails.
    reply = http.post("/sessions/s/answers", json={"text": "hmm, the one my aunt likes", "turn": 0})
    assert reply.status_code == 200, reply.text
    seen = reply.text + http.get("/sessions/s/transcript").text
    assert "model server unreachable" in seen
    assert "secret-path" not in seen and "127.0.0.1" not in seen
    assert "secret-path" in served.log.read_text(errors="replace")  # the detail is in the server's log
