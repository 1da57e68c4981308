"""run_design keeps the lease until the outcome is stored (issue 19.6)."""

from __future__ import annotations

import threading
import time
from pathlib import Path
from typing import Any

import pytest

from schemas.designs import DesignStatus
from service.db import repo
from service.db.models import Design
from service.db.session import session_scope
from service.jobs import run
from tests.helpers.service import claimed_design


def test_a_slow_store_keeps_the_lease(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    lease_s = 0.4
    factory, design_id = claimed_design(
        tmp_path / "lease.db", {"type": "test_sleep"}, lease_s=lease_s
    )
    real = repo.finish_design
    requeued: list[str] = []

    def slow_finish(session: Any, *args: Any, **kwargs: Any) -> bool:
        # A result that takes several leases to serialize and write, with a reaper
        # looking meanwhile: it must find the lease alive.
        time.sleep(4 * lease_s)
        with session_scope(factory) as other:
            requeued.extend(repo.requeue_expired(other, max_attempts=3)[0])
        return real(session, *args, **kwargs)

    monkeypatch.setattr(run.repo, "finish_design", slow_finish)
    status = run.run_design(factory, design_id, worker="w", lease_s=lease_s)
    assert requeued == []  # before the fix: [design_id], and the result was discarded
    assert status == DesignStatus.SUCCEEDED
    with factory() as s:
        row = s.get(Design, design_id)
        assert row is not None and row.status == DesignStatus.SUCCEEDED and row.attempts == 1


def test_a_stored_problem_that_fails_validation_is_not_blamed_on_the_solver(tmp_path: Path) -> None:
    factory, design_id = claimed_design(tmp_path / "bad.db", {"type": "test_sleep", "seconds": -1})
    assert run.run_design(factory, design_id, worker="w", lease_s=5) == DesignStatus.FAILED
    with factory() as s:
        row = s.get(Design, design_id)
        assert row is not None and row.error is not None
        assert row.error.startswith("the stored problem does not validate any more: seconds")
        assert "solver" not in row.error


def test_cancelling_a_running_design_frees_its_thread(tmp_path: Path) -> None:
    # Before: the solver ran to its end (an inline or Dramatiq thread cannot be killed),
    # so three cancelled long designs kept every worker busy.
    factory, design_id = claimed_design(
        tmp_path / "cancel.db", {"type": "test_sleep", "seconds": 60}, lease_s=0.6
    )
    outcome: list[DesignStatus | None] = []
    worker = threading.Thread(
        target=lambda: outcome.append(
            run.run_design(factory, design_id, worker="w", lease_s=0.6, interrupt=True)
        )
    )
    worker.start()
    time.sleep(0.5)
    with session_scope(factory) as s:
        assert repo.cancel_design(s, design_id)
    worker.join(timeout=10)
    assert not worker.is_alive(), "the cancelled solver kept its thread"
    assert outcome == [None]  # nothing stored: the row stays cancelled
    with factory() as s:
        row = s.get(Design, design_id)
        assert row is not None and row.status == DesignStatus.CANCELLED
