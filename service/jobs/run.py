"""run_design: load, look up, solve, store. The one place solvers meet the database.

While the solver runs, a heartbeat thread renews the design's lease and records the
latest progress, so a design is taken up again only if its worker really stopped.
"""

from __future__ import annotations

import ctypes
import json
import logging
import resource
import threading
import time
import traceback
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

from pydantic import ValidationError
from sqlalchemy.orm import Session, sessionmaker

from schemas.designs import DesignStatus
from service import files
from service.db import repo
from service.db.session import session_scope
from solvers.errors import SolverInputError
from solvers.registry import get_solver
from solvers.warnings import WarningLimits

log = logging.getLogger("equipoise.jobs")


class Abandoned(BaseException):  # not an error: the work is no longer wanted
    """Raised in a solver's thread when its design was cancelled or taken over."""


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

    interrupt: bool = False
    """Raise :class:`Abandoned` in the solver when the design is lost (threads that
    nobody can kill: inline, Dramatiq). The local backend kills the process instead."""
    _solving: bool = False
    _target: int = 0
    _lock: threading.Lock = field(default_factory=threading.Lock)

    @contextmanager
    def interruptible(self) -> Iterator[None]:
        """While the block runs, losing the design raises :class:`Abandoned` in it."""
        with self._lock:
            self._target, self._solving = threading.get_ident(), True
        try:
            yield
        finally:
            with self._lock:
                self._solving = False

    def _interrupt(self) -> None:
        # Free the worker for the next design: a cancelled design's solver stops at its
        # next Python bytecode (a long numpy call first returns), as Dramatiq's own time
        # limit stops an actor.
        with self._lock:
            if self.interrupt and self._solving:
                ctypes.pythonapi.PyThreadState_SetAsyncExc(ctypes.c_ulong(self._target),
                                                           ctypes.py_object(Abandoned))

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
                    self._interrupt()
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


@dataclass
class Outcome:
    """What a run stores: the status and, when it succeeded, the result as the JSON text
    pydantic wrote, its ``feasible``, and its files, rendered once here, with why it lacks the
    others."""

    status: DesignStatus
    error: str | None = None
    result_json: str | None = None
    feasible: bool | None = None
    files: dict[str, files.File] = field(default_factory=dict)
    unavailable: dict[str, str] = field(default_factory=dict)


def limit_memory(megabytes: int) -> None:
    """Cap this solver process's address space (RLIMIT_AS) at ``megabytes`` (0: no cap).

    A design that needs more then fails with MemoryError, stored as a clear reason,
    instead of pushing the machine into swap or the OOM killer.
    """
    if megabytes > 0:
        limit = megabytes * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


def run_design(factory: sessionmaker[Session], design_id: str, *, worker: str,
               lease_s: float, limits: WarningLimits | None = None,
               max_file_bytes: int = 20_000_000, interrupt: bool = False) -> DesignStatus | None:
    """Solve a design that ``worker`` has claimed, render its files, and store the outcome
    (with its warnings, judged by ``limits``: the settings' ``EQUIPOISE_WARN_*``).

    Returns the final status, or None when the design was no longer ours to finish
    (cancelled, or taken over after our lease ran out). Never raises for a solver error:
    a crash becomes a ``failed`` design with a readable reason.
    """
    with factory() as s:
        design = repo.held_design(s, design_id, worker=worker)
        if design is None:
            return None
        problem_type, problem_json = design.type, design.problem

    t0 = time.perf_counter()
    # The heartbeat runs until the outcome is stored: serializing, rendering and writing
    # a large result takes seconds, and a lease that ran out meanwhile would hand a live
    # worker's design to another (and count a death that never happened).
    with _Heartbeat(factory, design_id, worker, lease_s, interrupt=interrupt) as beat:
        out = _outcome(problem_type, problem_json, beat, design_id, max_file_bytes, limits)
        log.info("design %s %s in %.3f s", design_id, out.status, time.perf_counter() - t0)
        with session_scope(factory) as s:
            stored = repo.finish_design(s, design_id, worker=worker, status=out.status,
                                        result_json=out.result_json, feasible=out.feasible,
                                        files=out.files, unavailable=out.unavailable,
                                        error=out.error)
    return out.status if stored else None


def _outcome(problem_type: str, problem_json: dict[str, Any], beat: _Heartbeat,
             design_id: str, max_file_bytes: int, limits: WarningLimits | None) -> Outcome:
    """Validate the stored problem, solve it, validate the result, render its files."""
    failed = DesignStatus.FAILED
    try:
        solver = get_solver(problem_type)
        problem = solver.problem.model_validate(problem_json)
    except KeyError:
        return Outcome(failed, f"no solver is registered for problem type {problem_type!r}")
    except ValidationError as exc:
        # It passed at POST, so the stored problem or this version's schema changed: not
        # the solver's fault, and the reason says so.
        return Outcome(failed, f"the stored problem does not validate any more: "
                       f"{_first_error(exc)}")
    try:
        with beat.interruptible():
            outcome = solver.run(problem, progress=beat.progress, limits=limits)
        result = solver.result.model_validate(outcome)
        beat.progress(1.0, "rendering files")
        text = result.model_dump_json()
        result_json = json.loads(text)
        rendered = files.render_all(problem_type, problem, result, problem_json,
                                    result_json, max_bytes=max_file_bytes)
        unavailable = files.unrendered(problem_type, problem_json, result_json, rendered)
    except Abandoned:
        return Outcome(DesignStatus.CANCELLED, "cancelled while it ran")
    except SolverInputError as exc:
        where = f" (field {exc.field})" if exc.field else ""
        return Outcome(failed, f"the solver could not use this input{where}: {exc}")
    except ValidationError as exc:
        log.error("invalid result for %s:\n%s", design_id, exc)
        return Outcome(failed, f"the solver produced an invalid result: {_first_error(exc)}")
    except MemoryError:
        return Outcome(failed, "the solver ran out of memory: this design needs more than "
                       "the worker's memory limit (EQUIPOISE_WORKER_MEMORY_MB)")
    except Exception as exc:  # a bug: keep the service up and say what happened
        log.error("solver crash on %s:\n%s", design_id, traceback.format_exc())
        return Outcome(failed, f"the solver crashed: {type(exc).__name__}: {exc}")
    feasible = getattr(result, "feasible", None)
    return Outcome(DesignStatus.SUCCEEDED, None, text,
                   feasible if isinstance(feasible, bool) else None, rendered, unavailable)


def _first_error(exc: ValidationError) -> str:
    err = exc.errors()[0]
    return f"{'.'.join(str(p) for p in err['loc'])}: {err['msg']}"
