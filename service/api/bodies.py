"""Request bodies: JSON only (415 otherwise), validated once and strictly.

Strictly: JSON ``false`` is not the number 0, nor ``"2"`` 2. FastAPI validates a body in
pydantic's lax mode (the mode that also documents it); :func:`strict` makes that one
validation the strict one, and :func:`strict_body` validates strictly in a dependency.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Annotated, Any

from fastapi import Request
from fastapi.exceptions import RequestValidationError
from pydantic import BaseModel, ValidationError, ValidatorFunctionWrapHandler, WrapValidator

from service.errors import ApiError
from service.hints import hinted
from service.solve import strictly


class UnsupportedMediaType(ApiError):
    """A body that is not JSON."""

    status = 415


def json_body(request: Request) -> None:
    """415 for a body that is not JSON (a dependency: it runs before the body is parsed)."""
    media = request.headers.get("content-type", "application/json").split(";")[0].strip()
    if media != "application/json" and not media.endswith("+json"):
        raise UnsupportedMediaType(f"the body must be application/json, not {media!r}")


@dataclass(frozen=True)
class Coerced:
    """A body that validates only by coercion: its strict errors, and the body."""

    errors: list[Any]
    body: Any


def strict(model: type[BaseModel]) -> Any:
    """``model`` as a route's body type, validated strictly, once.

    The body FastAPI parsed is validated strictly (:func:`service.solve.strictly`). If that
    fails, lax mode words the refusal when it fails too (with :mod:`service.hints`; its
    errors join those of the query and headers, as FastAPI's own validation did); a body
    that passes only lax mode arrives as :class:`Coerced`, for :func:`refuse_coerced` in
    the route, so every answer is the one two validations (lax, then strict in the route)
    gave.
    """

    def validate(value: Any, lax: ValidatorFunctionWrapHandler) -> Any:
        if isinstance(value, bytes):  # not parsed (no Content-Type): lax mode refuses it
            return lax(value)
        try:
            return strictly(model, value)
        except ValidationError as exc:
            refused = exc.errors()
        try:
            lax(value)
        except ValidationError as exc:
            raise hinted(model, value, exc) from None
        return Coerced(refused, value)

    return Annotated[model, WrapValidator(validate)]


def refuse_coerced(body: Any) -> Any:
    """The strictly validated body, or the 422 of one that passed only by coercion."""
    if isinstance(body, Coerced):
        raise RequestValidationError(body.errors, body=body.body)
    return body


async def strict_body(request: Request, model: type[BaseModel]) -> Any:
    """The body validated strictly, in a dependency (before FastAPI's lax validation, whose
    errors it therefore never shows): a request that passes only by coercion is refused
    with the same 422 shape."""
    raw = await request.body()
    if not raw.strip():  # as FastAPI answers a POST without a body (json.loads fails on it)
        raise RequestValidationError(
            [{"type": "missing", "loc": ("body",), "msg": "Field required", "input": None}]
        )
    try:
        return model.model_validate_json(raw, strict=True)
    except ValidationError as exc:
        raise RequestValidationError(exc.errors(), body=json.loads(raw)) from None


def documented(model: type[BaseModel]) -> Any:
    """``model`` as a route's body type that documents the body and leaves its validation
    to a dependency (:func:`strict_body`): the value passes through as parsed."""

    def unvalidated(value: Any, _lax: ValidatorFunctionWrapHandler) -> Any:
        return value

    return Annotated[model, WrapValidator(unvalidated)]
