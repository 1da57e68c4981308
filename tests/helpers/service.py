"""Helpers the service tests share: the contract's examples and posting a design."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

from fastapi.testclient import TestClient
from sqlalchemy.orm import Session, sessionmaker

from service.db import repo
from service.db.migrate import upgrade
from service.db.session import make_engine, make_sessionmaker, session_scope
from tests import contract

CONTRACT = contract.EXAMPLES
contract_examples = contract.examples


def make_design(
    client: TestClient,
    problem: dict[str, Any] | None = None,
    *,
    wait: float | None = 10,
    name: str = "test",
    headers: dict[str, str] | None = None,
) -> dict[str, Any]:
    """Post a design (a quick sleep by default) and return the response body."""
    body = {"name": name, "problem": problem or {"type": "test_sleep"}}
    url = "/v1/designs" + (f"?wait={wait}" if wait else "")
    r = client.post(url, json=body, headers=headers or {})
    assert r.status_code in (201, 202), r.text
    data: dict[str, Any] = r.json()
    return data


def rendered(
    client: TestClient, design: dict[str, Any], *, timeout: float = 60.0
) -> dict[str, Any]:
    """The design once its worker is done with its files (stage no longer ``rendering
    files``): the result is stored, and ``POST ?wait`` answered, before the files are."""
    deadline = time.monotonic() + timeout
    while design["progress"]["stage"] == "rendering files":
        assert time.monotonic() < deadline, f"files still rendering: {design['links']}"
        time.sleep(0.05)
        got = client.get(design["links"]["self"])
        assert got.status_code == 200, got.text
        design = got.json()
    return design


def claimed_design(
    path: Path, problem: dict[str, Any], *, lease_s: float = 5, worker: str = "w"
) -> tuple[sessionmaker[Session], str]:
    """A fresh SQLite database at ``path`` holding one design of ``problem``, claimed by
    ``worker`` (as a worker holds it before :func:`service.jobs.run.run_design`)."""
    engine = make_engine(f"sqlite:///{path}")
    upgrade(engine)
    factory = make_sessionmaker(engine)
    with session_scope(factory) as s:
        design_id = repo.create_design(
            s,
            owner="-",
            name=path.stem,
            problem_type=problem["type"],
            problem=problem,
            solver_version="0",
        ).id
    with session_scope(factory) as s:
        assert repo.claim_design(s, design_id, worker=worker, lease_s=lease_s)
    return factory, design_id
