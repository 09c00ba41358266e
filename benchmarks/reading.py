"""Reading accuracy of the scene readers against the ground truth of scene files.

    python benchmarks/reading.py [PATH ...] [--reader rules|model ...] [--llm SPEC]

PATH is any scene file or folder of docs/scenes.md files (default: examples/ and
benchmarks/scenes/). Each reader reads only the file's `description`; its objects are
matched to the file's ground-truth objects and scored (`whichone.language.reading.scoring`):

- objects: read / true; count= and cats=: whether the object count, and the categories
  with their counts, are exactly right (in the mean row: the share of scenes, a scene
  that could not be read counting as wrong);
- count: sum over categories of min(read, true) over max(read total, true total), 1.0 only
  when the categories and their counts are exactly right;
- attr R / attr P: attribute recall (ground-truth values reproduced, over all of them: the
  file's attributes that the text never states count as misses) and precision (read values
  that are right, over all read values). Matching: same category, then the same rank in
  (layer, front-to-back level, left-to-right level) order; ordinal values compare by rank;
  values whose placement the reader says it assumed compare as a multiset per category;
- position: share of (pair of matched objects, axis x / y / layer) in the same order;
- support R / P: recall and precision of `rests_on` and `in` links between matched objects;
- unread, assumed: how many phrases the reader says it could not read, and assumptions made.

A description the reader refuses (not English, no object in it), or a model that gives no
usable answer, shows as an error row; numbers that clash are read as the reader notes in its
`conflicts` and scored like any reading. The model reader runs only with --llm (e.g. `--llm local`, the embedded
SmolLM2, which reads poorly; `--llm openai:MODEL@URL` for a capable model).

The report is a list of sections, each a function of the scenes and the options that
returns a table; request grounding (precision and recall of `whichone.language.grounding`)
is meant to be added as one more function in SECTIONS.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from rich.console import Console
from rich.table import Table

from whichone.errors import BackendError, ContradictionError, InputError
from whichone.language.grounding import make_grounder
from whichone.language.grounding.report import precision_recall
from whichone.language.reading import SceneReader, make_reader
from whichone.language.reading.scoring import ReadingScore, score
from whichone.llm import backend_from_spec
from whichone.llm.backend import Backend
from whichone.pipeline import grounding_scene
from whichone.scene import Scene
from whichone.scene_io import load_scene, scene_files

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_PATHS = [ROOT / "examples", ROOT / "benchmarks" / "scenes"]


@dataclass(frozen=True)
class Options:
    """What every section may use."""

    readers: tuple[str, ...]
    backend: Backend | None


Section = Callable[[list[Scene], Options], Table]


def readers(options: Options) -> list[SceneReader]:
    out = []
    for name in options.readers:
        if name == "model" and options.backend is None:
            continue
        out.append(make_reader(name, options.backend))
    return out


def reading_section(scenes: list[Scene], options: Options) -> Table:
    """Per scene and reader: object count, attribute, position and support accuracy."""
    table = Table(title="scene reading: read objects against each file's ground truth")
    for column in (
        "scene",
        "reader",
        "objects",
        "count=",
        "cats=",
        "count",
        "attr R",
        "attr P",
        "position",
        "support R",
        "support P",
        "unread",
        "assumed",
        "ms",
    ):
        table.add_column(column, justify="left" if column in ("scene", "reader") else "right")
    for reader in readers(options):
        scores: list[ReadingScore] = []
        failed = 0
        for scene in scenes:
            start = time.perf_counter()
            try:
                reading = reader.read(scene.description)
            except (InputError, BackendError) as error:
                table.add_row(scene.name, reader.name, f"error: {type(error).__name__}", *[""] * 11)
                failed += 1
                continue
            ms = (time.perf_counter() - start) * 1000
            result = score(reading, scene)
            scores.append(result)
            table.add_row(
                scene.name,
                reader.name,
                f"{result.read_objects}/{result.true_objects}",
                "yes" if result.count_exact else "no",
                "yes" if result.categories_exact else "no",
                *(
                    f"{v:.2f}"
                    for v in (
                        result.count_accuracy,
                        result.attribute_recall,
                        result.attribute_precision,
                        result.position_agreement,
                        result.support_recall,
                        result.support_precision,
                    )
                ),
                str(len(reading.unread)),
                str(len(reading.assumptions)),
                f"{ms:.0f}",
            )
        if scores:
            table.add_row(
                "[b]mean[/b]",
                reader.name,
                f"{len(scores)}/{len(scenes)} read",
                f"{sum(s.count_exact for s in scores) / (len(scores) + failed):.2f}",
                f"{sum(s.categories_exact for s in scores) / (len(scores) + failed):.2f}",
                *(
                    f"{statistics.fmean(getattr(s, f) for s in scores):.2f}"
                    for f in (
                        "count_accuracy",
                        "attribute_recall",
                        "attribute_precision",
                        "position_agreement",
                        "support_recall",
                        "support_precision",
                    )
                ),
                "",
                "",
                "",
                end_section=True,
            )
    return table


def grounding_section(scenes: list[Scene], options: Options) -> Table:
    """Per scene: precision and recall of request grounding against `targets`, on the
    ground-truth objects and on what the rules reader read (mapped onto the truth)."""
    table = Table(title="request grounding: precision / recall against each request's targets")
    for column in ("scene", "request", "targets", "on the truth", "on the reading"):
        table.add_column(column, justify="right" if column != "request" else "left")
    grounder = make_grounder("model" if options.backend is not None else "rules", options.backend)
    reader = make_reader("rules")
    truth_scores: list[tuple[float, float]] = []
    read_scores: list[tuple[float, float]] = []
    for scene in scenes:
        try:
            reading = reader.read(scene.description)
            to_truth = dict(score(reading, scene).matched)
        except (ContradictionError, InputError):
            reading, to_truth = None, {}
        for request in scene.requests:
            on_truth = precision_recall(grounder.ground(request.text, scene).candidates, request.targets)
            truth_scores.append(on_truth)
            cell = "unread"
            if reading is not None:
                found = grounder.ground(request.text, grounding_scene(reading)).candidates
                on_read = precision_recall([to_truth.get(c, "?" + c) for c in found], request.targets)
                read_scores.append(on_read)
                cell = f"{on_read[0]:.2f} / {on_read[1]:.2f}"
            table.add_row(scene.name, request.text, str(len(request.targets)),
                          f"{on_truth[0]:.2f} / {on_truth[1]:.2f}", cell)
    for label, scores in (("mean", truth_scores),):
        if scores:
            mean_read = (f"{statistics.fmean(p for p, _ in read_scores):.2f} / "
                         f"{statistics.fmean(r for _, r in read_scores):.2f}") if read_scores else ""
            table.add_row(f"[b]{label}[/b]", f"{len(scores)} requests", "",
                          f"{statistics.fmean(p for p, _ in scores):.2f} / "
                          f"{statistics.fmean(r for _, r in scores):.2f}", mean_read, end_section=True)
    return table


SECTIONS: list[Section] = [reading_section, grounding_section]
"""The report, in order."""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("paths", nargs="*", type=Path, help="scene files or folders")
    parser.add_argument(
        "--reader",
        action="append",
        choices=("rules", "model"),
        dest="readers",
        help="reader to score (repeatable; default: rules, and model when --llm is given)",
    )
    parser.add_argument(
        "--llm", default="none", help="backend for the model reader: none | local[:PATH] | openai:MODEL@URL"
    )
    args = parser.parse_args()
    console = Console(width=170)
    try:
        backend = backend_from_spec(args.llm)
        files = scene_files(list(args.paths or DEFAULT_PATHS))
        scenes = [load_scene(path) for path in files]
    except InputError as error:
        console.print(f"[red]error:[/red] {error}")
        raise SystemExit(2) from error
    names = tuple(args.readers or (("rules", "model") if backend is not None else ("rules",)))
    if "model" in names and backend is None:
        console.print("[yellow]the model reader needs --llm; skipped[/yellow]")
    options = Options(names, backend)
    for section in SECTIONS:
        console.print(section(scenes, options))


if __name__ == "__main__":
    main()
