"""The service refuses more candidates than its limit with 422 naming it, in both modes."""

from __future__ import annotations

from pathlib import Path

import pytest

from whichone.dialogue.chat import build_engine
from whichone.scene_io import load_scene, object_to_data

pytest.importorskip("fastapi")
pytest.importorskip("httpx")

from fastapi.testclient import TestClient

from whichone.service.app import create_app
from whichone.service.store import SessionStore

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def client(tmp_path: Path) -> TestClient:
    return TestClient(create_app(SessionStore(tmp_path / "sessions.db"), build_engine(max_candidates=10)))


def test_objects_over_the_limit_is_422(client: TestClient) -> None:
    scene = load_scene(ROOT / "examples" / "plum-pyramid.yaml")
    body = {"request": "bring me a plum", "scene": {"objects": [object_to_data(o) for o in scene.objects]},
            "candidates": list(scene.requests[0].targets)}
    response = client.post("/sessions", json=body)
    assert response.status_code == 422 and "limit of 10" in response.json()["detail"]


def test_text_over_the_limit_is_422_and_under_it_plans(client: TestClient) -> None:
    twelve = {"request": "a marble", "scene": {"description": "Twelve marbles."}}
    response = client.post("/sessions", json=twelve)
    assert response.status_code == 422 and "12 candidates" in response.json()["detail"]
    response = client.post("/sessions", json={"request": "a cup", "scene": {"description": "Four cups."}})
    assert response.status_code == 201 and response.json()["question"]
