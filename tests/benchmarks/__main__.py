"""Run every benchmark: ``python -m tests.benchmarks [name ...]`` (names without ``bench_``).

Each prints its table and writes ``benchmark-results/<name>.json``.
"""

from __future__ import annotations

import importlib
import pkgutil
import sys

import tests.benchmarks as package


def main(argv: list[str]) -> None:
    names = sorted(
        m.name for m in pkgutil.iter_modules(package.__path__) if m.name.startswith("bench_")
    )
    wanted = [n if n.startswith("bench_") else f"bench_{n}" for n in argv] or names
    unknown = set(wanted) - set(names)
    if unknown:
        raise SystemExit(f"no such benchmark: {', '.join(sorted(unknown))}; have {names}")
    for name in wanted:
        module = importlib.import_module(f"tests.benchmarks.{name}")
        sys.argv = [name]  # each benchmark's own options take their defaults
        module.main()


if __name__ == "__main__":
    main(sys.argv[1:])
