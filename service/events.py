"""A design's progress as Server-Sent Events (``GET /v1/designs/{id}/events``).

The stream sends ``progress`` events (status, fraction, stage) whenever the row's
progress changes, then one ``status`` event with the final status and the stream ends.
The row is the source of truth, as for ``?wait``: workers record progress on it with
their lease, and the queue's waiters (``JobQueue.wait``) wake the stream as soon as a
worker reports a design finished, so the final event is not held back by a poll period.
Reads run in threads and waits are ``asyncio`` waits: a stream never blocks the event
loop, and an idle stream costs one small column read per waiter poll.
"""

from __future__ import annotations

import json
from collections.abc import AsyncIterator
from dataclasses import asdict, dataclass
from typing import Any

from sqlalchemy.orm import Session, sessionmaker
from starlette.concurrency import run_in_threadpool

from schemas.designs import DesignStatus
from service import representation
from service.db import repo
from service.jobs.queue import JobQueue

KEEPALIVE_S = 15.0
"""A comment line this often keeps proxies from closing a quiet stream."""
RETRY_MS = 1000
"""How long a browser's EventSource waits before reconnecting."""


@dataclass(frozen=True)
class Snapshot:
    """What a progress event says about a design."""

    id: str
    status: DesignStatus
    fraction: float
    stage: str | None


def snapshot(factory: sessionmaker[Session], design_id: str, owner: str) -> Snapshot | None:
    """The design's status and progress, or None when it is gone (or not the owner's).

    Only these columns are read: the result can be hundreds of kilobytes.
    """
    with factory() as session:
        row = repo.progress_of(session, design_id, owner)
    if row is None:
        return None
    status, progress, stage = row
    return Snapshot(design_id, status, min(1.0, max(0.0, progress or 0.0)), stage)


def final(factory: sessionmaker[Session], design_id: str, owner: str) -> dict[str, Any] | None:
    """The final event's data: status, error, the result's feasible, buildable and code,
    the URL."""
    with factory() as session:
        design = repo.get_owned_design(session, design_id, owner)
        if design is None:
            return None
        # read once per stream, at its end: parsing the stored result here is cheap enough
        result = representation.stored_result(design) or {}
        return {
            "id": design.id,
            "status": str(design.status),
            "error": design.error,
            "feasible": result.get("feasible"),
            "buildable": result.get("buildable"),
            "code": result.get("code"),
            "href": f"/v1/designs/{design.id}",
        }


def sse(event: str, data: dict[str, Any], event_id: int) -> str:
    """One event in the ``text/event-stream`` format (one ``data`` line of JSON)."""
    return f"id: {event_id}\nevent: {event}\ndata: {json.dumps(data, separators=(',', ':'))}\n\n"


async def stream(
    factory: sessionmaker[Session],
    queue: JobQueue,
    design_id: str,
    owner: str,
    *,
    keepalive_s: float = KEEPALIVE_S,
) -> AsyncIterator[str]:
    """The event stream of one design, ending after its final ``status`` event."""
    yield f"retry: {RETRY_MS}\n\n"
    sent: Snapshot | None = None
    latest = await run_in_threadpool(snapshot, factory, design_id, owner)

    async def changed() -> bool:
        # The waiter's poll: a fresh read, done when anything an event shows has moved.
        nonlocal latest
        latest = await run_in_threadpool(snapshot, factory, design_id, owner)
        return latest != sent

    n = 0
    while latest is not None and not latest.status.finished:
        if latest != sent:
            n += 1
            yield sse("progress", {**asdict(latest), "status": str(latest.status)}, n)
            sent = latest
        else:
            yield ": keep-alive\n\n"
        await queue.wait(design_id, keepalive_s, changed)
    end = await run_in_threadpool(final, factory, design_id, owner)
    n += 1
    if end is None:
        yield sse(
            "status",
            {
                "id": design_id,
                "status": "deleted",
                "error": None,
                "feasible": None,
                "buildable": None,
                "code": None,
                "href": None,
            },
            n,
        )
    else:
        yield sse("status", end, n)
