"""ruff and mypy are clean on the whole tree (run here so CI enforces them)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=600)


def test_ruff_is_clean() -> None:
    r = _run("ruff", "check", ".")
    assert r.returncode == 0, r.stdout + r.stderr


def test_mypy_is_clean() -> None:
    r = _run("mypy", "schemas", "solvers", "service", "migrations")
    assert r.returncode == 0, r.stdout + r.stderr


def test_solvers_stay_pure() -> None:
    """solvers/ and schemas/ import no web, database or service code.

    The arrows point one way: service -> solvers -> schemas.
    """
    forbidden = ("fastapi", "starlette", "sqlalchemy", "alembic", "dramatiq", "redis",
                 "service", "uvicorn", "httpx")
    offenders = []
    for package in ("solvers", "schemas"):
        for path in (ROOT / package).rglob("*.py"):
            for n, line in enumerate(path.read_text().splitlines(), 1):
                words = line.split()
                if len(words) >= 2 and words[0] in ("import", "from"):
                    top = words[1].split(".")[0]
                    if top in forbidden or (package == "schemas" and top == "solvers"):
                        offenders.append(f"{path.relative_to(ROOT)}:{n}: {line.strip()}")
    assert not offenders, "\n".join(offenders)
