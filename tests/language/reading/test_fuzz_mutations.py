"""Fuzzing the reader with real descriptions, mangled: words shuffled, cut short, punctuation
strewn, odd tokens put in. Real descriptions reach the reader's deeper rules (sequences,
relations) that made-up sentences do not; whatever comes in, the reader reads or refuses
with an `InputError`, never fails inside.
"""

from __future__ import annotations

import random
from pathlib import Path

import pytest

from whichone.errors import InputError
from whichone.language.reading import make_reader
from whichone.scene_io import load_scene, scene_files

SEED = 11
ROOT = Path(__file__).resolve().parents[3]
ODD = ["99999", "0", "-3", "½", "thirty-seven", "a million", "1e9", "\u200b", "((", "the the", "and,", ";",
       "NaN"]
SEEN = [  # each once made the reader fail inside
    "Four towels are stacked: from the bottom up, red, white, red, blue,",
    "is left four green, stacks stacks the they red, desk right there's Between books the stack white, "
    "bottom yellow.",
]


def descriptions() -> list[str]:
    files = scene_files([ROOT / "examples", ROOT / "benchmarks" / "scenes", ROOT / "benchmarks" / "blind"])
    return [d for d in (load_scene(f).description for f in files) if d]


def mangle(text: str, rng: random.Random) -> str:
    words = text.split()
    kind = rng.randrange(5)
    if kind == 0:
        rng.shuffle(words)
    elif kind == 1:
        words = words[: rng.randint(1, len(words))]
    elif kind == 2:
        words = [w + rng.choice(",.;:!?") if rng.random() < 0.2 else w for w in words]
    elif kind == 3:
        words.insert(rng.randint(0, len(words)), rng.choice(ODD))
    else:
        words = [w[::-1] if rng.random() < 0.2 else w for w in words]
    return " ".join(words)


def cases() -> list[str]:
    rng = random.Random(SEED)
    pool = descriptions()
    return SEEN + [mangle(rng.choice(pool), rng) for _ in range(80)]


@pytest.mark.parametrize("text", cases())
def test_a_mangled_description_is_read_or_refused(text: str) -> None:
    try:
        reading = make_reader("rules").read(text)
    except InputError:
        return
    assert all(o.category for o in reading.scene.objects)
