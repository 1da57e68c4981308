"""A pure ASGI middleware that answers an unhandled exception with a 500 problem+json and
keeps the connection open.

Starlette's outermost ``ServerErrorMiddleware`` sends the 500 handler's answer and then
re-raises the exception, so that the server sees it; uvicorn then closes the keep-alive
connection, and a client's next request on it fails with a reset. Caught here, inside
it, the exception is logged and answered like any other response, and the connection
is reused. An exception after the response has started cannot be answered any more: it
is re-raised, and the server closes the connection, as it must.
"""

from __future__ import annotations

from starlette.types import ASGIApp, Message, Receive, Scope, Send

from service.api.errors import CRASH_DETAIL, log, send_problem


class CrashesAsProblems:
    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        started = False

        async def tracking_send(message: Message) -> None:
            nonlocal started
            if message["type"] == "http.response.start":
                started = True
            await send(message)

        try:
            await self.app(scope, receive, tracking_send)
        except Exception:
            if started:
                raise
            log.exception("unhandled error on %s %s", scope.get("method"), scope.get("path"))
            await send_problem(scope, receive, send, 500, CRASH_DETAIL)
