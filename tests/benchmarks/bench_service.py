"""Service overhead against a bare FastAPI endpoint, all in one run.

``python -m tests.benchmarks.bench_service [--clients N] [--seconds S] [--postgres]``

Starts a bare FastAPI app and ``equipoise serve`` (SQLite by default, local workers)
on loopback, then drives each endpoint with N concurrent clients:
``GET /ping`` of the bare app (the baseline), ``GET /healthz``, ``GET /v1/designs/{id}``
and ``POST /v1/designs?wait=30`` of a small pulley problem, then GET and POST ?wait of
the 2000-point pulley example (``examples/pulley-endo2010-inverted.json``). Prints a table with
throughput and latency as ratios to the bare endpoint, and writes JSON.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import httpx

from tests.benchmarks.load import run_load
from tests.benchmarks.report import report
from tests.service.servers import Server, free_port

SMALL_PULLEY: dict[str, Any] = {
    "name": "bench",
    "problem": {
        "type": "pulley",
        "torque": {"type": "gravity", "mass": 0.5, "length": 0.5},
        "range_deg": [18.0, 90.0],
        "spring": {"type": "linear", "rate": 1150.0, "initial_tension": 14.71,
                   "max_extension": 0.07521},
        "anchor": {"x": 0.0, "y": -0.2},
        "boundary": {"theta_deg": 18.0, "extension": 0.0},
        "points": 200,
    },
}


# The 2000-point pulley of examples/ (issue 16 measures POST ?wait and GET on it).
LARGE_PULLEY: dict[str, Any] = json.loads(
    (Path(__file__).resolve().parents[2] / "examples" / "pulley-endo2010-inverted.json")
    .read_text())


def _bare(port: int) -> subprocess.Popen[bytes]:
    proc = subprocess.Popen([sys.executable, "-m", "tests.benchmarks.bare_app", str(port)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline:
        try:
            httpx.get(f"http://127.0.0.1:{port}/ping", timeout=1)
            return proc
        except httpx.HTTPError:
            time.sleep(0.1)
    raise TimeoutError("bare app did not start")


def main(argv: list[str] | None = None) -> list[dict[str, Any]]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--clients", type=int, default=8)
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--postgres", action="store_true", help="use the PostgreSQL at 127.0.0.1")
    args = ap.parse_args(argv)

    tmp = Path(tempfile.mkdtemp(prefix="equipoise-bench-"))
    if args.postgres:
        from tests.service.pg import pg_schema_url
        ctx = pg_schema_url()
        db = ctx.__enter__()
    else:
        db = f"sqlite:///{tmp / 'bench.db'}"
    bare_port = free_port()
    bare = _bare(bare_port)
    server = Server(db, log=tmp / "server.log", workers=2).start()
    rows: list[dict[str, Any]] = []
    try:
        with httpx.Client(base_url=server.url, timeout=60) as c:
            design = c.post("/v1/designs?wait=30", json=SMALL_PULLEY).json()
            assert design["status"] == "succeeded", design
            large = c.post("/v1/designs?wait=30", json=LARGE_PULLEY).json()
            assert large["status"] == "succeeded", large
        design_url = f"/v1/designs/{design['id']}"
        large_url = f"/v1/designs/{large['id']}"
        cases = [
            ("bare FastAPI GET /ping", f"http://127.0.0.1:{bare_port}",
             lambda c, i: c.get("/ping")),
            ("GET /healthz", server.url, lambda c, i: c.get("/healthz")),
            ("GET /v1/designs/{id}", server.url, lambda c, i: c.get(design_url)),
            ("POST /v1/designs?wait (pulley, 200 points)", server.url,
             lambda c, i: c.post("/v1/designs?wait=30", json=SMALL_PULLEY)),
            ("GET /v1/designs/{id} (pulley, 2000 points)", server.url,
             lambda c, i: c.get(large_url)),
            ("POST /v1/designs?wait (pulley, 2000 points)", server.url,
             lambda c, i: c.post("/v1/designs?wait=30", json=LARGE_PULLEY)),
        ]
        for name, base, fn in cases:
            ok = (lambda r: r.status_code == 201) if name.startswith("POST") else None
            res = run_load(base, fn, clients=args.clients, seconds=args.seconds, ok=ok)
            rows.append(res.row(name, args.clients))
        base_rate, base_p50 = rows[0]["req_per_s"], rows[0]["p50_ms"]
        for row in rows:
            row["rate_vs_bare"] = row["req_per_s"] / base_rate
            row["p50_vs_bare"] = row["p50_ms"] / base_p50
        for row in rows:
            row["database"] = "postgresql" if args.postgres else "sqlite"
    finally:
        server.stop()
        bare.kill()
        if args.postgres:
            ctx.__exit__(None, None, None)
    report("bench_service" + ("_postgres" if args.postgres else ""), rows)
    return rows


if __name__ == "__main__":
    main()
