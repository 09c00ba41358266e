"""Fixtures shared by the language tests."""

from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def wordnet_cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """One WordNet corpus folder for the whole session (every test module uses this path)."""
    return tmp_path_factory.getbasetemp() / "whichone-wordnet-cache"
