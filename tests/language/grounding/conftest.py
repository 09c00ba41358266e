"""Fixtures shared by the grounding tests."""

from __future__ import annotations

import pytest

from whichone.language.grounding import Grounder, make_grounder


@pytest.fixture(scope="module")
def grounder() -> Grounder:
    """The rules grounder on household knowledge alone (WordNet switched off), one per module."""
    return make_grounder("rules", use_wordnet=False)
