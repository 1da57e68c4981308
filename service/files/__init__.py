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
import logging
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from typing import Any

from pydantic import BaseModel

from service.errors import ApiError

log = logging.getLogger("equipoise.files")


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


def render_all(problem_type: str, problem: BaseModel, result: BaseModel,
               problem_json: dict[str, Any], result_json: dict[str, Any], *,
               max_bytes: int) -> dict[str, File]:
    """Every file a succeeded design has, rendered once (by the worker that solved it).

    A file its writer cannot draw for this design (:class:`FileUnavailable`), or that
    fails, or that is larger than ``max_bytes``, is left out and logged: the design
    then lists only the files that exist.
    """
    out: dict[str, File] = {}
    for name in file_names(problem_type, problem_json, result_json):
        try:
            file = render(problem_type, name, problem, result)
        except FileUnavailable:
            continue
        except Exception:  # a writer's bug must not fail a solved design
            log.exception("could not render %s of a %s design", name, problem_type)
            continue
        if len(file.content) > max_bytes:
            log.warning("%s of a %s design is %d bytes, over EQUIPOISE_MAX_FILE_BYTES=%d: "
                        "left out", name, problem_type, len(file.content), max_bytes)
            continue
        out[name] = file
    return out
