"""One solve for a worker and ``equipoise solve`` (service.solve): a failed design says the
same words wherever it ran."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from schemas.designs import DesignStatus
from service.cli import solve_body
from service.db.models import Design
from service.jobs import run
from solvers.errors import SolverInputError
from solvers.registry import Solver
from tests.helpers.service import claimed_design

PROBLEM = {"type": "test_sleep", "tag": "words"}


def _worker_error(tmp_path: Path) -> str | None:
    factory, design_id = claimed_design(tmp_path / "words.db", PROBLEM)
    assert run.run_design(factory, design_id, worker="w", lease_s=5) == DesignStatus.FAILED
    with factory() as s:
        row = s.get(Design, design_id)
        assert row is not None
        error = row.error
    return error


@pytest.mark.parametrize(
    ("raised", "words"),
    [
        (
            SolverInputError("no such part", field="problem.tag"),
            "the solver could not use this input (field problem.tag): no such part",
        ),
        (MemoryError(), "the solver ran out of memory: "),
        (
            ZeroDivisionError("asked to crash"),
            "the solver crashed: ZeroDivisionError: asked to crash",
        ),
        (None, "the solver produced an invalid result: "),
    ],
)
def test_the_cli_words_a_failure_as_the_worker_does(
    raised: BaseException | None, words: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    def failing(self: Solver, problem: Any, **_: Any) -> Any:
        if raised is None:
            return {"tag": 1}  # not a SleepResult
        raise raised

    monkeypatch.setattr(Solver, "run", failing)
    cli = solve_body({"name": "words", "problem": PROBLEM})
    assert cli["status"] == DesignStatus.FAILED
    assert cli["error"].startswith(words)
    assert cli["error"] == _worker_error(tmp_path)
