"""/v1/solvers, /healthz, /readyz and the small page at /."""

from __future__ import annotations

import asyncio
from concurrent.futures import ThreadPoolExecutor
from importlib import resources

from fastapi import APIRouter, Request
from fastapi.responses import HTMLResponse, JSONResponse
from pydantic import Field

from schemas.common import Model
from schemas.designs import Limits, SolverInfo, SolversPage
from service import files
from service.api.deps import QueueDep, SettingsDep
from service.api.routes.designs import problems
from service.db import repo
from service.jobs.queue import JobQueue
from solvers.registry import SIZE_LIMITS, registry

router = APIRouter(tags=["meta"])


class Health(Model):
    status: str = Field(description="`ok`.")


class Readiness(Model):
    status: str = Field(description="`ok`, or `unavailable` (with a 503).")
    checks: dict[str, str] = Field(description="`database`, `queue`: `ok` or what is wrong.")


@router.get("/v1/solvers", response_model=SolversPage, responses=problems(500))
def list_solvers(settings: SettingsDep) -> SolversPage:
    """Every problem type: its JSON schemas, version, files, what the page shows of its
    results, and the service's limits."""
    data = [
        SolverInfo(
            type=s.type,
            version=s.version,
            summary=s.summary,
            files=files.file_names(s.type),
            problem_schema=s.problem.model_json_schema(),
            result_schema=s.result.model_json_schema(mode="serialization"),
            display=s.display,
        )
        for s in registry().values()
    ]
    limits = Limits(
        max_body_bytes=settings.max_body_bytes,
        max_wait_s=settings.max_wait_s,
        time_limit_s=settings.time_limit_s,
        page_size_max=settings.page_size_max,
        **{f"max_{name}": settings.limit(name) for name in SIZE_LIMITS},
    )
    return SolversPage(data=data, limits=limits)


@router.get("/healthz", response_model=Health)
async def healthz() -> dict[str, str]:
    """The process is up (answered on the event loop: never behind busy worker threads)."""
    return {"status": "ok"}


_PROBES = ThreadPoolExecutor(2, thread_name_prefix="readyz")
"""Threads of /readyz's own: under load the shared pool is busy, and readiness must answer."""
PROBE_TIMEOUT_S = 0.8


def _probe(request: Request, queue: JobQueue) -> dict[str, str]:
    checks = {"database": "ok", "queue": "ok"}
    try:
        with request.app.state.sessionmaker() as session:
            repo.ping(session)
    except Exception as exc:
        checks["database"] = f"error: {type(exc).__name__}"
    full = request.app.state.full_disk.seconds_ago()
    if full is not None:
        checks["database"] = f"disk full: a write failed {full:.0f} s ago"
    if not queue.healthy():
        checks["queue"] = "not ready"
    return checks


@router.get(
    "/readyz",
    response_model=Readiness,
    responses={503: {"model": Readiness, "description": "Database or queue not ready."}},
)
async def readyz(request: Request, queue: QueueDep) -> JSONResponse:
    """The database answers and can be written, and the queue can take work, within a
    second (not ready for 30 s after a write found the disk full)."""
    loop = asyncio.get_running_loop()
    try:
        checks = await asyncio.wait_for(
            loop.run_in_executor(_PROBES, _probe, request, queue), PROBE_TIMEOUT_S
        )
    except TimeoutError:
        checks = {"database": "no answer within 1 s", "queue": "unknown"}
    ok = all(v == "ok" for v in checks.values())
    return JSONResponse(
        {"status": "ok" if ok else "unavailable", "checks": checks}, status_code=200 if ok else 503
    )


@router.get("/", response_class=HTMLResponse, include_in_schema=False)
def index(request: Request) -> HTMLResponse:
    page = resources.files("service").joinpath("static/index.html").read_text()
    return HTMLResponse(page)
