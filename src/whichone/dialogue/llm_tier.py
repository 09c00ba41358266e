"""The last tier: the configured language model picks one of the asked options, or declines.

The schema is made per question so that the model can only answer with one of the
enumerated option letters, 'none' or 'unknown' (with a grammar-constrained backend it
cannot say anything else). Its own confidence is asked for and a low one is declined,
so an answer the model is unsure of is asked again, never forced.
"""

from __future__ import annotations

import logging
from typing import Any, Literal

from pydantic import BaseModel, Field, create_model

from whichone.dialogue import prompts
from whichone.dialogue.interpret import Tier, TierChoice
from whichone.errors import BackendError
from whichone.features.question import Question
from whichone.llm.backend import Backend, Message

LOG = logging.getLogger(__name__)

CONFIDENCE = {"high": 0.9, "medium": 0.7, "low": 0.4}


def choice_schema(question: Question) -> type[BaseModel]:
    """A pydantic model whose `choice` is one of the option letters, 'none' or 'unknown'."""
    letters = tuple(prompts.option_letter(i) for i in range(len(question.options)))
    allowed: Any = Literal[(*letters, "none", "unknown")]
    listed = "; ".join(f"{prompts.option_letter(i)} = {o.label}" for i, o in enumerate(question.options))
    levels: Any = Literal["high", "medium", "low"]
    model: type[BaseModel] = create_model(
        "AnswerChoice",
        __doc__="Which offered option the person's answer picks.",
        choice=(allowed, Field(description=f"The option the answer picks ({listed}); 'none' if it rejects "
                                           "them all; 'unknown' if it does not say which.")),
        confidence=(levels, Field(description="How sure you are.")),
    )
    return model


class LlmTier:
    """Maps an answer onto an option with a `Backend`; declines below `min_confidence`."""

    name: Tier = "llm"

    def __init__(self, backend: Backend, min_confidence: float = 0.6) -> None:
        self.backend = backend
        self.min_confidence = min_confidence

    def choose(self, answer: str, question: Question, noun: str) -> TierChoice:
        schema = choice_schema(question)
        messages = [
            Message("system", prompts.ANSWER_SYSTEM),
            Message("user", prompts.answer_prompt(question.text, [o.label for o in question.options], answer)),
        ]
        try:
            result = self.backend.complete(messages, schema)
        except BackendError as error:
            # The detail (URL, upstream body) is for the log; the turn record reaches clients.
            LOG.warning("answer model failed: %s", error)
            return TierChoice(None, 0.0, note=f"the model failed: {error.category}")
        data = result.model_dump()
        choice, said = str(data["choice"]), str(data["confidence"])
        confidence = CONFIDENCE[said]
        if choice == "unknown":
            return TierChoice(None, confidence, note="the model could not tell")
        if choice == "none":
            return TierChoice(None, confidence, none_of_these=confidence >= self.min_confidence,
                              note="the model read it as none of the options")
        index = ord(choice) - ord("A")
        if confidence < self.min_confidence:
            return TierChoice(None, confidence, note=f"the model chose {question.options[index].label!r} "
                                                     f"with {said} confidence")
        return TierChoice(index, confidence, note=f"the model chose {question.options[index].label!r}")
