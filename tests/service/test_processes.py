"""Behaviour that is about processes, against real ``equipoise serve`` subprocesses."""

from __future__ import annotations

import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import httpx
import pytest

from tests.service.servers import Server, all_designs, running_server, wait_finished

# xdist_group("load"): on one worker with the other load and kill -9 tests, one at a time.
pytestmark = [pytest.mark.slow, pytest.mark.server, pytest.mark.xdist_group("load")]


def test_kill_9_while_running_then_restart_finishes_all_ten(tmp_path: Path) -> None:
    db = f"sqlite:///{tmp_path / 'crash.db'}"
    log = tmp_path / "server.log"
    server = Server(db, log=log, workers=2, lease_s=2).start()
    try:
        with httpx.Client(base_url=server.url, timeout=10) as c:
            ids = [
                c.post(
                    "/v1/designs",
                    json={
                        "name": f"d{i}",
                        "problem": {"type": "test_sleep", "seconds": 1.0, "tag": str(i)},
                    },
                ).json()["id"]
                for i in range(10)
            ]
            deadline = time.monotonic() + 20
            while sum(c.get(f"/v1/designs/{i}").json()["status"] == "running" for i in ids) < 2:
                assert time.monotonic() < deadline, "designs never started running"
                time.sleep(0.05)
        server.kill9()
    finally:
        server.stop()
    with running_server(db, log=log, workers=2, lease_s=2) as again:
        designs = wait_finished(again.url, ids, timeout=60)
        assert [d["status"] for d in designs] == ["succeeded"] * 10
        assert sorted(d["result"]["tag"] for d in designs) == sorted(str(i) for i in range(10))
        assert max(d["attempts"] for d in designs) == 2  # the interrupted ones ran again
        assert len(all_designs(again.url)) == 10  # none lost, none stored twice


def test_twenty_clients_posting_at_once(tmp_path: Path) -> None:
    with running_server(
        f"sqlite:///{tmp_path / 'many.db'}", workers=2, log=tmp_path / "s.log"
    ) as server:

        def post(i: int) -> httpx.Response:
            with httpx.Client(base_url=server.url, timeout=60) as c:
                return c.post(
                    "/v1/designs?wait=30",
                    json={
                        "name": f"c{i}",
                        "problem": {"type": "test_sleep", "seconds": 0.05, "tag": str(i)},
                    },
                    headers={"Idempotency-Key": f"client-{i}"},
                )

        with ThreadPoolExecutor(20) as pool:
            responses = list(pool.map(post, range(20)))
        assert all(r.status_code in (201, 202) for r in responses), [r.text for r in responses]
        ids = [r.json()["id"] for r in responses]
        assert len(set(ids)) == 20
        designs = wait_finished(server.url, ids, timeout=60)
        assert all(d["status"] == "succeeded" for d in designs)
        assert sorted(d["result"]["tag"] for d in designs) == sorted(str(i) for i in range(20))
        assert len(all_designs(server.url)) == 20
        # A worker that just stored its design must not be mistaken for one whose design
        # was cancelled (a race once restarted workers under load): the same two
        # processes run everything.
        with httpx.Client(base_url=server.url, timeout=60) as c:
            more = [
                c.post("/v1/designs", json={"name": "q", "problem": {"type": "test_sleep"}}).json()[
                    "id"
                ]
                for _ in range(60)
            ]
        pids = {d["result"]["pid"] for d in designs + wait_finished(server.url, more, timeout=60)}
        assert len(pids) == 2, pids


def test_time_limit_fails_the_design_and_the_worker_recovers(tmp_path: Path) -> None:
    with (
        running_server(
            f"sqlite:///{tmp_path / 't.db'}", workers=1, time_limit_s=1, log=tmp_path / "s.log"
        ) as server,
        httpx.Client(base_url=server.url, timeout=30) as c,
    ):
        slow = c.post(
            "/v1/designs?wait=10",
            json={"name": "slow", "problem": {"type": "test_sleep", "seconds": 30}},
        ).json()
        assert slow["status"] == "failed", slow
        assert "time limit" in slow["error"]
        quick = c.post(
            "/v1/designs?wait=20", json={"name": "next", "problem": {"type": "test_sleep"}}
        ).json()
        assert quick["status"] == "succeeded"


def test_cancel_running_design_stops_its_worker(tmp_path: Path) -> None:
    with (
        running_server(
            f"sqlite:///{tmp_path / 'c.db'}", workers=1, log=tmp_path / "s.log"
        ) as server,
        httpx.Client(base_url=server.url, timeout=30) as c,
    ):
        d = c.post(
            "/v1/designs", json={"name": "long", "problem": {"type": "test_sleep", "seconds": 60}}
        ).json()
        deadline = time.monotonic() + 20
        while c.get(f"/v1/designs/{d['id']}").json()["status"] != "running":
            assert time.monotonic() < deadline
            time.sleep(0.05)
        assert c.delete(f"/v1/designs/{d['id']}").json()["status"] == "cancelled"
        # With one worker, the next design can only run if the cancelled one was stopped.
        t0 = time.monotonic()
        nxt = c.post(
            "/v1/designs?wait=30", json={"name": "after", "problem": {"type": "test_sleep"}}
        ).json()
        assert nxt["status"] == "succeeded" and time.monotonic() - t0 < 30
        assert c.get(f"/v1/designs/{d['id']}").json()["status"] == "cancelled"


def test_worker_that_dies_is_retried_then_failed(tmp_path: Path) -> None:
    with (
        running_server(
            f"sqlite:///{tmp_path / 'd.db'}", workers=1, max_attempts=2, log=tmp_path / "s.log"
        ) as server,
        httpx.Client(base_url=server.url, timeout=30) as c,
    ):
        d = c.post(
            "/v1/designs?wait=40",
            json={"name": "dies", "problem": {"type": "test_sleep", "outcome": "exit"}},
        ).json()
        assert d["status"] == "failed" and "died 2 times" in d["error"], d
        assert d["attempts"] == 2


def test_serve_beyond_loopback_without_keys_refuses(tmp_path: Path) -> None:
    env = {"EQUIPOISE_DATABASE_URL": f"sqlite:///{tmp_path / 'k.db'}", "PATH": "/usr/bin:/bin"}
    r = subprocess.run(
        [sys.executable, "-m", "service.cli", "serve", "--host", "0.0.0.0", "--port", "1"],
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert r.returncode == 2
    assert "refusing to listen on 0.0.0.0 without API keys" in r.stderr
    assert "equipoise keys create" in r.stderr


def test_a_design_over_the_worker_memory_cap_fails_with_a_reason(tmp_path: Path) -> None:
    # Before: nothing capped a solver process, so a few large designs could exhaust the
    # machine's memory. Now RLIMIT_AS makes it a MemoryError, stored as the reason.
    with (
        running_server(
            f"sqlite:///{tmp_path / 'mem.db'}",
            workers=1,
            worker_memory_mb=1500,
            log=tmp_path / "s.log",
        ) as server,
        httpx.Client(base_url=server.url, timeout=60) as c,
    ):
        big = c.post(
            "/v1/designs?wait=30",
            json={"name": "big", "problem": {"type": "test_sleep", "allocate_mb": 3000}},
        ).json()
        assert big["status"] == "failed", big
        assert "ran out of memory" in big["error"] and "EQUIPOISE_WORKER_MEMORY_MB" in big["error"]
        small = c.post(
            "/v1/designs?wait=30",
            json={"name": "small", "problem": {"type": "test_sleep", "allocate_mb": 50}},
        ).json()
        assert small["status"] == "succeeded"  # the same worker goes on
