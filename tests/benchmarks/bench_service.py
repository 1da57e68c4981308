"""Service overhead against a bare FastAPI endpoint, all in one run.

``python -m tests.benchmarks.bench_service [--clients N] [--seconds S] [--postgres]``
``python -m tests.benchmarks.bench_service --against REV [--repeat N]``

Starts a bare FastAPI app and ``equipoise serve`` (SQLite by default, local workers)
on loopback, then drives each endpoint with N concurrent clients:
``GET /ping`` of the bare app (the baseline), ``GET /healthz``, ``GET /v1/designs/{id}``
and ``POST /v1/designs?wait=30`` of a small pulley problem, then GET and POST ?wait of
the 2000-point pulley example (``examples/pulley-endo2010-inverted.json``). Prints a table with
throughput and latency as ratios to the bare endpoint, and writes JSON.

With ``--against REV`` it instead compares, in one run, the service of a checkout of that
git revision (``git worktree add`` into a temporary folder) with this tree's, on the
2000-point pulley: ``POST ?wait`` (each post on an idle service: the next is sent once the
previous design's files are written, untimed) and ``GET`` of the design, one client, with
``Accept-Encoding: gzip`` and ``identity``, the two services measured in turns. It writes
``bench_service_against.json``. Issue 16.6's before is ``af6f82d`` (the commit before the
result was stored as JSON text).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import httpx

from tests.benchmarks.load import run_load
from tests.benchmarks.report import report
from tests.benchmarks.revisions import checkout
from tests.service.servers import Server, free_port

SMALL_PULLEY: dict[str, Any] = {
    "name": "bench",
    "problem": {
        "type": "pulley",
        "torque": {"type": "gravity", "mass": 0.5, "length": 0.5},
        "range_deg": [18.0, 90.0],
        "spring": {
            "type": "linear",
            "rate": 1150.0,
            "initial_tension": 14.71,
            "max_extension": 0.07521,
        },
        "anchor": {"x": 0.0, "y": -0.2},
        "boundary": {"theta_deg": 18.0, "extension": 0.0},
        "points": 200,
    },
}


# The 2000-point pulley of examples/ (issue 16 measures POST ?wait and GET on it).
LARGE_PULLEY: dict[str, Any] = json.loads(
    (Path(__file__).resolve().parents[2] / "examples" / "pulley-endo2010-inverted.json").read_text()
)


def _bare(port: int) -> subprocess.Popen[bytes]:
    proc = subprocess.Popen(
        [sys.executable, "-m", "tests.benchmarks.bare_app", str(port)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline:
        try:
            httpx.get(f"http://127.0.0.1:{port}/ping", timeout=1)
            return proc
        except httpx.HTTPError:
            time.sleep(0.1)
    raise TimeoutError("bare app did not start")


ENCODINGS = ("gzip", "identity")


def _files_written(c: httpx.Client, url: str, timeout: float = 120) -> None:
    """Wait until the design's worker has written its files (``links.rendering`` empty;
    revisions before it rendered no files in the worker, and have no such field)."""
    deadline = time.monotonic() + timeout
    while c.get(url).json()["links"].get("rendering"):
        if time.monotonic() > deadline:
            raise TimeoutError(f"files of {url} still rendering")
        time.sleep(0.05)


def _timed(send: Any, n: int, after: Any = None) -> tuple[list[float], int]:
    """Latencies [ms] of ``n`` calls of ``send()`` and the bytes the last one took on
    the wire; ``after(response)`` runs between calls, untimed."""
    lat, wire = [], 0
    for _ in range(n):
        t0 = time.perf_counter()
        r = send()
        lat.append((time.perf_counter() - t0) * 1000)
        assert r.status_code in (200, 201), r.text[:300]
        wire = r.num_bytes_downloaded
        if after is not None:
            after(r)
    return lat, wire


def _stats(lat: list[float]) -> dict[str, float]:
    q = statistics.quantiles(lat, n=100, method="inclusive")
    return {"p50_ms": statistics.median(lat), "p99_ms": q[98], "min_ms": min(lat)}


def _measure(
    case: str, c: httpx.Client, url: str, hdr: dict[str, str], repeat: int
) -> tuple[list[float], int]:
    if case.startswith("POST"):
        return _timed(
            lambda: c.post("/v1/designs?wait=30", json=LARGE_PULLEY, headers=hdr),
            repeat,
            lambda r: _files_written(c, r.json()["links"]["self"]),
        )
    return _timed(lambda: c.get(url, headers=hdr), repeat * 5)


def _against(args: argparse.Namespace) -> list[dict[str, Any]]:
    """Issue 16.6's benchmark: ``POST ?wait`` and ``GET`` of the 2000-point pulley on the
    revision ``args.against`` and on this tree, in one run (see the module docstring)."""
    tmp = Path(tempfile.mkdtemp(prefix="equipoise-bench-"))
    trees = {
        f"before ({args.against})": checkout(args.against, tmp),
        "after (this tree)": Path(__file__).resolve().parents[2],
    }
    servers = {
        label: Server(
            f"sqlite:///{tmp / f'{i}.db'}", log=tmp / f"server{i}.log", tree=tree, workers=2
        ).start()
        for i, (label, tree) in enumerate(trees.items())
    }
    rows: list[dict[str, Any]] = []
    try:
        clients = {
            label: httpx.Client(base_url=srv.url, timeout=60) for label, srv in servers.items()
        }
        urls = {}
        for label, c in clients.items():
            d = c.post("/v1/designs?wait=30", json=LARGE_PULLEY).json()
            assert d["status"] == "succeeded", d
            urls[label] = d["links"]["self"]
            _files_written(c, urls[label])
        for encoding in ENCODINGS:
            hdr = {"Accept-Encoding": encoding}
            for case in ("POST /v1/designs?wait", "GET /v1/designs/{id}"):
                for label, c in clients.items():  # in turns, so drift hits both alike
                    lat, wire = _measure(case, c, urls[label], hdr, args.repeat)
                    rows.append(
                        {
                            "case": f"{case} (pulley, 2000 points)",
                            "encoding": encoding,
                            "service": label,
                            "n": len(lat),
                            **_stats(lat),
                            "wire_bytes": wire,
                        }
                    )
        for c in clients.values():
            c.close()
    finally:
        for srv in servers.values():
            srv.stop()
        subprocess.run(
            ["git", "worktree", "remove", "--force", str(trees[next(iter(trees))])],
            cwd=Path(__file__).resolve().parents[2],
            capture_output=True,
        )
    for before, after in zip(rows[::2], rows[1::2], strict=True):
        after["p50_vs_before"] = after["p50_ms"] / before["p50_ms"]
        after["p99_vs_before"] = after["p99_ms"] / before["p99_ms"]
    report("bench_service_against", rows)
    return rows


def main(argv: list[str] | None = None) -> list[dict[str, Any]]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--clients", type=int, default=8)
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--postgres", action="store_true", help="use the PostgreSQL at 127.0.0.1")
    ap.add_argument(
        "--against",
        help="a git revision to compare with on the 2000-point "
        "pulley, in the same run (e.g. af6f82d)",
    )
    ap.add_argument(
        "--repeat",
        type=int,
        default=40,
        help="--against: posts per case (GETs: five times as many)",
    )
    args = ap.parse_args(argv)
    if args.against:
        return _against(args)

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
            (
                "bare FastAPI GET /ping",
                f"http://127.0.0.1:{bare_port}",
                lambda c, i: c.get("/ping"),
            ),
            ("GET /healthz", server.url, lambda c, i: c.get("/healthz")),
            ("GET /v1/designs/{id}", server.url, lambda c, i: c.get(design_url)),
            (
                "POST /v1/designs?wait (pulley, 200 points)",
                server.url,
                lambda c, i: c.post("/v1/designs?wait=30", json=SMALL_PULLEY),
            ),
            (
                "GET /v1/designs/{id} (pulley, 2000 points)",
                server.url,
                lambda c, i: c.get(large_url),
            ),
            (
                "POST /v1/designs?wait (pulley, 2000 points)",
                server.url,
                lambda c, i: c.post("/v1/designs?wait=30", json=LARGE_PULLEY),
            ),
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
