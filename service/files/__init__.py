"""Files a design offers for download (SVG, DXF, CSV), written from its problem and result.

A solver family adds its files by listing a module in :data:`FAMILIES`; that module
defines ``FILES: dict[str, dict[str, Renderer]]``, problem type -> file name -> renderer.
Writers are pure: (problem, result) in, bytes out.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache

from pydantic import BaseModel


@dataclass(frozen=True)
class File:
    """A rendered file: its bytes and media type."""

    content: bytes
    media_type: str


Renderer = Callable[[BaseModel, BaseModel], File]
"""``renderer(problem, result) -> File``; raises :class:`FileUnavailable` when the design has no such file."""


class FileUnavailable(LookupError):
    """The design has no such file (e.g. an infeasible pulley has no profile to draw)."""


FAMILIES: tuple[str, ...] = (
    "service.files.pulley",
    "service.files.planar",
    "service.files.fit",
    "service.files.spherical",
)


@cache
def renderers() -> dict[str, dict[str, Renderer]]:
    """Problem type -> file name -> renderer, from every module in :data:`FAMILIES`."""
    found: dict[str, dict[str, Renderer]] = {}
    for name in FAMILIES:
        for problem_type, files in importlib.import_module(name).FILES.items():
            found.setdefault(problem_type, {}).update(files)
    return found


def file_names(problem_type: str) -> list[str]:
    """The file names a design of ``problem_type`` may offer."""
    return sorted(renderers().get(problem_type, {}))


def render(problem_type: str, name: str, problem: BaseModel, result: BaseModel) -> File:
    """Render file ``name``; :class:`FileUnavailable` when the type has no such file."""
    try:
        renderer = renderers()[problem_type][name]
    except KeyError:
        raise FileUnavailable(f"designs of type {problem_type!r} have no file {name!r}") from None
    return renderer(problem, result)
