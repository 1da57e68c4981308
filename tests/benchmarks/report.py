"""Print a benchmark table and write it as JSON under ``benchmark-results/``."""

from __future__ import annotations

import json
import os
import platform
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

RESULTS = Path(os.environ.get("EQUIPOISE_BENCH_DIR", "benchmark-results"))


def best_of(fn: Any, *, repeat: int = 5, number: int = 1) -> float:
    """Best wall time of ``number`` calls of ``fn()`` over ``repeat`` rounds [s per call]."""
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - t0) / number)
    return best


def report(name: str, rows: Sequence[dict[str, Any]]) -> Path:
    """Print ``rows`` as an aligned table and write ``benchmark-results/{name}.json``."""
    cols: list[str] = []
    for row in rows:
        cols += [c for c in row if c not in cols]

    def fmt(v: Any) -> str:
        if isinstance(v, float):
            return f"{v:.4g}"
        return str(v)

    cells = [[fmt(r.get(c, "")) for c in cols] for r in rows]
    widths = [max([len(c)] + [len(x[i]) for x in cells]) for i, c in enumerate(cols)]
    print(f"\n== {name}")
    print("  ".join(c.ljust(w) for c, w in zip(cols, widths, strict=True)))
    for line in cells:
        print("  ".join(x.ljust(w) for x, w in zip(line, widths, strict=True)))
    RESULTS.mkdir(parents=True, exist_ok=True)
    path = RESULTS / f"{name}.json"
    meta = {
        "python": platform.python_version(),
        "machine": platform.machine(),
        "cpus": os.cpu_count(),
        "when": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
    }
    path.write_text(json.dumps({"name": name, "meta": meta, "rows": list(rows)}, indent=2))
    print(f"(written to {path})")
    return path
