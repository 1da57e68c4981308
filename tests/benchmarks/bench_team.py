"""Design throughput: the local backend against Dramatiq workers on PostgreSQL + Redis.

``python -m tests.benchmarks.bench_team [--designs N] [--processes 1 2 4]``

For each backend and worker count, posts N small pulley problems (200 profile
points, verified) as fast as one client can, then waits for all; throughput is
designs finished per second from the first post to the last finish. The local
backend runs on SQLite and on PostgreSQL; Dramatiq on PostgreSQL with a private
redis-server. Ratios are to the local backend with one worker, in the same run.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from contextlib import ExitStack
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import httpx

from tests.benchmarks.bench_service import SMALL_PULLEY
from tests.benchmarks.report import report
from tests.service.pg import pg_schema_url
from tests.service.servers import Server, all_designs
from tests.service.team import PrivateRedis, Worker


def _throughput(url: str, designs: int) -> tuple[float, float]:
    """(designs per second, seconds) from the first post to the last finish.

    The last finish is read from the designs' own ``finished_at``, so the polling
    that waits for them (every 0.2 s, two one-row queries) barely loads the server.
    """
    with httpx.Client(base_url=url, timeout=60) as c:
        t0 = datetime.now(UTC)
        for _ in range(designs):
            assert c.post("/v1/designs", json=SMALL_PULLEY).status_code == 202
        while any(
            c.get("/v1/designs", params={"status": s, "limit": 1}).json()["count"]
            for s in ("queued", "running")
        ):
            time.sleep(0.2)
    done = all_designs(url)
    assert all(d["status"] == "succeeded" for d in done), "a design failed"
    finished = [datetime.fromisoformat(d["finished_at"]) for d in done]
    assert len(finished) == designs
    elapsed = (max(finished) - t0).total_seconds()
    return designs / elapsed, elapsed


def main(argv: list[str] | None = None) -> list[dict[str, Any]]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--designs", type=int, default=200)
    ap.add_argument("--processes", type=int, nargs="+", default=[1, 2, 4])
    args = ap.parse_args(argv)
    tmp = Path(tempfile.mkdtemp(prefix="equipoise-team-bench-"))
    rows: list[dict[str, Any]] = []

    def run(backend: str, database: str, n: int, url: str) -> None:
        rate, seconds = _throughput(url, args.designs)
        rows.append(
            {
                "backend": backend,
                "database": database,
                "worker_processes": n,
                "designs": args.designs,
                "seconds": seconds,
                "designs_per_s": rate,
            }
        )
        print(f"  {backend:9s} {database:10s} {n} processes: {rate:6.1f} designs/s")

    for n in args.processes:
        with ExitStack() as stack:
            server = Server(
                f"sqlite:///{tmp / f'local{n}.db'}", log=tmp / "local.log", workers=n
            ).start()
            stack.callback(server.stop)
            run("local", "sqlite", n, server.url)
        with ExitStack() as stack:
            db = stack.enter_context(pg_schema_url())
            server = Server(db, log=tmp / "localpg.log", workers=n).start()
            stack.callback(server.stop)
            run("local", "postgresql", n, server.url)
        with ExitStack() as stack:
            db = stack.enter_context(pg_schema_url())
            redis = PrivateRedis(tmp).start()
            stack.callback(redis.stop)
            server = Server(
                db, log=tmp / "dq.log", queue="dramatiq", redis_url=redis.url, workers=1
            )
            # Workers first: /readyz (which start() waits for) needs one beating.
            worker = Worker(server.env, processes=n, log=tmp / "worker.log").start()
            stack.callback(worker.stop)
            server.start()
            stack.callback(server.stop)
            time.sleep(3)  # let the other worker processes boot and import the solvers
            run("dramatiq", "postgresql", n, server.url)
    base = next(
        r["designs_per_s"]
        for r in rows
        if r["backend"] == "local"
        and r["database"] == "sqlite"
        and r["worker_processes"] == min(args.processes)
    )
    for r in rows:
        r["vs_local_sqlite_1"] = r["designs_per_s"] / base
    report("bench_team", rows)
    return rows


if __name__ == "__main__":
    main()
