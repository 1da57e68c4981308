"""A progress callback that long solvers call, and the no-op default."""

from collections.abc import Callable

ProgressCallback = Callable[[float, str], None]
"""``progress(fraction, stage)``: fraction in [0, 1] of the work done, and a short stage label."""


def no_progress(fraction: float, stage: str) -> None:
    """Ignore progress (the default when a solver runs outside the service)."""
