"""Small helpers the grounding tests share: scenes written inline, and what a grounding kept.

Imported by name (`from grounding_help import scene`): pytest's `pythonpath` setting puts
`tests/support` on the path, since under `--import-mode=importlib` test files cannot import
each other and a module-level scene cannot come from a fixture.
"""

from __future__ import annotations

from whichone.language.grounding import Grounding
from whichone.scene import Scene
from whichone.scene_io import parse_scene

PLACEHOLDER = "requests:\n  - {text: placeholder, targets: []}\n"
"""The requests are each test's own, so a scene file lists one placeholder."""


def scene(text: str) -> Scene:
    """A scene from YAML that gives its name, description and objects."""
    return parse_scene(text + PLACEHOLDER, source="<test>")


def objects_scene(objects: str, name: str = "t", description: str = "a table") -> Scene:
    """A scene from YAML object lines alone ('  - {id: cup-1, category: cup, ...}')."""
    return scene(f"name: {name}\ndescription: {description}\nobjects:\n{objects}")


def status(grounding: Grounding) -> dict[str, str]:
    """Each object's standing: 'fits', 'unsure' or 'excluded'."""
    return {v.id: v.status for v in grounding.verdicts}


def by_status(grounding: Grounding, wanted: str) -> set[str]:
    """The objects of one standing."""
    return {i for i, s in status(grounding).items() if s == wanted}


def kept(grounding: Grounding) -> set[str]:
    """The candidates the grounding kept."""
    return set(grounding.candidates)
