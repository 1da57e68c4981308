"""Another git revision of this repo, for benchmarks that compare before and after in one run."""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def solver_tree(rev: str = "main") -> str | None:
    """A copy of revision ``rev``'s ``solvers`` and ``schemas`` in a new temporary folder
    (to put first on ``sys.path``), or None when git cannot give it."""
    out = Path(tempfile.mkdtemp(prefix="equipoise-before-"))
    try:
        archive = subprocess.run(
            ["git", "-C", str(ROOT), "archive", rev, "solvers", "schemas"],
            capture_output=True,
            check=True,
        ).stdout
        subprocess.run(["tar", "-x", "-C", str(out)], input=archive, check=True)
    except (OSError, subprocess.CalledProcessError):
        return None
    return str(out)


def checkout(rev: str, into: Path) -> Path:
    """A whole working tree of revision ``rev`` under ``into`` (``git worktree add``), for
    benchmarks that run its CLI or service."""
    tree = into / "tree"
    subprocess.run(
        ["git", "worktree", "add", "--detach", str(tree), rev],
        cwd=ROOT,
        check=True,
        capture_output=True,
    )
    return tree
