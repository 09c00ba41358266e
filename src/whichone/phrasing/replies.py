"""What the robot says between questions: nothing fits, unclear answers, contradictions, restarts."""

from __future__ import annotations

from collections.abc import Sequence

from whichone.phrasing.labels import join_or


def nothing_fits(request: str, reason: str) -> str:
    why = f" ({reason})" if reason else ""
    return f"Nothing here fits {request!r}{why}."


def unclear(answer: str, unread: Sequence[str]) -> str:
    if not answer.strip():
        return "Sorry, I didn't hear an answer."
    if unread:
        return f"Sorry, I didn't understand {', '.join(repr(w) for w in unread)}."
    return f"Sorry, I couldn't tell which one you mean from {answer.strip()!r}."


def no_information(phrases: Sequence[str]) -> str:
    said = ", ".join(repr(p) for p in phrases) or "that"
    return f"{said[0].upper()}{said[1:]} fits all of them, so I still can't tell."


def contradiction(phrase: str, earlier: Sequence[str]) -> str:
    if earlier:
        before = "; ".join(repr(e) for e in earlier)
        return (f"None of the ones left is {phrase!r}, given what you said before ({before}). "
                "If you meant something else earlier, say so (\"sorry, I meant ...\"), or say \"start over\".")
    return f"None of them is {phrase!r}."


def none_of_these(options: Sequence[str]) -> str:
    return (f"Those are the only ones I see that fit ({join_or(list(options))}). "
            "If something you said earlier was wrong, tell me (\"sorry, I meant ...\"), or say \"start over\".")


def dont_know() -> str:
    return "No problem, let me ask another way."


def offer_restart() -> str:
    return "We seem to be stuck. Shall we start over from the beginning? (yes or no)"


def restarted() -> str:
    return "All right, let's start over."


def any_chosen(description: str) -> str:
    return f"Then I'll take {description}."


def cannot_find(left: int) -> str:
    among = f" among the {left} I had left" if left > 1 else ""
    return (f"I'm sorry, I cannot find what you mean{among}, and I have no other question that could "
            "tell me. Please ask me again in other words.")
