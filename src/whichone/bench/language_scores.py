"""Text mode's extra figures: how well the scene was read and the request grounded.

Reading is scored with `whichone.language.reading.scoring` (object count and attribute
accuracy against the file's ground truth); grounding on what was read is scored by
mapping the read objects onto the true ones through the same matching, then taking
precision and recall of the grounded candidates against each request's `targets`.
"""

from __future__ import annotations

from dataclasses import dataclass

from whichone.language.grounding import Grounder
from whichone.language.grounding.report import precision_recall
from whichone.language.reading import ReadScene
from whichone.language.reading.scoring import score
from whichone.pipeline import ground_read
from whichone.scene import Scene


@dataclass(frozen=True)
class LanguageScores:
    """One scene's reading and grounding figures (means over its requests)."""

    count_accuracy: float
    attribute_recall: float
    attribute_precision: float
    grounding_precision: float
    grounding_recall: float


def language_scores(truth: Scene, read: ReadScene, grounder: Grounder) -> LanguageScores:
    reading = score(read, truth)
    to_truth = dict(reading.matched)
    precisions, recalls = [], []
    for request in truth.requests:
        found = ground_read(grounder, request.text, read).candidates
        mapped = [to_truth.get(c, f"(unmatched {c})") for c in found]
        precision, recall = precision_recall(mapped, request.targets)
        precisions.append(precision)
        recalls.append(recall)
    n = max(1, len(truth.requests))
    return LanguageScores(
        count_accuracy=reading.count_accuracy,
        attribute_recall=reading.attribute_recall,
        attribute_precision=reading.attribute_precision,
        grounding_precision=sum(precisions) / n,
        grounding_recall=sum(recalls) / n,
    )
