"""The planner registry: a bad option is the caller's error, a constructor's own error is not."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from whichone.errors import RequestError
from whichone.planners import make, register
from whichone.planners.base import _REGISTRY
from whichone.planners.enumeration import EnumerationPlanner


class Broken:
    """A planner whose constructor has a bug that raises TypeError."""

    name = "broken"

    def __init__(self, depth: int = 1) -> None:
        self.depth = len(depth)  # type: ignore[arg-type]  # the bug: len() of an int


@pytest.fixture
def broken() -> Iterator[str]:
    register("test-broken", "raises TypeError inside its constructor", Broken)
    yield "test-broken"
    del _REGISTRY["test-broken"]


def test_unknown_option_is_a_request_error_naming_it_and_the_accepted_ones() -> None:
    with pytest.raises(RequestError, match="does not take these options") as caught:
        make("optimal", familes={"category"})
    assert "familes" in str(caught.value) and "families" in str(caught.value)


def test_known_options_still_build() -> None:
    assert make("optimal", families={"category"}).families == frozenset({"category"})  # type: ignore[attr-defined]
    assert isinstance(make("enumeration"), EnumerationPlanner)


def test_a_constructors_own_type_error_is_not_reported_as_a_bad_option(broken: str) -> None:
    with pytest.raises(TypeError) as caught:
        make(broken, depth=3)
    assert not isinstance(caught.value, RequestError)
    assert "len()" in str(caught.value)
    with pytest.raises(RequestError, match="depht"):  # a misspelt option still is
        make(broken, depht=3)


def test_a_constructors_request_error_passes_unchanged() -> None:
    with pytest.raises(RequestError, match="--llm") as caught:
        make("llm-zeroshot")
    assert "does not take these options" not in str(caught.value)
