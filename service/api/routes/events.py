"""GET /v1/designs/{id}/events: a design's progress pushed as Server-Sent Events."""

from __future__ import annotations

from fastapi import APIRouter, Request
from fastapi.responses import StreamingResponse

from service import events
from service.api.deps import CurrentKey, OwnedDesign, QueueDep
from service.api.routes.designs import DESIGN_ERRORS

router = APIRouter(prefix="/v1/designs", tags=["designs"])

EVENT_STREAM = "text/event-stream"
DESCRIBED = (
    "`text/event-stream`: `progress` events (`{id, status, fraction, stage}`) as the design "
    "moves, then one `status` event (`{id, status, error, feasible, code, href}`, status "
    "`succeeded`, `failed`, `cancelled` or `deleted`) and the stream ends. Each event's data "
    "is one line of JSON."
)


@router.get(
    "/{design_id}/events",
    response_class=StreamingResponse,
    responses={
        200: {"content": {EVENT_STREAM: {"schema": {"type": "string"}}}, "description": DESCRIBED},
        **DESIGN_ERRORS,
    },
)
def stream_design_events(
    design: OwnedDesign, request: Request, key: CurrentKey, queue: QueueDep
) -> StreamingResponse:
    """Progress, stage and the final status of a design, pushed (Server-Sent Events)."""
    return StreamingResponse(
        events.stream(request.app.state.sessionmaker, queue, design.id, key),
        media_type=EVENT_STREAM,
        # no-cache and no proxy buffering: each event must reach the client when sent.
        headers={"Cache-Control": "no-cache", "X-Accel-Buffering": "no"},
    )
