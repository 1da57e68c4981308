"""A pure ASGI middleware that answers only requests naming a loopback host (DNS rebinding).

A service on loopback without API keys trusts whoever can reach 127.0.0.1. A web page
on another site can reach it too, through DNS rebinding: its name first resolves to
the attacker's server, then to 127.0.0.1, and the browser sends the page's requests
(``Host: evil.example``) to this service as same-origin ones. Refusing every request
whose ``Host`` is not a loopback name (``localhost``, ``127.0.0.1``, ``[::1]``, with
any port) or one the operator allowed (``EQUIPOISE_ALLOWED_HOSTS``) closes that door;
``service.main`` installs it exactly when the service is on loopback with keys off.
"""

from __future__ import annotations

import re

from starlette.types import ASGIApp, Receive, Scope, Send

from service.api.errors import send_problem

LOOPBACK_NAMES = frozenset({"localhost", "127.0.0.1", "[::1]"})


_HOST = re.compile(r"(\[[0-9a-f:.]+\]|[^\[\]:/@\s]*)(?::[0-9]*)?")
"""RFC 9110's ``Host``: a name or an IPv6 literal in brackets, then at most a port."""


def host_name(host: str) -> str | None:
    """The name of a ``Host`` header, without its port, lower case (``[::1]:8000`` -> ``[::1]``);
    None for a header that is no host (``[::1]evil.example``, ``localhost:80:80``)."""
    match = _HOST.fullmatch(host.strip().lower())
    return match.group(1) if match else None


class AllowedHosts:
    """Answer 421 (problem+json) to an HTTP request whose ``Host`` is not in ``allowed``."""

    def __init__(self, app: ASGIApp, allowed: frozenset[str]) -> None:
        self.app = app
        self.allowed = frozenset(name for h in allowed if (name := host_name(h)) is not None)

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        raw = dict(scope.get("headers") or []).get(b"host", b"").decode("latin-1")
        name = host_name(raw)
        if name is not None and name in self.allowed:
            await self.app(scope, receive, send)
            return
        await send_problem(
            scope,
            receive,
            send,
            421,
            f"this service answers only requests for a loopback host, not "
            f"{name or raw or '(no Host)'!r}: it runs on loopback without API keys. Add the "
            "name to EQUIPOISE_ALLOWED_HOSTS if it is yours.",
            title="Misdirected Request",
        )
