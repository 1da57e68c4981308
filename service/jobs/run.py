"""run_design: load, look up, solve, store. The one place solvers meet the database.

While the solver runs, a heartbeat thread renews the design's lease and records the
latest progress, so a design is taken up again only if its worker really stopped.
"""

from __future__ import annotations

import logging
import threading
import time
import traceback
from dataclasses import dataclass, field

from pydantic import ValidationError
from sqlalchemy.orm import Session, sessionmaker

from schemas.designs import DesignStatus
from service.db import repo
from service.db.session import session_scope
from solvers.errors import SolverInputError
from solvers.registry import get_solver
from solvers.warnings import WarningLimits

log = logging.getLogger("equipoise.jobs")


@dataclass
class _Heartbeat:
    """Renews the lease every ``period`` seconds and writes the latest progress."""

    factory: sessionmaker[Session]
    design_id: str
    worker: str
    lease_s: float
    fraction: float = 0.0
    stage: str = "solving"
    lost: threading.Event = field(default_factory=threading.Event)
    _stop: threading.Event = field(default_factory=threading.Event)

    def progress(self, fraction: float, stage: str) -> None:
        self.fraction, self.stage = fraction, stage

    def _beat(self) -> None:
        period = max(0.05, min(1.0, self.lease_s / 4))
        while not self._stop.wait(period):
            try:
                with session_scope(self.factory) as s:
                    mine = repo.renew_lease(s, self.design_id, worker=self.worker,
                                            lease_s=self.lease_s, progress=self.fraction,
                                            stage=self.stage)
                if not mine:
                    self.lost.set()  # cancelled or taken over: our result will not be stored
                    return
            except Exception:  # a transient DB error must not kill the run
                log.exception("lease renewal failed for %s", self.design_id)

    def __enter__(self) -> _Heartbeat:
        self._thread = threading.Thread(target=self._beat, name="heartbeat", daemon=True)
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join()


def run_design(factory: sessionmaker[Session], design_id: str, *, worker: str,
               lease_s: float, limits: WarningLimits | None = None) -> DesignStatus | None:
    """Solve a design that ``worker`` has claimed, and store the outcome (with its warnings,
    judged by ``limits``: the settings' ``EQUIPOISE_WARN_*``).

    Returns the final status, or None when the design was no longer ours to finish
    (cancelled, or taken over after our lease ran out). Never raises for a solver error:
    a crash becomes a ``failed`` design with a readable reason.
    """
    with factory() as s:
        design = repo.held_design(s, design_id, worker=worker)
        if design is None:
            return None
        problem_type, problem_json = design.type, design.problem

    status, result, error = DesignStatus.FAILED, None, None
    t0 = time.perf_counter()
    with _Heartbeat(factory, design_id, worker, lease_s) as beat:
        try:
            solver = get_solver(problem_type)
            problem = solver.problem.model_validate(problem_json)
            outcome = solver.run(problem, progress=beat.progress, limits=limits)
            result = solver.result.model_validate(outcome).model_dump(mode="json")
            status = DesignStatus.SUCCEEDED
        except KeyError:
            error = f"no solver is registered for problem type {problem_type!r}"
        except SolverInputError as exc:
            where = f" (field {exc.field})" if exc.field else ""
            error = f"the solver could not use this input{where}: {exc}"
        except ValidationError as exc:
            error = f"the solver produced an invalid result: {_first_error(exc)}"
            log.error("invalid result for %s:\n%s", design_id, exc)
        except Exception as exc:  # a bug: keep the service up and say what happened
            error = f"the solver crashed: {type(exc).__name__}: {exc}"
            log.error("solver crash on %s:\n%s", design_id, traceback.format_exc())
    log.info("design %s %s in %.3f s", design_id, status, time.perf_counter() - t0)
    with session_scope(factory) as s:
        stored = repo.finish_design(s, design_id, worker=worker, status=status, result=result,
                                    error=error)
    return status if stored else None


def _first_error(exc: ValidationError) -> str:
    err = exc.errors()[0]
    return f"{'.'.join(str(p) for p in err['loc'])}: {err['msg']}"
