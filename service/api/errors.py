"""RFC 9457 ``application/problem+json`` for every error the service gives.

Five handlers: one for :class:`service.errors.ApiError` (every refusal of the
service's own, which carries its status, title and kind), the framework's request
validation and HTTP errors, the database's errors (a 503 or 507 when it is away or
full, ``service.db.outages``), and a catch-all 500.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from http import HTTPStatus
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from sqlalchemy.exc import DBAPIError
from sqlalchemy.exc import TimeoutError as PoolTimeout
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.routing import Match
from starlette.types import Receive, Scope, Send

from service.db.outages import cause, outage
from service.errors import ApiError
from service.hints import NOT_WRAPPED

PROBLEM_JSON = "application/problem+json"
log = logging.getLogger("equipoise.api")


def problem_response(
    status: int,
    detail: str | None = None,
    *,
    title: str | None = None,
    instance: str | None = None,
    errors: list[dict[str, Any]] | None = None,
    headers: dict[str, str] | None = None,
) -> JSONResponse:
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


DISCRIMINATORS = ("type", "kind")
"""The fields the schemas' tagged unions are discriminated on (``Field(discriminator=...)``)."""


def _clean_loc(loc: Sequence[Any], body: Any) -> list[str]:
    """The path of a failing field in the request, without pydantic's union tags.

    pydantic puts the discriminator value of a tagged union member into the path
    (``problem.pulley.spring.linear.rate``, ``problem.mechanism.planar_arm.links``); it is
    not a field of the request, so a path element that is not a key of the body but is
    that object's discriminator (:data:`DISCRIMINATORS`) is dropped.
    """
    node, out = body, []
    for part in loc:
        if isinstance(node, dict):
            if part in node:
                node = node[part]
            elif any(node.get(tag) == part for tag in DISCRIMINATORS):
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
        out.append(
            {
                "field": ".".join(path) or "(body)",
                "pointer": "/" + "/".join(path),
                "message": err.get("msg", "invalid"),
                "kind": err.get("type", "invalid"),
            }
        )
    return out


METHODS = ("GET", "HEAD", "POST", "PUT", "PATCH", "DELETE")


def _allowed_methods(request: Request) -> list[str]:
    """Every method some route serves at this path (Starlette lists only the first route's).

    Each method is tried against the routes, so included routers (which FastAPI keeps as
    nested route groups without a ``methods`` of their own) answer for their routes.
    """
    return sorted(
        m
        for m in METHODS
        if any(
            route.matches({**request.scope, "method": m})[0] == Match.FULL
            for route in request.app.router.routes
        )
    )


async def _validation(request: Request, exc: RequestValidationError) -> JSONResponse:
    raw = exc.errors()
    if any(e.get("type") == "json_invalid" for e in raw):
        return problem_response(
            400,
            "the body is not valid JSON: " + str(raw[0].get("ctx", {}).get("error", raw[0]["msg"])),
            title="Malformed JSON",
            instance=request.url.path,
        )
    errors = field_errors(raw, exc.body)
    if [e["kind"] for e in errors] == [NOT_WRAPPED]:  # one sentence says it all
        return problem_response(
            422,
            errors[0]["message"],
            title="Invalid request",
            instance=request.url.path,
            errors=errors,
        )
    listed = "; ".join(f"{e['field']}: {e['message']}" for e in errors[:5])
    more = f" (and {len(errors) - 5} more)" if len(errors) > 5 else ""
    return problem_response(
        422,
        f"{len(errors)} invalid field(s): {listed}{more}",
        title="Invalid request",
        instance=request.url.path,
        errors=errors,
    )


async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
    detail = exc.detail if isinstance(exc.detail, str) else None
    if exc.status_code == 404 and detail == "Not Found":
        detail = f"no resource at {request.url.path}"
    headers = getattr(exc, "headers", None)
    if exc.status_code == 405:
        allowed = _allowed_methods(request)
        detail = (
            f"{request.method} is not allowed on {request.url.path}; it allows {', '.join(allowed)}"
        )
        headers = {**(headers or {}), "Allow": ", ".join(allowed)}
    return problem_response(exc.status_code, detail, instance=request.url.path, headers=headers)


async def _api_error(request: Request, exc: ApiError) -> JSONResponse:
    return problem_response(
        exc.status,
        str(exc),
        title=exc.title,
        instance=request.url.path,
        errors=exc.errors,
        headers=dict(exc.headers) or None,
    )


async def _database(request: Request, exc: Exception) -> JSONResponse:
    refusal = outage(exc)
    if refusal is None:
        raise exc  # a bug of the service's: service.api.crashes logs it and answers 500
    log.warning("%s %s: %s (%r)", request.method, request.url.path, refusal, cause(exc))
    request.app.state.full_disk.note(refusal)
    return await _api_error(request, refusal)


CRASH_DETAIL = "internal error; it has been logged"


async def send_problem(
    scope: Scope,
    receive: Receive,
    send: Send,
    status: int,
    detail: str,
    *,
    title: str | None = None,
    headers: dict[str, str] | None = None,
) -> None:
    """Answer from a pure ASGI middleware (no Request yet) with :func:`problem_response`,
    its ``instance`` the request's path."""
    response = problem_response(
        status, detail, title=title, instance=scope.get("path"), headers=headers
    )
    await response(scope, receive, send)


async def _crash(request: Request, exc: Exception) -> JSONResponse:
    # Reached only for an exception outside service.api.crashes (in a middleware): the
    # server then closes the connection after this answer.
    log.exception("unhandled error on %s %s", request.method, request.url.path)
    return problem_response(500, CRASH_DETAIL, instance=request.url.path)


HANDLERS: dict[type[Exception], Any] = {
    RequestValidationError: _validation,
    StarletteHTTPException: _http,
    ApiError: _api_error,
    DBAPIError: _database,
    PoolTimeout: _database,
    Exception: _crash,
}


def install(app: FastAPI) -> None:
    """Register the handlers on ``app``."""
    for exc_class, handler in HANDLERS.items():
        app.add_exception_handler(exc_class, handler)
