"""Every error whichone raises on purpose, in one place.

Hierarchy::

    WhichoneError                 base of everything below
    ├── InputError                the user gave us something we cannot use (CLI exit code 2)
    │   ├── SceneError            a scene file or structure is malformed; names file and field
    │   ├── RequestError          a request or a command-line choice is unusable
    │   ├── BackendConfigError    a bad `--llm` value, missing model file or package; names it
    │   ├── ContradictionError    a scene description that contradicts itself; names the phrase
    │   ├── DescriptionError      a description the reader refuses: not English, nothing in it, too many
    │   ├── SessionError          a dialogue session cannot take this step (over, unknown id...)
    │   ├── LimitError            a service request beyond a configured limit; names field and limit
    │   └── NotAvailableError     a part that is not installed or not built; names how to get it
    ├── UnknownNameError          no planner (or backend) is registered under that name
    ├── PlanningError             a planner broke its own contract (a bug: CLI exit code 1)
    ├── BackendError              a language-model call failed (timeout, refused, HTTP error...)
    │   ├── BackendUnreachableError   no connection, or no answer in time
    │   ├── BackendRefusedError       the server answered with an HTTP error
    │   └── BackendRetryError     the model never gave schema-valid output within its attempts
    └── StoreError                the service's session store cannot do this now (full, read-only...)

Catch `InputError` at the edges (CLI, service) to report the message; anything else
reaching the edge is a bug and is reported as an internal error.
"""

from __future__ import annotations


class WhichoneError(Exception):
    """Base class of all whichone errors."""


class InputError(WhichoneError):
    """Input from the user that we refuse, with a message that says what to fix."""


SCENE_FORMAT_HINT = "the scene file format is described in docs/scenes.md"
"""Said after a scene error where a person reads it (CLI; bench lists skipped files)."""


class SceneError(InputError):
    """A malformed scene: `source` is the file (or '<data>'), `field` the path inside it."""

    def __init__(self, source: str, field: str, problem: str) -> None:
        self.source = source
        self.field = field
        self.problem = problem
        where = f"{source}: {field}" if field else source
        super().__init__(f"{where}: {problem}")


class RequestError(InputError):
    """A request, candidate list or option that cannot be used with this scene."""


class UnknownNameError(InputError, KeyError):
    """A planner or backend name that is not registered."""

    def __init__(self, kind: str, name: str, known: list[str]) -> None:
        self.kind = kind
        self.name = name
        self.known = known
        super().__init__(f"unknown {kind} {name!r}; known: {', '.join(known) or 'none'}")

    def __str__(self) -> str:  # KeyError would quote the message
        return str(self.args[0])


class PlanningError(WhichoneError):
    """A planner produced a tree that breaks the rules (a leaf with two candidates...)."""


class BackendConfigError(InputError):
    """A language-model backend that cannot be set up as asked; `value` is what was given."""

    def __init__(self, value: str, problem: str) -> None:
        self.value = value
        self.problem = problem
        super().__init__(f"llm backend {value!r}: {problem}")


class BackendError(WhichoneError):
    """A language-model call failed in transport; the message names the URL or model.

    The message is for the server's log; `category` is what a client may be told (no URL,
    body or key).
    """

    category = "model server gave no usable answer"


class BackendUnreachableError(BackendError):
    """No connection to the model server, or no answer within the timeout."""

    category = "model server unreachable"


class BackendRefusedError(BackendError):
    """The model server answered the request with an HTTP error."""

    category = "model server refused the request"


class BackendRetryError(BackendError):
    """The model gave no schema-valid answer in `attempts` tries; `last_output` is its last."""

    def __init__(self, attempts: int, last_output: str, last_error: str) -> None:
        self.attempts = attempts
        self.last_output = last_output
        self.last_error = last_error
        shown = last_output if len(last_output) <= 200 else last_output[:200] + "..."
        super().__init__(
            f"no valid answer after {attempts} attempt(s); last output {shown!r}: {last_error}"
        )


class ContradictionError(InputError):
    """A description that contradicts itself ("three cups: two blue and two green").

    `phrase` is the part of the description (or the group) at fault, `problem` what
    does not add up.
    """

    def __init__(self, phrase: str, problem: str) -> None:
        self.phrase = phrase
        self.problem = problem
        super().__init__(f"the description contradicts itself: {phrase!r}: {problem}")


class DescriptionError(InputError):
    """A scene description the reader refuses as a whole: not English, no object in it, or a
    count past the object limit; the message names the field and says which."""

    def __init__(self, problem: str) -> None:
        super().__init__(f"description: {problem}")


class SessionError(InputError):
    """A step a dialogue session cannot take: an answer after the end, an unknown session."""


class LimitError(InputError):
    """A request beyond a configured limit; `field` is where, `status` the HTTP answer."""

    def __init__(self, field: str, problem: str, status: int = 422) -> None:
        self.field = field
        self.status = status
        super().__init__(f"{field}: {problem}")


class NotAvailableError(InputError):
    """Something asked for needs a part that is not installed; the message says how to get it."""


class StoreError(WhichoneError):
    """The session store cannot take this operation now; `state` is 'full', 'read-only',
    'locked' or 'unavailable', `store` the file. A fault of the machine, not of the input."""

    def __init__(self, store: str, state: str, problem: str) -> None:
        self.store = store
        self.state = state
        self.problem = problem
        super().__init__(f"session store {store}: {problem}")
