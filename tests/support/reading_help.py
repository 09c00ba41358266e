"""Small helpers the reading tests share: a description read by the rules reader, and the
categories it read.

Imported by name (`from reading_help import read, categories`): pytest's `pythonpath` setting
puts `tests/support` on the path, since under `--import-mode=importlib` test files cannot
import each other.
"""

from __future__ import annotations

from collections import Counter

from whichone.language.reading import ReadScene, make_reader


def read(text: str) -> ReadScene:
    """`text` read by the rules reader."""
    return make_reader("rules").read(text)


def categories(reading: ReadScene) -> Counter[str]:
    """How many objects of each category a reading read."""
    return Counter(o.category for o in reading.scene.objects)
