"""Request grounding: which objects of a scene a request in English may mean, and why.

The one entry point is `make_grounder(name)`; its `ground(request, scene)` returns a
`Grounding` whose `verdicts` say, for every object, whether it `fits`, is `unsure` (kept
as a candidate: the grounder could not judge it) or `excluded` (knowledge says it does
not fit), each with its reason. The modules behind it: `parse` reads the request,
`evaluate` applies it, `knowledge` and `household` know words and things, `model` asks a
language model, `report` scores a grounder against scene files.
"""

from whichone.language.grounding.core import (
    GROUNDERS,
    Grounder,
    Grounding,
    ObjectVerdict,
    RulesGrounder,
    make_grounder,
)

__all__ = ["GROUNDERS", "Grounder", "Grounding", "ObjectVerdict", "RulesGrounder", "make_grounder"]
