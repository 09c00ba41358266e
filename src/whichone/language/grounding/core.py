"""Request grounding: which objects of a scene satisfy a request in English.

Two grounders behind one interface (`Grounder.ground(request, scene) -> Grounding`):

- ``rules``, the embedded default: category matches (plurals, multi-word categories,
  synonyms), attribute words, relative words ("the larger", "the leftmost"), relations
  and containers ("the grapes in the blue bowl"), negation and exclusion, and vague
  requests ("something to eat") through word lists plus WordNet when it is installed;
- ``model``: the rules first; when they are not confident, a language model picks, for
  every object, yes or no, through a schema that only allows those two answers per object
  id (`whichone.language.grounding.model`); ``model-only`` always asks the model.

Candidates are always object ids in scene order; `()` means nothing fits and the reason
says so. A grounding that fell back, guessed, or left words unread is not `confident`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Literal, Protocol

from whichone.errors import BackendConfigError, UnknownNameError
from whichone.language.grounding.evaluate import Evaluator
from whichone.language.grounding.knowledge import Knowledge
from whichone.language.grounding.outcome import Outcome
from whichone.language.grounding.parse import RequestParser
from whichone.language.grounding.query import Query, Vocabulary
from whichone.language.wordnet import DEBIAN_WORDNET
from whichone.scene import Scene

if TYPE_CHECKING:
    from whichone.llm.backend import Backend

GROUNDERS = ("model", "model-only", "rules")
Status = Literal["fits", "unsure", "excluded"]


@dataclass(frozen=True)
class ObjectVerdict:
    """One object's standing for the request: `fits`, `unsure` (kept: could not judge) or
    `excluded` (knowledge says it does not fit), and why."""

    id: str
    status: Status
    reason: str

    def to_data(self) -> dict[str, str]:
        return {"id": self.id, "status": self.status, "reason": self.reason}


@dataclass(frozen=True)
class Grounding:
    """Which objects satisfy `request`, and why."""

    request: str
    candidates: tuple[str, ...]
    """Object ids, in scene order; () = nothing fits."""
    reason: str
    """Why, in words a person understands ("apple, chocolate bar and grapes are food")."""
    unresolved: tuple[str, ...]
    """Words or phrases of the request that could not be interpreted."""
    confident: bool
    """False when it fell back, guessed, or could not read part of the request."""
    verdicts: tuple[ObjectVerdict, ...] = ()
    """For every object of the scene, in scene order (empty when the grounder gives none)."""
    backend_error: str | None = None
    """The kind of model failure the rules stood in for ('BackendUnreachableError'), else None."""

    @property
    def unsure(self) -> tuple[str, ...]:
        """Candidates the grounder could not judge: worth asking about first."""
        return tuple(v.id for v in self.verdicts if v.status == "unsure")

    @property
    def excluded(self) -> tuple[str, ...]:
        """Objects left out, in scene order: where "none of those" looks next."""
        return tuple(v.id for v in self.verdicts if v.status == "excluded")


class Grounder(Protocol):
    """Anything that grounds requests on scenes."""

    @property
    def name(self) -> str: ...

    def ground(self, request: str, scene: Scene) -> Grounding:
        """Which objects of `scene` satisfy `request`."""
        ...


class RulesGrounder:
    """Deterministic grounding: word lists, scene words and (when installed) WordNet."""

    name = "rules"

    def __init__(self, knowledge: Knowledge | None = None) -> None:
        self.knowledge = knowledge if knowledge is not None else Knowledge()

    def __repr__(self) -> str:
        return f"RulesGrounder(wordnet={self.knowledge.use_wordnet})"

    def parse(self, request: str, scene: Scene) -> Query:
        """The request as read against this scene's words (for inspection and tests)."""
        return RequestParser(Vocabulary.of(scene), self.knowledge).parse(request)

    def ground(self, request: str, scene: Scene) -> Grounding:
        query = self.parse(request, scene)
        evaluator = Evaluator(scene, self.knowledge)
        outcomes = [evaluator.phrase(np) for np in query.phrases]
        chosen = {i for out in outcomes for i in out.ids}
        candidates = tuple(o.id for o in scene.objects if o.id in chosen)
        unresolved = tuple(dict.fromkeys(u for out in outcomes for u in out.unresolved))
        doubts = list(dict.fromkeys(d for out in outcomes for d in out.doubts))
        verdicts = _verdicts(scene, outcomes, chosen)
        reason = _reason(outcomes, candidates, unresolved, doubts)
        return Grounding(request, candidates, reason, unresolved, not unresolved and not doubts, verdicts)


def _verdicts(scene: Scene, outcomes: list[Outcome], chosen: set[str]) -> tuple[ObjectVerdict, ...]:
    """Each object's status: kept and judged (fits), kept unjudged (unsure), or left out."""
    out: list[ObjectVerdict] = []
    for obj in scene.objects:
        if obj.id in chosen:
            doubt = next((o.unsure[obj.id] for o in outcomes if obj.id in o.ids and obj.id in o.unsure), "")
            step = next((s for o in outcomes if obj.id in o.ids for s in o.steps[-1:]), "it fits")
            out.append(ObjectVerdict(obj.id, "unsure", doubt) if doubt else ObjectVerdict(obj.id, "fits", step))
        else:
            why = next((o.excluded[obj.id] for o in outcomes if obj.id in o.excluded), "")
            out.append(ObjectVerdict(obj.id, "excluded", why or "the request does not name it"))
    return tuple(out)


def _reason(
    outcomes: list[Outcome], candidates: tuple[str, ...], unresolved: tuple[str, ...], doubts: list[str]
) -> str:
    if candidates:
        parts = ["; or ".join(_said(out) for out in outcomes if out.ids)]
    else:
        why = [out.empty_reason for out in outcomes if out.empty_reason]
        parts = ["nothing fits" + (": " + "; ".join(dict.fromkeys(why)) if why else "")]
    if unresolved:
        parts.append("could not interpret " + ", ".join(repr(u) for u in unresolved))
    parts.extend(doubts)
    return "; ".join(p for p in parts if p)


def _said(out: Outcome) -> str:
    """What one alternative kept and why; kept only unjudged, the doubt says why."""
    if out.steps:
        return "; ".join(out.steps)
    doubts = list(dict.fromkeys(out.unsure[i] for i in out.ids if i in out.unsure))
    if doubts:
        return f"kept {', '.join(out.ids)} as unsure: " + "; ".join(doubts)
    return f"kept {', '.join(out.ids)}"


def make_grounder(
    name: str = "rules",
    backend: Backend | None = None,
    *,
    wordnet_source: Path = DEBIAN_WORDNET,
    cache: Path | None = None,
    use_wordnet: bool = True,
) -> Grounder:
    """A grounder by name: ``rules`` (no model), ``model`` or ``model-only`` (need `backend`).

    `wordnet_source` is the folder of Debian's WordNet files and `cache` where the NLTK
    corpus folder is built (default ``~/.cache/whichone/nltk_data``); `use_wordnet=False`
    keeps to the word list. The model grounder falls back to the rules grounder when the
    model fails, and says so.
    """
    knowledge = Knowledge(wordnet_source, cache, use_wordnet=use_wordnet)
    if name == "rules":
        return RulesGrounder(knowledge)
    if name in ("model", "model-only"):
        if backend is None:
            raise BackendConfigError(
                "none", f"the {name} grounder needs a language model (--llm local|openai:...)"
            )
        from whichone.language.grounding.model import ModelGrounder

        return ModelGrounder(backend, fallback=RulesGrounder(knowledge), only_when_unsure=name == "model")
    raise UnknownNameError("grounder", name, list(GROUNDERS))
