"""Helpers the service tests share: the contract's examples and posting a design."""

from __future__ import annotations

import time
from typing import Any

from fastapi.testclient import TestClient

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
