"""A POST validates its body once, strictly, and shapes its answer once (issue 23.3)."""

from __future__ import annotations

from typing import Any

import pytest
from fastapi.testclient import TestClient

from service import representation
from tests.service import plugin_solvers


def test_a_post_validates_the_problem_once_and_shapes_the_design_once(
    client: TestClient, monkeypatch: pytest.MonkeyPatch
) -> None:
    shaped = []

    def public(*args: Any, **kwargs: Any) -> Any:
        shaped.append(args[0].id)
        return shape(*args, **kwargs)

    shape = representation.public
    monkeypatch.setattr(representation, "public", public)
    r = client.post(
        "/v1/designs?wait=10",
        json={"name": "once", "problem": {"type": "test_sleep", "tag": "once"}},
    )
    assert r.status_code == 201, r.text
    # Once for the request, once in the worker (the stored problem): before, three times
    # (FastAPI's lax validation, then the strict one) and the answer was shaped twice.
    assert plugin_solvers.VALIDATED["once"] == 2
    assert shaped == [r.json()["id"]]


def _refused(client: TestClient, query: str, seconds: Any) -> list[tuple[str, str]]:
    r = client.post(
        f"/v1/designs{query}",
        json={"name": "x", "problem": {"type": "test_sleep", "seconds": seconds}},
    )
    assert r.status_code == 422, r.text
    return [(e["field"], e["kind"]) for e in r.json()["errors"]]


def test_a_body_valid_only_by_coercion_is_refused_in_the_words_it_was(client: TestClient) -> None:
    assert _refused(client, "", "1") == [("problem.seconds", "float_type")]
    # A body lax mode refuses too is refused in lax mode's words, beside the query's errors
    # (as when FastAPI validated it); one that only coercion passes, after them.
    assert _refused(client, "?wait=-1", -1) == [
        ("query.wait", "greater_than_equal"),
        ("problem.seconds", "greater_than_equal"),
    ]
    assert _refused(client, "", "x") == [("problem.seconds", "float_parsing")]
    assert _refused(client, "?wait=-1", "1") == [("query.wait", "greater_than_equal")]
