"""The tree's structure (ruff, ruff format, mypy and lint-imports are steps of .ci/run)."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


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
