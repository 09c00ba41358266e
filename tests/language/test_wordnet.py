"""WordNet from Debian's wordnet-base through NLTK: the corpus folder, the loader, what it knows.

The tests that read the real database skip when it is not installed (install with
``apt-get install -y --no-install-recommends wordnet-base`` and ``pip install nltk``);
the fallback tests always run.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from whichone.language import wordnet
from whichone.language.wordnet import (
    DEBIAN_WORDNET,
    LEXNAMES,
    REQUIRED,
    WordNet,
    WordNetMissing,
    build_corpus,
    lexnames_text,
    open_wordnet,
    wordnet_installed,
)

INSTALLED = wordnet_installed()
requires_wordnet = pytest.mark.skipif(
    not INSTALLED, reason="WordNet not installed: apt-get install -y wordnet-base; pip install nltk"
)



@pytest.fixture
def loaded(wordnet_cache: Path) -> WordNet:
    found = open_wordnet(DEBIAN_WORDNET, wordnet_cache)
    assert isinstance(found, WordNet), found
    return found


def test_lexnames_file_lists_the_45_wordnet_3_files_in_order() -> None:
    lines = lexnames_text().splitlines()
    assert len(lines) == len(LEXNAMES) == 45
    assert lines[0] == "00\tadj.all\t3"
    assert lines[13] == "13\tnoun.food\t1"
    assert lines[44] == "44\tadj.ppl\t3"
    assert all(int(line.split("\t")[0]) == i for i, line in enumerate(lines))


def fake_source(folder: Path) -> Path:
    folder.mkdir()
    for name in REQUIRED:
        (folder / name).write_text(f"{name}\n", encoding="utf-8")
    return folder


def test_corpus_folder_copies_the_files_adds_the_missing_two_and_is_reused(tmp_path: Path) -> None:
    source = fake_source(tmp_path / "debian")
    target = build_corpus(source, tmp_path / "cache")
    assert target == tmp_path / "cache" / "corpora" / "wordnet"
    assert (target / "data.noun").read_text(encoding="utf-8") == "data.noun\n"
    assert not (target / "data.noun").is_symlink()
    assert (target / "lexnames").read_text(encoding="utf-8") == lexnames_text()
    assert (target / "index.sense").read_text(encoding="utf-8") == ""
    marker = target / "lexnames"
    marker.write_text("kept", encoding="utf-8")
    build_corpus(source, tmp_path / "cache")
    assert marker.read_text(encoding="utf-8") == "kept"  # same source: reused, not rebuilt
    (source / "data.noun").write_text("changed and longer\n", encoding="utf-8")
    build_corpus(source, tmp_path / "cache")
    assert (target / "data.noun").read_text(encoding="utf-8") == "changed and longer\n"
    assert marker.read_text(encoding="utf-8") == lexnames_text()


def test_corpus_folder_names_a_missing_source_file(tmp_path: Path) -> None:
    source = fake_source(tmp_path / "debian")
    (source / "index.verb").unlink()
    with pytest.raises(FileNotFoundError, match=r"index\.verb"):
        build_corpus(source, tmp_path / "cache")


def test_missing_data_names_the_install_command(tmp_path: Path) -> None:
    found = open_wordnet(tmp_path / "empty", tmp_path / "cache")
    assert isinstance(found, WordNetMissing)
    assert "apt-get install" in found.message and "wordnet-base" in found.message
    assert str(tmp_path / "empty") in found.message
    assert not (tmp_path / "cache").exists()


def test_missing_nltk_names_the_pip_command(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "nltk.corpus.reader.wordnet", None)  # import fails
    found = open_wordnet(fake_source(tmp_path / "debian"), tmp_path / "cache")
    assert isinstance(found, WordNetMissing)
    assert "pip install nltk" in found.message


def test_default_cache_follows_xdg(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert wordnet.default_cache_dir() == tmp_path / "whichone" / "nltk_data"


@requires_wordnet
def test_loads_once_per_folder(wordnet_cache: Path, loaded: WordNet) -> None:
    assert open_wordnet(DEBIAN_WORDNET, wordnet_cache) is loaded
    assert loaded.version == "3.0"


@requires_wordnet
def test_knows_the_issue_examples_and_their_traps(loaded: WordNet) -> None:
    plum = [s.name for s in loaded.senses("plums") if s.lexname == "noun.food"]
    assert plum == ["plum.n.02"]  # the first sense is the tree
    assert "food.n.02" in loaded.closure("apple.n.01")
    assert "food.n.02" in loaded.closure("chocolate_bar.n.01")
    assert "writing_implement.n.01" in loaded.closure("pencil.n.01")
    assert "cutting_implement.n.01" in loaded.closure("scissors.n.01")
    assert "beverage.n.01" in loaded.closure("cola.n.02")
    assert any(s.lexname == "noun.food" for s in loaded.senses("cup"))  # a cup of punch: filter senses
    assert loaded.senses("cup")[0].lexname == "noun.artifact"
    assert not loaded.knows("box cutter")
    assert loaded.knows("chocolate bar") and loaded.knows("eraser")
    assert "drink" in loaded.lemma_names("beverage.n.01")


@requires_wordnet
def test_tagged_counts_say_which_use_of_a_word_is_the_usual_one(loaded: WordNet) -> None:
    assert loaded.tagged_count("pour", "v") > 0 == loaded.tagged_count("pour", "n")
    assert loaded.tagged_count("coffee", "n") > loaded.tagged_count("coffee", "v")
    assert loaded.tagged_count("no such word", "n") == 0


@requires_wordnet
def test_hypernyms_are_the_synsets_directly_above(loaded: WordNet) -> None:
    assert loaded.hypernyms("coffee_mug.n.01") == ("mug.n.04",)
    assert "container.n.01" in loaded.closure("coffee_mug.n.01")
    assert "container.n.01" not in loaded.hypernyms("coffee_mug.n.01")  # only the step above
