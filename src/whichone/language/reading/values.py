"""Attribute values of expanded objects: a group's attribute spread over its objects, and
what the expander notes while it does (defaults taken, features assumed)."""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace

from whichone.language.reading.groups import GroupAttribute, ObjectGroup
from whichone.language.reading.wordlists import mapping, words
from whichone.language.reading.words import (
    COMPARATIVES,
    ORDINAL_KEYS,
    SIZE_WORDS,
    ordinal_value,
    plural,
    singular,
)
from whichone.scene import AttributeValue, SceneObject

ORDER_WORDS = {
    "row": "from left to right", "column": "from front to back", "grid": "front row first, left to right",
    "stack": "from bottom to top", "pile": "from bottom to top", "pyramid": "bottom layer first",
    "scattered": "in the order given", "single": "",
}  # fmt: skip


@dataclass
class _Notes:
    unread: list[str] = field(default_factory=list)
    assumptions: list[str] = field(default_factory=list)
    features: set[str] = field(default_factory=set)

    def assume(self, text: str, *features: str) -> None:
        if text not in self.assumptions:
            self.assumptions.append(text)
        self.features.update(features)


# --- values --------------------------------------------------------------------------------


def _values(group: ObjectGroup, attribute: GroupAttribute, notes: _Notes) -> list[AttributeValue | None]:
    n = group.count
    key = attribute.name.strip().lower()
    many = plural(group.category)
    order = ORDER_WORDS[group.arrangement]
    if attribute.all_different:
        if key not in ORDINAL_KEYS:
            notes.unread.append(f"the {n} {many} differ in {key}, but which {key}s was not said")
            return [None] * n
        if n > 1:
            notes.assume(f"the {n} {many} differ in {key}, but which is which was not said: assumed "
                         f"{key} growing {order}", f"ordinal:{key}")  # fmt: skip
        return [k + 1 for k in range(n)]
    texts = [v.strip().lower() for v in attribute.values]
    if attribute.counts:
        sequence = [t for t, c in zip(texts, attribute.counts, strict=True) for _ in range(c)]
    elif len(texts) == 1:
        sequence = texts * n
    else:
        sequence = texts
    sequence = (sequence + [""] * n)[:n]
    values = [_value(key, t) for t in sequence]
    distinct = {v for v in values if v is not None}
    some = bool(distinct) and None in values  # "one of them is empty": which one was not said either
    if not attribute.in_order and (len(distinct) > 1 or some):
        kind = "ordinal" if all(_number(key, v) is not None for v in distinct) else "attr"
        shown = ", ".join(t or "?" for t in sequence)
        notes.assume(f"which of the {n} {many} has which {key} was not said: assumed {shown} {order}".rstrip(),
                     f"{kind}:{key}")  # fmt: skip
    return values


def _value(key: str, text: str) -> AttributeValue | None:
    if not text:
        return None
    if text in SIZE_WORDS:
        return text  # a word until it is known to compare (`sizes_as_compared`)
    number = ordinal_value(key, text)
    if number is None:
        return text
    return int(number) if number.is_integer() else number



_Said = dict[int, dict[str, AttributeValue]]


def sizes_as_compared(objects: tuple[SceneObject, ...]) -> tuple[SceneObject, ...]:
    """Objects whose ordinal values are ranks only where they are compared.

    A size ranks an object only among objects of the same kind that differ in it ("a big jug
    and a small one"): there the words become numbers. Said of the only box ("a little box"),
    or alike of every box ("three little boxes"), it sets none apart and is left out (scene
    files record such a word about as often as not). A comparative or superlative ("the
    taller one") always compares: of two, the other is the opposite.
    """
    kinds: dict[str, list[int]] = {}
    for i, obj in enumerate(objects):
        kinds.setdefault(obj.category, []).append(i)
    said: _Said = {i: dict(o.attributes) for i, o in enumerate(objects)}
    for members in kinds.values():
        for key in ORDINAL_KEYS:
            values = [said[i].get(key) for i in members]
            if all(v is None for v in values):
                continue
            _rank_or_word(key, members, values, said)
    return tuple(
        replace(o, attributes=said[i]) if said[i] != dict(o.attributes) else o for i, o in enumerate(objects)
    )


def _rank_or_word(key: str, members: list[int], values: list[AttributeValue | None], said: _Said) -> None:
    """Set `key` on `members` as ranks where the values compare them, as words where not."""
    distinct = {v for v in values if v is not None}
    comparing = any(isinstance(v, str) and v in COMPARATIVES for v in distinct)
    if not comparing and len(distinct) == 1 and (len(members) == 1 or None not in values):
        for i in members:  # "a little box", "three little pots": no rank, and no use to ask on
            said[i].pop(key, None)
        return
    numbers = [_number(key, v) for v in values]
    known = {n for n in numbers if n is not None}
    if comparing and len(known) == 1 and len(members) == 2:
        said_one = known.pop()  # "the taller one" of two: the other is the shorter
        numbers = [n if n is not None else (said_one - 1 if said_one > 3 else said_one + 1) for n in numbers]
    for i, value in zip(members, numbers, strict=True):
        if value is None:
            said[i].pop(key, None)
        else:
            said[i][key] = int(value) if float(value).is_integer() else value


def _number(key: str, value: AttributeValue | None) -> float | None:
    if value is None:
        return None
    if isinstance(value, str):
        return ordinal_value(key, value)
    return float(value)


_BETWEEN = r"(?:['\u2019]s)?[\s\-&+.]+"


def as_written(value: str, text: str) -> str:
    """A brand as the description writes it ('oral b' -> 'oral-b', 'hellmann' -> "hellmann's"),
    lower case; `value` itself where the text does not hold it."""
    words = value.split()
    if not words:
        return value
    pattern = r"(?<![A-Za-z])" + _BETWEEN.join(map(re.escape, words)) + r"(?:['\u2019]s)?(?![A-Za-z])"
    found = re.search(pattern, text, flags=re.IGNORECASE)
    if found is None:
        return value
    joined = re.search(r"(?:[A-Z][A-Za-z]*-)+$", text[: found.start()])  # "Oral-B": one name
    start = joined.start() if joined else found.start()
    return " ".join(text[start : found.end()].lower().replace("\u2019", "'").split())


def brands_as_written(objects: tuple[SceneObject, ...], text: str) -> tuple[SceneObject, ...]:
    """`objects` with each brand spelt as in `text`: hyphens, '&' and a possessive 's are the name's;
    a code in a brand's place ('AA batteries', 'HB pencils') is the kind or grade it gives."""
    out = []
    codes = mapping("codes")
    for obj in objects:
        brand = obj.attributes.get("brand")
        if isinstance(brand, str) and brand in codes and codes[brand] not in obj.attributes:
            said = {k: v for k, v in obj.attributes.items() if k != "brand"}
            obj = replace(obj, attributes={**said, codes[brand]: brand})
            brand = None
        elif isinstance(brand, str) and (named := brand.rsplit(" ", 1))[-1] in codes and len(named) == 2 \
                and isinstance(held := obj.attributes.get("contents"), str):  # fmt: skip
            held = f"{named[1]} {held}"
            obj = replace(obj, attributes={**obj.attributes, "brand": named[0], "contents": held})
            brand = named[0]  # "a box of Duracell AA batteries": Duracell's, holding AA batteries
        if isinstance(brand, str) and (written := as_written(brand, text)) != brand:
            said = {**obj.attributes, "brand": written}
            maker, _, product = written.partition("'s ")
            if product and "contents" not in said:  # "Kellogg's Corn Flakes": the maker's product
                said["brand"], said["contents"] = maker + "'s", product
            obj = replace(obj, attributes=said)
        out.append(obj)
    return tuple(out)


_WORD = re.compile(r"[a-z]+(?:['\u2019][a-z]+)?")


def contents_as_written(objects: tuple[SceneObject, ...], text: str) -> tuple[SceneObject, ...]:
    """`objects` with each `contents` in the number the description gives it: 'a jar of
    buttons' holds buttons, 'a cup of tea' tea. The reader names things in the singular;
    what a container holds is said as written, as people say it ('the tin of tomatoes')."""
    written = _WORD.findall(text.lower())
    cache: dict[str, str] = {}
    out = []
    for obj in objects:
        held = obj.attributes.get("contents")
        if isinstance(held, str) and held:
            if held not in cache:
                cache[held] = _as_written(held, written)
            if cache[held] != held:
                obj = replace(obj, attributes={**obj.attributes, "contents": cache[held]})
        out.append(obj)
    return tuple(out)


def _as_written(held: str, written: list[str]) -> str:
    """`held` ('cherry tomato') as the words of the text give it ('cherry tomatoes'), when the
    text says it only in the plural; `held` itself otherwise."""
    words = held.split()
    n = len(words)
    plurals: list[str] = []
    for k in range(len(written) - n + 1):
        if written[k : k + n - 1] != words[:-1]:
            continue
        last = written[k + n - 1]
        if last == words[-1]:
            return held  # said in the singular somewhere: as read
        if last != words[-1] and (singular(last) == words[-1] or last in (words[-1] + "s", words[-1] + "es")):
            plurals.append(last)
    return " ".join([*words[:-1], plurals[0]]) if plurals else held



def wines_as_contents(objects: tuple[SceneObject, ...]) -> tuple[SceneObject, ...]:
    """`objects` with a glass or bottle of a wine's colour ('a glass of red') holding that wine."""
    out = []
    for obj in objects:
        held = obj.attributes.get("contents")
        if held in words("wine_colors") and obj.category.rsplit(" ", 1)[-1] in words("wine_vessels"):
            obj = replace(obj, attributes={**obj.attributes, "contents": f"{held} wine"})
        out.append(obj)
    return tuple(out)
