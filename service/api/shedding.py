"""A pure ASGI middleware that bounds the requests in flight and sheds the rest with 503.

Past the bound a request is answered at once with ``503`` and ``Retry-After``, so an
overloaded service says so within milliseconds instead of queueing work until clients
time out. ``/healthz`` and ``/readyz`` are never counted nor shed: an orchestrator must
be able to tell a busy service from a dead one. Nor are event streams: open for as long
as their design runs and idle meanwhile, they have a bound of their own
(``service.api.streams``), and counted here a few would shed every other request.
"""

from __future__ import annotations

from starlette.types import ASGIApp, Message, Receive, Scope, Send

from service.api.errors import send_problem

EXEMPT = frozenset({"/healthz", "/readyz"})


def exempt(path: str) -> bool:
    """A health check, or a design's event stream (``/v1/designs/{id}/events``)."""
    return path in EXEMPT or (path.startswith("/v1/designs/") and path.endswith("/events"))


class LoadShedding:
    def __init__(self, app: ASGIApp, max_in_flight: int, retry_after_s: int = 1) -> None:
        self.app = app
        self.max_in_flight = max_in_flight
        self.retry_after_s = retry_after_s
        self.in_flight = 0  # one event loop: no lock needed between the awaits below

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or exempt(scope.get("path", "")):
            await self.app(scope, receive, send)
            return
        if self.in_flight >= self.max_in_flight:
            await send_problem(
                scope,
                receive,
                send,
                503,
                f"the service is at its limit of {self.max_in_flight} requests in flight "
                f"(EQUIPOISE_MAX_IN_FLIGHT); retry after {self.retry_after_s} s",
                title="Service Unavailable",
                headers={"Retry-After": str(self.retry_after_s)},
            )
            return
        # A request counts until its response is sent, not until the app returns: the
        # clean-up after a response (closing a session in a thread) must not make a
        # client's next request look like one more.
        self.in_flight += 1
        done = False

        def release() -> None:
            nonlocal done
            if not done:
                done = True
                self.in_flight -= 1

        async def counting_send(message: Message) -> None:
            await send(message)
            if message["type"] == "http.response.body" and not message.get("more_body"):
                release()

        try:
            await self.app(scope, receive, counting_send)
        finally:
            release()
