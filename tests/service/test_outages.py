"""The database away or its disk full is a 503 or a 507 saying so, never a 500, and loses
nothing: a post whose design was committed answers as committed, and one that was not is
recovered by a retry with its Idempotency-Key (issue 28, item 4)."""

from __future__ import annotations

import threading
import time
import uuid
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import httpx
import pytest
from fastapi.testclient import TestClient
from sqlalchemy import create_engine, event, text
from sqlalchemy.orm import Session, sessionmaker

from service.db import repo
from service.db.models import ANONYMOUS
from service.main import create_app
from service.settings import Settings
from tests.service.pg import pg_schema_url

BODY = {"name": "o", "problem": {"type": "test_sleep"}}


def app_sessions(c: TestClient) -> Session:
    factory: sessionmaker[Session] = c.app.state.sessionmaker  # type: ignore[attr-defined]
    return factory()


def post(c: TestClient, key: str) -> httpx.Response:
    return c.post("/v1/designs", json=BODY, headers={"Idempotency-Key": key})


def assert_refused(r: httpx.Response, status: int, words: str) -> None:
    assert r.status_code == status, r.text
    assert r.headers["content-type"] == "application/problem+json"
    assert int(r.headers["retry-after"]) > 0
    assert words in r.json()["detail"], r.json()


@pytest.fixture
def pg_url() -> Iterator[str]:
    """A fresh schema whose connections say who they are, to be terminated alone (other
    tests and programs share the server)."""
    with pg_schema_url() as url:
        yield f"{url}&application_name=eqp_{uuid.uuid4().hex[:12]}"


def test_connections_terminated_during_posts_are_503s_and_lose_nothing(pg_url: str) -> None:
    name = pg_url.rpartition("application_name=")[2]
    admin = create_engine(pg_url.partition("?")[0], isolation_level="AUTOCOMMIT")
    stop = threading.Event()

    def terminate() -> None:  # pg_terminate_backend on the service's connections, again and again
        with admin.connect() as c:
            while not stop.is_set():
                c.execute(
                    text(
                        "SELECT pg_terminate_backend(pid) FROM pg_stat_activity "
                        "WHERE application_name = :name"
                    ),
                    {"name": name},
                )
                time.sleep(0.005)

    settings = Settings(database_url=pg_url, queue="inline", workers=1)
    keys = [f"k{i}" for i in range(300)]
    with TestClient(create_app(settings), raise_server_exceptions=False) as c:
        killer = threading.Thread(target=terminate)
        killer.start()
        try:
            with ThreadPoolExecutor(8) as pool:
                answers = dict(zip(keys, pool.map(lambda k: post(c, k), keys), strict=True))
        finally:
            stop.set()
            killer.join()
        admin.dispose()
        statuses = {r.status_code for r in answers.values()}
        crashed = {k: r.text for k, r in answers.items() if r.status_code >= 500}
        assert statuses <= {202, 503}, crashed
        refused = [k for k, r in answers.items() if r.status_code == 503]
        assert refused, "no post met a terminated connection"
        for k in refused:
            assert_refused(answers[k], 503, "the database is unavailable")
        # Each refused post, sent again with its key, finds or makes its one design.
        again = {k: post(c, k) for k in refused}
        assert {r.status_code for r in again.values()} <= {201, 202}, again
        with app_sessions(c) as session:
            count = repo.count_designs(session, ANONYMOUS)
    # (the idempotency keys are unique per owner: no design was made twice)
    assert count == len(keys), (count, len(refused))


def test_a_full_disk_is_a_507_and_readyz_says_so_until_space_is_back(tmp_path: Path) -> None:
    # A full filesystem, simulated: SQLite's max_page_count caps the file at its size when
    # the limit is set, so a write needing a new page fails with SQLITE_FULL, as on a
    # full disk (no tmpfs can be mounted in the test's container).
    settings = Settings(database_url=f"sqlite:///{tmp_path / 'full.db'}", queue="inline")
    app = create_app(settings)
    cap: dict[str, Any] = {"pages": None}

    @event.listens_for(app.state.engine, "connect")
    def _cap(dbapi_connection: Any, _record: Any) -> None:
        if cap["pages"] is not None:
            dbapi_connection.execute(f"PRAGMA max_page_count = {cap['pages']}")

    def set_cap(pages: int | None) -> None:
        cap["pages"] = pages
        app.state.engine.dispose()  # every connection from now on has the cap

    with TestClient(app, raise_server_exceptions=False) as c:
        assert post(c, "before").status_code == 202
        with app.state.engine.connect() as conn:
            set_cap(int(conn.execute(text("PRAGMA page_count")).scalar_one()))
        answers = [post(c, f"full{i}") for i in range(40)]
        assert {r.status_code for r in answers} <= {202, 507}, [r.text for r in answers]
        full = [r for r in answers if r.status_code == 507]
        assert full, "the capped file never filled"
        assert_refused(full[-1], 507, "disk is full")
        ready = c.get("/readyz")
        assert ready.status_code == 503 and "disk full" in ready.json()["checks"]["database"]

        set_cap(None)  # space is back
        app.state.full_disk.HOLD_S = 1.0  # rather than 30 s
        time.sleep(1.0)
        assert c.get("/readyz").status_code == 200
        retried = [post(c, f"full{i}") for i in range(40)]
        assert {r.status_code for r in retried} <= {201, 202}
        with app_sessions(c) as session:
            assert repo.count_designs(session, ANONYMOUS) == 41
        with app.state.engine.connect() as conn:
            assert conn.execute(text("PRAGMA integrity_check")).scalar_one() == "ok"
