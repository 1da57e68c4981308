"""ApiError: the one exception the API turns into an RFC 9457 problem+json answer.

A domain module (``service.designs``, ``service.catalogues``, ``service.auth``, ...)
subclasses it once per refusal and says there, as class attributes, which status,
title and kind the answer has; ``service.api.errors`` has one handler that renders
them all, so no module below the API imports FastAPI to refuse something.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar


class ApiError(Exception):
    """A request the service refuses; ``str(exc)`` is the answer's ``detail``.

    Attributes
    ----------
    status : int
        HTTP status of the answer.
    title : str or None
        The answer's ``title``; None for the status's reason phrase ("Not Found").
    kind : str or None
        With a kind the answer lists the error in ``errors`` as
        ``{"field": field, "pointer": pointer, "message": detail, "kind": kind}``,
        as a 422 naming a field does; without one it has no ``errors``.
    field, pointer : str
        What the ``errors`` entry names (the request part, a JSON pointer into the body).
    headers : Mapping[str, str]
        Headers of the answer (``WWW-Authenticate`` of a 401, say).
    """

    status: ClassVar[int] = 500
    title: ClassVar[str | None] = None
    kind: ClassVar[str | None] = None
    field: ClassVar[str] = ""
    pointer: ClassVar[str] = ""
    headers: ClassVar[Mapping[str, str]] = {}

    @property
    def errors(self) -> list[dict[str, Any]] | None:
        """The answer's ``errors`` member, or None for an answer without one."""
        if self.kind is None:
            return None
        return [
            {"field": self.field, "pointer": self.pointer, "message": str(self), "kind": self.kind}
        ]


class QuotaExceeded(ApiError):
    """A key holds as many designs or catalogues as its quota allows (a setting)."""

    status = 403
    title = "Quota exceeded"
    kind = "quota"

    def __init__(self, what: str, quota: int, setting: str) -> None:
        super().__init__(
            f"this key already holds {quota} {what}, its quota ({setting}); "
            f"delete some to store more"
        )
        self.field = setting  # type: ignore[misc]  # the quota is what the error names
