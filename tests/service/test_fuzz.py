"""Schemathesis against the live service's /openapi.json: no 5xx, every response matches
the schema it documents. At least 1,000 generated requests in all."""

from __future__ import annotations

import os
import tempfile
import threading
from collections.abc import Iterator
from pathlib import Path

import pytest
import schemathesis
from hypothesis import HealthCheck, settings
from schemathesis import checks

from tests.service.servers import Server

pytestmark = pytest.mark.slow

EXAMPLES_PER_OPERATION = int(os.environ.get("EQUIPOISE_FUZZ_EXAMPLES", "150"))
_count = {"requests": 0}
_lock = threading.Lock()


def _server() -> Iterator[str]:
    tmp = Path(tempfile.mkdtemp(prefix="equipoise-fuzz-"))
    # Short waits and time limits: generated problems can be large, and the point here
    # is the HTTP surface, not solving them.
    server = Server(f"sqlite:///{tmp / 'fuzz.db'}", log=tmp / "server.log", workers=1,
                    max_wait_s=0.5, time_limit_s=5).start()
    try:
        yield server.url
    finally:
        server.stop()


@pytest.fixture(scope="module")
def live_url() -> Iterator[str]:
    yield from _server()


schema = schemathesis.pytest.from_fixture("openapi_schema")


@pytest.fixture(scope="module")
def openapi_schema(live_url: str) -> schemathesis.BaseSchema:
    return schemathesis.openapi.from_url(f"{live_url}/openapi.json")


@schema.parametrize()
@settings(max_examples=EXAMPLES_PER_OPERATION, deadline=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
def test_api_conforms_to_its_schema(case: schemathesis.Case) -> None:
    with _lock:
        _count["requests"] += 1
    # Schema-valid is not always valid: cross-field rules (a range's start below its end,
    # an anchor away from the pivot) are checked by validators a JSON schema cannot
    # express, and rightly answer 422. Every other check runs, 5xx and schema included.
    case.call_and_validate(timeout=30, excluded_checks=[checks.positive_data_acceptance])


def test_enough_requests_were_generated() -> None:
    """Runs after the fuzz test (file order): the run must have made >= 1,000 requests."""
    if _count["requests"] == 0:
        pytest.skip("the fuzz test did not run in this session (selected out)")
    print(f"schemathesis made {_count['requests']} requests")
    assert _count["requests"] >= 1000, _count
