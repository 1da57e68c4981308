"""clients/python: generated from this service's document and current, drives a live
server (post, events, typed result, a file), and its sample passes ``mypy --strict``."""

from __future__ import annotations

import filecmp
import json
import os
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest

from service.openapi_client import CLIENT_DIR, generate
from tests.service.servers import Server, running_server

pytestmark = [pytest.mark.slow, pytest.mark.server, pytest.mark.subprocess]

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT / "examples" / "client_sample.py"
EXAMPLE = ROOT / "examples" / "pulley-endo2010-inverted.json"


def _files(folder: Path) -> set[str]:
    return {
        str(p.relative_to(folder))
        for p in folder.rglob("*")
        if p.is_file() and "__pycache__" not in p.parts
    }


def test_the_committed_client_is_what_the_generator_writes_now(tmp_path: Path) -> None:
    fresh = generate(tmp_path / "python")
    committed, written = _files(CLIENT_DIR), _files(fresh)
    assert committed == written, (
        f"stale clients/python (run `python -m service.openapi_client`): "
        f"only committed {sorted(committed - written)}, only new {sorted(written - committed)}"
    )
    _, changed, errors = filecmp.cmpfiles(CLIENT_DIR, fresh, sorted(written), shallow=False)
    assert not changed and not errors, (
        f"stale clients/python (run `python -m service.openapi_client`): {changed + errors}"
    )


def _polylines(dxf: bytes) -> dict[str, list[list[float]]]:
    """Each layer's polyline points from a DXF file."""
    import io

    import ezdxf
    from ezdxf.entities import LWPolyline

    doc = ezdxf.read(io.StringIO(dxf.decode()))
    return {
        e.dxf.layer: [[p[0], p[1]] for p in e.get_points("xy")]
        for e in doc.modelspace()
        if isinstance(e, LWPolyline)
    }


@pytest.fixture(scope="module")
def server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Server]:
    tmp = tmp_path_factory.mktemp("client")
    with running_server(
        f"sqlite:///{tmp / 'client.db'}", log=tmp / "server.log", workers=2, lease_s=2
    ) as s:
        yield s


@pytest.fixture
def client_package(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.syspath_prepend(str(CLIENT_DIR))


@pytest.mark.usefixtures("client_package")
def test_the_client_posts_follows_events_reads_a_typed_result_and_downloads(server: Server) -> None:
    from equipoise_client import Client
    from equipoise_client.api.designs import create_design, get_design
    from equipoise_client.api.files import get_design_file
    from equipoise_client.api.meta import list_solvers
    from equipoise_client.events import follow
    from equipoise_client.models import (
        DesignCreate,
        DesignPulley,
        ProblemDetail,
        PulleyProblem,
        PulleyResult,
    )

    client = Client(base_url=server.url, raise_on_unexpected_status=True, timeout=httpx.Timeout(60))
    raw = json.loads(EXAMPLE.read_text())
    posted = create_design.sync(client=client, body=DesignCreate.from_dict(raw))
    assert isinstance(posted, DesignPulley), posted
    assert isinstance(posted.problem, PulleyProblem) and posted.problem.points == 2000
    events = list(follow(client, posted.id))
    assert events[-1].final and events[-1].data["status"] == "succeeded"
    assert all(e.event == "progress" for e in events[:-1])
    design = get_design.sync(posted.id, client=client)
    assert isinstance(design, DesignPulley) and isinstance(design.result, PulleyResult)
    # The typed result says what the JSON on the wire says.
    wire: dict[str, Any] = httpx.get(f"{server.url}/v1/designs/{posted.id}").json()
    assert design.result.to_dict() == wire["result"]
    assert design.result.feasible is True
    assert len(design.result.pitch_curve) == len(wire["result"]["pitch_curve"]) > 1000
    assert design.result.max_radius == wire["result"]["max_radius"]
    dxf = get_design_file.sync(posted.id, "profile.dxf", client=client)
    direct = httpx.get(f"{server.url}/v1/designs/{posted.id}/files/profile.dxf")
    assert not isinstance(dxf, ProblemDetail) and dxf is not None
    # The same drawing as a plain GET (the bytes differ: ezdxf stamps times and GUIDs),
    # and its pitch curve is the typed result's, in millimetres.
    ours, theirs = (_polylines(b) for b in (dxf.payload.read(), direct.content))
    assert ours == theirs
    pitch = [c for point in ours["PITCH_POLYLINE"] for c in point]
    assert pitch == pytest.approx(
        [1e3 * c for point in design.result.pitch_curve for c in point], abs=1e-9
    )
    # Errors parse to the ProblemDetail the document promises.
    missing = get_design.sync("no-such-design", client=client)
    assert isinstance(missing, ProblemDetail) and missing.status == 404
    solvers = list_solvers.sync(client=client)
    assert solvers is not None and not isinstance(solvers, ProblemDetail)
    assert solvers.limits.max_wait_s == 60


def test_the_sample_runs_against_a_live_server(server: Server, tmp_path: Path) -> None:
    env = {**os.environ, "PYTHONPATH": str(CLIENT_DIR)}
    out = subprocess.run(
        [sys.executable, str(SAMPLE), server.url],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 0, out.stderr
    assert "succeeded: feasible=True" in out.stdout
    assert "event status: succeeded" in out.stdout
    assert (tmp_path / "profile.dxf").read_bytes().startswith(b"  0\nSECTION")


def test_the_sample_passes_mypy_strict() -> None:
    env = {**os.environ, "MYPYPATH": str(CLIENT_DIR)}
    out = subprocess.run(
        [sys.executable, "-m", "mypy", "--strict", "--no-incremental", str(SAMPLE)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert out.returncode == 0, out.stdout + out.stderr
