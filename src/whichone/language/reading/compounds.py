"""What a compound noun phrase is called: 'watering can' stays one name, 'shampoo bottle' is a bottle.

A person names a thing by the compound when the compound is a word of its own (WordNet
has it as a lemma, spaced or closed: "tape measure", "paper clip", "jam jar" as
"jamjar"). A compound English makes up on the spot for a food ("sourdough loaf",
"shortbread biscuits") names the food by its head, the modifier saying which kind; so
does one for a container, which says what it holds, is for or is made of ("a spice
jar", "a shampoo bottle", "a biscuit tin", "a wire basket", "a pint glass"). Boxes and
packs are the exception: English names them by what they are for ("a juice box", "an
egg carton", "a seed packet"), and so is a container named for what is done with it ("a
measuring jug", "a wash bottle", "a paint pot": a modifier English uses mostly as a verb). An
adjective before its head says the kind even where WordNet lists the pair, if WordNet files
the pair under its head ("an adjustable wrench" is a wrench; "a graduated cylinder" is no
cylinder). Any other made-up compound keeps its words ("glue gun",
"label printer"): its head alone would name something else, or people name it by the
whole, unless its modifier names a place or a person, which says where or whose it is ("a lab
notebook", "a library book", "kid scissors" are a notebook, a book, scissors; a bare location
word says no such thing: "a place card" keeps its words). A toy is never
named by its head ("a toy car" is no car).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

from whichone.language.reading import words as w
from whichone.language.reading.brands import names_a_standard, thing_of_brand
from whichone.language.reading.chunk_types import CONTAINERS
from whichone.language.reading.parse import Token
from whichone.language.reading.senses import (
    TOY_WORDS,
    first_lexnames,
    is_container,
    kind_of,
    known_noun,
    known_word,
    noun_lemma,
    purpose_compound,
    wordnet,
)


@dataclass
class Naming:
    """The name a compound gives its thing, and what its dropped modifiers say."""

    head: list[str]
    kinds: list[str] = field(default_factory=list)
    brand: str | None = None


def lexical(words: list[str]) -> bool:
    """Whether these words are one noun of English: a WordNet lemma, spaced or closed."""
    if len(words) < 2:
        return True
    return known_noun(" ".join(words)) or known_noun("".join(words)) or known_noun("-".join(words))


@lru_cache(maxsize=4096)
def vessel_for_food(modifier: str, head: str) -> bool:
    """Whether '<modifier> <head>', a noun WordNet lists, is a vessel or a piece of tableware
    named for the food or drink it is for, filed directly under its head ('a coffee mug', 'a
    dinner plate', 'a jam jar', 'a soup bowl'): a person calls it by its head, the modifier
    saying its kind. Not so where the head alone also names a material or a food ('a wine
    glass', 'a butter dish': a glass is first a material, a dish also a meal), or where WordNet
    files the compound elsewhere ('an egg cup' is crockery, 'a sugar bowl' a dish, 'a butter
    knife' a table knife)."""
    net = wordnet()
    if net is None or first_lexnames(modifier)[:1] != ("noun.food",) \
            or set(first_lexnames(head)) & {"noun.substance", "noun.food"}:  # fmt: skip
        return False
    senses = net.senses(f"{modifier} {head}") or net.senses(f"{modifier}{head}")
    if not senses or not net.closure(senses[0].name) & _SERVING_SENSES:
        return False
    return any(head in net.lemma_names(name) for name in net.hypernyms(senses[0].name))


_SERVING_SENSES = frozenset({"container.n.01", "tableware.n.01"})


def named_by_head(modifier: str, head: str) -> bool:
    """Whether a made-up compound is named by its head alone: a food ('a sourdough loaf' is a
    loaf: its first senses are food, none a made thing), or a container ('a spice jar' is a
    jar holding spice, 'a pint glass' a glass holding a pint)."""
    heads = first_lexnames(head)
    if heads and heads[0] == "noun.food" and "noun.artifact" not in heads:
        return True
    act = first_lexnames(modifier)[:1] == ("noun.act",) or _mostly_a_verb(modifier)
    if modifier in TOY_WORDS or act or purpose_compound(modifier, head):
        return False  # "a measuring jug", "a wash bottle": named for what is done with it
    if _a_made_place(modifier) or first_lexnames(modifier)[:1] == ("noun.person",):
        return True  # "a lab notebook", "a library book", "kid scissors": where or whose, not what it is
    return (head in CONTAINERS or is_container(head)) and not _a_box(head)


def _a_made_place(noun: str) -> bool:
    """Whether a noun before a head says where the thing is used: a place, but not a bare location
    word (WordNet's first sense a location: 'a place card', 'a corner shelf' keep their words)."""
    return kind_of(noun) == "place" and first_lexnames(noun)[:1] != ("noun.location",)


@lru_cache(maxsize=4096)
def _mostly_a_verb(word: str) -> bool:
    """Whether English uses `word` mostly as a verb (WordNet's tagged counts: at least twice as often,
    and often enough to tell), so that before a container it says what is done with it ('a wash
    bottle', 'a weigh boat', 'a squeeze bottle', 'a paint pot'), not what it holds ('a water
    bottle', 'a spice jar') or how it is made ('a brush pot', 'a zip bag')."""
    net = wordnet()
    if net is None:
        return False
    as_verb = net.tagged_count(word, "v")
    return as_verb >= _TOLD and as_verb >= 2 * net.tagged_count(word, "n")


_TOLD = 5
"""Tagged uses below which WordNet's counts say nothing of a word's usual part of speech."""


_BOX_SENSES = frozenset({"box.n.01", "package.n.02"})


@lru_cache(maxsize=4096)
def _a_box(noun: str) -> bool:
    """Whether the noun names a box or a pack: English names those by what they are for ('a juice
    box', 'an egg carton', 'a seed packet', 'a jewellery box'), the compound being the name."""
    net = wordnet()
    return net is not None and any(net.closure(s.name) & _BOX_SENSES for s in net.senses(noun)[:3])


@lru_cache(maxsize=4096)
def kind_before_head(adjective: str, head: str) -> bool:
    """Whether '<adjective> <head>', a noun WordNet lists, is a <head> of the kind the adjective
    says, and named as that <head> ('an adjustable wrench', 'an electric toothbrush', 'a digital
    thermometer'): WordNet files the compound under a sense of its head. Not so where the head
    alone names something else ('a graduated cylinder' is no cylinder, 'a hot plate' no plate,
    'a sweet potato' no potato)."""
    net = wordnet()
    senses = net.senses(f"{adjective} {head}") if net is not None else ()
    if net is None or not senses or not net.known_as(adjective, "a"):
        return False  # "a petri dish": a name, not an adjective
    above = net.closure(senses[0].name) - {senses[0].name}
    return any(head in net.lemma_names(name) for name in above)


def _capitalised(tokens: list[Token] | None, k: int) -> bool:
    """Whether the first `k` words were written with capitals (a brand that is also an English
    word, 'Dove' or 'Mars', is a brand only so)."""
    return tokens is not None and len(tokens) >= k and all(t.capital for t in tokens[:k])


def _leading_brand(words: list[str], tokens: list[Token] | None) -> int:
    """How many first words of a compound are a brand: a listed brand ('Oral B electric
    toothbrush'), or a capitalised word English does not know ('a Brita water bottle',
    'the Xbox controller'), with a noun after it. A listed brand of several words ('MacBook
    Air') is one name, mapped by the brands list."""
    if thing_of_brand(" ".join(words)) is not None:
        return 0
    for k in (2, 1):
        if len(words) > k and thing_of_brand(" ".join(words[:k])) is not None \
                and (k > 1 or _capitalised(tokens, k) or not known_word(words[0])):  # fmt: skip  # a white dove
            return k
    token = tokens[0] if tokens else None
    if token is not None and token.capital and token.pos == "PROPN" and not known_word(words[0]) \
            and not names_a_standard(words[0]):  # fmt: skip  # "a USB stick" is no brand's stick
        return 1
    return 0


def name_compound(words: list[str], tokens: list[Token] | None = None) -> Naming:
    """The name of a thing said with the nouns `words` (last: the head, already singular)."""
    if len(words) > 1 and words[0] not in TOY_WORDS and (branded := _leading_brand(words, tokens)):
        naming = name_compound(words[branded:], tokens[branded:] if tokens is not None else None)
        naming.brand = " ".join(words[:branded])  # "my Brita water bottle": a water bottle, brand Brita
        return naming
    if len(words) == 2 and vessel_for_food(*words):
        return Naming(words[1:], kinds=words[:1])  # "a coffee mug": a mug, of kind coffee
    if len(words) < 2 or lexical(words) or words[0] in TOY_WORDS:  # a toy car is no car
        return Naming(list(words))
    suffix = next((k for k in range(1, len(words) - 1) if lexical(words[k:])), len(words) - 1)
    head, modifiers = words[suffix:], words[:suffix]
    if not named_by_head(modifiers[-1], head[-1]):
        return Naming(list(words))
    naming = Naming(head)
    for k, word in enumerate(modifiers):
        token = tokens[k] if tokens is not None and k < len(tokens) else None
        if token is not None and token.capital and token.pos == "PROPN" and k == 0:
            naming.brand = word  # "my Brita water bottle": a water bottle, brand Brita
        else:
            naming.kinds.append(word)
    return naming


def counted_name(category: str, count: int) -> str:
    """A category is a singular noun: a group read as a plural before its count was known
    ("lots of crayons ... seven") is named in the singular once counted, as any other; one
    object named in the plural ("some grapes") and a paired noun ("pliers") stay as said."""
    words = category.split()
    last = words[-1]
    if last in w.PAIRED_NOUNS or count == 1 or not w.is_plural(last):
        return category
    return " ".join([*words[:-1], noun_lemma(last, w.singular(last))])
