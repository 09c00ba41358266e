"""Language-model backends: one interface (`Backend.complete`), several providers.

Select one with a `--llm` value (see `whichone.llm.registry`)::

    backend = backend_from_spec("openai:qwen2.5:7b@http://127.0.0.1:11434/v1")
    answer = backend.complete([Message("user", "...")], MyPydanticModel)
"""

from whichone.llm.backend import (
    Backend,
    BackendStats,
    Message,
    Provider,
    SchemaBackend,
    TokenUsage,
    json_schema_for,
    stats_of,
)
from whichone.llm.cache import DiskCache, ResponseCache, cache_key
from whichone.llm.registry import (
    SPEC_USAGE,
    BackendKinds,
    BackendOptions,
    backend_from_spec,
    make,
    names,
    parse_spec,
    register,
)
from whichone.llm.scripted import ScriptedBackend

__all__ = [
    "SPEC_USAGE",
    "Backend",
    "BackendKinds",
    "BackendOptions",
    "BackendStats",
    "DiskCache",
    "Message",
    "Provider",
    "ResponseCache",
    "SchemaBackend",
    "ScriptedBackend",
    "TokenUsage",
    "backend_from_spec",
    "cache_key",
    "json_schema_for",
    "make",
    "names",
    "parse_spec",
    "register",
    "stats_of",
]
