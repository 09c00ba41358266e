"""Filters that compare candidates by place: ordinals by attribute, the middle one, the
second from the left (docs/scenes.md: ordinal attributes are compared among candidates)."""

from __future__ import annotations

from collections.abc import Sequence

from whichone.features.levels import DEFAULT_TOLERANCE, cluster_levels
from whichone.language.grounding.evaluator_base import EvaluatorBase
from whichone.language.grounding.outcome import Outcome, the_said
from whichone.language.grounding.query import MiddleMod, OrdinalMod, RankMod
from whichone.language.lexicon import Axis

_AXIS_INDEX = {"x": 0, "y": 1, "z": 2}
_AXIS_NAMES = {"x": "left to right", "y": "front to back", "z": "bottom to top"}
_SIDE_WORDS = {("x", "min"): "left", ("x", "max"): "right", ("y", "min"): "front", ("y", "max"): "back",
               ("z", "min"): "bottom", ("z", "max"): "top"}  # fmt: skip



class PlaceFilters(EvaluatorBase):
    """Relative filters over positions and ordinal attributes."""

    def ordinal_filter(self, mod: OrdinalMod, out: Outcome) -> None:
        objs = self.objects(out.ids)
        key = next((k for k in mod.word.keys if any(k in o.ordinal() for o in objs)), None)
        if key is None:
            out.unresolved.append(mod.said)
            out.doubts.append(f"the scene gives no {mod.word.keys[0]} to tell which is {mod.said}")
            return
        have = [o for o in objs if key in o.ordinal()]
        values = sorted({o.ordinal()[key] for o in have}, reverse=mod.word.direction == "max")
        count = 1 if mod.word.degree != "positive" else max(1, len(values) // 2)
        chosen = set(values[:count])
        out.keep([o.id for o in have if o.ordinal()[key] in chosen], lambda i: f"it is not the {mod.said}")
        out.steps.append(f"the {mod.said} by {key}: {self.listing(out.ids)}")

    def levels(self, ids: Sequence[str], axis: Axis) -> dict[str, int]:
        values = [self.scene.get(i).position[_AXIS_INDEX[axis]] for i in ids]
        return dict(zip(ids, cluster_levels(values, DEFAULT_TOLERANCE), strict=True))

    def middle_filter(self, mod: MiddleMod, out: Outcome) -> None:
        best: tuple[int, Axis] = (0, "x")
        for axis in ("x", "y", "z") if mod.axis is None else (mod.axis,):
            count = len(set(self.levels(out.ids, axis).values()))
            if count > best[0]:
                best = (count, axis)
        count, axis = best
        levels = self.levels(out.ids, axis)
        middle = {(count - 1) // 2, count // 2}
        out.keep([i for i in out.ids if levels[i] in middle], lambda i: f"it is not {the_said(mod.said)}")
        along = f" ({_AXIS_NAMES[axis]})" if mod.axis is None else ""
        out.steps.append(f"{the_said(mod.said)}{along}: {self.listing(out.ids)}")

    def rank_filter(self, mod: RankMod, out: Outcome) -> None:
        if mod.side is None:
            out.unresolved.append(mod.said)
            out.doubts.append(f"{mod.said!r} needs a side to count from ('from the left')")
            return
        axis, direction = mod.side
        levels = self.levels(out.ids, axis)
        count = max(levels.values()) + 1
        if mod.rank > count:
            out.keep([], lambda i: f"there is no {mod.said} from the {_SIDE_WORDS[(axis, direction)]}")
            out.empty_reason = f"there are only {count} from the {_SIDE_WORDS[(axis, direction)]}"
            return
        pick = mod.rank - 1 if direction == "min" else count - mod.rank
        out.keep([i for i in out.ids if levels[i] == pick], lambda i: f"it is not the {mod.said}")
        out.steps.append(f"the {mod.said} from the {_SIDE_WORDS[(axis, direction)]}: {self.listing(out.ids)}")

