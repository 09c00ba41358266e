"""Fixtures shared by the grounding tests."""

from __future__ import annotations

import pytest

from whichone.language.grounding import Grounder, make_grounder
from whichone.language.wordnet import wordnet_installed


@pytest.fixture(scope="module")
def grounder() -> Grounder:
    """The rules grounder on household knowledge alone (WordNet switched off), one per module."""
    return make_grounder("rules", use_wordnet=False)


@pytest.fixture(scope="module")
def wordnet_grounder() -> Grounder:
    """The rules grounder with WordNet (skipped where WordNet is not installed), one per module."""
    if not wordnet_installed():
        pytest.skip("WordNet is not installed")
    return make_grounder("rules")
