"""A database `equipoise serve` or `worker` cannot open or write is one line naming it
(issue 19, item 10: it was a 110-line traceback)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.subprocess


def run(url: str, *command: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "service.cli", *command],
        env={**os.environ, "EQUIPOISE_DATABASE_URL": url},
        timeout=60,
        capture_output=True,
        text=True,
    )


def read_only_copy(tmp: Path) -> tuple[str, Path]:
    """A migrated database opened read-only (SQLite's mode=ro: root ignores chmod)."""
    path = tmp / "ro.db"
    assert run(f"sqlite:///{path}", "migrate").returncode == 0
    return f"sqlite:///file:{path}?mode=ro&uri=true", path


@pytest.mark.parametrize("command", [("serve", "--port", "8799"), ("worker",)])
def test_a_read_only_database_is_one_line_naming_it(
    tmp_path: Path, command: tuple[str, ...]
) -> None:
    url, path = read_only_copy(tmp_path)
    out = run(url, *command)
    assert out.returncode == 2, out.stderr
    assert out.stderr.strip().splitlines() == [
        f"equipoise: cannot use the database {path}: attempt to write a readonly database"
    ]


@pytest.mark.parametrize(
    "command", [("serve", "--port", "8799"), ("worker",), ("migrate",), ("keys", "list")]
)
def test_an_unwritable_database_path_is_one_line_naming_it(
    tmp_path: Path, command: tuple[str, ...]
) -> None:
    path = tmp_path / "no-such-dir" / "x.db"
    out = run(f"sqlite:///{path}", *command)
    assert out.returncode == 2, out.stderr
    assert out.stderr.strip().splitlines() == [
        f"equipoise: cannot use the database {path}: unable to open database file"
    ]


def test_a_database_url_password_is_not_printed(tmp_path: Path) -> None:
    out = run("postgresql+psycopg://who:s3cret@127.0.0.1:1/none", "migrate")
    assert out.returncode == 2 and len(out.stderr.strip().splitlines()) == 1, out.stderr
    assert "s3cret" not in out.stderr and "who:***@127.0.0.1:1/none" in out.stderr
