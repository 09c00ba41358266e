"""Words of free answers: normalising text into tokens, and the vocabulary of features.

Answers and option labels go through the same `tokens()`, so a label can be found
inside an answer token by token ("the front row, please" holds "front row"). Number
words become digits and ordinal words become "2nd"-style tokens, so "the second from
the left" and "2nd from the left" read alike. Only vocabulary lives here; what the
words mean relative to the candidates in play is `whichone.dialogue.mentions`.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Literal

End = Literal["low", "high", "middle"]

_NUMBERS = {
    "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9,
    "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14, "fifteen": 15,
    "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19, "twenty": 20, "couple": 2,
    "pair": 2,
}
_ORDINALS = {
    "first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7,
    "eighth": 8, "ninth": 9, "tenth": 10, "eleventh": 11, "twelfth": 12, "thirteenth": 13,
    "fourteenth": 14, "fifteenth": 15, "sixteenth": 16, "seventeenth": 17, "eighteenth": 18,
    "nineteenth": 19, "twentieth": 20,
}
_SPELLING = {"colour": "color", "colours": "colors", "centre": "center", "gray": "grey",
             "favourite": "favorite", "metre": "meter"}
_ORDINAL_TOKEN = re.compile(r"^(\d+)(st|nd|rd|th)$")


def ordinal_token(n: int) -> str:
    """The canonical token of the n-th: 1st, 2nd, 3rd, 4th..."""
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return f"{n}{suffix}"


def ordinal_value(token: str) -> int | None:
    """n for an ordinal token ("2nd"), else None."""
    match = _ORDINAL_TOKEN.match(token)
    return int(match.group(1)) if match else None


def number_value(token: str) -> int | None:
    """n for a plain number token ("2"), else None."""
    return int(token) if token.isdigit() else None


def tokens(text: str) -> list[str]:
    """Lower-case words with contractions joined ("don't" -> "dont") and numbers canonical."""
    return [token for token, _ in typed_tokens(text)]


_WORD = re.compile(r"[^\W_]+(?:'[^\W_]+)*")


def typed_tokens(text: str) -> list[tuple[str, str]]:
    """Each token of `tokens(text)` with the word the person typed for it ("2nd", "second"),
    so that a reply quotes their words, never the canonical token."""
    text = text.replace("’", "'").replace("‘", "'")
    out: list[tuple[str, str]] = []
    for match in _WORD.finditer(text):
        typed = match.group(0)
        for word in re.sub(r"[^a-z0-9]+", " ", typed.lower().replace("'", "")).split():
            out.append((_canonical(_SPELLING.get(word, word)), typed))
    return out


def _canonical(word: str) -> str:
    if word in _NUMBERS:
        return str(_NUMBERS[word])
    if word in _ORDINALS:
        return ordinal_token(_ORDINALS[word])
    match = _ORDINAL_TOKEN.match(word)
    return ordinal_token(int(match.group(1))) if match else word


def find(haystack: Sequence[str], needle: Sequence[str], start: int = 0) -> int:
    """Index of the first occurrence of `needle` as a run of tokens, or -1."""
    n = len(needle)
    if n == 0:
        return -1
    for i in range(start, len(haystack) - n + 1):
        if list(haystack[i:i + n]) == list(needle):
            return i
    return -1


def variants(phrase: str) -> list[list[str]]:
    """Token forms a value may take in an answer: itself, plural and singular of its last word."""
    base = tokens(phrase)
    if not base:
        return []
    forms = [base]
    last = base[-1]
    if last.endswith("s") and len(last) > 3:
        forms.append([*base[:-1], last[:-1]])
    else:
        if last.endswith(("s", "x", "ch", "sh")):
            forms.append([*base[:-1], last + "es"])
        elif last.endswith("y") and len(last) > 2 and last[-2] not in "aeiou":
            forms.append([*base[:-1], last[:-1] + "ies"])
        forms.append([*base[:-1], last + "s"])
    return forms


# -- the ordered features: words for each end --------------------------------------------

AXIS_WORDS: dict[str, dict[str, End]] = {
    "axis:x": {
        "left": "low", "leftmost": "low", "lefthand": "low", "leftside": "low",
        "right": "high", "rightmost": "high", "righthand": "high", "rightside": "high",
    },
    "axis:y": {
        "front": "low", "frontmost": "low", "nearest": "low", "closest": "low", "near": "low",
        "nearer": "low", "closer": "low", "close": "low", "forward": "low",
        "back": "high", "backmost": "high", "furthest": "high", "farthest": "high", "far": "high",
        "further": "high", "farther": "high", "rear": "high", "behind": "high", "distant": "high",
    },
    "layer": {
        "bottom": "low", "lowest": "low", "lower": "low", "base": "low", "bottommost": "low",
        "top": "high", "highest": "high", "upper": "high", "uppermost": "high", "topmost": "high",
    },
}
PHRASES: dict[tuple[str, ...], tuple[str, End]] = {
    ("far", "left"): ("axis:x", "low"), ("far", "right"): ("axis:x", "high"),
    ("very", "left"): ("axis:x", "low"), ("very", "right"): ("axis:x", "high"),
    ("in", "front"): ("axis:y", "low"), ("far", "end"): ("axis:y", "high"),
    ("away", "from", "me"): ("axis:y", "high"), ("near", "me"): ("axis:y", "low"),
    ("on", "top"): ("layer", "high"), ("at", "the", "top"): ("layer", "high"),
    ("at", "the", "bottom"): ("layer", "low"),
}
"""Several-word phrases, read before single words (so "far left" is not "far")."""

ORDINAL_ATTRIBUTE_WORDS: dict[str, dict[str, End]] = {
    "size": {
        "small": "low", "smaller": "low", "smallest": "low", "little": "low", "littler": "low",
        "littlest": "low", "tiny": "low", "tinier": "low", "tiniest": "low", "mini": "low",
        "big": "high", "bigger": "high", "biggest": "high", "large": "high", "larger": "high",
        "largest": "high", "huge": "high", "giant": "high", "medium": "middle",
    },
    "height": {"short": "low", "shorter": "low", "shortest": "low", "tall": "high",
               "taller": "high", "tallest": "high"},
    "weight": {"light": "low", "lighter": "low", "lightest": "low", "heavy": "high",
               "heavier": "high", "heaviest": "high"},
    "length": {"short": "low", "shorter": "low", "shortest": "low", "long": "high",
               "longer": "high", "longest": "high"},
    "width": {"narrow": "low", "narrower": "low", "narrowest": "low", "wide": "high",
              "wider": "high", "widest": "high", "broad": "high"},
}
GENERIC_ORDINAL_WORDS: dict[str, End] = {
    "low": "low", "lower": "low", "lowest": "low", "less": "low", "least": "low",
    "high": "high", "higher": "high", "highest": "high", "more": "high", "most": "high",
}
"""For an ordinal attribute without its own words: "the lowest price"."""

MIDDLE_WORDS = frozenset({"middle", "center", "central", "mid", "medium", "inner", "between"})
LEVEL_NOUNS: dict[str, str] = {
    "column": "axis:x", "columns": "axis:x",
    "row": "axis:y", "rows": "axis:y",
    "layer": "layer", "layers": "layer", "level": "layer", "levels": "layer", "tier": "layer",
    "tiers": "layer",
}
SIDE_NOUNS = frozenset({"side", "end", "edge", "one", "ones"})
LAST_WORDS: dict[str, int] = {"last": 1, "final": 1, "penultimate": 2}
"""Counts from the far end: "the last one", "the penultimate"; "second last" adds its own n."""
COUNT_IDIOMS = (("1st", "of", "all"), ("at", "1st"), ("at", "last"), ("at", "long", "last"), ("1st", "time"),
                ("last", "time"), ("2nd", "time"), ("in", "the", "1st", "place"), ("for", "now"))
"""Phrases with a count word that count nothing ("first of all, the blue one")."""
NUMBER_NOUNS = frozenset({"number", "num", "nr"})
"""Words before a plain number that make it a count: "number three" is the third."""
OPTION_NOUNS = frozenset({"option", "choice"})
"""Words before a number that name an option as listed: "option 2"."""

# -- answer kinds ---------------------------------------------------------------------------

RESTART = (("start", "over"), ("start", "again"), ("restart",), ("begin", "again"),
           ("from", "the", "beginning"), ("start", "from", "scratch"), ("reset",))
NONE_OF_THESE = (("none", "of", "those"), ("none", "of", "these"), ("none", "of", "them"),
                 ("none", "of", "the", "above"), ("not", "any", "of", "those"),
                 ("not", "any", "of", "these"), ("not", "any", "of", "them"),
                 ("neither", "of", "them"), ("neither", "of", "those"), ("neither",), ("none",),
                 ("nothing", "like", "that"))
OTHER_THING = (("something", "else"), ("anything", "else"), ("another", "thing"), ("not", "what", "i", "meant"),
               ("not", "what", "i", "want"), ("i", "meant"), ("i", "mean"))
"""Said when no option is it, unless an option is called so ('block or something else?')."""
ANY = (("any", "of", "them"), ("any", "of", "those"), ("any", "one"), ("anyone",), ("any",),
       ("either", "one"), ("either",), ("whichever",), ("whatever",), ("dont", "mind"),
       ("do", "not", "mind"), ("doesnt", "matter"), ("does", "not", "matter"),
       ("dont", "care"), ("do", "not", "care"), ("no", "preference"), ("you", "choose"),
       ("you", "pick"), ("up", "to", "you"), ("surprise", "me"), ("any", "will", "do"),
       ("all", "the", "same"))
DONT_KNOW = (("dont", "know"), ("do", "not", "know"), ("not", "sure"), ("no", "idea"),
             ("cant", "tell"), ("cannot", "tell"), ("cant", "remember"), ("dont", "remember"),
             ("dunno",), ("no", "clue"), ("unsure",), ("forget",), ("forgot",),
             ("hard", "to", "say"), ("cant", "see"), ("cannot", "see"), ("not", "certain"))
CORRECTION = (("sorry",), ("i", "meant"), ("i", "mean"), ("actually",), ("no", "wait"),
              ("wait",), ("correction",), ("my", "mistake"), ("my", "bad"), ("misspoke",),
              ("instead",), ("oops",), ("changed", "my", "mind"), ("rather",), ("on", "2nd", "thought"),
              ("2nd", "thoughts"))
YES = (("yes",), ("yeah",), ("yep",), ("yup",), ("sure",), ("correct",), ("exactly",),
       ("that", "one"), ("this", "one"), ("thats", "it"), ("thats", "the", "one"),
       ("it", "is"), ("ok",), ("okay",), ("please", "do"), ("right", "one"))
NO = (("no",), ("nope",), ("nah",), ("not", "that", "one"), ("not", "this", "one"),
      ("another", "one"), ("a", "different", "one"), ("the", "other", "one"), ("it", "isnt"),
      ("it", "is", "not"), ("wrong",))
NEGATIONS = frozenset({"not", "isnt", "arent", "except", "without", "but"})
"""A negation this close before a mention (within two tokens) turns it around."""

STOPWORDS = frozenset({
    "the", "a", "an", "one", "ones", "of", "it", "its", "is", "i", "want", "would", "like",
    "please", "me", "my", "to", "that", "this", "which", "on", "in", "at", "from", "give",
    "bring", "get", "hand", "some", "with", "and", "or", "for", "you", "can", "could", "id",
    "im", "thanks", "thank", "well", "um", "uh", "hmm", "so", "just", "think", "guess", "be",
    "maybe", "probably", "lets", "say", "go", "take", "pick", "mean", "meant", "sorry", "oh",
})
"""Words an answer may hold that carry no choice; anything else left unread is reported."""
