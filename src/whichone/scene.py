"""The scene model: objects on a table, the requests made about them, and blockers.

Values only: loading and validation live in `whichone.scene_io`. Coordinates follow
docs/scenes.md: metres, x to the right, y away from the user, z up.
"""

from __future__ import annotations

import heapq
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import cached_property

AttributeValue = str | float | int
"""A string is categorical; a number is ordinal (compared only relatively)."""

TABLE = "table"


@dataclass(frozen=True)
class SceneObject:
    """One object. `rests_on` is empty when it stands on the table (or only in a container)."""

    id: str
    category: str
    position: tuple[float, float, float]
    rests_on: tuple[str, ...] = ()
    inside: str | None = None
    attributes: Mapping[str, AttributeValue] = field(default_factory=dict)

    @property
    def x(self) -> float:
        return self.position[0]

    @property
    def y(self) -> float:
        return self.position[1]

    @property
    def z(self) -> float:
        return self.position[2]

    def categorical(self) -> dict[str, str]:
        return {k: v for k, v in self.attributes.items() if isinstance(v, str)}

    def ordinal(self) -> dict[str, float]:
        return {k: float(v) for k, v in self.attributes.items() if not isinstance(v, str)}


@dataclass(frozen=True)
class Request:
    """What the user says, and (ground truth) the ids of every object that satisfies it."""

    text: str
    targets: tuple[str, ...] = ()


@dataclass(frozen=True)
class Scene:
    """A table scene. Objects keep the order of the file; ids are unique."""

    name: str
    description: str
    objects: tuple[SceneObject, ...]
    requests: tuple[Request, ...] = ()

    @cached_property
    def by_id(self) -> dict[str, SceneObject]:
        return {o.id: o for o in self.objects}

    def get(self, object_id: str) -> SceneObject:
        return self.by_id[object_id]

    @cached_property
    def _resting_on(self) -> dict[str, tuple[str, ...]]:
        """For each id, the ids of the objects resting directly on it."""
        above: dict[str, list[str]] = {o.id: [] for o in self.objects}
        for o in self.objects:
            for below in o.rests_on:
                above[below].append(o.id)
        return {k: tuple(v) for k, v in above.items()}

    def resting_on(self, object_id: str) -> tuple[str, ...]:
        """Objects resting directly on `object_id`."""
        return self._resting_on[object_id]

    @cached_property
    def _contents(self) -> dict[str, tuple[str, ...]]:
        inside: dict[str, list[str]] = {o.id: [] for o in self.objects}
        for o in self.objects:
            if o.inside is not None:
                inside[o.inside].append(o.id)
        return {k: tuple(v) for k, v in inside.items()}

    def contents(self, container_id: str) -> tuple[str, ...]:
        """What is directly inside `container_id`."""
        return self._contents[container_id]

    def blockers(self, object_id: str) -> tuple[str, ...]:
        """What must be moved away before `object_id` is delivered, topmost first.

        The objects resting on it, directly or through a chain of `rests_on` links,
        and, when it is inside a container, the blockers of that container. Never a
        blocker: the object itself, what travels with it (the containers holding it, its
        contents) and what it rests on (an egg `in` a pot that also `rests_on` the pot
        blocks neither the pot nor an egg lying on it).
        """
        roots = self.holders(object_id)
        found: set[str] = set()
        stack = list(roots)
        while stack:
            current = stack.pop()
            for above in self._resting_on[current]:
                if above not in found:
                    found.add(above)
                    stack.append(above)
        found.difference_update(roots)
        found.difference_update(self._held_by(object_id))
        found.difference_update(self._supports(object_id))
        return self.topmost_first(found)

    def _supports(self, object_id: str) -> set[str]:
        """Everything `object_id` rests on, directly or through a chain of `rests_on` links."""
        below: set[str] = set()
        stack = [object_id]
        while stack:
            for item in self.by_id[stack.pop()].rests_on:
                if item not in below:
                    below.add(item)
                    stack.append(item)
        return below

    def _held_by(self, container_id: str) -> set[str]:
        """Everything inside `container_id`, directly or inside something inside it."""
        held: set[str] = set()
        stack = [container_id]
        while stack:
            for item in self.contents(stack.pop()):
                if item not in held:
                    held.add(item)
                    stack.append(item)
        return held

    def holders(self, object_id: str) -> tuple[str, ...]:
        """The object and every container it is (transitively) inside, innermost first:
        delivering any of them delivers it, and what rests on any of them blocks it."""
        seen: list[str] = []
        current: str | None = object_id
        while current is not None and current not in seen:
            seen.append(current)
            current = self.by_id[current].inside
        return tuple(seen)

    @cached_property
    def _above(self) -> dict[str, frozenset[str]]:
        """For each id, the ids resting on it directly or through a chain of links."""
        above: dict[str, frozenset[str]] = {}
        for start in self._resting_on:
            seen: set[str] = set()
            stack = [start]
            while stack:
                for item in self._resting_on[stack.pop()]:
                    if item not in seen:
                        seen.add(item)
                        stack.append(item)
            above[start] = frozenset(seen)
        return above

    @cached_property
    def _below(self) -> dict[str, frozenset[str]]:
        """For each id, the ids it rests on directly or through a chain of links."""
        below: dict[str, set[str]] = {i: set() for i in self.by_id}
        for top, above in self._above.items():
            for item in above:
                below[item].add(top)
        return {k: frozenset(v) for k, v in below.items()}

    def topmost_first(self, ids: Iterable[str]) -> tuple[str, ...]:
        """Order ids so that whatever rests on another, directly or through a chain of
        objects left out of `ids`, comes before it; among free ones the highest first.

        Kahn's algorithm over the transitive "rests on" relation, with a heap keyed by
        (-z, id), so that large stacks and pyramids stay fast.
        """
        pending = set(ids)
        waiting = {i: len(self._above[i] & pending) for i in pending}
        heap = [(-self.by_id[i].z, i) for i, count in waiting.items() if count == 0]
        heapq.heapify(heap)
        ordered: list[str] = []
        while heap:
            _, current = heapq.heappop(heap)
            ordered.append(current)
            for lower in self._below[current] & pending:
                waiting[lower] -= 1
                if waiting[lower] == 0:
                    heapq.heappush(heap, (-self.by_id[lower].z, lower))
        if len(ordered) < len(pending):  # only reachable through a cycle, which scene_io rejects
            ordered.extend(sorted(pending - set(ordered)))
        return tuple(ordered)
