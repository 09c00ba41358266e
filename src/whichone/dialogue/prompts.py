"""Every prompt the dialogue sends to a language model, in one place."""

from __future__ import annotations

from collections.abc import Sequence

ANSWER_SYSTEM = (
    "A household robot asked a person a question to find out which object they mean. "
    "Decide which of the offered options the person's answer picks. Answer with the option's "
    "letter; 'none' if the answer rejects every option; 'unknown' if the answer does not say."
)

REPHRASE_SYSTEM = (
    "Rewrite a household robot's question so that it sounds natural and friendly. Keep it one "
    "short question, keep every option in it word for word, and add nothing else."
)


def option_letter(index: int) -> str:
    return chr(ord("A") + index)


def answer_prompt(question: str, options: Sequence[str], answer: str) -> str:
    listed = "\n".join(f"{option_letter(i)}: {label}" for i, label in enumerate(options))
    return f"Question: {question}\nOptions:\n{listed}\nThe person answered: {answer!r}\nWhich option?"


def rephrase_prompt(question: str, options: Sequence[str]) -> str:
    return f"Question: {question}\nOptions to keep word for word: {'; '.join(options)}"
