"""How much one request may ask of the service, and the errors that name the limit passed.

Every limit has a `whichone serve` flag; a breach is a 4xx that names the field, the
size found and the limit (413 for the body, 422 for the rest), before any work is done.
Number sizes (finite, within ±1e6 m) are checked by the scene loader itself.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from typing import Any

from whichone.errors import LimitError


@dataclass(frozen=True)
class Limits:
    body_bytes: int = 1_000_000
    description_chars: int = 20_000
    objects: int = 1_000
    string_chars: int = 128
    text_chars: int = 1_000

    def check_body(self, size: int) -> None:
        if size > self.body_bytes:
            raise LimitError("body", f"{size} bytes or more, more than the limit of {self.body_bytes} "
                                     "(--max-body)", status=413)

    def check_text(self, field: str, text: str) -> None:
        if len(text) > self.text_chars:
            raise LimitError(field, f"{len(text)} characters, more than the limit of {self.text_chars} "
                                    "(--max-text)")

    def check_description(self, text: str) -> None:
        if len(text) > self.description_chars:
            raise LimitError("scene.description", f"{len(text)} characters, more than the limit of "
                                                  f"{self.description_chars} (--max-description)")

    def check_count(self, field: str, count: int) -> None:
        if count > self.objects:
            raise LimitError(field, f"{count} objects, more than the limit of {self.objects} (--max-objects)")

    def check_objects(self, objects: list[dict[str, Any]]) -> None:
        """The object count and every id, category, attribute name and value's length."""
        self.check_count("scene.objects", len(objects))
        for i, item in enumerate(objects):
            for where, text in _strings(item, f"scene.objects[{i}]"):
                self.check_string(where, text)

    def check_string(self, field: str, text: str) -> None:
        if len(text) > self.string_chars:
            raise LimitError(field, f"{len(text)} characters, more than the limit of {self.string_chars} "
                                    "(--max-string)")


def check_encodable(value: Any, where: str) -> None:
    """Refuse text that cannot be stored: JSON lets a lone surrogate (\\ud800) through."""
    if isinstance(value, str):
        try:
            value.encode("utf-8")
        except UnicodeEncodeError as error:
            raise LimitError(where, f"holds a character that is not valid Unicode text "
                                    f"({value[error.start]!r} at position {error.start})") from None
    elif isinstance(value, Mapping):
        for key, item in value.items():
            check_encodable(key, f"{where} (a field name)")
            check_encodable(item, f"{where}.{key}" if where else str(key))
    elif isinstance(value, list | tuple):
        for i, item in enumerate(value):
            check_encodable(item, f"{where}[{i}]")


def _strings(item: Mapping[str, Any], where: str) -> Iterator[tuple[str, str]]:
    """Every string of one object's data, with its field path (nesting is refused later)."""
    for key, value in item.items():
        yield f"{where} (a field name)", str(key)
        if isinstance(value, str):
            yield f"{where}.{key}", value
        elif isinstance(value, list):
            for j, part in enumerate(value):
                if isinstance(part, str):
                    yield f"{where}.{key}[{j}]", part
