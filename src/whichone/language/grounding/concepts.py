"""What kinds of things fit a vague request: food, drinks, things to write or cut with...

Each `Concept` is decided first by its word lists, then by WordNet when it is installed:
an object is in the concept when the WordNet sense of its category (the first sense that
names a tabletop thing, see `whichone.language.grounding.knowledge`) has one of the
concept's anchor synsets above it and none of the excluded ones. WordNet alone gets some
wrong ("cup" has a sense meaning punch, "water" is first H2O, "box cutter" is missing), so
the word lists are checked first and win. Marker words ("decaf", "canned") are read in an
object's category words and attribute values.
"""

from __future__ import annotations

from dataclasses import dataclass

from whichone.language.grounding.household import household
from whichone.language.lexicon import phrases, words


@dataclass(frozen=True)
class Concept:
    """A kind of thing a person may ask for without naming it."""

    name: str
    noun: str
    """How the reason names it: 'apple and grapes are {noun}'."""
    members: frozenset[str]
    non_members: frozenset[str] = frozenset()
    anchors: frozenset[str] = frozenset()
    excluded: frozenset[str] = frozenset()
    lexnames: frozenset[str] = frozenset()
    """When set, the WordNet sense must come from one of these lexicographer files."""
    markers: frozenset[str] = frozenset()
    """Words in a category or attribute value that put an object in the concept."""
    anti_markers: frozenset[str] = frozenset()
    """Words that take it out ('decaf' coffee is not caffeinated)."""
    through_contents: bool = False
    """A container named after its contents counts ('can of cola', 'water bottle')."""
    through_package: bool = False
    """A category whose head names the package counts ('cola can' for 'canned')."""
    one: str = ""
    """How the reason names one of them ('a drink'); `noun` when empty."""
    any_of: tuple[str, ...] = ()
    """A property that is any of these ('a kick': spicy, caffeinated or alcoholic)."""
    closed_list: bool = True
    """The word lists are complete: a known word they do not list is not in it."""
    consumable: bool = False
    """Only food and drink can have it (sweet, fizzy): judged through what a container holds."""

    def called(self, count: int) -> str:
        """'a drink' for one, 'drinks' for several."""
        return self.one if count == 1 and self.one else self.noun


FRUIT = words(
    "apple plum grape grapes banana orange pear peach apricot cherry strawberry raspberry blueberry "
    "lemon lime mango pineapple melon watermelon kiwi fig nectarine tangerine mandarin clementine "
    "grapefruit pomegranate papaya avocado date"
)
DRINKS = words(
    "water cola soda lemonade juice milk coffee tea espresso latte cappuccino beer wine cider "
    "smoothie milkshake cocoa"
) | phrases("orange juice, apple juice, iced tea, energy drink, soft drink, sparkling water, hot chocolate")
FOOD = (
    FRUIT
    | words(
        "bread sandwich cheese yogurt yoghurt cookie biscuit cracker crackers chips crisps cake muffin "
        "donut doughnut candy sweet sweets chocolate pretzel popcorn nuts peanut almond carrot tomato "
        "cucumber pepper potato egg rice pasta soup salad pizza burger sausage ham croissant bagel "
        "cereal granola sushi noodles pie tart"
    )
    | frozenset(("chocolate bar", "candy bar", "granola bar", "energy bar", "cereal bar", "boiled egg"))
)
WRITING = words("pen pencil marker crayon chalk highlighter quill stylus") | frozenset(
    ("ballpoint pen", "fountain pen", "felt tip", "felt-tip pen", "colored pencil", "coloured pencil")
)
CUTTING = words("knife scissors razor blade scalpel saw cleaver cutter shears secateurs") | phrases(
    "box cutter, utility knife, craft knife, bread knife, paper cutter, pocket knife, stanley knife"
)
CAFFEINATED = words("coffee tea cola espresso latte cappuccino mocha americano macchiato mate coke") | phrases(
    "energy drink, iced tea, black tea, green tea, iced coffee, cold brew"
)

CONCEPTS: dict[str, Concept] = {
    "edible": Concept(
        "edible", "food", FOOD, non_members=DRINKS | words("water ice salt"),
        anchors=words("food.n.01 food.n.02 foodstuff.n.02"), excluded=words("beverage.n.01"),
        lexnames=words("noun.food"), markers=words("edible"), through_contents=True,
    ),
    "drinkable": Concept(
        "drinkable", "drinks", DRINKS, non_members=phrases("chocolate, chocolate bar"),
        anchors=words("beverage.n.01"), lexnames=words("noun.food"), markers=words("drinkable"),
        through_contents=True, one="a drink",
    ),
    "fruit": Concept(
        "fruit", "fruit", FRUIT, anchors=words("edible_fruit.n.01"), lexnames=words("noun.food"),
        through_contents=True,
    ),
    "writing": Concept(
        "writing", "things to write with", WRITING, anchors=words("writing_implement.n.01"),
        lexnames=words("noun.artifact"), one="a thing to write with",
    ),
    "cutting": Concept(
        "cutting", "things to cut with", CUTTING, non_members=words("fork spoon"),
        anchors=words("cutting_implement.n.01 edge_tool.n.01 saw.n.02"), lexnames=words("noun.artifact"),
        one="a thing to cut with",
    ),
    "caffeinated": Concept(
        "caffeinated", "caffeinated", CAFFEINATED, non_members=words("decaf tisane rooibos"),
        anchors=words("coffee.n.01 tea.n.01 cola.n.02"), lexnames=words("noun.food"),
        markers=words("caffeinated"),
        anti_markers=words("decaf decaffeinated caffeine-free uncaffeinated herbal"),
        through_contents=True,
    ),
    "canned": Concept(
        "canned", "in a can", phrases("can, tin, tin can, soda can, beer can"),
        anchors=words("can.n.01"), lexnames=words("noun.artifact"), markers=words("can canned tin tinned"),
        through_package=True,
    ),
    "alcoholic": Concept(
        "alcoholic", "alcoholic", words("beer wine cider whisky whiskey vodka gin rum champagne"),
        anchors=words("alcohol.n.01"), lexnames=words("noun.food"), markers=words("alcoholic"),
        anti_markers=words("non-alcoholic alcohol-free"), through_contents=True,
    ),
    "reading": Concept(
        "reading", "things to read", words("book magazine newspaper comic novel journal letter"),
        anchors=words("publication.n.01 book.n.02 magazine.n.02 newspaper.n.03 print_media.n.01"),
        lexnames=words("noun.artifact"), one="a thing to read",
    ),
    "toy": Concept(
        "toy", "toys", words("toy ball doll teddy lego puzzle yo-yo") | phrases("toy car, teddy bear"),
        anchors=words("plaything.n.01"), lexnames=words("noun.artifact"), markers=words("toy"), one="a toy",
    ),
    "container": Concept(
        "container", "containers",
        words("cup mug glass bowl pot jar box bottle can tin basket tray carton jug pan bag vase"),
        non_members=words("car spoon"), anchors=words("container.n.01 vessel.n.03"),
        lexnames=words("noun.artifact"), one="a container",
    ),
}  # fmt: skip

HEAD_CONCEPTS: dict[str, str] = {
    "food": "edible", "snack": "edible", "snacks": "edible", "meal": "edible", "treat": "edible",
    "edibles": "edible", "drink": "drinkable", "drinks": "drinkable", "beverage": "drinkable",
    "beverages": "drinkable", "fruit": "fruit", "fruits": "fruit", "writing implement": "writing",
    "writing tool": "writing", "writing utensil": "writing", "cutting tool": "cutting",
    "blade": "cutting", "toy": "toy", "toys": "toy", "plaything": "toy", "reading material": "reading",
    "container": "container", "vessel": "container",
}  # fmt: skip
"""Nouns of a request that name a concept rather than a category."""
ADJECTIVE_CONCEPTS: dict[str, tuple[str, bool]] = {
    "edible": ("edible", True), "drinkable": ("drinkable", True), "caffeinated": ("caffeinated", True),
    "decaf": ("caffeinated", False), "decaffeinated": ("caffeinated", False),
    "caffeine-free": ("caffeinated", False), "uncaffeinated": ("caffeinated", False),
    "canned": ("canned", True), "tinned": ("canned", True), "alcoholic": ("alcoholic", True),
    "non-alcoholic": ("alcoholic", False), "alcohol-free": ("alcoholic", False), "sharp": ("cutting", True),
}  # fmt: skip
"""Adjectives of a request that name a concept: (concept, True) or its negation."""
PROPERTY_NOUNS = {"caffeine": "caffeinated", "alcohol": "alcoholic"}
"""'with caffeine', 'that has no alcohol'."""
PURPOSE_VERBS: dict[str, str] = {
    **dict.fromkeys(("eat", "eats", "eating", "snack", "munch", "bite", "nibble", "chew"), "edible"),
    **dict.fromkeys(("drink", "drinks", "drinking", "sip", "quench"), "drinkable"),
    **dict.fromkeys(("write", "writes", "writing", "draw", "drawing", "scribble", "jot", "sign"), "writing"),
    **dict.fromkeys(("cut", "cuts", "cutting", "slice", "slicing", "chop", "trim"), "cutting"),
    **dict.fromkeys(("read", "reads", "reading"), "reading"),
    **dict.fromkeys(("play", "plays", "playing"), "toy"),
    **dict.fromkeys(("hold", "carry", "store", "keep", "pour", "put"), "container"),
}  # fmt: skip
"""'something to eat', 'something I can write with', 'for cutting'."""
CONTENT_KEYS = words("contents content contains filled_with filling drink food")
"""Attribute keys whose values name what an object holds or is made of as food."""
PACKAGE_HEADS = words(
    "can tin bottle cup mug glass box carton jar bag packet pack pot jug flask thermos tub pouch bowl "
    "sachet teacup tumbler tube punnet"
)
"""Nouns that, at the end of a category, name the package around its contents ('cola can')."""


def _from_household() -> None:
    """Add the household file's properties: new concepts, and request words for known ones."""
    for name, entry in household().data.properties.items():
        known = CONCEPTS.get(name)
        if known is None:
            CONCEPTS[name] = Concept(
                name, entry.noun, frozenset(), anchors=frozenset(entry.wordnet_anchors),
                lexnames=words("noun.food") if entry.consumable else frozenset(),
                markers=frozenset(entry.markers), anti_markers=frozenset(entry.anti_markers),
                through_contents=entry.consumable or name in ("hot", "cold"), one=entry.one,
                any_of=entry.any_of, closed_list=False, consumable=entry.consumable,
            )
        else:
            CONCEPTS[name] = Concept(
                known.name, known.noun, known.members, known.non_members, known.anchors, known.excluded,
                known.lexnames, known.markers | frozenset(entry.markers),
                known.anti_markers | frozenset(entry.anti_markers), known.through_contents,
                known.through_package, known.one, consumable=entry.consumable,
            )
        for word in entry.adjectives:
            ADJECTIVE_CONCEPTS.setdefault(word, (name, True))
        for word in entry.negatives:
            ADJECTIVE_CONCEPTS.setdefault(word, (name, False))
        for word in entry.nouns:
            PROPERTY_NOUNS.setdefault(word, name)
        for word in entry.verbs:
            PURPOSE_VERBS.setdefault(word, name)


ADJECTIVE_CONCEPTS.pop("sharp", None)  # 'sharp' is its own property now (pins, needles, knives)
_from_household()
NEEDS = household().data.needs
"""Words of a need ('thirsty', 'my hands are sticky') and the properties that meet it."""
