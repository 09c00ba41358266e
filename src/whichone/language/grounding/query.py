"""What a request is read into: a head, modifiers, and the scene words it was read against.

Plain frozen values: `parse` builds them, `evaluate` evaluates them. A
`RelationMod` or `ExclusionMod` holds another `NounPhrase` ("in the blue bowl"), so a
query is a small tree; it is never sent to a model.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from whichone.language.lexicon import Axis, Direction, OrdinalWord, tokens
from whichone.scene import Scene


@dataclass(frozen=True)
class Head:
    """What kind of thing is asked for: scene categories, a concept, another noun, or anything."""

    said: str
    kind: Literal["category", "concept", "noun", "vague", "object", "unknown"]
    """`unknown`: a statement it could not read ('my nose is stuffed up'): every object is unsure."""
    categories: tuple[str, ...] = ()
    concept: str = ""
    ids: tuple[str, ...] = ()
    """For kind `object`: the object ids the request names ('cup-3')."""


@dataclass(frozen=True)
class ValueMod:
    """An attribute value ('blue', 'milka', 'wooden' -> wood); `kind` when the word is a known kind."""

    said: str
    value: str
    kind: str | None = None
    negated: bool = False


@dataclass(frozen=True)
class ConceptMod:
    said: str
    concept: str
    negated: bool = False


@dataclass(frozen=True)
class OrdinalMod:
    said: str
    word: OrdinalWord


@dataclass(frozen=True)
class ExtremeMod:
    said: str
    axis: Axis
    direction: Direction


@dataclass(frozen=True)
class MiddleMod:
    """The middle row, column or layer: along `axis`, else along the axis with the most levels."""

    said: str
    axis: Axis | None = None


@dataclass(frozen=True)
class RankMod:
    """'the second from the left': `side` None until a 'from the ...' phrase gives it."""

    said: str
    rank: int
    side: tuple[Axis, Direction] | None = None


@dataclass(frozen=True)
class RelationMod:
    """A relation to other objects: in, on, under, above, has, near, behind, front-of, left-of, right-of;
    `part` for a part of the object itself ('with the flat tip'), which the scene does not list."""

    said: str
    relation: str
    ref: NounPhrase
    negated: bool = False
    other: bool = False
    """'the other one': the reference is the other candidates of the same kind."""


@dataclass(frozen=True)
class ExclusionMod:
    said: str
    ref: NounPhrase


Modifier = ValueMod | ConceptMod | OrdinalMod | ExtremeMod | MiddleMod | RankMod | RelationMod | ExclusionMod
RELATIVE_KINDS = (OrdinalMod, ExtremeMod, MiddleMod, RankMod)
"""Modifiers compared among the candidates left by the others, so applied after them."""


@dataclass(frozen=True)
class NounPhrase:
    said: str
    head: Head
    modifiers: tuple[Modifier, ...] = ()
    unresolved: tuple[str, ...] = ()


@dataclass(frozen=True)
class Query:
    """A request read: alternatives ('an apple or a plum') whose matches are united."""

    text: str
    phrases: tuple[NounPhrase, ...]


@dataclass(frozen=True)
class Vocabulary:
    """The scene's own words: categories in scene order and categorical values."""

    categories: tuple[str, ...]
    values: frozenset[str]
    ids: dict[str, tuple[str, str]]
    """Lower-case object id -> (id, category), so a request may name an object by its id."""
    names: frozenset[str] = frozenset()
    """Brand and kind values: they name an object even when they are also nouns ('crest')."""

    @staticmethod
    def of(scene: Scene) -> Vocabulary:
        categories = tuple(dict.fromkeys(o.category for o in scene.objects))
        values = frozenset(value_key(v) for o in scene.objects for v in o.categorical().values())
        names = frozenset(
            value_key(v) for o in scene.objects for k, v in o.categorical().items() if k.lower() in NAME_KEYS
        )
        ids = {o.id.lower(): (o.id, o.category) for o in scene.objects}
        return Vocabulary(categories, values | first_words(names) | name_forms(names), ids, names)


def first_words(names: frozenset[str]) -> frozenset[str]:
    """'the Jack' for Jack Daniel's: the first word of a brand of several, where it is no
    word of its own kind (a colour, an adjective, a short word: not 'red' of Red Bull)."""
    from whichone.features.colors import basic_color
    from whichone.language.lexicon import DETERMINERS, MATERIAL_ADJECTIVES, STATE_ADJECTIVES

    out = set()
    for name in names:
        first, *rest = name.split()
        if rest and len(first) > 3 and basic_color(first) is None and first not in DETERMINERS \
                and first not in MATERIAL_ADJECTIVES and first not in STATE_ADJECTIVES and first not in _PLAIN:
            out.add(first)
    return frozenset(out)


def name_forms(names: frozenset[str]) -> frozenset[str]:
    """Other ways a brand is said: in the plural for its things ('the Crayolas', 'my Ray-Bans'),
    and, for a brand led by an article or a saint's title ('San Pellegrino', 'La Croix'), by
    the rest of its name."""
    out = set()
    for name in names:
        words = name.split()
        last = words[-1]
        if (last.isalpha() or "-" in last) and not last.endswith("s") and len(last) > 2:
            out.add(" ".join([*words[:-1], last + "s"]))
        if len(words) > 1 and words[0] in _LEADS and len(" ".join(words[1:])) > 3:
            out.add(" ".join(words[1:]))
    return frozenset(out)


_LEADS = frozenset(("san", "santa", "st", "saint", "le", "la", "el", "los", "las", "les", "il", "the"))
"""Words that lead a brand and are left off when it is said ('Pellegrino', 'Croix')."""


_PLAIN = frozenset(("sweet", "diet", "light", "fresh", "extra", "super", "mini", "classic", "original", "pure",
                    "natural", "little", "big", "baby", "ocean", "texas", "head", "canada", "grey", "blue"))
"""First words of brands that are common words in requests ('sweet' of Sweet Baby Ray's)."""


NAME_KEYS = frozenset(("brand", "kind", "type", "product", "variety", "make"))
"""Attribute keys whose values name what an object is ('brand: red bull' is an energy drink)."""


def value_key(value: str) -> str:
    """A value as the request reader splits words ("Burt's Bees" -> "burt 's bees")."""
    return " ".join(tokens(value)) or value.lower()
