"""What the page at ``/`` needs beyond the API: its own assets and the example requests.

The page is plain ES modules and one stylesheet in ``service/static/``, served from the
installed package so it works with no internet. The examples are the repo's
``examples/*.json`` (one POST body per problem type): found next to the source tree
(``<repo>/examples``, as an editable install or a checkout has it) or wherever
``EQUIPOISE_EXAMPLES_DIR`` points (the Docker image sets it).
"""

from __future__ import annotations

import json
import os
import re
from importlib import resources
from pathlib import Path
from typing import Any

from fastapi import APIRouter, HTTPException
from fastapi.responses import Response

from schemas.common import Model
from service.api.routes.designs import problems

router = APIRouter(tags=["page"])

# Only these suffixes are served, each with its content type; anything else is a 404.
ASSET_TYPES = {
    ".js": "text/javascript; charset=utf-8",
    ".css": "text/css; charset=utf-8",
    ".svg": "image/svg+xml",
    ".txt": "text/plain; charset=utf-8",
}
# A file name, not a path: no slash, no leading dot, so nothing outside the folder.
SAFE_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]{0,99}$")


class ExampleInfo(Model):
    name: str
    title: str
    type: str


class ExamplesPage(Model):
    data: list[ExampleInfo]


def examples_dir() -> Path:
    """``EQUIPOISE_EXAMPLES_DIR`` when set, else ``examples/`` beside the ``service`` package."""
    configured = os.environ.get("EQUIPOISE_EXAMPLES_DIR")
    if configured:
        return Path(configured)
    return Path(__file__).resolve().parents[3] / "examples"


def _read_example(path: Path) -> dict[str, Any] | None:
    """The request in ``path``, or None when it is not a request body (no ``problem.type``)."""
    try:
        body = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    problem = body.get("problem") if isinstance(body, dict) else None
    if not isinstance(problem, dict) or not isinstance(problem.get("type"), str):
        return None
    return body


@router.get("/v1/examples", response_model=ExamplesPage, responses=problems(500))
def list_examples() -> ExamplesPage:
    """The example requests this service carries: name, title and problem type of each."""
    folder = examples_dir()
    data = []
    for path in sorted(folder.glob("*.json")) if folder.is_dir() else []:
        body = _read_example(path)
        if body is not None:
            data.append(
                ExampleInfo(
                    name=path.stem,
                    title=str(body.get("name") or path.stem),
                    type=body["problem"]["type"],
                )
            )
    return ExamplesPage(data=data)


@router.get("/v1/examples/{name}", responses=problems(404, 422, 500))
def get_example(name: str) -> dict[str, Any]:
    """One example request, a body ready for ``POST /v1/designs``."""
    stem = name.removesuffix(".json")
    body = _read_example(examples_dir() / f"{stem}.json") if SAFE_NAME.match(stem) else None
    if body is None:
        raise HTTPException(404, f"no example {name!r}; GET /v1/examples lists them")
    return body


@router.get("/static/{name}", include_in_schema=False)
def asset(name: str) -> Response:
    """One of the page's own files (scripts, stylesheet), from the installed package."""
    kind = ASSET_TYPES.get(Path(name).suffix)
    node = resources.files("service").joinpath("static", name)
    if kind is None or not SAFE_NAME.match(name) or not node.is_file():
        raise HTTPException(404, f"no asset {name!r}")
    # no-cache: the browser revalidates, so a new release's page never runs old modules.
    return Response(node.read_bytes(), media_type=kind, headers={"Cache-Control": "no-cache"})
