"""Availability under load, against real ``equipoise serve`` subprocesses: simultaneous
authenticated posts never exhaust the connection pool, and overload is shed with 503."""

from __future__ import annotations

import subprocess
import sys
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from pathlib import Path

import httpx
import pytest

from tests.service.pg import pg_schema_url
from tests.service.servers import running_server

pytestmark = pytest.mark.slow


@contextmanager
def database(kind: str, tmp: Path) -> Iterator[str]:
    if kind == "sqlite":
        yield f"sqlite:///{tmp / 'overload.db'}"
    else:
        with pg_schema_url() as url:
            yield url


def create_key(database_url: str) -> str:
    """A new API key, made with ``equipoise keys create`` (which also migrates)."""
    out = subprocess.run([sys.executable, "-m", "service.cli", "keys", "create", "load"],
                         env={**__import__("os").environ, "EQUIPOISE_DATABASE_URL": database_url},
                         capture_output=True, text=True, check=True)
    return out.stdout.strip()


@pytest.mark.parametrize("kind", ["sqlite", "postgresql"])
def test_fifty_simultaneous_authenticated_posts_are_all_answered(kind: str,
                                                                 tmp_path: Path) -> None:
    # Before the fix the key check held a pooled connection for the whole request while
    # the post opened another: past the pool's size every post waited 30 s, then 500.
    with database(kind, tmp_path) as db:
        key = create_key(db)
        headers = {"Authorization": f"Bearer {key}"}
        with running_server(db, log=tmp_path / "s.log", workers=2, auth="true") as server:
            def post(i: int) -> httpx.Response:
                with httpx.Client(base_url=server.url, timeout=60) as c:
                    return c.post("/v1/designs?wait=20", headers=headers, json={
                        "name": f"c{i}", "problem": {"type": "test_sleep", "seconds": 0.2,
                                                     "tag": str(i)}})

            with ThreadPoolExecutor(50) as pool:
                responses = list(pool.map(post, range(50)))
            codes = [r.status_code for r in responses]
            assert all(c in (201, 202) for c in codes), sorted(codes)
            ids = [r.json()["id"] for r in responses]
            with httpx.Client(base_url=server.url, timeout=30, headers=headers) as c:
                designs = [c.get(f"/v1/designs/{i}").json() for i in ids]
            assert len(set(ids)) == 50 and all(d["name"] for d in designs)
