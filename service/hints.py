"""What a refused request body most likely meant, said in its 422 (API and CLI alike).

Two mistakes a new user makes get a hint instead of a bare list of field errors:

- the problem sent alone, without the ``{"name": ..., "problem": ...}`` wrapper of
  ``POST /v1/designs``: one error naming the body, saying how to wrap it, instead of one
  per field (``name`` missing, ``problem`` missing, each of the problem's own fields
  unknown);
- a misspelt field (``extra_forbidden``): its message ends "did you mean `rate`?" when a
  field of that model is close (:func:`difflib.get_close_matches`).

Every other error is left as pydantic wrote it.
"""

from __future__ import annotations

import difflib
import types
from collections.abc import Sequence
from typing import Annotated, Any, Literal, Union, get_args, get_origin

from pydantic import BaseModel, ValidationError
from pydantic_core import InitErrorDetails, PydanticCustomError

from schemas.common import field_error

NOT_WRAPPED = "problem_not_wrapped"
"""The kind of the one error a problem sent without its wrapper gets."""


def hinted(model: type[BaseModel], body: Any, exc: ValidationError) -> ValidationError:
    """``exc`` (``body`` refused as ``model``) with the hints above, or ``exc`` itself."""
    alone = _problem_alone(model, body)
    if alone is not None:
        message = (
            f"this body is a `{alone}` problem on its own; send it inside a design: "
            f'{{"name": "...", "problem": {{"type": "{alone}", ...}}}}'
        )
        return field_error((), NOT_WRAPPED, message, body, title=exc.title)
    errors = exc.errors()
    suggested = [_suggestion(model, e) for e in errors]
    if not any(suggested):
        return exc
    # Each error again, as pydantic worded it (a custom error without a context keeps its
    # message as written), the misspelt ones with their guess.
    return ValidationError.from_exception_data(
        exc.title,
        [
            InitErrorDetails(
                type=PydanticCustomError(
                    e["type"], f"{e['msg']}; did you mean `{s}`?" if s else e["msg"]
                ),
                loc=e["loc"],
                input=e["input"],
            )
            for e, s in zip(errors, suggested, strict=True)
        ],
    )


def _problem_alone(model: type[BaseModel], body: Any) -> str | None:
    """The problem type ``body`` is, when it is a problem where ``model`` wraps one."""
    field = model.model_fields.get("problem")
    if field is None or not isinstance(body, dict) or "problem" in body:
        return None
    named = body.get("type")
    known = {t for m in _models(field.annotation) for t in _tags(m)}
    return named if isinstance(named, str) and named in known else None


def _suggestion(model: type[BaseModel], error: Any) -> str | None:
    """The known field closest to an unknown one, if one is close."""
    if error["type"] != "extra_forbidden" or not error["loc"]:
        return None
    *where, name = error["loc"]
    owner = _model_at(model, where)
    if owner is None or not isinstance(name, str):
        return None
    known = [f.alias or n for n, f in owner.model_fields.items()]
    close = difflib.get_close_matches(name, known, n=1)
    return close[0] if close else None


def _model_at(model: type[BaseModel], loc: Sequence[Any]) -> type[BaseModel] | None:
    """The model that holds the field at pydantic's ``loc`` (which names a tagged union's
    member by its tag, another union's by its class name)."""
    current: Any = model
    parts = list(loc)
    while parts:
        if isinstance(current, type) and issubclass(current, BaseModel):
            field = current.model_fields.get(parts.pop(0))
            if field is None:
                return None
            current = field.annotation
            continue
        members = _members(current)
        origin = get_origin(current)
        if len(members) > 1:
            tag = parts.pop(0)
            current = next(
                (m for m in members if tag in _tags(m) or getattr(m, "__name__", None) == tag),
                None,
            )
        elif members:
            current = members[0]
        elif origin in (list, tuple, set, frozenset, Sequence) or origin is dict:
            parts.pop(0)
            current = get_args(current)[-1]
        else:
            return None
    return current if isinstance(current, type) and issubclass(current, BaseModel) else None


def _members(tp: Any) -> list[Any]:
    """A union's members (None left out), or ``[tp]`` for an annotated type; else []."""
    origin = get_origin(tp)
    if origin is Annotated:
        return [get_args(tp)[0]]
    if origin is Union or origin is types.UnionType:
        return [m for m in get_args(tp) if m is not type(None)]
    return []


def _models(tp: Any) -> list[type[BaseModel]]:
    """Every model a (possibly annotated, possibly union) type can be."""
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        return [tp]
    return [m for member in _members(tp) for m in _models(member)]


def _tags(model: Any) -> tuple[Any, ...]:
    """A tagged-union member's tags: the literal values of its ``type`` or ``kind``."""
    if not (isinstance(model, type) and issubclass(model, BaseModel)):
        return ()
    for name in ("type", "kind"):
        field = model.model_fields.get(name)
        if field is not None and get_origin(field.annotation) is Literal:
            return get_args(field.annotation)
    return ()
