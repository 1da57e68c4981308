"""Fixtures: a temporary SQLite database migrated to head, the app with an inline queue
(so ``POST ?wait`` finishes in-process), a client whose lifespan runs, and factories."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from service.main import create_app
from service.settings import Settings
from tests import contract

CONTRACT = contract.EXAMPLES
contract_examples = contract.examples


@pytest.fixture
def settings(tmp_path: Path) -> Settings:
    return Settings(database_url=f"sqlite:///{tmp_path / 'equipoise.db'}", queue="inline",
                    workers=2, lease_s=2.0, max_body_bytes=200_000)


@pytest.fixture
def client(settings: Settings) -> Iterator[TestClient]:
    with TestClient(create_app(settings)) as c:
        yield c


def make_design(client: TestClient, problem: dict[str, Any] | None = None, *,
                wait: float | None = 10, name: str = "test", headers: dict[str, str] | None = None,
                ) -> dict[str, Any]:
    """Post a design (a quick sleep by default) and return the response body."""
    body = {"name": name, "problem": problem or {"type": "test_sleep"}}
    url = "/v1/designs" + (f"?wait={wait}" if wait else "")
    r = client.post(url, json=body, headers=headers or {})
    assert r.status_code in (201, 202), r.text
    data: dict[str, Any] = r.json()
    return data
