"""Precision and recall of grounders against scene files' targets."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest

from whichone.errors import SceneError
from whichone.language.grounding import Grounding, make_grounder
from whichone.language.grounding.report import (
    grounding_report,
    precision_recall,
    scene_paths,
    summarize,
)
from whichone.scene import Scene

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"


@pytest.mark.parametrize(
    ("candidates", "targets", "expected"),
    [
        (["a", "b"], ["a", "b"], (1.0, 1.0)),
        (["a", "b", "c", "d"], ["a"], (0.25, 1.0)),
        (["a"], ["a", "b"], (1.0, 0.5)),
        ([], [], (1.0, 1.0)),  # nothing fits, and it says so
        (["a"], [], (0.0, 1.0)),  # something handed where nothing fits
        ([], ["a"], (1.0, 0.0)),  # nothing handed where something fits
        (["x"], ["a"], (0.0, 0.0)),
    ],
)
def test_precision_and_recall(candidates: list[str], targets: list[str], expected: tuple[float, float]) -> None:
    assert precision_recall(candidates, targets) == expected


def test_scene_paths_expand_folders_and_refuse_what_is_missing(tmp_path: Path) -> None:
    found = scene_paths([EXAMPLES])
    assert [p.name for p in found] == sorted(p.name for p in EXAMPLES.glob("*.yaml"))
    assert scene_paths([EXAMPLES / "four-cups.yaml"]) == [EXAMPLES / "four-cups.yaml"]
    with pytest.raises(SceneError, match="no such scene file"):
        scene_paths([tmp_path / "absent.yaml"])


def test_report_scores_every_request_of_every_file() -> None:
    scores = grounding_report([EXAMPLES], make_grounder("rules", use_wordnet=False))
    files = scene_paths([EXAMPLES])
    from whichone.scene_io import load_scene

    assert len(scores) == sum(len(load_scene(p).requests) for p in files)
    assert all(s.grounder == "rules" for s in scores)
    assert all(s.precision == 1.0 and s.recall == 1.0 and s.exact for s in scores), [
        (s.request, s.candidates) for s in scores if not s.exact
    ]
    banana = next(s for s in scores if s.request == "bring me a banana")
    assert banana.targets == () and banana.candidates == ()
    total = summarize(scores, "all")
    assert (total.requests, total.precision, total.recall, total.exact) == (len(scores), 1.0, 1.0, len(scores))


class EveryObject:
    """A grounder that hands over everything, to check the scores can go down."""

    name = "everything"

    def ground(self, request: str, scene: Scene) -> Grounding:
        return Grounding(request, tuple(o.id for o in scene.objects), "everything", (), True)


def test_report_scores_a_bad_grounder_low(write_scene: Callable[..., Path]) -> None:
    path = write_scene(
        """
name: two
description: an apple and a pear
requests:
  - {text: the apple, targets: [apple-1]}
  - {text: a banana, targets: []}
objects:
  - {id: apple-1, category: apple, position: [0, 0.4, 0.04]}
  - {id: pear-1, category: pear, position: [0.1, 0.4, 0.04]}
"""
    )
    scores = grounding_report([path], EveryObject())
    assert [(s.precision, s.recall) for s in scores] == [(0.5, 1.0), (0.0, 1.0)]
    assert summarize(scores, "two").exact == 0
    assert summarize([], "none").requests == 0
