"""WordNet 3.0, read offline from Debian's `wordnet-base` files through NLTK.

Nothing is downloaded. Debian ships the database (``/usr/share/wordnet``) but not two
files NLTK's reader insists on: ``lexnames`` (the 45 lexicographer file names, fixed by
WordNet 3.0 and written here from `LEXNAMES`) and ``index.sense`` (sense keys, which we
never use: an empty file will do). So on first use we build an NLTK-shaped corpus folder,
``<cache>/corpora/wordnet/``, from copies of the Debian files plus those two (copies, not
links: NLTK refuses files that resolve outside the corpus folder), and put ``<cache>`` on
``nltk.data.path`` (NLTK only opens files under its data roots, and the reader looks
itself up there as the ``wordnet`` corpus).

Loading takes a few seconds (NLTK's import and the index files), so `open_wordnet`
keeps one loaded reader per corpus folder for the life of the process; the database is
read-only. When the data or NLTK are missing it returns `WordNetMissing`, whose message
names the install command: callers fall back to the word list, never crash.
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import shutil
import tempfile
import threading
import warnings
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Any

DEBIAN_WORDNET = Path("/usr/share/wordnet")
APT_INSTALL = "apt-get install -y --no-install-recommends wordnet-base"
PIP_INSTALL = "pip install nltk"
_POS = ("noun", "verb", "adj", "adv")
REQUIRED = (*(f"{kind}.{pos}" for kind in ("data", "index") for pos in _POS), *(f"{p}.exc" for p in _POS))
OPTIONAL = ("cntlist.rev",)
LEXNAMES: tuple[str, ...] = (
    "adj.all", "adj.pert", "adv.all", "noun.Tops", "noun.act", "noun.animal", "noun.artifact",
    "noun.attribute", "noun.body", "noun.cognition", "noun.communication", "noun.event",
    "noun.feeling", "noun.food", "noun.group", "noun.location", "noun.motive", "noun.object",
    "noun.person", "noun.phenomenon", "noun.plant", "noun.possession", "noun.process",
    "noun.quantity", "noun.relation", "noun.shape", "noun.state", "noun.substance", "noun.time",
    "verb.body", "verb.change", "verb.cognition", "verb.communication", "verb.competition",
    "verb.consumption", "verb.contact", "verb.creation", "verb.emotion", "verb.motion",
    "verb.perception", "verb.possession", "verb.social", "verb.stative", "verb.weather", "adj.ppl",
)  # fmt: skip
"""WordNet 3.0's lexicographer files, in file-number order (lexnames(5WN))."""
_SYNTACTIC = {"noun": 1, "verb": 2, "adj": 3, "adv": 4}
_STAMP = ".whichone-source"

_LOADED: dict[Path, WordNet] = {}
_LOCK = threading.Lock()


@dataclass(frozen=True)
class WordNetMissing:
    """WordNet could not be opened; `message` says why and how to install it."""

    message: str


@dataclass(frozen=True)
class Sense:
    """One noun sense: its synset name ('plum.n.02') and lexicographer file ('noun.food')."""

    name: str
    lexname: str


def lexnames_text() -> str:
    """The ``lexnames`` file: number, name and syntactic category, tab separated."""
    return "".join(f"{i:02d}\t{name}\t{_SYNTACTIC[name.split('.')[0]]}\n" for i, name in enumerate(LEXNAMES))


def default_cache_dir() -> Path:
    """Where the corpus folder is built: ``$XDG_CACHE_HOME/whichone`` or ``~/.cache/whichone``."""
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "whichone" / "nltk_data"


def build_corpus(source: Path, cache: Path) -> Path:
    """Make ``cache/corpora/wordnet`` from the Debian files in `source`; return the folder.

    Reused when it was built from the same source files (names and sizes); rebuilt
    atomically otherwise. `FileNotFoundError` names the first missing source file.
    """
    for name in REQUIRED:
        if not (source / name).is_file():
            raise FileNotFoundError(str(source / name))
    files = [n for n in (*REQUIRED, *OPTIONAL) if (source / n).is_file()]
    stamp = f"{source.resolve()}\n" + "".join(f"{n} {(source / n).stat().st_size}\n" for n in files)
    target = cache / "corpora" / "wordnet"
    if (target / _STAMP).is_file() and (target / _STAMP).read_text(encoding="utf-8") == stamp:
        return target
    target.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=".wordnet-", dir=target.parent))
    try:
        for name in files:
            shutil.copyfile(source / name, staging / name)
        (staging / "lexnames").write_text(lexnames_text(), encoding="utf-8")
        (staging / "index.sense").write_text("", encoding="utf-8")
        (staging / _STAMP).write_text(stamp, encoding="utf-8")
        if target.exists():
            shutil.rmtree(target)
        os.replace(staging, target)
    finally:
        if staging.exists():
            shutil.rmtree(staging, ignore_errors=True)
    return target


def has_data(source: Path = DEBIAN_WORDNET) -> bool:
    """Whether `source` holds every WordNet 3.0 file the loader needs."""
    return all((source / name).is_file() for name in REQUIRED)


def wordnet_installed(source: Path = DEBIAN_WORDNET) -> bool:
    """Whether WordNet can be opened here: the Debian data and NLTK are both installed."""
    return has_data(source) and importlib.util.find_spec("nltk") is not None


def open_wordnet(source: Path = DEBIAN_WORDNET, cache: Path | None = None) -> WordNet | WordNetMissing:
    """WordNet from the Debian files in `source`, or `WordNetMissing` saying what to install."""
    if not has_data(source):
        return WordNetMissing(
            f"WordNet 3.0 data not found in {source}; install it with: {APT_INSTALL} (and {PIP_INSTALL})"
        )
    try:
        reader_module = importlib.import_module("nltk.corpus.reader.wordnet")
        data_module = importlib.import_module("nltk.data")
    except ImportError:
        return WordNetMissing(f"NLTK is not installed, so WordNet cannot be read; install it: {PIP_INSTALL}")
    root = cache if cache is not None else default_cache_dir()
    with _LOCK:
        try:
            folder = build_corpus(source, root).resolve()
        except OSError as error:
            return WordNetMissing(f"cannot build the WordNet corpus folder under {root}: {error}")
        if folder in _LOADED:
            return _LOADED[folder]
        data_root = str(folder.parent.parent)
        if data_root not in data_module.path:
            data_module.path.append(data_root)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # "multilingual functions are not available"
                reader = reader_module.WordNetCorpusReader(str(folder), None)
        except (OSError, ValueError, LookupError) as error:
            return WordNetMissing(f"NLTK could not read WordNet from {folder}: {error}")
        loaded = WordNet(reader, folder)
        _LOADED[folder] = loaded
        return loaded


class WordNet:
    """Noun lookups on a loaded reader; phrases use spaces ('chocolate bar')."""

    def __init__(self, reader: Any, folder: Path) -> None:
        self._reader = reader
        self.folder = folder
        self._closures: dict[str, frozenset[str]] = {}
        self._lock = threading.Lock()

    def __repr__(self) -> str:
        return f"WordNet({str(self.folder)!r})"

    @cached_property
    def version(self) -> str:
        return str(self._reader.get_version())

    def senses(self, phrase: str) -> tuple[Sense, ...]:
        """Noun senses of `phrase` (plurals are reduced by WordNet's morphy), most frequent first."""
        key = "_".join(phrase.lower().split())
        if not key:
            return ()
        with self._lock:
            found = self._reader.synsets(key, pos="n")
            return tuple(Sense(str(s.name()), str(s.lexname())) for s in found)

    def base_form(self, word: str) -> str | None:
        """WordNet's base form of a noun ('knives' -> 'knife', 'atlas' -> 'atlas'), or None."""
        with self._lock:
            found = self._reader.morphy("_".join(word.lower().split()), "n")
            return None if found is None else str(found).replace("_", " ")

    def known_word(self, word: str) -> bool:
        """Whether `word` (any inflection) is a WordNet word in any part of speech."""
        key = "_".join(word.lower().split())
        with self._lock:
            return any(self._reader.morphy(key, pos) is not None for pos in ("n", "v", "a", "r"))

    def known_as(self, word: str, pos: str) -> bool:
        """Whether `word` (any inflection) is a WordNet word of part of speech `pos` ('n', 'v', 'a', 'r')."""
        key = "_".join(word.lower().split())
        with self._lock:
            return self._reader.morphy(key, pos) is not None

    def singular_form(self, word: str) -> str | None:
        """The noun's base form by WordNet's morphology, preferring a form other than the word
        ('plums' -> 'plum', 'glasses' -> 'glass', 'teeth' -> 'tooth': morphy alone keeps
        'glasses', itself a noun), or None if WordNet knows no such noun."""
        key = "_".join(word.lower().split())
        if not key:
            return None
        with self._lock:
            forms = [str(f) for f in self._reader._morphy(key, "n")]
        others = [f for f in forms if f != key] or forms
        if not others:
            return None
        return min(others, key=lambda f: (len(f), f)).replace("_", " ")

    def tagged_count(self, word: str, pos: str) -> int:
        """How often `word` was tagged as part of speech `pos` ('n', 'v') in WordNet's sense-tagged
        corpus (``cntlist.rev``; 0 where that file is missing): which use of a word is the usual one."""
        key = "_".join(word.lower().split())
        with self._lock:
            return sum(
                int(lemma.count()) for synset in self._reader.synsets(key, pos) for lemma in synset.lemmas()
                if str(lemma.name()).lower() == key
            )  # fmt: skip

    def knows(self, phrase: str) -> bool:
        return bool(self.senses(phrase))

    def closure(self, sense: str) -> frozenset[str]:
        """The synset and every hypernym (instance hypernyms too) above it."""
        with self._lock:
            if sense not in self._closures:
                synset = self._reader.synset(sense)
                names = {str(synset.name())}
                for path in synset.hypernym_paths():
                    names.update(str(s.name()) for s in path)
                self._closures[sense] = frozenset(names)
            return self._closures[sense]

    def hypernyms(self, sense: str) -> tuple[str, ...]:
        """The synsets directly above this one (a coffee mug's: 'mug.n.04')."""
        with self._lock:
            synset = self._reader.synset(sense)
            return tuple(str(s.name()) for s in (*synset.hypernyms(), *synset.instance_hypernyms()))

    def definition(self, sense: str) -> str:
        """The synset's gloss ('a disposable cup made of paper; for holding drinks')."""
        with self._lock:
            return str(self._reader.synset(sense).definition())

    def lemma_names(self, sense: str) -> tuple[str, ...]:
        """The words of a synset, with spaces ('chocolate bar')."""
        with self._lock:
            return tuple(str(n).replace("_", " ") for n in self._reader.synset(sense).lemma_names())
