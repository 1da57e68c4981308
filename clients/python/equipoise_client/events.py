"""Follow a design's Server-Sent Events (``GET /v1/designs/{design_id}/events``).

Written by hand (the generator gives a text/event-stream response as one string, read
only once the stream has ended) and kept through regeneration: ``python -m
service.openapi_client`` copies ``clients/python-handwritten/`` over what it generates.

    from equipoise_client.events import follow

    for event in follow(client, design_id):
        print(event.event, event.data["status"])

The stream sends ``progress`` events (``status``, ``fraction``, ``stage``) as the design
moves, then one ``status`` event (``status``, ``error``, ``feasible``, ``code``,
``href``) and ends.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from typing import Any
from urllib.parse import quote

from .client import AuthenticatedClient, Client
from .models.problem_detail import ProblemDetail


@dataclass(frozen=True)
class Event:
    """One event: its name (``progress`` or ``status``), its id, and its JSON data."""

    event: str
    data: dict[str, Any] = field(default_factory=dict)
    id: str | None = None

    @property
    def final(self) -> bool:
        """Whether this is the last event of the stream (the design's final status)."""
        return self.event == "status"


class EventsRefused(Exception):
    """The server answered the stream with an error (404: no such design of this key)."""

    def __init__(self, problem: ProblemDetail) -> None:
        super().__init__(f"{problem.status} {problem.title}: {problem.detail}")
        self.problem = problem


def follow(client: Client | AuthenticatedClient, design_id: str) -> Iterator[Event]:
    """Every event of the design as it comes, on the client's own httpx client (its base
    URL, key and timeout), until the final ``status`` event.

    Raises :class:`EventsRefused` when the server refuses the stream.
    """
    url = f"/v1/designs/{quote(design_id, safe='')}/events"
    http = client.get_httpx_client()
    with http.stream("GET", url, headers={"Accept": "text/event-stream"}) as response:
        if response.status_code != 200:
            response.read()
            raise EventsRefused(ProblemDetail.from_dict(response.json()))
        yield from parse(response.iter_lines())


def parse(lines: Iterable[str]) -> Iterator[Event]:
    """Events from the lines of a ``text/event-stream`` (the HTML standard's format):
    ``event:``, ``id:`` and ``data:`` fields, a blank line ending each event; comments
    (``:``) and ``retry:`` are skipped."""
    name, event_id = "message", None
    data: list[str] = []
    for line in lines:
        if not line:
            if data:
                yield Event(name, json.loads("\n".join(data)), event_id)
            name, event_id, data = "message", None, []  # the next event's fields
            continue
        key, _, value = line.partition(":")
        value = value.removeprefix(" ")
        if key == "event":
            name = value
        elif key == "id":
            event_id = value
        elif key == "data":
            data.append(value)
    if data:
        yield Event(name, json.loads("\n".join(data)), event_id)
