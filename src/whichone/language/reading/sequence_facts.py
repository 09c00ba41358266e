"""What a sentence lists along an arrangement: the value runs (`whichone.language.reading.value_runs`)
and the size gradient (`whichone.language.reading.gradients`) that `sequences` reads."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class Sequence:
    """Values listed in order: `items` are (count, {key: value}, place or None)."""

    key: str
    items: list[tuple[int, dict[str, str], str | None]]
    start: int  # character offset of the run, for messages
    end: int
    tokens: range = range(0)  # the run's token indices in the sentence
    pair: bool = False  # "black and white": one object's two colours, or two objects' colours
    after_colon: bool = False  # "three cups: two blue and one green": the group before the colon
    uncounted_and: tuple[bool, ...] = ()  # per item: joined to the one before by a bare "and", no count
    one_of: bool = False  # "two white mugs (one upside down)": one of the group just named

    def pairs_joined(self) -> Sequence | None:
        """'2 red and blue, 1 silver': the run with each bare 'and' joining two values of the
        same objects (two red-and-blue ones, one silver), or None where no 'and' joins."""
        absorbing = [self.items[i - 1][0] for i, joined in enumerate(self.uncounted_and) if joined and i]
        if not absorbing or max(absorbing) < 2:
            return None  # "red and yellow and blue": three values, or one object's three colours
        items: list[tuple[int, dict[str, str], str | None]] = []
        for (count, attrs, place), joined in zip(self.items, self.uncounted_and, strict=False):
            if joined and items:
                before = items[-1]
                items[-1] = (before[0], {self.key: f"{before[1][self.key]} and {attrs[self.key]}"}, before[2])
            else:
                items.append((count, attrs, place))
        return Sequence(self.key, items, self.start, self.end, self.tokens, False, self.after_colon)

    @property
    def joined(self) -> dict[str, str]:
        """A pair as one value: 'black and white'."""
        return {self.key: " and ".join(attrs[self.key] for _, attrs, _ in self.items)}

    @property
    def total(self) -> int:
        return sum(count for count, _, _ in self.items)

    @property
    def one_by_one(self) -> bool:
        return all(count == 1 for count, _, _ in self.items)


@dataclass
class SequenceFacts:
    """What one sentence lists along an arrangement."""

    runs: list[Sequence] = field(default_factory=list)
    gradient: int = 0  # +1: size grows along the order, -1: it shrinks, 0: none said
    gradient_span: tuple[int, int] = (0, 0)
    backward: bool | None = None  # the sentence's direction: None when it says none
    used: set[int] = field(default_factory=set)

    @property
    def empty(self) -> bool:
        return not self.runs and not self.gradient
