"""A pure ASGI middleware that refuses bodies over the size limit with a 413.

It checks Content-Length up front and counts streamed bytes too (chunked bodies
have no length), so an oversized body is never read whole into memory.
"""

from __future__ import annotations

from fastapi import HTTPException
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from service.api.errors import send_problem


class BodySizeLimit:
    def __init__(self, app: ASGIApp, max_bytes: int) -> None:
        self.app = app
        self.max_bytes = max_bytes

    @property
    def detail(self) -> str:
        return f"the request body exceeds {self.max_bytes} bytes (EQUIPOISE_MAX_BODY_BYTES)"

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        length = dict(scope.get("headers") or []).get(b"content-length")
        if length is not None and length.isdigit() and int(length) > self.max_bytes:
            await send_problem(scope, receive, send, 413, self.detail, title="Content Too Large")
            return
        seen = 0

        async def counting_receive() -> Message:
            nonlocal seen
            message = await receive()
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                if seen > self.max_bytes:
                    # FastAPI re-raises an HTTPException met while reading the body, and the
                    # problem+json handler renders it.
                    raise HTTPException(413, self.detail)
            return message

        await self.app(scope, counting_receive, send)
