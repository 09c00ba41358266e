"""States said in several words ("half full", "face down", "switched on", "not lit"), read
as one adjective before the chunker sees the sentence.

`_data/state_phrases.txt` lists the phrases and the state each gives; "not" before a state
with an opposite (`_data/antonyms.txt`: lit, unlit) gives the opposite. The merged token
spans the words it replaces, so messages still quote the description.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import replace
from functools import cache

from whichone.language.reading import words as w
from whichone.language.reading.chunk_types import ARRANGEMENT_NOUNS, CONTAINERS
from whichone.language.reading.parse import Token
from whichone.language.reading.senses import first_lexnames, is_container, wordnet
from whichone.language.reading.wordlists import lines, pairs, words


@cache
def state_phrases() -> dict[tuple[str, ...], str]:
    """Phrase words -> the state they say, longest first."""
    out: dict[tuple[str, ...], str] = {}
    for line in lines("state_phrases"):
        phrase, _, value = line.partition("=")
        out[tuple(phrase.split())] = " ".join(value.split())
    return dict(sorted(out.items(), key=lambda item: -len(item[0])))


@cache
def _by_first() -> dict[str, list[tuple[tuple[str, ...], str]]]:
    out: dict[str, list[tuple[tuple[str, ...], str]]] = {}
    for phrase, value in state_phrases().items():
        out.setdefault(phrase[0], []).append((phrase, value))
    return out


@cache
def state_values() -> dict[str, str]:
    """A state phrase as written ('switched on') -> the state it says ('on'), for `words.attribute_of`."""
    return {" ".join(phrase): value for phrase, value in state_phrases().items()}


def state_of(text: str) -> str | None:
    """The state a phrase says ('switched on' -> 'on', 'not used' -> 'not used'), or None."""
    said = state_values().get(text) or (text if text in closure_states() else None)
    if said is None and text.startswith("not ") and text[4:].isalpha():
        said = text  # a negated state, merged by `_negated`
    return said


def _match(tokens: list[Token], k: int) -> tuple[int, str] | None:
    """(words used, state) of a state phrase at `k`, or None."""
    for phrase, value in _by_first().get(tokens[k].text, ()):
        if len(phrase) == 1 and tokens[k].tag == "VBD":
            continue  # "somebody opened it": an action, not the state "opened"
        if tuple(t.text for t in tokens[k : k + len(phrase)]) == phrase:
            return len(phrase), value
    if tokens[k].text == "not":
        return _negated(tokens, k)
    return None


def _negated(tokens: list[Token], k: int) -> tuple[int, str] | None:
    """'(not lit)' -> unlit: the opposite, where a state has one and no copula makes it a
    predicate; 'not used', 'is not yet finished' -> 'not used', 'not finished': a state with no
    opposite, negated, is never the state itself."""
    j = k + 1 + (k + 1 < len(tokens) and tokens[k + 1].text in ("yet", "still"))
    if j >= len(tokens):
        return None
    following = tokens[j]
    phrase = _match(tokens, j) if following.text != "not" else None
    if phrase is not None and phrase[0] > 1:  # "not switched on": not on
        return j + phrase[0] - k, f"not {phrase[1]}"
    attribute = w.attribute_of(following.text)
    if attribute is None and _predicate_participle(tokens, k, j):
        attribute = ("state", following.text)  # "it is not finished", "a pen that is not working"
    if attribute is None or attribute[0] != "state":
        return None
    opposite = pairs("antonyms").get(following.text)
    if opposite is not None and (k == 0 or tokens[k - 1].text not in ("is", "are", "was", "were")):
        return j + 1 - k, opposite  # "candle (not lit)"
    if opposite is not None:
        return None  # "is not full" is not "empty"; "the rest are not lit" is the ordinal rule's
    return j + 1 - k, f"not {attribute[1]}"


def _predicate_participle(tokens: list[Token], k: int, j: int) -> bool:
    """Whether 'not' at `k` negates the participle or adjective at `j` that a copula gives its
    subject ('is not finished', 'are not working'): the negation arc points at it, and it is
    no colour, size or other attribute of another kind."""
    word = tokens[j]
    copula = (k > 0 and tokens[k - 1].lemma == "be") or (k > 1 and tokens[k - 2].lemma == "be")
    return copula and word.tag in ("VBN", "VBG", "JJ") and word.text.isalpha() \
        and tokens[k].head == j and tokens[k].dep == "neg"  # fmt: skip


def _material_after(tokens: list[Token], k: int) -> tuple[int, str] | None:
    """'cups from paper', 'a plank of wood', 'a bowl made of glass': (words used, material) after
    the noun at `k`; not for portions ('a sheet of paper' is paper) or before a noun ('of glass jars')."""
    noun = tokens[k]
    portion = w.singular(noun.text) in words("portions")  # "three sheets of paper" are paper, too
    if noun.pos not in ("NOUN", "PROPN") or portion or w.attribute_of(noun.text):
        return None
    j = k + 1
    made = j < len(tokens) and tokens[j].text == "made"
    j += made
    if j + 1 >= len(tokens) or tokens[j].text not in ("of", "from"):
        return None
    if tokens[j].text == "of" and not made and (
            noun.text in ARRANGEMENT_NOUNS or noun.text in CONTAINERS or is_container(noun.text)):
        return None  # "a pile of paper" is paper, "a bag of plastic" holds it; "a box made of wood" is wood
    attribute = w.attribute_of(tokens[j + 1].text)
    following = tokens[j + 2] if j + 2 < len(tokens) else None
    if attribute is None or attribute[0] != "material" or (following is not None and following.pos == "NOUN"):
        return None
    return j + 2 - k - 1, tokens[j + 1].text


@cache
def made_of(material: str, head: str) -> bool:
    """Whether WordNet's '<material> <head>' is a <head> made of that material ('paper cup':
    'a disposable cup made of paper'), so that the material is an attribute of a <head>;
    not so 'paper clip' ('a wire or plastic clip for holding sheets of paper'), nor 'paper
    plate' ('made of cardboard': the compound names a kind, not its material)."""
    net = wordnet()
    senses = net.senses(f"{material} {head}") if net is not None else ()
    if not senses:
        return False
    gloss = net.definition(senses[0].name) if net is not None else ""
    one = re.escape(w.singular(head))
    said = re.search(rf"\b{one} (?:made|built) (?:of|from) ([^;,]*)", gloss)
    stem = material[:4]  # "wicker" in "wickerwork", "wooden" and "wood"
    return said is not None and stem in said.group(1)


def merge_states(tokens: list[Token]) -> list[Token]:
    """`tokens` with each state phrase as one adjective token (a closure said with how it sits,
    'with the lid off', among them), a material said after its noun ('cups from paper') as an
    adjective before it, and two foods joined before a food ('sour cream and onion crisps') as
    one flavour."""
    merged = _rewrite(_rewrite(_rewrite(tokens, _colour_word), _material_first), _closure_state)
    merged = _rewrite(merged, _state_token)
    return _rewrite(merged, _flavour_pair)


def _food_words(tokens: list[Token], k: int) -> int:
    """How many words (1 or 2) at `k` name one food ('onion', 'sour cream'), or 0."""
    for n in (2, 1):
        said = tokens[k : k + n]
        if len(said) < n or any(t.tag not in ("NN", "NNP", "JJ") or not t.text.isalpha() for t in said):
            continue
        if said[-1].tag == "JJ" or (n == 1 and said[0].tag == "JJ"):
            continue
        if is_food(" ".join(t.text for t in said)):
            return n
    return 0


@cache
def is_food(text: str) -> bool:
    """Whether a word names a food or a flavour in any of its senses ('onion', 'vinegar')."""
    if text in w.FLAVORS:
        return True
    net = wordnet()
    return net is not None and any(s.lexname == "noun.food" for s in net.senses(text))


def flavour_pair(text: str) -> bool:
    """Whether `text` is two foods joined by 'and' ('salt and vinegar'), one flavour."""
    first, joined, second = text.partition(" and ")
    return bool(joined) and is_food(first) and is_food(second)


def _flavour_pair(tokens: list[Token], k: int) -> tuple[int, list[Token], int] | None:
    """'salt and vinegar crisps', 'sour cream and onion Pringles' at `k`: before a food or a
    brand, two foods joined by 'and' are its one flavour, not two things; not 'salt and pepper
    shakers' (a shaker is no food) nor 'two apples and orange juice' (a plural is counted)."""
    left = _food_words(tokens, k)
    j = k + left
    if not left or j >= len(tokens) or tokens[j].text not in ("and", "&"):
        return None
    right = _food_words(tokens, j + 1)
    end = j + 1 + right
    if not right:
        return None
    product = tokens[end] if end < len(tokens) else None
    if product is None or product.text in _PAIR_ENDS:
        if not _flavour_of_said_food(tokens, k):
            return None
    elif not (_a_food(product) or (product.pos == "PROPN" and product.capital)):
        return None
    text = " ".join(t.text for t in tokens[k:end]).replace(" & ", " and ")
    first, last = tokens[k], tokens[end - 1]
    return end - k, [replace(first, text=text, end=last.end, pos="ADJ", tag="JJ", lemma=text, dep="amod",
                             head=first.head)], 0


_PAIR_ENDS = frozenset({",", ";", ".", ")", "and", "&"})


def _a_food(token: Token) -> bool:
    """A noun whose first sense is a food ('crisps', 'tortillas')."""
    forms = {token.text, w.singular(token.text)}
    return token.pos == "NOUN" and "noun.food" in {first_lexnames(n)[:1][0] for n in forms if first_lexnames(n)}


def _flavour_of_said_food(tokens: list[Token], k: int) -> bool:
    """Whether two foods at `k` that end their phrase are the flavour of a packed food said just
    before: after 'one' ('two tubes of Pringles, one sour cream and onion'), after a brand or a
    plural food and a colon ('a tube of Pringles, sour cream and onion', 'two bags of crisps: salt
    and vinegar and cheese and onion'), or after such a flavour and 'and'; a list goes on after a
    comma ('apples, cheese and ham')."""
    before = tokens[k - 1].text if k > 0 else ""
    if before == "one":
        return True
    if before in (",", ":", "(") and k > 1:
        said = tokens[k - 2]
        return (said.pos == "PROPN" and said.capital) or (before == ":" and said.plural_noun and _a_food(said))
    if before in ("and", "&") and k > 3 and tokens[k - 3].text in ("and", "&"):
        return _food_words(tokens, k - 2) == 1 and _food_words(tokens, k - 4) == 1 \
            and _flavour_of_said_food(tokens, k - 4)  # fmt: skip
    return False


# A rewrite at `k`: (tokens it replaces, the tokens put in their place, which of those the
# replaced ones' arcs now point at), or None to keep the token at `k` as it is.
_Rewrite = Callable[[list[Token], int], tuple[int, list[Token], int] | None]


def _rewrite(tokens: list[Token], at: _Rewrite) -> list[Token]:
    """`tokens` with every rewrite `at` finds made, left to right; arcs that pointed into a
    replaced run point at its anchor token."""
    out: list[Token] = []
    moved: dict[int, int] = {}
    k, changed = 0, False
    while k < len(tokens):
        found = at(tokens, k)
        if found is None:
            moved[k] = len(out)
            out.append(tokens[k])
            k += 1
            continue
        used, new, anchor = found
        for j in range(k, k + used):
            moved[j] = len(out) + anchor
        out.extend(new)
        k += used
        changed = True
    if not changed:
        return tokens
    return [replace(t, head=moved.get(t.head, -1)) for t in out]


def _state_token(tokens: list[Token], k: int) -> tuple[int, list[Token], int] | None:
    """'half full', 'switched on', 'not lit' at `k`, as one adjective."""
    found = _match(tokens, k)
    if found is None:
        return None
    n, value = found
    text = " ".join(t.text for t in tokens[k : k + n]) if n > 1 and value in state_values().values() else value
    text = value if tokens[k].text == "not" else text
    first, last = tokens[k], tokens[k + n - 1]
    return n, [replace(first, text=text, end=last.end, pos="ADJ", tag="JJ", lemma=text, dep="amod")], 0


_CLOSURE_LEADS = frozenset({"the", "its", "their", "his", "her", "my", "your", "our", "a", "an"})
_NOT_AFTER_CLOSURE = frozenset({"NOUN", "PROPN", "DET", "NUM"})


@cache
def _closure_states() -> dict[str, str]:
    """How a closure sits ('off') -> the state it gives its thing ('* off', '*' the closure)."""
    out: dict[str, str] = {}
    for line in lines("closure_states"):
        said, _, state = line.partition("=")
        out[said.strip()] = " ".join(state.split())
    return out


@cache
def closure_states() -> frozenset[str]:
    """Every state a closure gives its thing ('lid off', 'no cap', 'cork missing')."""
    made = {state.replace("*", name) for name in words("closures") for state in _closure_states().values()}
    return frozenset(made | {f"no {name}" for name in words("closures")})


def _closure_at(tokens: list[Token], k: int) -> tuple[int, str] | None:
    """(words, closure in the singular) of a closure named at `k` ('lid', 'screw caps'), or None."""
    for n in (2, 1):
        said = " ".join(w.singular(t.text) if i == n - 1 else t.text for i, t in enumerate(tokens[k : k + n]))
        if len(tokens) >= k + n and said in words("closures"):
            return n, said
    return None


def _closure_state(tokens: list[Token], k: int) -> tuple[int, list[Token], int] | None:
    """'(with) the lid open', 'cap missing', '(with) no lid', 'without its cork' at `k`: how the
    thing's closure sits is a state of the thing ('open', 'cap missing', 'no lid'), and the
    closure no thing of its own. 'With its lid on' is left alone: a lid on a pot is a thing on it
    (it blocks what is in the pot); so is 'the lid off' (`_data/closure_states.txt`)."""
    j, negated = k, False
    if tokens[j].text in ("with", "without"):
        negated, j = tokens[j].text == "without", j + 1
    if j < len(tokens) and tokens[j].text == "no":
        negated, j = True, j + 1
    elif j < len(tokens) and tokens[j].text in _CLOSURE_LEADS:
        j += 1
    closure = _closure_at(tokens, j) if j < len(tokens) else None
    if closure is None:
        return None
    n, name = closure
    end = j + n
    if negated:
        state = f"no {name}"
    else:
        state = _closure_states().get(tokens[end].text if end < len(tokens) else "", "")
        if not state or (name.endswith("top") and "*" not in state):
            return None  # "the lid on": a lid on the thing; "from the top down": a direction
        state, end = state.replace("*", name), end + 1
    if end < len(tokens) and tokens[end].pos in _NOT_AFTER_CLOSURE:
        return None  # "the lid off the pot", "no lid ring": more than a state of the thing
    first, last = tokens[k], tokens[end - 1]
    return end - k, [replace(first, text=state, end=last.end, pos="ADJ", tag="JJ", lemma=state, dep="amod")], 0


_COLOUR_WORDS = frozenset({"colour", "color", "coloured", "colored", "colours", "colors"})


def _colour_word(tokens: list[Token], k: int) -> tuple[int, list[Token], int] | None:
    """'black colour', 'white in colour', 'cream-coloured' at `k`: the colour alone, as an adjective."""
    colour = w.attribute_of(tokens[k].text)
    if colour is None or colour[0] != "color":
        return None
    j = k + 1 + (k + 1 < len(tokens) and tokens[k + 1].text == "in")
    if j >= len(tokens) or tokens[j].text not in _COLOUR_WORDS or (j > k + 1 and tokens[j].text != "colour"
                                                                    and tokens[j].text != "color"):
        return None
    if j + 1 < len(tokens) and tokens[j + 1].pos in ("NOUN", "PROPN") and tokens[j].text in ("colour", "color"):
        return None  # "a black colour pencil": a compound the noun phrase reads
    first, last = tokens[k], tokens[j]
    return j + 1 - k, [replace(first, end=last.end, pos="ADJ", tag="JJ", lemma=first.text)], 0


def _material_first(tokens: list[Token], k: int) -> tuple[int, list[Token], int] | None:
    """'cups from paper' at `k`: the material as an adjective before its noun."""
    found = _material_after(tokens, k)
    if found is None:
        return None
    used, material = found
    noun = tokens[k]
    adjective = replace(noun, text=material, end=noun.start, pos="ADJ", tag="JJ", lemma=material, dep="amod")
    return 1 + used, [adjective, noun], 1
