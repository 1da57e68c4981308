"""Event streams open at once, bounded: past ``EQUIPOISE_MAX_STREAMS`` a new one is a 503.

A stream holds no database connection and no thread while it is open (its reads are
short sessions, ``service.events``), but each one is a socket and a poll of the row;
the bound keeps a client that opens streams without end from taking the service. A
stream is counted from the route that opens it until its response ends, however it
ends (the design finished, the client went away, an error).
"""

from __future__ import annotations

from collections.abc import AsyncIterator, Mapping
from typing import ClassVar

from fastapi.responses import StreamingResponse
from starlette.types import Receive, Scope, Send

from service.errors import ApiError

EVENT_STREAM = "text/event-stream"
RETRY_AFTER_S = 1


class TooManyStreams(ApiError):
    status = 503
    title = "Service Unavailable"
    headers: ClassVar[Mapping[str, str]] = {"Retry-After": str(RETRY_AFTER_S)}

    def __init__(self, limit: int) -> None:
        super().__init__(
            f"the service has its limit of {limit} event streams open "
            f"(EQUIPOISE_MAX_STREAMS); retry after {RETRY_AFTER_S} s"
        )


class EventStream(StreamingResponse):
    """A ``text/event-stream`` response (the route's ``response_class``, so the OpenAPI
    document names that media type), counted in its :class:`OpenStreams` until it ends."""

    media_type = EVENT_STREAM

    def __init__(
        self,
        body: AsyncIterator[str],
        *,
        headers: dict[str, str] | None = None,
        streams: OpenStreams | None = None,
    ) -> None:
        super().__init__(body, headers=headers)
        self.streams = streams

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        try:
            await super().__call__(scope, receive, send)
        finally:
            if self.streams is not None:
                self.streams.open -= 1


class OpenStreams:
    """The streams open in this process (one event loop: the count needs no lock)."""

    def __init__(self, limit: int) -> None:
        self.limit = limit
        self.open = 0

    def response(self, body: AsyncIterator[str], *, headers: dict[str, str]) -> EventStream:
        """A response streaming ``body``, counted until it ends; :class:`TooManyStreams`
        when ``limit`` are open. Call it on the event loop (from an ``async def`` route)."""
        if self.open >= self.limit:
            raise TooManyStreams(self.limit)
        self.open += 1
        return EventStream(body, headers=headers, streams=self)
