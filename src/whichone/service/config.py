"""Everything `whichone serve` was told, as one value that crosses process boundaries.

Tokens travel only as SHA-256 fingerprints: a session's owner is the fingerprint of the
token that created it, and the worker processes never see a token itself.
"""

from __future__ import annotations

import hashlib
import hmac
import ipaddress
from dataclasses import asdict, dataclass, field

from whichone.planners.base import DEFAULT_MAX_CANDIDATES
from whichone.service.limits import Limits

LOOPBACK_NAMES = frozenset({"localhost", "127.0.0.1", "::1"})
WILDCARD = frozenset({"0.0.0.0", "::", ""})
PUBLIC_OWNER = ""  # the owner of every session when the service runs without tokens


def fingerprint(token: str) -> str:
    return hashlib.sha256(token.encode()).hexdigest()


def is_loopback(host: str) -> bool:
    if host in LOOPBACK_NAMES:
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


@dataclass(frozen=True)
class ServiceConfig:
    db: str
    host: str = "127.0.0.1"
    port: int = 8000
    llm: str = "none"
    embeddings: bool = False
    max_options: int = 3
    max_candidates: int = DEFAULT_MAX_CANDIDATES
    request_timeout_s: float = 10.0
    grace_s: float = 10.0
    pool: int = 2
    idle_expiry_s: float = 86_400.0
    token_hashes: tuple[str, ...] = ()
    allowed_hosts: tuple[str, ...] = ()
    limits: Limits = field(default_factory=Limits)

    @property
    def busy_timeout_s(self) -> float:
        """How long a write waits on a locked database: well inside the request's deadline."""
        return max(0.1, min(5.0, self.request_timeout_s / 2))

    def owner(self, token: str | None) -> str | None:
        """The owner a bearer token stands for; None when it is not one of ours."""
        if not self.token_hashes:
            return PUBLIC_OWNER
        if token is None:
            return None
        presented = fingerprint(token)
        found = None
        for known in self.token_hashes:  # compare with every one: no timing hint
            if hmac.compare_digest(presented, known):
                found = known
        return None if found is None else found[:32]

    def host_allowed(self, host_header: str | None) -> bool:
        """Whether a request's Host names this service (against DNS rebinding)."""
        if host_header is None:
            return False
        name = _host_name(host_header).lower()
        if name in self.allowed_hosts or name == self.host.lower():
            return True
        if is_loopback(self.host) or self.host in WILDCARD:
            # a wildcard bind knows no names of its own: any, unless an allow-list says which
            return is_loopback(name) or (self.host in WILDCARD and not self.allowed_hosts)
        return False

    def to_json(self) -> dict[str, object]:
        return asdict(self)

    @classmethod
    def from_json(cls, data: dict[str, object]) -> ServiceConfig:
        values = dict(data)
        limits = Limits(**values.pop("limits"))  # type: ignore[arg-type]
        for key in ("token_hashes", "allowed_hosts"):
            values[key] = tuple(values[key])  # type: ignore[arg-type]
        return cls(limits=limits, **values)  # type: ignore[arg-type]


def _host_name(header: str) -> str:
    """The host of a Host header, without its port ('[::1]:8000' -> '::1')."""
    header = header.strip()
    if header.startswith("["):
        return header[1:].partition("]")[0]
    if header.count(":") == 1:
        return header.partition(":")[0]
    return header
