"""Word senses: whether a noun names a thing that can stand on a table, and its lemma.

WordNet decides by the noun's senses: a thing when its most frequent sense is an
artifact, food, plant, natural object, substance or animal, or when that sense is only
weakly abstract (a quantity, group, body part, person or communication: "mug", "book",
"atlas", "lid") and one of its next senses is physical. A noun whose first sense is a
place, time, attribute, act, state or the like is not a thing. The data files add what
WordNet cannot tell (the table, an edge, the spine of a book, a centimetre, a guest);
an unknown word (a brand, a title) in a noun's slot is a thing. Without WordNet the
lists alone decide.
"""

from __future__ import annotations

from collections.abc import Collection
from functools import lru_cache

from whichone.language.reading.wordlists import words
from whichone.language.reading.words import ATTRIBUTE_NOUNS, singular
from whichone.language.wordnet import WordNet, WordNetMissing, open_wordnet

PHYSICAL = frozenset(
    {"noun.artifact", "noun.food", "noun.plant", "noun.object", "noun.substance", "noun.animal"}
)
WEAK = frozenset({"noun.quantity", "noun.group", "noun.body", "noun.person", "noun.communication",
                  "noun.Tops", "noun.possession"})  # fmt: skip
KINDS = ("measure", "place", "part", "person")
PLACE_SENSES = frozenset({"building.n.01", "room.n.01", "facility.n.01", "establishment.n.04", "location.n.01",
                          "geographical_area.n.01", "celestial_body.n.01", "furniture.n.01",
                          "body_of_water.n.01", "white_goods.n.01", "storage_space.n.01",
                          "plumbing_fixture.n.01"})  # fmt: skip
"""WordNet senses whose nouns are no tabletop thing: buildings and rooms, places, the sun, furniture,
large appliances, cupboards and drawers, sinks and taps ("still in the dishwasher", "by the fridge",
"back in the cupboard", "next to the sink")."""
_ENCLOSURES = frozenset({"building.n.01", "room.n.01", "facility.n.01", "establishment.n.04", "furniture.n.01",
                         "white_goods.n.01", "storage_space.n.01", "plumbing_fixture.n.01"})  # fmt: skip
"""Where a thing put is away from the table: a building, a room, furniture, a store, a sink ('in the
shed', 'on the bed'; not 'in the corner', a place on the table)."""
_STORES = frozenset({*_ENCLOSURES, "home_appliance.n.01"})
_DEPICTIONS = frozenset({"representation.n.02", "artwork.n.01", "graphic_art.n.01", "art.n.01"})
TOY_WORDS = frozenset({"toy", "model", "miniature", "lego", "play"})
"""A toy or a model of a place is a thing: 'a toy garage', 'a Lego fire station'."""


@lru_cache(maxsize=1)
def wordnet() -> WordNet | None:
    found = open_wordnet()
    return None if isinstance(found, WordNetMissing) else found


@lru_cache(maxsize=4096)
def first_lexnames(noun: str) -> tuple[str, ...]:
    """The lexicographer files of a noun's first three senses ('noun.food', 'noun.artifact');
    empty without WordNet."""
    net = wordnet()
    return tuple(s.lexname for s in net.senses(noun)[:3]) if net is not None else ()


def _listed(noun: str) -> str | None:
    for kind, name in (("measure", "measures"), ("place", "places"), ("part", "parts"), ("person", "people")):
        if noun in words(name):
            return kind
    return None


@lru_cache(maxsize=8192)
def kind_of(noun: str) -> str:
    """'thing', or why not: 'measure', 'place', 'part', 'person' (people, time, abstractions), 'abstract'."""
    noun = " ".join(noun.lower().split())
    last = noun.rsplit(" ", 1)[-1]
    listed = _listed(noun)
    if listed is not None:
        return listed
    net = wordnet()
    whole = net.senses(noun) if net is not None and last != noun else ()
    if whole and whole[0].lexname in PHYSICAL:
        return "thing"  # "drill bit", "tape measure": the compound is a thing, whatever its head alone is
    if _instrument(noun):
        return "thing"  # "a card reader", "a CD player": a tool named by what it works on
    listed = _listed(last) if last != noun else None
    if listed is not None:
        return listed
    if last in ATTRIBUTE_NOUNS:
        return "abstract"  # "colours left to right: ...", "of different sizes": what things are like
    if noun in words("numbers"):
        return "measure"  # "the first three have basil": a number is how many, never a thing
    if last in words("household") or singular(last) in words("household"):
        return "thing"  # an everyday thing, whatever WordNet's first sense ("wrench": a twist)
    if net is None:
        return "thing"
    senses = net.senses(noun) or (net.senses(last) if last != noun else ())
    if not senses:
        return "thing"  # a brand, a title, a word WordNet does not know: in a noun's slot, a thing
    first = senses[0].lexname
    if net.closure(senses[0].name) & PLACE_SENSES and not any(w in TOY_WORDS for w in noun.split()):
        return "place"  # a room, a building, a shop, a garden, the sun: where things are, or far away
    if first == "noun.shape" and last != noun:
        return "thing"  # "fabric squares", "a Rubik's cube": a shape of something is a thing
    if first in PHYSICAL or first == "noun.possession":  # a coin is money, and money is a possession
        return "thing"
    if first == "noun.communication" and "artifact.n.01" in net.closure(senses[0].name):
        return "thing"  # "a dictionary", "a cookbook": a written work WordNet files as a made thing (a book)
    if first in WEAK and any(s.lexname in PHYSICAL - {"noun.animal"} for s in senses[1:5]):
        return "thing"
    if first not in WEAK and len(senses) > 1 and senses[1].lexname in PHYSICAL - {"noun.animal"} \
            and first not in ("noun.location", "noun.time", "noun.shape"):
        return "thing"
    if any(net.closure(s.name) & _PUBLICATIONS for s in senses[:2]):
        return "thing"  # "a thick dictionary", "a cookbook": a published work is a printed copy on the table
    if first == "noun.quantity":
        return "measure"
    if first in ("noun.location", "noun.shape"):
        return "place"
    if first in ("noun.person", "noun.time"):
        return "person"
    if first == "noun.body":
        return "part"
    return "abstract"


_PUBLICATIONS = frozenset({"publication.n.01"})
"""Published works: a dictionary, an atlas, a cookbook, a magazine are copies one can put down."""


def _instrument(noun: str) -> bool:
    """'card reader', 'seam ripper', 'CD player': an -er noun whose first WordNet sense is a person,
    after a physical thing it works on, names the instrument (English makes tools so), unless the
    compound itself is known."""
    net = wordnet()
    before = noun.split()
    last = before.pop() if before else ""
    if net is None or not before or not last.endswith(("er", "or")) or net.senses(noun):
        return False
    if first_lexnames(last)[:1] != ("noun.person",):  # "a seam ripper": its first sense a person
        return False
    modifier = net.senses(before[-1])
    return bool(modifier) and modifier[0].lexname in ("noun.artifact", "noun.food", "noun.substance")


@lru_cache(maxsize=4096)
def is_container(noun: str) -> bool:
    """Whether a noun names a container (a cup, a tin, a basket), by WordNet's first sense."""
    net = wordnet()
    if net is None:
        return noun.rsplit(" ", 1)[-1] in ("cup", "mug", "bowl", "box", "jar", "tin", "pot", "bottle", "basket")
    senses = net.senses(noun) or net.senses(noun.lower().rsplit(" ", 1)[-1])
    return any(net.closure(s.name) & _CONTAINER_SENSES for s in senses[:3] if s.lexname == "noun.artifact")


_CONTAINER_SENSES = frozenset({"container.n.01", "vessel.n.03", "receptacle.n.01",
                               "drinking_vessel.n.01", "crockery.n.01"})  # fmt: skip


def is_thing(noun: str) -> bool:
    return kind_of(noun) == "thing"


def names_a_kind_of(word: str, thing: str, everyday: Collection[str] = ()) -> bool:
    """Whether `word`, said of things of the category `thing`, says which kind of it ('two
    screwdrivers: one flathead, one Phillips'): it makes a compound with the thing's head
    that WordNet lists ('Phillips screwdriver'), or names nothing made, eaten or grown on its
    own (WordNet files 'flathead' as a fish). A word in `everyday` is a thing of its own
    ('saw' listed for tools is a saw) unless it makes such a compound."""
    if known_noun(f"{word} {thing.rsplit(' ', 1)[-1]}"):
        return True
    senses = first_lexnames(word)[:1]
    return word not in everyday and (not senses or senses[0] not in PHYSICAL - {"noun.animal"})


@lru_cache(maxsize=8192)
def known_noun(word: str) -> bool:
    """Whether WordNet knows `word` (any form) as a noun; False without WordNet."""
    net = wordnet()
    return net is not None and bool(net.senses(word))


_NOT_UNITS = frozenset({"lot", "bit", "lots", "bits"})


@lru_cache(maxsize=1024)
def is_unit(word: str) -> bool:
    """Whether a word is a unit of measure ('g', 'ml', 'litre', 'inches', 'grit'): a listed unit, or
    a listed measure whose first WordNet sense is a quantity ('a lot', 'a bit' are vague amounts,
    not units)."""
    word = " ".join(word.lower().split())
    if word in words("units") or singular(word) in words("units"):
        return True
    if word in _NOT_UNITS or (word not in words("measures") and singular(word) not in words("measures")):
        return False
    net = wordnet()
    senses = net.senses(word) if net is not None else ()
    return not senses or senses[0].lexname == "noun.quantity" or word in ("foot", "feet")


@lru_cache(maxsize=4096)
def depicts(noun: str) -> bool:
    """Whether a noun names a picture or a likeness ('a photo', 'a drawing', 'a figurine'): what it
    is 'of' is shown on it ('a photo of his dog' has no dog on the table)."""
    net = wordnet()
    senses = net.senses(noun)[:2] if net is not None else ()
    return any(net.closure(s.name) & _DEPICTIONS for s in senses) if net is not None else False


@lru_cache(maxsize=4096)
def shaker_of(noun: str) -> str | None:
    """'<noun> shaker' where WordNet files that under a shaker ('salt shaker', 'pepper shaker'), or
    None: a seasoning said alone as a thing on a table is the shaker it is served in ('the salt
    and pepper'), never the loose substance."""
    net = wordnet()
    if net is None or not noun.isalpha():
        return None
    name = f"{noun} shaker"
    under = (net.hypernyms(s.name) for s in net.senses(name))
    return name if any(_SHAKERS & set(names) for names in under) else None


_SHAKERS = frozenset({"shaker.n.03"})


@lru_cache(maxsize=4096)
def purpose_compound(gerund: str, noun: str) -> bool:
    """Whether '<gerund> <noun>' names a made thing by what it is for ('reading glasses', 'a
    spinning top', 'a sewing box'): the gerund names an activity (WordNet's first sense an act,
    a skill or a communication) and is no adjective, and the noun is a made thing; 'boiling
    water', 'a steaming mug', 'a ticking clock' and 'a sleeping cat' say what they are doing."""
    net = wordnet()
    if net is None or not gerund.endswith("ing") or net.known_as(gerund, "a"):
        return False
    first, after = net.senses(gerund)[:1], net.senses(noun)[:1]
    return bool(first and after) and first[0].lexname in _ACTIVITIES and after[0].lexname == "noun.artifact"


_ACTIVITIES = frozenset({"noun.act", "noun.cognition", "noun.communication"})


@lru_cache(maxsize=8192)
def known_word(word: str) -> bool:
    """Whether `word` is an English word of any part of speech (True without WordNet, which
    cannot tell: a brand is then never guessed)."""
    net = wordnet()
    return net is None or net.known_word(word)


@lru_cache(maxsize=8192)
def noun_only(word: str) -> bool:
    """Whether WordNet knows `word` as a thing and never as an adjective ('glue', 'tape'), so that
    before another noun it is a modifier noun ('a glue gun'), whatever the tagger said."""
    net = wordnet()
    senses = net.senses(word) if net is not None else ()
    return net is not None and bool(senses) and senses[0].lexname in PHYSICAL and not net.known_as(word, "a")


@lru_cache(maxsize=8192)
def noun_lemma(word: str, parsed: str) -> str:
    """The singular of a noun tagged plural: the parser's lemma where WordNet knows it as a
    noun, else WordNet's own base form ('atlas' stays 'atlas', 'knives' is 'knife')."""
    net = wordnet()
    if net is None:
        return parsed if parsed != word else singular(word)
    if parsed != word and known_noun(parsed) and net.base_form(parsed) == parsed:
        return _thing_form(parsed, singular(word))
    base = net.base_form(word)
    return base if base else singular(word)


def _thing_form(parsed: str, regular: str) -> str:
    """Of two singulars of one plural, the regular one where it names a thing: the parser reads
    'syringes' as the plural of 'syrinx' (a panpipe), but a plural is regular unless English says
    otherwise, and 'syringe' is a made thing; 'leaves' stay leaves ('leave' is no thing)."""
    if regular == parsed or not known_noun(regular):
        return parsed
    first = first_lexnames(regular)[:1]
    return regular if first and first[0] in PHYSICAL else parsed


@lru_cache(maxsize=4096)
def elsewhere(noun: str, inside: bool) -> bool:
    """Whether a thing said to be in (`inside`) or on `noun` is somewhere else than the table: a
    building, a room, furniture or a store ('in the shed', 'on the bed', 'back in the cupboard'),
    or, for 'in', an appliance ('in the oven'); a thing on the stove, in a box or in the corner
    is where the stove, the box or the corner is."""
    net = wordnet()
    senses = net.senses(noun)[:1] if net is not None else ()
    if net is None or any(w in TOY_WORDS for w in noun.split()):
        return False
    return any(net.closure(s.name) & (_STORES if inside else _ENCLOSURES) for s in senses)
