"""Statements run in a fresh interpreter (the test's own has loaded everything)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def printed_by(code: str, env: dict[str, str] | None = None) -> str:
    """What ``code`` prints, run by a new interpreter on this tree (``env`` added)."""
    run_env = {**os.environ, "PYTHONPATH": str(ROOT), **(env or {})}
    r = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=ROOT,
        env=run_env,
    )
    assert r.returncode == 0, r.stderr
    return r.stdout


def imported_by(statement: str) -> set[str]:
    """The modules whose code ran when ``statement`` was executed in a new interpreter.

    A module :mod:`solvers.lazy` set up but never used is in ``sys.modules`` as a lazy
    module object, whose type becomes ``ModuleType`` only when its code runs: left out.
    """
    out = printed_by(
        f"import json, sys, types\n{statement}\n"
        "print(json.dumps([m for m, v in sys.modules.items() "
        "if type(v) is types.ModuleType]))"
    )
    return set(json.loads(out.splitlines()[-1]))
