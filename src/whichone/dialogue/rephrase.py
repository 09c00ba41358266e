"""Let a configured language model rephrase a question, keeping every option word for word."""

from __future__ import annotations

from pydantic import BaseModel, Field

from whichone.dialogue import prompts, words
from whichone.dialogue.engine import Rephraser
from whichone.errors import BackendError
from whichone.features.question import Question
from whichone.llm.backend import Backend, Message


class Rephrased(BaseModel):
    """The question, rewritten."""

    text: str = Field(description="The rewritten question: one sentence that keeps every option word for word.")


class LlmRephraser(Rephraser):
    """Uses the model's wording only when it still names every option; else the template."""

    def __init__(self, backend: Backend) -> None:
        self.backend = backend

    def rephrase(self, text: str, question: Question) -> str:
        labels = [o.label for o in question.options]
        try:
            messages = [Message("system", prompts.REPHRASE_SYSTEM),
                        Message("user", prompts.rephrase_prompt(text, labels))]
            result = self.backend.complete(messages, Rephrased)
        except BackendError:
            return text
        candidate = result.text.strip()
        found = words.tokens(candidate)
        if candidate and all(words.find(found, words.tokens(label)) >= 0 for label in labels):
            return candidate
        return text
