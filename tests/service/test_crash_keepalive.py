"""After a 500 the keep-alive connection stays usable (issue 19, item 9): the answer is
problem+json, and the client's next request goes over the same connection. Against a
real uvicorn server, since the TestClient has no connections to lose."""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest
import uvicorn
from fastapi import FastAPI, Request

from service.main import create_app
from service.settings import Settings
from tests.service.servers import free_port

pytestmark = pytest.mark.server


@pytest.fixture
def crashing_server(tmp_path: Path) -> Iterator[str]:
    app: FastAPI = create_app(
        Settings(database_url=f"sqlite:///{tmp_path / 'k.db'}", queue="inline")
    )

    # Test-only routes: one that fails as a bug would, one that says which connection
    # (client port) a request came on.
    @app.get("/test/crash")
    def crash() -> None:
        raise RuntimeError("a bug")

    @app.get("/test/port")
    def port(request: Request) -> dict[str, int]:
        assert request.client is not None
        return {"port": request.client.port}

    server = uvicorn.Server(
        uvicorn.Config(app, host="127.0.0.1", port=free_port(), log_level="critical")
    )
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 30
    while not server.started:
        assert time.monotonic() < deadline and thread.is_alive(), "uvicorn did not start"
        time.sleep(0.05)
    try:
        yield f"http://127.0.0.1:{server.config.port}"
    finally:
        server.should_exit = True
        thread.join(10)


def test_a_500_is_problem_json_on_a_connection_that_stays_open(crashing_server: str) -> None:
    limits = httpx.Limits(max_connections=1, max_keepalive_connections=1)
    with httpx.Client(base_url=crashing_server, limits=limits, timeout=10) as c:
        before = c.get("/test/port").json()["port"]
        r = c.get("/test/crash")
        assert r.status_code == 500
        assert r.headers["content-type"] == "application/problem+json"
        assert r.json()["detail"] == "internal error; it has been logged"
        assert r.headers.get("connection") != "close"
        # The same connection (the same client port) answers the next request.
        assert c.get("/test/port").json()["port"] == before
        assert c.get("/healthz").status_code == 200
