"""The service refuses more candidates than its limit with 422 naming it, in both modes."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import httpx
import pytest

from whichone.scene_io import load_scene, object_to_data
from whichone.service.launch import Served

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def client(start_service: Callable[..., Served]) -> httpx.Client:
    return start_service("--max-candidates", "10").client()


def test_objects_over_the_limit_is_422(client: httpx.Client) -> None:
    scene = load_scene(ROOT / "examples" / "plum-pyramid.yaml")
    body = {"request": "bring me a plum", "scene": {"objects": [object_to_data(o) for o in scene.objects]},
            "candidates": list(scene.requests[0].targets)}
    response = client.post("/sessions", json=body)
    assert response.status_code == 422 and "limit of 10" in response.json()["detail"]


def test_text_over_the_limit_is_422_and_under_it_plans(client: httpx.Client) -> None:
    twelve = {"request": "a marble", "scene": {"description": "Twelve marbles."}}
    response = client.post("/sessions", json=twelve)
    assert response.status_code == 422 and "12 candidates" in response.json()["detail"]
    response = client.post("/sessions", json={"request": "a cup", "scene": {"description": "Four cups."}})
    assert response.status_code == 201 and response.json()["question"]


def test_a_description_past_the_readers_limits_is_422(client: httpx.Client) -> None:
    response = client.post("/sessions", json={"request": "a marble", "scene": {"description": "6000 marbles."}})
    assert response.status_code == 422 and "6000 objects in one group" in response.json()["detail"]
