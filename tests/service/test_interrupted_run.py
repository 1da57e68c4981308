"""A test run stopped midway (Ctrl-C, a timeout's SIGTERM) leaves no ``equipoise serve``
behind, nor any of its workers: a small pytest session starts a server, is interrupted
while it waits for it, and every process of the server's group must be gone."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import httpx
import pytest

from tests.service.servers import free_port

pytestmark = [pytest.mark.subprocess, pytest.mark.server]

ROOT = Path(__file__).resolve().parents[2]

HOLD = """
from tests.service.servers import Server


def test_hold(tmp_path):
    # /never never answers 200: the run is interrupted while it waits for the server
    Server(f"sqlite:///{tmp_path / 'hold.db'}", port={port}, workers=1).start(
        timeout=600, ready="/never"
    )
"""


def _group(pgid: int) -> list[int]:
    """Every live process of the process group ``pgid``."""
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:  # gone meanwhile
            continue
        if int(fields[2]) == pgid and fields[0] != "Z":
            out.append(int(stat.parent.name))
    return out


def _server_pid(port: int) -> int | None:
    for cmdline in Path("/proc").glob("[0-9]*/cmdline"):
        try:
            args = cmdline.read_bytes().split(b"\0")
        except OSError:
            continue
        if b"serve" in args and str(port).encode() in args:
            return int(cmdline.parent.name)
    return None


@pytest.mark.parametrize("stop", [signal.SIGINT, signal.SIGTERM], ids=["ctrl-c", "sigterm"])
def test_an_interrupted_run_leaves_no_server_behind(tmp_path: Path, stop: signal.Signals) -> None:
    port = free_port()
    (tmp_path / "test_hold.py").write_text(textwrap.dedent(HOLD).replace("{port}", str(port)))
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    pytest_args = ["-q", "-p", "no:cacheprovider", "-p", "no:xdist", "test_hold.py"]
    run = subprocess.Popen(
        [sys.executable, "-m", "pytest", *pytest_args],
        cwd=tmp_path,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
    )
    pgid = None
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and run.poll() is None:
            pgid = pgid or _server_pid(port)
            try:  # up, its workers started: the whole group is there to leave behind
                if pgid and httpx.get(f"http://127.0.0.1:{port}/readyz").status_code == 200:
                    break
            except httpx.HTTPError:
                pass
            time.sleep(0.2)
        assert pgid is not None and run.poll() is None, run.communicate()[0]
        run.send_signal(stop)
        output = run.communicate(timeout=60)[0].decode()
        deadline = time.monotonic() + 15  # the group's own shutdown, if it is under way
        while _group(pgid) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert _group(pgid) == [], f"left running: {_group(pgid)}\n{output}"
    finally:
        run.kill()
        if pgid is not None:
            for pid in _group(pgid):
                os.kill(pid, signal.SIGKILL)
