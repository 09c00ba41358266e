"""Turn the one `--llm` option used everywhere into a backend, and list backend kinds.

Grammar::

    none                 no language model (deterministic readers only)
    local                the embedded SmolLM2-135M model, in process
    local:PATH           a GGUF file, in process (its own chat template)
    openai:MODEL@URL     an OpenAI-compatible server, e.g.
                         openai:qwen2.5:7b@http://127.0.0.1:11434/v1

Model names may contain ':' and '@' is split at its last occurrence, so
``openai:qwen2.5:7b@http://host:11434/v1`` is model ``qwen2.5:7b`` at that URL. Every
error names the value that was given. Building a backend does no network I/O and loads no
weights (that happens on first use).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from whichone.errors import BackendConfigError, UnknownNameError
from whichone.llm.backend import DEFAULT_MAX_ATTEMPTS, Backend
from whichone.llm.cache import ResponseCache
from whichone.llm.openai_compat import DEFAULT_API_KEY_ENV, DEFAULT_TIMEOUT_S

SPEC_USAGE = "none | local[:PATH] | openai:MODEL@URL"


@dataclass(frozen=True)
class BackendOptions:
    """Settings shared by every kind; a kind ignores those that do not apply to it."""

    cache: ResponseCache | None = None
    max_attempts: int = DEFAULT_MAX_ATTEMPTS
    timeout_s: float = DEFAULT_TIMEOUT_S
    api_key_env: str = DEFAULT_API_KEY_ENV
    max_tokens: int | None = None
    temperature: float = 0.0
    seed: int = 0


BackendFactory = Callable[[str | None, BackendOptions], Backend]
"""Builds a backend from the text after ``KIND:`` (None when there was none)."""


@dataclass(frozen=True)
class LlmSpec:
    """A parsed `--llm` value: the kind and what followed ``KIND:``, if anything."""

    kind: str
    argument: str | None
    text: str


@dataclass
class BackendKinds:
    """A registry of backend kinds by name, so the CLI can list and build them."""

    _factories: dict[str, tuple[BackendFactory, str]] = field(default_factory=dict)

    def register(self, name: str, factory: BackendFactory, usage: str) -> None:
        """Add a kind; `usage` is its spec form for listings (``openai:MODEL@URL``)."""
        if not name or ":" in name or name == "none":
            raise BackendConfigError(name, "a backend kind name must be non-empty, without ':'")
        if name in self._factories:
            raise BackendConfigError(name, "a backend kind of that name is already registered")
        self._factories[name] = (factory, usage)

    def names(self) -> list[str]:
        """Registered kind names, sorted."""
        return sorted(self._factories)

    def usage(self, name: str) -> str:
        """The spec form of kind `name`."""
        return self._lookup(name)[1]

    def make(self, name: str, argument: str | None = None, options: BackendOptions | None = None) -> Backend:
        """Build a backend of kind `name`; `UnknownNameError` if there is none."""
        return self._lookup(name)[0](argument, options or BackendOptions())

    def _lookup(self, name: str) -> tuple[BackendFactory, str]:
        try:
            return self._factories[name]
        except KeyError:
            raise UnknownNameError("backend", name, self.names()) from None


def parse_spec(text: str) -> LlmSpec | None:
    """Split a `--llm` value into kind and argument (None for ``none``); no checks of kinds."""
    value = text.strip()
    if not value:
        raise BackendConfigError(text, f"empty --llm value; use {SPEC_USAGE}")
    if value.lower() == "none":
        return None
    kind, sep, argument = value.partition(":")
    if sep and not argument:
        raise BackendConfigError(text, f"nothing after '{kind}:'; use {SPEC_USAGE}")
    return LlmSpec(kind=kind, argument=argument if sep else None, text=text)


def split_model_url(argument: str) -> tuple[str, str]:
    """``MODEL@URL`` into (model, url), splitting at the last '@'."""
    model, sep, url = argument.rpartition("@")
    value = f"openai:{argument}"
    if not sep:
        raise BackendConfigError(value, "expected openai:MODEL@URL (no '@' before the URL)")
    if not model:
        raise BackendConfigError(value, "the model name before '@' is empty")
    if not url.startswith(("http://", "https://")):
        raise BackendConfigError(value, f"the URL after '@' must start with http:// or https://, got {url!r}")
    return model, url


def _make_local(argument: str | None, options: BackendOptions) -> Backend:
    from whichone.llm.embedded import CHAT_FORMAT, embedded_model_path
    from whichone.llm.local import local_backend

    if argument is None:
        path, chat_format = embedded_model_path(), CHAT_FORMAT
    else:
        path, chat_format = Path(argument).expanduser(), None  # the file's own template
        if not path.is_file():
            raise BackendConfigError(f"local:{argument}", f"no such model file: {path}")
    extra = {} if options.max_tokens is None else {"max_tokens": options.max_tokens}
    return local_backend(
        path,
        cache=options.cache,
        max_attempts=options.max_attempts,
        chat_format=chat_format,
        temperature=options.temperature,
        seed=options.seed,
        **extra,
    )


def _make_openai(argument: str | None, options: BackendOptions) -> Backend:
    from whichone.llm.openai_compat import openai_backend

    if argument is None:
        raise BackendConfigError("openai", "expected openai:MODEL@URL")
    model, url = split_model_url(argument)
    extra = {} if options.max_tokens is None else {"max_tokens": options.max_tokens}
    return openai_backend(
        model,
        url,
        cache=options.cache,
        max_attempts=options.max_attempts,
        api_key_env=options.api_key_env,
        timeout_s=options.timeout_s,
        temperature=options.temperature,
        seed=options.seed,
        **extra,
    )


def default_kinds() -> BackendKinds:
    """A fresh registry holding the built-in kinds."""
    kinds = BackendKinds()
    kinds.register("local", _make_local, "local[:PATH]")
    kinds.register("openai", _make_openai, "openai:MODEL@URL")
    return kinds


KINDS = default_kinds()
"""The registry the CLI uses; `register`, `make` and `names` below act on it."""


def register(name: str, factory: BackendFactory, usage: str) -> None:
    """Add a backend kind to `KINDS`."""
    KINDS.register(name, factory, usage)


def make(name: str, argument: str | None = None, options: BackendOptions | None = None) -> Backend:
    """Build a backend of kind `name` from `KINDS`."""
    return KINDS.make(name, argument, options)


def names() -> list[str]:
    """Kind names in `KINDS` (``none`` is a spec value, not a kind)."""
    return KINDS.names()


def backend_from_spec(
    text: str, options: BackendOptions | None = None, *, kinds: BackendKinds | None = None
) -> Backend | None:
    """The backend a `--llm` value asks for, or None for ``none``."""
    spec = parse_spec(text)
    if spec is None:
        return None
    registry = KINDS if kinds is None else kinds
    if spec.kind not in registry.names():
        known = ", ".join(["none", *registry.names()])
        raise BackendConfigError(text, f"unknown backend kind {spec.kind!r} (known: {known}); use {SPEC_USAGE}")
    return registry.make(spec.kind, spec.argument, options)
