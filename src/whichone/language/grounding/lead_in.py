"""The words around a request that say nothing about which thing: 'could you please bring
me', 'where is', 'which of these is', 'would be nice', 'any ... left?'.

Each shape is one branch of `strip_lead_in`; the words live in `_data/`."""

from __future__ import annotations

from whichone.language.grounding.request_words import EXCLUSIONS, PREPOSITION_WORDS, longest
from whichone.language.grounding.wordlists import lines, mapping, sequences, words
from whichone.language.lexicon import (
    COPULAS,
    DETERMINERS,
    LEAD_FILLERS,
    LEAD_VERBS,
    MIDDLE_WORDS,
    POSITION_WORDS,
    PREPOSITIONS,
    TRAILERS,
)

WHERE_AUX = words("where_aux")
GONE_WORDS = words("gone_words")
PLACE_TRAILERS = words("place_trailers")
MORE_TRAILERS = lines("more_trailers")
"""Words after the request that say nothing about which thing ('a cold beer would be nice')."""
ALL_TRAILERS = tuple(sorted((*TRAILERS, *MORE_TRAILERS), key=lambda tail: -len(tail.split())))
MOVE_VERBS = words("move_verbs")
"""Verbs that, like 'bring', only say the thing should come to the speaker ('slide the
Logitech over to me'), when the thing follows them."""
OPENERS = words("lead_openers")
AFTER_LEAD_VERB = words("after_lead_verb")
WHICH_LEADS = sequences("which_leads")
PLACE_PARTICLES = words("place_particles")
PERMISSION_VERBS = words("permission_verbs")
ADVERBS_OF_TIME = words("adverbs_of_time")
WHAT_MODALS = words("what_modals")
WHAT_THING_MODALS = words("what_thing_modals")
SUBJECTS = words("subjects")
REMAINING_CUES = words("remaining_cues")
LEFT_IN = PLACE_PARTICLES | PLACE_TRAILERS
"""'left on the table', 'left in the fridge', 'left over there': what remains, then where."""
SIDE_LEADS = words("side_leads")
SPEAKER_ADVERBS = words("speaker_adverbs")
SPEAKER_WANTS = sequences("speaker_wants")
FURNITURE = words("furniture")
TAKEN_FROM = words("taken_from")
DIRECTION_PARTICLES = words("direction_particles")
DIRECTION_GOALS = words("direction_goals")
DIRECTION_OWNERS = words("direction_owners")
TIME_PREPOSITIONS = words("place_particles") | words("place_trailers") | frozenset(PREPOSITIONS)
_ASKING = words("asking_modals")
_ASKED = words("asked_persons")
SPEAKERS = words("speakers")
_SPEAKER_VERBS = words("speaker_verbs")
_SPEAKER_LEADS = LEAD_FILLERS | LEAD_VERBS | _SPEAKER_VERBS
_AFTER_SPEAKER = (LEAD_FILLERS | _SPEAKER_VERBS | words("after_speaker")) - {"one"}
WHERE_LEADS = sequences("where_leads")
ASKING_PAIRS = sequences("asking_pairs")
ASKING_ANY = sequences("asking_any")
GOT_OPENERS = words("got_openers")
DO_AUX, DO_PERSONS, DO_VERBS = words("do_aux"), words("do_persons"), words("do_verbs")
HAVE_PERSONS = words("have_persons")
SEEN_AUX, SEEN_ASKERS, SEEN_VERBS = words("seen_aux"), words("seen_askers"), words("seen_verbs")
PERMISSION_MODALS, THIRD_PERSONS = words("permission_modals"), words("third_persons")
DIMENSION_WORDS = frozenset(mapping("dimensions")) | frozenset(f"{k}s" for k in mapping("dimensions"))
WHICH_VERBS = words("which_verbs")


def _after_adverbs(words_: list[str], at: int) -> str:
    """The first word from `at` on that is not an adverb of degree ('I really | need')."""
    while at < len(words_) - 1 and words_[at] in SPEAKER_ADVERBS:
        at += 1
    return words_[at] if at < len(words_) else ""


def wants(words_: list[str]) -> int:
    """How many words 'I could (really) do with', "I'd kill for" take after the speaker (0: none)."""
    kept = [j for j in range(1, min(len(words_), 8)) if words_[j] not in SPEAKER_ADVERBS]
    for lead in SPEAKER_WANTS:
        n = len(lead)
        if len(kept) > n and tuple(words_[j] for j in kept[:n]) == lead:
            return kept[n - 1] + 1
    return 0


def _drop_direction(words_: list[str]) -> list[str]:
    """'the bread down this end', 'a condiment down my way', 'the salt over our side': after a
    verb of passing, a last particle of motion and the speaker's end says where, not which."""
    if len(words_) > 4 and words_[-1] in DIRECTION_GOALS and words_[-2] in DIRECTION_OWNERS \
            and words_[-3] in DIRECTION_PARTICLES:
        return words_[:-3]
    return words_


def _drop_taken_from(words_: list[str]) -> list[str]:
    """'grab my Advil off the shelf', 'take the mug from the counter': after a verb of taking,
    the furniture it is taken from says where it is, which every object on the table shares."""
    if len(words_) > 3 and words_[-1] in FURNITURE and words_[-2] in DETERMINERS and words_[-3] in TAKEN_FROM:
        return words_[:-3]
    return words_


def plain_times(words_: list[str]) -> list[str]:
    """'a bit of wine still in it', 'that iron that is still plugged in': 'still' or 'already'
    before a preposition or a participle says when, not that a drink is not fizzy."""
    return [w for i, w in enumerate(words_)
            if not (w in ADVERBS_OF_TIME and 0 < i < len(words_) - 1 and _starts_a_when(words_[i + 1]))]


def _starts_a_when(word: str) -> bool:
    return word in TIME_PREPOSITIONS or (len(word) > 4 and word.endswith(("ed", "ing")))


def plain_positions(words_: list[str]) -> list[str]:
    """'the very top', 'the very back': 'very' before a position word only stresses it."""
    return [w for i, w in enumerate(words_)
            if not (w == "very" and i + 1 < len(words_) and (words_[i + 1] in POSITION_WORDS
                                                              or words_[i + 1] in MIDDLE_WORDS))]


POSITION_DEGREES = words("position_degrees")
RETURN_FOLLOWERS = words("return_followers")
POINTING_PRONOUNS = frozenset(("that", "this", "these", "those"))


def plain_returns(words_: list[str]) -> list[str]:
    """'pass it back to me', 'hand me back my glass', 'can I have it back?': 'back' after a
    verb, a pronoun or a noun means return, not the one at the back. A determiner, a
    preposition, a side word or a word of degree before it ('the back', 'at the back',
    'furthest back'), or a word after it that it places ('the back one', 'back left', 'the
    back row'), makes it a place; 'that' before it is a pronoun ('slide that back over')."""
    places = (DETERMINERS - POINTING_PRONOUNS) | PREPOSITION_WORDS | SIDE_LEADS | POSITION_DEGREES \
        | frozenset(POSITION_WORDS)
    out: list[str] = []
    for i, word in enumerate(words_):
        before = words_[i - 1] if i else ""
        after = words_[i + 1] if i + 1 < len(words_) else ""
        placed = after in RETURN_FOLLOWERS or after in POSITION_WORDS or after in DIMENSION_WORDS
        if word == "back" and len(words_) > 1 and before not in places and not placed:
            continue
        out.append(word)
    return out


def strip_lead_in(words_: list[str]) -> list[str]:
    """Drop 'could you please bring me', 'I'd like', 'where is' and trailing 'please'."""
    out = list(words_)
    changed = True
    while out and changed:
        changed = False
        if out[0] in OPENERS:
            out, changed = out[1:], True
        elif len(out) > 1 and out[0] in _ASKING and out[1] in _ASKED:
            out, changed = out[2:], True
        elif out[0] in SPEAKERS and (said_wants := wants(out)):
            out, changed = out[said_wants:], True  # 'I could do with a coffee', "I'd kill for a beer"
        elif out[0] in SPEAKERS and len(out) > 1 and _after_adverbs(out, 1) in _SPEAKER_LEADS:
            out, changed = out[1:], True
            while out and out[0] in SPEAKER_ADVERBS:
                out = out[1:]  # "I really need", 'we just want'
            while out and out[0] in _AFTER_SPEAKER:
                out = out[1:]
        elif out[0] in LEAD_VERBS or (
            out[0] in MOVE_VERBS and len(out) > 1 and out[1] in DETERMINERS | {"me", "us"}
        ):
            out, changed = out[1:], True
            while out and out[0] in AFTER_LEAD_VERB:
                out = out[1:]
            out = _drop_taken_from(_drop_direction(out))  # 'pass the bread down this end', 'off the shelf'
            if len(out) > 2 and out[-1] == "back" and out[-2] not in SIDE_LEADS | {"at", "in", "the", "very"}:
                out = out[:-1]  # "pass that jar back": return it, not the one at the back
        elif tuple(out[:2]) in WHERE_LEADS:
            out, changed = out[2:], True
        elif out[0] == "where" and len(out) > 2 and out[1] in WHERE_AUX:
            out, changed = out[2:], True  # "where'd the haribo go", "where's my phone gone"
            while len(out) > 1 and out[-1] in GONE_WORDS:
                out = out[:-1]
        elif len(out) > 3 and out[0] in DO_AUX and out[1] in DO_PERSONS and out[2] in DO_VERBS:
            out, changed = out[3:], True  # "do we have an antihistamine", "do you see a pen"
        elif len(out) > 3 and out[0] in {"have", "has"} and out[1] in HAVE_PERSONS and out[2] == "got":
            out, changed = out[3:], True
        elif len(out) > 2 and (seen := _seen_lead(out)):
            out, changed = out[seen:], True  # "anyone seen the tabasco?", "have you seen my keys?"
        elif len(out) > 1 and out[0] in GOT_OPENERS:
            out, changed = out[1:], True  # "got a coke zero?", "gotta write this down"
        elif len(out) > 1 and tuple(out[:2]) in ASKING_PAIRS:
            out, changed = out[2:], True
        elif len(out) > 2 and out[0] in {"is", "are"} and out[-1] in PLACE_TRAILERS:
            out, changed = out[1:-1], True  # "is my sleep mask there?"
            while len(out) > 1 and (out[-1] in PLACE_PARTICLES or out[-1] in ADVERBS_OF_TIME):
                out = out[:-1]  # "is anything hot on there?", "is the gin still there?": where it is
        elif out[0] == "what" and len(out) > 3 and (asked := _what_for(out)):
            out, changed = asked, True  # "what can I cut this with?": something I can cut it with
        elif out[0] == "which" and len(out) > 3 and (which := _which_lead(out)):
            out, changed = out[which:], True  # "which of these is a spirit?", "which one's flammable?"
        elif len(out) > 2 and tuple(out[:2]) in ASKING_ANY:
            out, changed = out[1:], True  # "is anything on here still hot?"
        elif len(out) > 1 and out[0] == "whose":
            out, changed = _whose(out[1:]), True  # "whose coffee is that?": the coffee
        elif len(out) > 2 and out[0] in PERMISSION_MODALS and out[1] in THIRD_PERSONS:
            out, changed = out[2:], True  # "can he have a milk-bone?"
            while out and out[0] in PERMISSION_VERBS:
                out = out[1:]
    out = _drop_where_to_look(_drop_remaining(out))
    changed = True
    while out and changed:
        changed = False
        for tail in ALL_TRAILERS:  # the longest first: 'down this way' before 'this way'
            size = len(tail.split())
            if len(out) > size and out[-size:] == tail.split():
                out, changed = out[:-size], True
    return out


def _whose(words_: list[str]) -> list[str]:
    """'(whose) coffee is that', '(whose) keys are these': asking whose a thing is names the
    thing; the copula and the pronoun after it only point at it."""
    if len(words_) > 2 and words_[-2] in COPULAS and words_[-1] in POINTING_PRONOUNS | {"it", "them"}:
        return words_[:-2]
    return words_


def _what_for(words_: list[str]) -> list[str]:
    """'what can I slice this box open with?', 'what do I use to open it?', 'what'll get it
    off?': a question for a thing, which asks for something that does it ([] if none)."""
    if words_[1] in WHAT_MODALS and words_[2] in SPEAKERS:
        return ["something", words_[2], "can", *words_[3:]]
    if words_[1] in WHAT_THING_MODALS and words_[2] not in SUBJECTS:
        return ["something", "that", "will", *words_[2:]]
    return []


def _seen_lead(words_: list[str]) -> int:
    """How many words 'has anyone seen', 'you seen', 'anybody got' take (0: none)."""
    at = 1 if words_[0] in SEEN_AUX else 0
    if words_[at] in SEEN_ASKERS and words_[at + 1] in SEEN_VERBS:
        return at + 2
    return 0


def _which_lead(words_: list[str]) -> int:
    """How many words 'which of these is', 'which one's', 'which ones are' take (0: none);
    what follows says what the thing is ('a spirit', 'flammable')."""
    for lead in WHICH_LEADS:
        n = len(lead)
        if tuple(words_[:n]) == lead and len(words_) > n + 1 and words_[n] in WHICH_VERBS:
            return n + 1
    return 0


def _drop_where_to_look(words_: list[str]) -> list[str]:
    """'any Smirnoff back there', 'any slug pellets around', 'a power tool here other than
    the DeWalt', 'any bread going': an adverb of place (with a particle of direction before
    it) right after the noun, at the end or before what it leaves out, says where the
    speaker looks or that it is to be had, not which thing. After a preposition it is the
    preposition's place ('in there'), and after a verb it is the clause's ('is there')."""
    for k in range(len(words_) - 1, 0, -1):
        word, before = words_[k], words_[k - 1]
        last = k == len(words_) - 1
        if not (last or longest(words_, k + 1, EXCLUSIONS)) or word not in PLACE_TRAILERS | {"going"}:
            continue
        if word == "going" and not (last and any(w in REMAINING_CUES for w in words_[:k])):
            continue
        start = k - 1 if before in WHERE_PARTICLES and k > 1 else k
        head_end = words_[start - 1]
        if start < 1 or head_end in DETERMINERS | PREPOSITION_WORDS | COPULAS | WHERE_PARTICLES:
            continue
        return words_[:start] + words_[k + 1 :]
    return words_


WHERE_PARTICLES = words("where_particles")
"""'back there', 'up there', 'over here': particles of direction before an adverb of place."""


def _drop_remaining(words_: list[str]) -> list[str]:
    """'any Oreos left?', 'is there some milk still left': a last 'left' after the noun
    means remaining, not the left side ('the one on the left', 'top left')."""
    if len(words_) > 2 and words_[-1] == "left" and words_[-2] not in SIDE_LEADS \
            and any(w in REMAINING_CUES for w in words_[:-1]):
        return words_[:-1] if words_[-2] != "still" else words_[:-2]
    at = next((k for k in range(2, len(words_) - 2) if words_[k] == "left" and words_[k + 1] in LEFT_IN), 0)
    if at and words_[at - 1] not in SIDE_LEADS and any(w in REMAINING_CUES for w in words_[:at]):
        # 'anything sweet left on the table?': remaining, and then where
        return words_[: at - 1 if words_[at - 1] == "still" else at] + words_[at + 1 :]
    return words_
