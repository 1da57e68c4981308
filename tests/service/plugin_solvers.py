"""A solver plugin for the service tests.

Registered with ``EQUIPOISE_SOLVER_PLUGINS=tests.service.plugin_solvers``.

``test_sleep`` sleeps for a given time while reporting progress, then returns, crashes
or reports infeasibility as asked, so that queue behaviour (time limits, cancel,
crash recovery, exactly-once) can be tested independently of how fast real solvers are.
"""

from __future__ import annotations

import os
import time
from collections import Counter
from typing import Literal

from pydantic import Field, model_validator

from schemas.common import Model, ResultBase
from solvers.progress import ProgressCallback, no_progress
from solvers.registry import Solver
from solvers.verify import residual_verification


class SleepProblem(Model):
    type: Literal["test_sleep"] = "test_sleep"
    seconds: float = Field(default=0.0, ge=0, le=3600, description="How long to work [s].")
    outcome: Literal["ok", "crash", "infeasible", "exit"] = "ok"
    tag: str = Field(default="", max_length=100, description="Echoed back, to tell runs apart.")
    allocate_mb: int = Field(default=0, ge=0, le=100_000, description="Memory to take [MiB].")

    @model_validator(mode="after")
    def _count(self) -> SleepProblem:
        VALIDATED[self.tag] += 1
        return self


VALIDATED: Counter[str] = Counter()
"""How often a problem was validated, by its ``tag`` (in this process)."""


class SleepResult(ResultBase):
    tag: str
    pid: int = Field(description="Process that ran it (to check which worker did).")
    started: float


def solve(problem: SleepProblem, *, progress: ProgressCallback = no_progress) -> SleepResult:
    started = time.time()
    hog = bytearray(problem.allocate_mb * 1024 * 1024)  # MemoryError past RLIMIT_AS
    steps = max(1, int(problem.seconds / 0.05))
    for i in range(steps):
        time.sleep(problem.seconds / steps)
        progress((i + 1) / steps, f"sleeping {i + 1}/{steps}")
    del hog
    if problem.outcome == "crash":
        raise ZeroDivisionError("asked to crash")
    if problem.outcome == "exit":
        os._exit(3)  # a worker dying hard, as on a segfault
    feasible = problem.outcome == "ok"
    return SleepResult(
        feasible=feasible,
        reason=None if feasible else "asked to be infeasible",
        tag=problem.tag,
        pid=os.getpid(),
        started=started,
        verification=residual_verification(
            [0.0], scale=1.0, relative_to="nothing", method="none (test plugin)", tolerance=1.0
        ),
    )


SOLVERS = [
    Solver("test_sleep", SleepProblem, SleepResult, solve, "Sleep (tests only).", version="0")
]
