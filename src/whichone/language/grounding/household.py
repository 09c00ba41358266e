"""Household knowledge as data: what common things and brands are, and what they are like.

`data/household.yaml` holds it (see its header for the fields); this module validates it
against a schema and answers two questions: what a word names a kind of (pepsi -> cola ->
soda -> soft drink -> drink), and whether a thing has a property, by the nearest entry
along those links that says so (decaf coffee lacks caffeine although coffee has it).
A malformed file is an `InputError` naming the file and the field.
"""

from __future__ import annotations

from collections.abc import Iterable
from functools import lru_cache
from pathlib import Path
from typing import Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from whichone.errors import InputError

HOUSEHOLD_FILE = Path(__file__).resolve().parent / "data" / "household.yaml"
SourceKind = Literal["general", "wordnet"]
"""Where an entry comes from: general knowledge, or WordNet's hypernyms and glosses."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class PropertyEntry(_Strict):
    """How requests say a property and which object words mark it."""

    noun: str = Field(min_length=1)
    one: str = ""
    adjectives: tuple[str, ...] = ()
    negatives: tuple[str, ...] = ()
    nouns: tuple[str, ...] = ()
    markers: tuple[str, ...] = ()
    anti_markers: tuple[str, ...] = ()
    any_of: tuple[str, ...] = ()
    verbs: tuple[str, ...] = ()
    """Verbs of a purpose it serves ('something to wipe with' -> cleaning)."""
    consumable: bool = False
    """Judged through what a container holds; only food and drink can have it."""
    closed: bool = False
    """The file lists what has it: a thing it knows that is not said to have it lacks it."""
    wordnet_anchors: tuple[str, ...] = ()
    """Synsets above which WordNet puts things that have it (none: WordNet cannot say yes)."""
    ambient: bool = False
    """A temperature: a thing that is neither food nor drink is at room temperature, so it
    lacks it unless the scene or the file says otherwise, or it is one of `may_have`."""
    may_have: tuple[str, ...] = ()
    """Kinds of things that may have it without the scene saying (a kettle may be hot)."""
    source: SourceKind


class ThingEntry(_Strict):
    """A thing or brand: what it is a kind of, which properties it has or lacks."""

    is_: tuple[str, ...] = Field(default=(), alias="is")
    same: tuple[str, ...] = ()
    """Other names of the same kind of thing (candy, sweets)."""
    has: tuple[str, ...] = ()
    lacks: tuple[str, ...] = ()
    source: SourceKind


class NeedEntry(_Strict):
    """Words of a need and the properties that meet it; `after` words must come before them."""

    words: tuple[str, ...] = Field(min_length=1)
    want: tuple[str, ...] = ()
    """Properties that meet the need (any of them)."""
    kinds: tuple[str, ...] = ()
    """Kinds of things that meet it (a toothbrush or toothpaste for 'brush my teeth')."""
    after: tuple[str, ...] = ()
    source: SourceKind

    @model_validator(mode="after")
    def _something(self) -> NeedEntry:
        if not self.want and not self.kinds:
            raise ValueError("a need must name properties (want) or kinds of things (kinds)")
        return self


class MaterialEntry(_Strict):
    """A material and the materials it is a kind of (terracotta is clay)."""

    is_: tuple[str, ...] = Field(default=(), alias="is")
    source: SourceKind


class HouseholdFile(_Strict):
    version: Literal[1]
    properties: dict[str, PropertyEntry]
    needs: tuple[NeedEntry, ...] = ()
    things: dict[str, ThingEntry]
    brands: dict[str, ThingEntry] = {}
    materials: dict[str, MaterialEntry] = {}

    @model_validator(mode="after")
    def _links(self) -> HouseholdFile:
        """Every property and kind named must be defined, so a typo is an error, not a gap."""
        kinds = set(self.things) | set(self.brands)
        for section, table in (("things", self.things), ("brands", self.brands)):
            for name, entry in table.items():
                for parent in (*entry.is_, *entry.same):
                    if parent not in self.things:
                        raise ValueError(f"{section}.{name}.is: {parent!r} is not in things")
                for prop in (*entry.has, *entry.lacks):
                    if prop not in self.properties:
                        raise ValueError(f"{section}.{name}: property {prop!r} is not in properties")
        for name, prop_entry in self.properties.items():
            for part in prop_entry.any_of:
                if part not in self.properties:
                    raise ValueError(f"properties.{name}.any_of: {part!r} is not in properties")
            for kind in prop_entry.may_have:
                if kind not in self.things:
                    raise ValueError(f"properties.{name}.may_have: {kind!r} is not in things")
        for n, need in enumerate(self.needs):
            for want in need.want:
                if want not in self.properties:
                    raise ValueError(f"needs[{n}].want: {want!r} is not in properties")
            for kind in need.kinds:
                if kind not in self.things:
                    raise ValueError(f"needs[{n}].kinds: {kind!r} is not in things")
        for name, material in self.materials.items():
            for parent in material.is_:
                if parent not in self.materials:
                    raise ValueError(f"materials.{name}.is: {parent!r} is not in materials")
        overlap = sorted(set(self.things) & set(self.brands))
        if overlap:
            raise ValueError(f"brands: {', '.join(overlap)} also in things")
        del kinds
        return self


class Household:
    """The loaded knowledge, with its links followed."""

    def __init__(self, data: HouseholdFile) -> None:
        self.data = data
        self.entries: dict[str, ThingEntry] = {**data.things, **data.brands}
        for name in [n for n in self.entries if "-" in n]:  # 'band-aid' is also read 'band aid'
            self.entries.setdefault(name.replace("-", " "), self.entries[name])
        self.brands = frozenset(data.brands)
        self._same_as: dict[str, list[str]] = {}
        for name, entry in self.entries.items():
            for other in entry.same:
                self._same_as.setdefault(other, []).append(name)

    def knows(self, name: str) -> bool:
        return name in self.entries

    def kinds(self, name: str) -> tuple[str, ...]:
        """`name` and everything it is a kind of, nearest first (breadth first)."""
        if name not in self.entries:
            return ()
        seen = [name]
        i = 0
        while i < len(seen):
            kind = seen[i]
            same = [*self.entries[kind].same, *self._same_as.get(kind, ())]
            for parent in (*same, *self.entries[kind].is_):
                if parent not in seen:
                    seen.append(parent)
            i += 1
        return tuple(seen)

    def made_of(self, material: str, wanted: str) -> bool:
        """Whether `material` is a kind of the `wanted` one (terracotta is clay, oak is wood),
        through the `materials` links."""
        seen, todo = {material}, [material]
        while todo:
            for parent in self.data.materials.get(todo.pop(), MaterialEntry(source="general")).is_:
                if parent == wanted:
                    return True
                if parent not in seen:
                    seen.add(parent)
                    todo.append(parent)
        return False

    def has(self, name: str, prop: str) -> bool | None:
        """Whether `name` has `prop`, by the nearest entry that says (None: none says)."""
        for kind in self.kinds(name):
            entry = self.entries[kind]
            if prop in entry.has:
                return True
            if prop in entry.lacks:
                return False
        return None

    def members(self, prop: str) -> tuple[frozenset[str], frozenset[str]]:
        """The names that have `prop` and those that lack it."""
        yes = {n for n in self.entries if self.has(n, prop) is True}
        no = {n for n in self.entries if self.has(n, prop) is False}
        return frozenset(yes), frozenset(no)

    def source_of(self, name: str) -> SourceKind | None:
        entry = self.entries.get(name)
        return entry.source if entry else None


class _UniqueKeys(yaml.SafeLoader):
    """A loader that refuses a key given twice (YAML would keep the last one silently)."""


def _mapping(loader: yaml.SafeLoader, node: yaml.MappingNode, deep: bool = False) -> dict[object, object]:
    seen: set[object] = set()
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        if key in seen:
            raise yaml.constructor.ConstructorError(
                None, None, f"the key {key!r} is given twice", key_node.start_mark
            )
        seen.add(key)
    return loader.construct_mapping(node, deep=deep)


_UniqueKeys.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping)


def parse_household(text: str, where: str) -> Household:
    """Validate the YAML `text` of a household file; errors name `where` and the field."""
    try:
        raw = yaml.load(text, Loader=_UniqueKeys)
    except yaml.YAMLError as error:
        raise InputError(f"{where}: not valid YAML: {error}") from None
    try:
        return Household(HouseholdFile.model_validate(raw))
    except ValidationError as error:
        first = error.errors()[0]
        field = ".".join(str(p) for p in first["loc"]) or "(top level)"
        raise InputError(f"{where}: field {field}: {first['msg']}") from None


def load_household(path: Path = HOUSEHOLD_FILE) -> Household:
    """The household knowledge in `path` (default: the file shipped in the package)."""
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise InputError(f"{path}: cannot read the household knowledge: {error}") from None
    return parse_household(text, str(path))


@lru_cache(maxsize=1)
def household() -> Household:
    """The shipped knowledge, loaded once per process."""
    return load_household()


def names_in(household_: Household, texts: Iterable[str]) -> list[str]:
    """The entries named by `texts` (lower case, spaces for hyphens tried too), in order."""
    found: list[str] = []
    for text in texts:
        for form in (text, text.replace("-", " ")):
            if household_.knows(form) and form not in found:
                found.append(form)
    return found
