"""Exceptions for inputs that a schema cannot judge.

They refine ``ValueError`` so that ``except ValueError`` still catches them. A
solver raises one only for a request it cannot interpret; a mechanism that cannot
be balanced is a result with ``feasible=False``, not an exception.
"""


class SolverInputError(ValueError):
    """The request is well-formed but makes no sense to this solver."""

    def __init__(self, message: str, *, field: str | None = None) -> None:
        super().__init__(message)
        self.field = field
