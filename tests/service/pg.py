"""A private PostgreSQL schema per test, on the machine's server (127.0.0.1:5432, db test).

Under ``CI=true`` an unreachable server fails the test instead of skipping it.
"""

from __future__ import annotations

import os
import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest
from sqlalchemy import create_engine, text

PG_BASE = os.environ.get("EQUIPOISE_TEST_PG", "postgresql+psycopg://postgres@127.0.0.1:5432/test")


def _reachable() -> bool:
    try:
        with create_engine(PG_BASE).connect() as c:
            c.execute(text("SELECT 1"))
        return True
    except Exception:
        return False


def require_postgres() -> None:
    if not _reachable():
        if os.environ.get("CI") == "true":
            pytest.fail(f"PostgreSQL is not reachable at {PG_BASE} (CI=true: must not skip)")
        pytest.skip(f"PostgreSQL is not reachable at {PG_BASE}")


@contextmanager
def pg_schema_url() -> Iterator[str]:
    """The URL of a fresh, empty schema, dropped afterwards."""
    require_postgres()
    schema = f"t_{uuid.uuid4().hex[:12]}"
    admin = create_engine(PG_BASE, isolation_level="AUTOCOMMIT")
    with admin.connect() as c:
        c.execute(text(f'CREATE SCHEMA "{schema}"'))
    try:
        yield f"{PG_BASE}?options=-csearch_path%3D{schema}"
    finally:
        with admin.connect() as c:
            c.execute(text(f'DROP SCHEMA "{schema}" CASCADE'))
        admin.dispose()


@contextmanager
def database_url(kind: str, tmp: Path, name: str = "test") -> Iterator[str]:
    """A fresh database of ``kind`` (``sqlite``: the file ``tmp/name.db``; ``postgresql``:
    a private schema, dropped afterwards)."""
    if kind == "sqlite":
        yield f"sqlite:///{tmp / f'{name}.db'}"
    else:
        with pg_schema_url() as url:
            yield url
