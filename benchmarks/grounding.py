"""Request grounding: precision and recall against each scene file's `targets`.

    python benchmarks/grounding.py [PATH ...] [--llm SPEC] [--no-wordlist-column] [--summary-only]

PATH is a scene file or a folder of them (default: examples/). Grounding runs on the
ground-truth objects. Columns: `rules` (word lists + WordNet when installed), `words`
(the word list alone, as on a machine without WordNet) and, with `--llm`, `model` (the
rules, and the model where they are not confident) and `model-only` (the model picks
yes/no for every object). A `*` marks a grounding that was not confident. Where the scene
files give each request a `kind:` (category, brand, property, need, negation, reference,
alternative, use, combined), a table per kind follows; `kept all` counts the requests
where no target was left out (what recall-first grounding must keep).
A benchmark, not a test: it prints figures and never fails on them.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from rich.console import Console
from rich.table import Table

from whichone.errors import InputError
from whichone.language.grounding import Grounder, make_grounder
from whichone.language.grounding.report import GroundingScore, grounding_report, scene_paths, summarize
from whichone.llm.registry import SPEC_USAGE, backend_from_spec


def _cell(score: GroundingScore) -> str:
    mark = "" if score.confident else "*"
    colour = "green" if score.exact else "red"
    return f"[{colour}]{score.precision:.2f} / {score.recall:.2f}{mark}[/{colour}]"


def main() -> int:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("paths", nargs="*", default=["examples"], help="scene files or folders")
    parser.add_argument("--llm", default="none", help=f"also ground with a model: {SPEC_USAGE}")
    parser.add_argument("--no-wordlist-column", action="store_true", help="leave out the word-list-only column")
    parser.add_argument("--summary-only", action="store_true", help="no table per scene file")
    args = parser.parse_args()
    console = Console()
    try:
        paths = scene_paths(args.paths)
        grounders: list[tuple[str, Grounder]] = [("rules", make_grounder("rules"))]
        if not args.no_wordlist_column:
            grounders.append(("words", make_grounder("rules", use_wordnet=False)))
        backend = backend_from_spec(args.llm)
        if backend is not None:
            grounders.append(("model", make_grounder("model", backend)))
            grounders.append(("model-only", make_grounder("model-only", backend)))
        results = {label: grounding_report(paths, g) for label, g in grounders}
    except InputError as error:
        console.print(f"[red]error:[/red] {error}")
        return 2

    for path in [] if args.summary_only else paths:
        rows = {label: [s for s in scores if s.path == str(path)] for label, scores in results.items()}
        first = next(iter(rows.values()))
        table = Table(title=f"{first[0].scene if first else path.stem}  ({path})", title_justify="left")
        table.add_column("request")
        table.add_column("targets", justify="right")
        for label in rows:
            table.add_column(f"{label} P / R", justify="right")
        for index, score in enumerate(first):
            cells = [_cell(rows[label][index]) for label in rows]
            table.add_row(score.request, str(len(score.targets)), *cells)
        console.print(table)

    summary = Table(title="all scene files", title_justify="left")
    columns = ("grounder", "requests", "mean precision", "mean recall", "exact", "kept all", "confident",
               "seconds")
    for column in columns:
        summary.add_column(column, justify="right")
    for label, scores in results.items():
        s = summarize(scores, "all")
        summary.add_row(
            label, str(s.requests), f"{s.precision:.3f}", f"{s.recall:.3f}", f"{s.exact}/{s.requests}",
            f"{s.kept_all}/{s.requests}", f"{s.confident}/{s.requests}", f"{s.seconds:.2f}",
        )  # fmt: skip
    console.print(summary)
    kinds = sorted({s.kind for scores in results.values() for s in scores if s.kind})
    if kinds:
        by_kind = Table(title="per request kind", title_justify="left")
        for column in ("grounder", "kind", "requests", "mean precision", "mean recall", "exact", "kept all"):
            by_kind.add_column(column, justify="right")
        for label, scores in results.items():
            for kind in kinds:
                k = summarize([x for x in scores if x.kind == kind], kind)
                by_kind.add_row(label, kind, str(k.requests), f"{k.precision:.3f}", f"{k.recall:.3f}",
                                f"{k.exact}/{k.requests}", f"{k.kept_all}/{k.requests}")
        console.print(by_kind)
    wrong = [s for scores in results.values() for s in scores if not s.exact]
    for s in wrong:
        console.print(
            f"[red]{s.grounder}[/red] {Path(s.path).name}: {s.request!r} -> {list(s.candidates)}: {s.reason}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
