"""Every word the robot says: option labels, plan and dialogue questions, objects, replies.

`labels` writes what each option says; `questions` the questions of plans and of the
dialogue from those labels; `objects` names objects; `replies` the rest of a dialogue.
The independent check of what the words denote is `whichone.features.label_reader`.
"""

from whichone.phrasing.labels import join_or, ordinal, plural
from whichone.phrasing.objects import action_text, describe
from whichone.phrasing.questions import noun_for, plan_question_text, question_text
from whichone.phrasing.replies import (
    any_chosen,
    cannot_find,
    contradiction,
    dont_know,
    no_information,
    none_of_these,
    nothing_fits,
    offer_restart,
    restarted,
    unclear,
)

__all__ = [
    "action_text", "any_chosen", "cannot_find", "contradiction", "describe", "dont_know", "join_or",
    "no_information", "none_of_these", "nothing_fits", "noun_for", "offer_restart", "ordinal",
    "plan_question_text", "plural", "question_text", "restarted", "unclear",
]
