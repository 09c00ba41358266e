"""Basic colour names, as POMDP-ATTR's question space uses them.

The eleven basic colour terms of Berlin and Kay; colour words a scene may use are
mapped onto them. Unknown words map to nothing: the baseline cannot ask about them.
"""

from __future__ import annotations

BASIC_COLORS = (
    "black", "white", "red", "green", "yellow", "blue", "brown", "purple", "pink", "orange", "grey",
)

_SYNONYMS = {
    "gray": "grey", "silver": "grey", "charcoal": "grey",
    "navy": "blue", "cyan": "blue", "teal": "blue", "turquoise": "blue", "azure": "blue",
    "crimson": "red", "maroon": "red", "scarlet": "red", "burgundy": "red",
    "lime": "green", "olive": "green", "emerald": "green", "mint": "green",
    "gold": "yellow", "golden": "yellow", "lemon": "yellow",
    "beige": "brown", "tan": "brown", "wooden": "brown", "chocolate": "brown",
    "violet": "purple", "lilac": "purple", "lavender": "purple", "magenta": "pink",
    "cream": "white", "ivory": "white", "transparent": "white", "clear": "white",
}


def basic_color(word: str) -> str | None:
    """The basic colour a colour word names, or None when it is not a colour we know."""
    word = word.strip().lower()
    for prefix in ("dark ", "light ", "bright ", "pale ", "deep "):
        word = word.removeprefix(prefix)
    if word in BASIC_COLORS:
        return word
    return _SYNONYMS.get(word)
