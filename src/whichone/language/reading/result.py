"""What a reader made of a description: the one result type every reader returns."""

from __future__ import annotations

from dataclasses import dataclass

from whichone.scene import Scene


@dataclass(frozen=True)
class ReadScene:
    """What a reader made of a description.

    `scene` holds objects with the reader's own ids ("plum-1", ...) and positions from the
    expander; `unread` what could not be placed; `assumptions` each default taken where
    the text was silent; `assumed_features` the feature names (as in
    `whichone.features.values`: "attr:color", "ordinal:size", "axis:x") whose per-object
    values were assumed, not read, so that a planner can avoid asking about them;
    `corrections` each misspelt word the reader read as another ("'spon' read as 'spoon'");
    `conflicts` each place where the text's numbers clash, with the reading taken instead
    ("'three cups: two blue and two green': 4 objects listed for 3; read the 4 listed").
    A reader told to be strict raises `ContradictionError` there instead.
    """

    scene: Scene
    unread: tuple[str, ...] = ()
    assumptions: tuple[str, ...] = ()
    assumed_features: frozenset[str] = frozenset()
    corrections: tuple[str, ...] = ()
    conflicts: tuple[str, ...] = ()

    def summary(self) -> dict[str, object]:
        """The reading in brief, for text-mode JSON: what was read, left unread, corrected, assumed,
        and where the text contradicted itself."""
        return {
            "objects": len(self.scene.objects),
            "unread": list(self.unread),
            "corrections": list(self.corrections),
            "assumptions": list(self.assumptions),
            "conflicts": list(self.conflicts),
        }
