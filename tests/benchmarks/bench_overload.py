"""The operator's load table: 50 and 200 clients, API keys on and off, SQLite (and
PostgreSQL with ``--postgres``): req/s, p50/p99, errors, 503s shed, designs lost.

``python -m tests.benchmarks.bench_overload [--seconds S] [--postgres [--dramatiq]]``

Each client posts a small ``test_sleep`` design with ``?wait=5`` or polls one it posted
(half and half), for S seconds, against ``equipoise serve`` with two local workers, or
(``--dramatiq``, with PostgreSQL) with ``equipoise worker -p 2`` and a private redis-server.
An error is any answer that is neither 2xx nor a 503 with ``Retry-After``, or a client
timeout (30 s). Lost: a design answered 201/202 that is not stored, or not finished.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Iterator
from contextlib import ExitStack, contextmanager
from pathlib import Path
from typing import Any

import httpx

from tests.benchmarks.load import run_load
from tests.benchmarks.report import report
from tests.service.pg import database_url
from tests.service.servers import Server
from tests.service.team import PrivateRedis, Worker

os.environ.setdefault("EQUIPOISE_SOLVER_PLUGINS", "tests.service.plugin_solvers")  # test_sleep


def _key(url: str) -> str:
    out = subprocess.run(
        [sys.executable, "-m", "service.cli", "keys", "create", "bench"],
        env={**os.environ, "EQUIPOISE_DATABASE_URL": url},
        capture_output=True,
        text=True,
        check=True,
    )
    return out.stdout.strip()


@contextmanager
def _service(url: str, tmp: Path, *, keys: bool, dramatiq: bool) -> Iterator[Server]:
    """``equipoise serve`` with two local workers, or with two Dramatiq worker processes."""
    auth = "true" if keys else "false"
    with ExitStack() as stack:
        if dramatiq:
            redis = PrivateRedis(tmp).start()
            stack.callback(redis.stop)
            server = Server(
                url, log=tmp / "server.log", auth=auth, queue="dramatiq", redis_url=redis.url
            )
            worker = Worker(dict(server.env), processes=2, log=tmp / "worker.log").start()
            stack.callback(worker.stop)
        else:
            server = Server(url, log=tmp / "server.log", auth=auth, workers=2)
        server.start()
        stack.callback(server.stop)
        yield server


def _run(
    url: str, tmp: Path, *, clients: int, seconds: float, keys: bool, dramatiq: bool = False
) -> dict[str, Any]:
    headers = {"Authorization": f"Bearer {_key(url)}"} if keys else {}
    posted: list[str] = []
    lock = threading.Lock()

    def step(c: httpx.Client, i: int) -> httpx.Response:
        if i % 2 == 0 or not posted:
            r = c.post(
                "/v1/designs?wait=5",
                headers=headers,
                json={"name": f"b{i}", "problem": {"type": "test_sleep", "seconds": 0.05}},
            )
            if r.status_code in (201, 202):
                with lock:
                    posted.append(r.json()["id"])
            return r
        with lock:
            design_id = posted[(i * 7919) % len(posted)]
        return c.get(f"/v1/designs/{design_id}", headers=headers)

    def answered(r: httpx.Response) -> bool:
        return r.status_code < 300 or (r.status_code == 503 and "retry-after" in r.headers)

    with _service(url, tmp, keys=keys, dramatiq=dramatiq) as server:
        res = run_load(server.url, step, clients=clients, seconds=seconds, ok=answered, timeout=30)
        with httpx.Client(base_url=server.url, headers=headers, timeout=30) as c:
            stored = {i for i in posted if c.get(f"/v1/designs/{i}").status_code == 200}
        finished = wait_finished_quiet(server.url, sorted(stored), headers)
    return {
        **res.row("post ?wait / poll", clients),
        "keys": keys,
        "shed_503": res.statuses.get(503, 0),
        "accepted": len(posted),
        "lost": len(posted) - len(stored & finished),
    }


def wait_finished_quiet(url: str, ids: list[str], headers: dict[str, str]) -> set[str]:
    """The ids that finished within two minutes (wait_finished fails a test instead)."""
    deadline = time.monotonic() + 120
    done: set[str] = set()
    with httpx.Client(base_url=url, headers=headers, timeout=30) as c:
        while time.monotonic() < deadline and len(done) < len(ids):
            for i in set(ids) - done:
                if c.get(f"/v1/designs/{i}").json()["status"] in ("succeeded", "failed"):
                    done.add(i)
            time.sleep(0.5)
    return done


def main(argv: list[str] | None = None) -> list[dict[str, Any]]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--clients", type=int, nargs="*", default=[50, 200])
    ap.add_argument("--postgres", action="store_true", help="use the PostgreSQL at 127.0.0.1")
    ap.add_argument(
        "--dramatiq",
        action="store_true",
        help="Dramatiq workers and a private redis-server (needs --postgres)",
    )
    args = ap.parse_args(argv)
    if args.dramatiq and not args.postgres:
        ap.error("--dramatiq needs --postgres (the team deployment)")
    queue = "dramatiq" if args.dramatiq else "local"
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        n = 0
        for clients in args.clients:
            for keys in (False, True):
                n += 1
                with database_url(
                    "postgresql" if args.postgres else "sqlite", Path(tmp), f"load{n}"
                ) as url:
                    row = _run(
                        url,
                        Path(tmp),
                        clients=clients,
                        seconds=args.seconds,
                        keys=keys,
                        dramatiq=args.dramatiq,
                    )
                rows.append(
                    {**row, "database": "postgresql" if args.postgres else "sqlite", "queue": queue}
                )
    name = "overload_postgresql" if args.postgres else "overload"
    report(f"{name}_dramatiq" if args.dramatiq else name, rows)
    return rows


if __name__ == "__main__":
    main(sys.argv[1:])
