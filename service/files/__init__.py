"""Files a design offers for download (SVG, DXF, CSV), written from its problem and result.

A solver family adds its files by listing a module in :data:`FAMILIES`; that module
defines ``FILES: dict[str, dict[str, Renderer]]``, problem type -> file name -> renderer.
Writers are pure: (problem, result) in, bytes out. Where a design of a type may lack
some of its files (an infeasible pulley has no profile), the module also defines
``AVAILABLE: dict[str, Available]``: which names a design offers, judged from its
stored JSON so that listing them costs no parsing.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from typing import Any

from pydantic import BaseModel

from service.errors import ApiError


@dataclass(frozen=True)
class File:
    """A rendered file: its bytes and media type."""

    content: bytes
    media_type: str


Renderer = Callable[[BaseModel, BaseModel], File]
"""``renderer(problem, result) -> File``; :class:`FileUnavailable` if the design has none."""


Available = Callable[[dict[str, Any], dict[str, Any]], list[str]]
"""``available(problem_json, result_json) -> names`` of the files this design offers."""


class FileUnavailable(ApiError):
    """The design has no such file (e.g. an infeasible pulley has no profile to draw)."""

    status = 404


FAMILIES: tuple[str, ...] = (
    "service.files.pulley",
    "service.files.pulley_design",
    "service.files.planar",
    "service.files.fit",
    "service.files.spherical",
)


@cache
def _modules() -> tuple[Any, ...]:
    return tuple(importlib.import_module(name) for name in FAMILIES)


@cache
def renderers() -> dict[str, dict[str, Renderer]]:
    """Problem type -> file name -> renderer, from every module in :data:`FAMILIES`."""
    found: dict[str, dict[str, Renderer]] = {}
    for module in _modules():
        for problem_type, files in module.FILES.items():
            found.setdefault(problem_type, {}).update(files)
    return found


@cache
def _available() -> dict[str, Available]:
    found: dict[str, Available] = {}
    for module in _modules():
        found.update(getattr(module, "AVAILABLE", {}))
    return found


def file_names(problem_type: str, problem: dict[str, Any] | None = None,
               result: dict[str, Any] | None = None) -> list[str]:
    """The file names a design of ``problem_type`` offers (given its JSON: this design's)."""
    names = set(renderers().get(problem_type, {}))
    check = _available().get(problem_type)
    if check is not None and problem is not None and result is not None:
        names &= set(check(problem, result))
    return sorted(names)


def render(problem_type: str, name: str, problem: BaseModel, result: BaseModel) -> File:
    """Render file ``name``; :class:`FileUnavailable` when the type has no such file."""
    try:
        renderer = renderers()[problem_type][name]
    except KeyError:
        raise FileUnavailable(f"designs of type {problem_type!r} have no file {name!r}") from None
    return renderer(problem, result)
