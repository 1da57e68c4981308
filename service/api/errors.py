"""RFC 9457 ``application/problem+json`` for every error the service gives.

Which exception becomes which status is decided here and nowhere else.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from http import HTTPStatus
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.routing import Match

from service import catalogues, files
from service.auth import InvalidKey
from service.db.repo import CursorError
from service.designs import DesignNotFound, IdempotencyConflict, LimitExceeded
from service.jobs.queue import QueueUnavailable

PROBLEM_JSON = "application/problem+json"
log = logging.getLogger("equipoise.api")


def problem_response(status: int, detail: str | None = None, *, title: str | None = None,
                     instance: str | None = None, errors: list[dict[str, Any]] | None = None,
                     headers: dict[str, str] | None = None) -> JSONResponse:
    body: dict[str, Any] = {
        "type": "about:blank",
        "title": title or HTTPStatus(status).phrase,
        "status": status,
    }
    if detail is not None:
        body["detail"] = detail
    if instance is not None:
        body["instance"] = instance
    if errors is not None:
        body["errors"] = errors
    return JSONResponse(body, status_code=status, media_type=PROBLEM_JSON, headers=headers)


def _clean_loc(loc: Sequence[Any], body: Any) -> list[str]:
    """The path of a failing field in the request, without pydantic's union tags.

    pydantic puts the discriminator value of a tagged union member into the path
    (``problem.pulley.spring.linear.rate``); it is not a field of the request, so a
    path element that is not a key of the body but is that object's ``type`` is dropped.
    """
    node, out = body, []
    for part in loc:
        if isinstance(node, dict):
            if part in node:
                node = node[part]
            elif node.get("type") == part:
                continue
            else:
                node = None
        elif isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
            node = node[part]
        else:
            node = None
        out.append(str(part))
    return out


def field_errors(raw: Sequence[Any], body: Any) -> list[dict[str, Any]]:
    """One entry per failing field: its dotted path, a JSON pointer, the message."""
    out = []
    for err in raw:
        loc = list(err.get("loc", ()))
        prefix: list[str] = []
        if loc and loc[0] in ("body", "query", "path", "header"):
            prefix = [] if loc[0] == "body" else [str(loc[0])]
            loc = loc[1:]
        path = prefix + _clean_loc(loc, body if not prefix else None)
        out.append({
            "field": ".".join(path) or "(body)",
            "pointer": "/" + "/".join(path),
            "message": err.get("msg", "invalid"),
            "kind": err.get("type", "invalid"),
        })
    return out


def _allowed_methods(request: Request) -> list[str]:
    """Every method some route serves at this path (Starlette lists only the first route's)."""
    methods: set[str] = set()
    for route in request.app.router.routes:
        match, _ = route.matches({**request.scope, "method": "GET"})
        if match != Match.NONE:
            methods |= set(getattr(route, "methods", None) or ())
    return sorted(methods)


def install(app: FastAPI) -> None:
    """Register the handlers on ``app``."""

    @app.exception_handler(RequestValidationError)
    async def _validation(request: Request, exc: RequestValidationError) -> JSONResponse:
        raw = exc.errors()
        if any(e.get("type") == "json_invalid" for e in raw):
            return problem_response(400, "the body is not valid JSON: "
                                    + str(raw[0].get("ctx", {}).get("error", raw[0]["msg"])),
                                    title="Malformed JSON", instance=request.url.path)
        errors = field_errors(raw, exc.body)
        listed = "; ".join(f"{e['field']}: {e['message']}" for e in errors[:5])
        more = f" (and {len(errors) - 5} more)" if len(errors) > 5 else ""
        return problem_response(422, f"{len(errors)} invalid field(s): {listed}{more}",
                                title="Invalid request", instance=request.url.path,
                                errors=errors)

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        detail = exc.detail if isinstance(exc.detail, str) else None
        if exc.status_code == 404 and detail == "Not Found":
            detail = f"no resource at {request.url.path}"
        headers = getattr(exc, "headers", None)
        if exc.status_code == 405:
            allowed = _allowed_methods(request)
            detail = (f"{request.method} is not allowed on {request.url.path}; "
                      f"it allows {', '.join(allowed)}")
            headers = {**(headers or {}), "Allow": ", ".join(allowed)}
        return problem_response(exc.status_code, detail, instance=request.url.path,
                                headers=headers)

    @app.exception_handler(DesignNotFound)
    async def _not_found(request: Request, exc: DesignNotFound) -> JSONResponse:
        return problem_response(404, str(exc), instance=request.url.path)

    @app.exception_handler(files.FileUnavailable)
    async def _no_file(request: Request, exc: files.FileUnavailable) -> JSONResponse:
        return problem_response(404, str(exc), instance=request.url.path)

    @app.exception_handler(IdempotencyConflict)
    async def _idem(request: Request, exc: IdempotencyConflict) -> JSONResponse:
        return problem_response(422, str(exc), title="Idempotency-Key reused",
                                instance=request.url.path,
                                errors=[{"field": "Idempotency-Key", "pointer": "",
                                         "message": str(exc), "kind": "idempotency_conflict"}])

    @app.exception_handler(LimitExceeded)
    async def _limits(request: Request, exc: LimitExceeded) -> JSONResponse:
        return problem_response(422, str(exc), title="Request too large for this service",
                                instance=request.url.path, errors=exc.errors)

    @app.exception_handler(catalogues.CatalogueNotFound)
    async def _no_catalogue(request: Request, exc: catalogues.CatalogueNotFound) -> JSONResponse:
        return problem_response(404, str(exc), instance=request.url.path)

    @app.exception_handler(catalogues.UnknownCatalogue)
    async def _unknown_catalogue(request: Request, exc: catalogues.UnknownCatalogue
                                 ) -> JSONResponse:
        return problem_response(422, str(exc), title="Invalid request",
                                instance=request.url.path, errors=exc.errors)

    @app.exception_handler(catalogues.ReservedName)
    async def _reserved(request: Request, exc: catalogues.ReservedName) -> JSONResponse:
        return problem_response(422, str(exc), title="Invalid request", instance=request.url.path,
                                errors=[{"field": "path.name", "pointer": "", "message": str(exc),
                                         "kind": "reserved_name"}])

    @app.exception_handler(CursorError)
    async def _cursor(request: Request, exc: CursorError) -> JSONResponse:
        return problem_response(422, str(exc), title="Invalid request", instance=request.url.path,
                                errors=[{"field": "cursor", "pointer": "", "message": str(exc),
                                         "kind": "cursor"}])

    @app.exception_handler(InvalidKey)
    async def _auth(request: Request, exc: InvalidKey) -> JSONResponse:
        return problem_response(401, str(exc), instance=request.url.path,
                                headers={"WWW-Authenticate": 'Bearer realm="equipoise"'})

    @app.exception_handler(QueueUnavailable)
    async def _queue(request: Request, exc: QueueUnavailable) -> JSONResponse:
        return problem_response(503, str(exc), instance=request.url.path,
                                headers={"Retry-After": "5"})

    @app.exception_handler(Exception)
    async def _crash(request: Request, exc: Exception) -> JSONResponse:
        log.exception("unhandled error on %s %s", request.method, request.url.path)
        return problem_response(500, "internal error; it has been logged",
                                instance=request.url.path)
