"""``equipoise_client.events`` (hand-written, kept through regeneration) against the app:
the generated client's own ``Client``, its httpx client the app's test client."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest
from fastapi.testclient import TestClient

from service.openapi_client import CLIENT_DIR
from tests.helpers.service import make_design


@pytest.fixture
def events(monkeypatch: pytest.MonkeyPatch) -> Iterator[Any]:
    monkeypatch.syspath_prepend(str(CLIENT_DIR))
    from equipoise_client import events

    yield events


@pytest.fixture
def api(client: TestClient, events: Any) -> Any:
    from equipoise_client import Client

    generated = Client(base_url=str(client.base_url))
    generated.set_httpx_client(client)  # TestClient is an httpx.Client on the app
    return generated


def test_follow_yields_progress_then_the_final_status(
    client: TestClient, api: Any, events: Any
) -> None:
    design = make_design(client, {"type": "test_sleep", "seconds": 0.5}, wait=None)
    followed = list(events.follow(api, design["id"]))
    assert followed[-1].event == "status" and followed[-1].final
    assert followed[-1].data["status"] == "succeeded"
    assert followed[-1].data["href"] == f"/v1/designs/{design['id']}"
    assert followed[:-1] and all(e.event == "progress" for e in followed[:-1])
    assert {"status", "fraction", "stage"} <= set(followed[0].data)
    assert [e.id for e in followed] == [str(n) for n in range(1, len(followed) + 1)]


def test_follow_of_an_unknown_design_raises_with_the_problem(api: Any, events: Any) -> None:
    with pytest.raises(events.EventsRefused) as refused:
        list(events.follow(api, "00000000-0000-0000-0000-000000000000"))
    assert refused.value.problem.status == 404


def test_parse_reads_the_event_stream_format(events: Any) -> None:
    lines = [
        "retry: 1000",
        "",
        ": keep-alive",
        "",
        "id: 7",
        "event: progress",
        'data: {"status":',
        'data: "running"}',
        "",
        'data: {"a": 1}',
    ]
    parsed = list(events.parse(lines))
    assert parsed == [
        events.Event("progress", {"status": "running"}, "7"),
        events.Event("message", {"a": 1}, None),
    ]
