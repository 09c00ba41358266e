"""Precision and recall of a grounder against the `targets` of scene files.

Grounding runs on the ground-truth objects of each file (objects mode), so the figures
measure grounding alone, not scene reading. Conventions for empty sets: a request with
`targets: []` scores 1/1 when the grounder says nothing fits, else precision 0 (and
recall 1, vacuously); a grounder that says nothing fits where something does scores
precision 1 (it handed nothing wrong) and recall 0.
"""

from __future__ import annotations

import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import yaml

from whichone.errors import SceneError
from whichone.language.grounding.core import Grounder, make_grounder
from whichone.scene_io import load_scene


@dataclass(frozen=True)
class GroundingScore:
    """One request of one scene file, grounded by one grounder."""

    path: str
    scene: str
    request: str
    grounder: str
    targets: tuple[str, ...]
    candidates: tuple[str, ...]
    precision: float
    recall: float
    confident: bool
    reason: str
    seconds: float
    kind: str = ""
    """The request's `kind:` key in the scene file (category, need, negation, ...), if any."""
    lost: tuple[str, ...] = ()
    """Targets the grounder left out."""

    @property
    def exact(self) -> bool:
        return set(self.candidates) == set(self.targets)


@dataclass(frozen=True)
class GroundingSummary:
    """Means over the requests of one scene file (or of all files) for one grounder."""

    label: str
    grounder: str
    requests: int
    precision: float
    recall: float
    exact: int
    confident: int
    seconds: float
    kept_all: int = 0
    """Requests where no target was left out (recall 1)."""


def precision_recall(candidates: Iterable[str], targets: Iterable[str]) -> tuple[float, float]:
    """Precision and recall of `candidates` against `targets`, with the empty-set rules above."""
    got, want = set(candidates), set(targets)
    hit = len(got & want)
    precision = hit / len(got) if got else 1.0
    recall = hit / len(want) if want else 1.0
    if not want and got:
        precision = 0.0
    return precision, recall


def scene_paths(paths: Iterable[str | Path]) -> list[Path]:
    """Scene files: each path as given, folders expanded to their *.yaml / *.yml files, sorted."""
    out: list[Path] = []
    for raw in paths:
        path = Path(raw)
        if path.is_dir():
            out.extend(sorted(p for p in path.iterdir() if p.suffix in (".yaml", ".yml") and p.is_file()))
        elif path.is_file():
            out.append(path)
        else:
            raise SceneError(str(path), "", "no such scene file or folder")
    return out


def request_kinds(path: Path) -> list[str]:
    """The `kind:` of each request in a scene file ('' where none), read from the raw YAML."""
    try:
        raw = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError):
        return []
    requests = raw.get("requests") if isinstance(raw, dict) else None
    if not isinstance(requests, list):
        return []
    return [str(r.get("kind", "")) if isinstance(r, dict) else "" for r in requests]


def grounding_report(paths: Iterable[str | Path], grounder: Grounder | None = None) -> list[GroundingScore]:
    """For every request of every scene file, precision and recall of `grounder` (default: rules)."""
    chosen = grounder if grounder is not None else make_grounder("rules")
    scores: list[GroundingScore] = []
    for path in scene_paths(paths):
        scene = load_scene(path)
        kinds = request_kinds(path)
        for number, request in enumerate(scene.requests):
            start = time.perf_counter()
            grounding = chosen.ground(request.text, scene)
            seconds = time.perf_counter() - start
            precision, recall = precision_recall(grounding.candidates, request.targets)
            scores.append(
                GroundingScore(
                    str(path), scene.name, request.text, chosen.name, request.targets, grounding.candidates,
                    precision, recall, grounding.confident, grounding.reason, seconds,
                    kinds[number] if number < len(kinds) else "",
                    tuple(t for t in request.targets if t not in grounding.candidates),
                )
            )  # fmt: skip
    return scores


def summarize(scores: Sequence[GroundingScore], label: str) -> GroundingSummary:
    """Mean precision and recall, exact matches and confident groundings over `scores`."""
    n = len(scores)
    grounder = scores[0].grounder if scores else ""
    return GroundingSummary(
        label,
        grounder,
        n,
        sum(s.precision for s in scores) / n if n else 0.0,
        sum(s.recall for s in scores) / n if n else 0.0,
        sum(s.exact for s in scores),
        sum(s.confident for s in scores),
        sum(s.seconds for s in scores),
        sum(not s.lost for s in scores),
    )
