"""Episodes as docs/scenes.md defines them, and what the robot is allowed to see of a scene."""

from __future__ import annotations

from dataclasses import dataclass

from whichone.scene import Scene


@dataclass(frozen=True)
class Episode:
    """One request of one scene, with the target the simulated user wants (None: nothing fits)."""

    scene: Scene
    request_index: int
    target: str | None

    @property
    def request(self) -> str:
        return self.scene.requests[self.request_index].text

    @property
    def targets(self) -> tuple[str, ...]:
        return self.scene.requests[self.request_index].targets


def episodes(scene: Scene) -> list[Episode]:
    """Every request x every target, and one episode for each `targets: []` request."""
    out: list[Episode] = []
    for index, request in enumerate(scene.requests):
        if not request.targets:
            out.append(Episode(scene, index, None))
        out.extend(Episode(scene, index, target) for target in request.targets)
    return out


def objects_view(scene: Scene) -> Scene:
    """What the robot sees in objects mode: the objects, as if from perception; no requests."""
    return Scene(name=scene.name, description="", objects=scene.objects, requests=())
