"""Reading and planning time against the length of the description.

    python benchmarks/reading_speed.py [--sizes 1000 4000 20000] [--planner greedy]

Each description is made of sentences from the example scenes, repeated until it is
the size asked (characters); the parser and WordNet are loaded before timing, as they are once per
process. Prints, per size: objects read, reading seconds, planning seconds.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from whichone.language.reading import make_reader
from whichone.language.reading.parse import pipeline
from whichone.language.reading.senses import wordnet
from whichone.pipeline import PlanSettings, plan_for
from whichone.scene_io import load_scene, scene_files

ROOT = Path(__file__).resolve().parent.parent


def description(size: int) -> str:
    parts = [" ".join(load_scene(p).description.split()) for p in scene_files([ROOT / "benchmarks" / "scenes"])]
    out: list[str] = []
    k = 0
    while sum(len(p) + 1 for p in out) < size:
        out.append(parts[k % len(parts)])
        k += 1
    return " ".join(out)[: max(size, 1)].rsplit(".", 1)[0] + "."


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", nargs="*", type=int, default=[1000, 4000, 20000])
    parser.add_argument("--planner", default="greedy")
    args = parser.parse_args()
    pipeline()
    wordnet()
    reader = make_reader("rules")
    settings = PlanSettings(planner=args.planner)
    print(f"{'chars':>7} {'objects':>8} {'read s':>8} {'plan s':>8}")
    for size in args.sizes:
        text = description(size)
        start = time.perf_counter()
        read = reader.read(text)
        middle = time.perf_counter()
        plan_for(read.scene, "bring me a cup", settings, None, read)
        end = time.perf_counter()
        print(f"{len(text):>7} {len(read.scene.objects):>8} {middle - start:>8.2f} {end - middle:>8.2f}")


if __name__ == "__main__":
    main()
