"""The base every request and result is built on.

Every model forbids unknown fields and non-finite numbers, so a typo or a NaN is
a 422 naming the field rather than a silently ignored value. Angles are degrees
in fields whose names end in ``_deg``; solvers convert them to radians once.
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError
from pydantic_core import InitErrorDetails, PydanticCustomError

GRAVITY_DEFAULT = 9.81
"""Standard gravity [m/s^2] used when a request does not give one."""


class Model(BaseModel):
    """Base for all schemas: unknown fields and non-finite numbers are rejected."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, populate_by_name=True)


def field_error(
    loc: tuple[str | int, ...], code: str, message: str, value: Any, *, title: str = "Model"
) -> ValidationError:
    """A ValidationError whose ``loc`` names the offending field, relative to the model.

    The one way a cross-field check (a ``model_validator``) reports its failure: a plain
    ``ValueError`` raised there is located at the whole model, so the API's 422 could
    only point at ``/problem``; this one points at the field (``/problem/spring/rate``).
    """
    return ValidationError.from_exception_data(
        title, [InitErrorDetails(type=PydanticCustomError(code, message), loc=loc, input=value)]
    )


# Reusable constrained numbers. Each says its unit in the description so that the
# JSON schema of every solver documents units and bounds without repeating them.
PositiveLength = Annotated[float, Field(gt=0, le=1e3, description="Length [m], > 0.")]
NonNegativeLength = Annotated[float, Field(ge=0, le=1e3, description="Length [m], >= 0.")]
PositiveMass = Annotated[float, Field(gt=0, le=1e6, description="Mass [kg], > 0.")]
PositiveRate = Annotated[float, Field(gt=0, le=1e9, description="Spring rate [N/m], > 0.")]
Gravity = Annotated[
    float,
    Field(gt=0, le=100, description="Magnitude of gravity [m/s^2]; it points along -y or -z."),
]
Coordinate = Annotated[float, Field(ge=-1e3, le=1e3, description="Coordinate [m].")]
AngleDeg = Annotated[float, Field(ge=-3600, le=3600, description="Angle [deg].")]

Vec3 = Annotated[
    list[Coordinate], Field(min_length=3, max_length=3, description="[x, y, z] in metres.")
]


class Vec2(Model):
    """A point of the plane [m]."""

    x: Coordinate
    y: Coordinate


class Verification(Model):
    """How far the design is from balance, computed by a route independent of the synthesis.

    Residuals are dimensionless: the residual joint torque divided by ``scale``
    (what ``relative_to`` names, in ``unit``). ``passed`` is ``max_residual <= tolerance``
    (and, where an energy is checked, the energy spread within its tolerance).
    """

    method: str = Field(description="The independent route used, in a sentence.")
    samples: int = Field(ge=0, description="Number of postures or angles checked.")
    max_residual: float = Field(description="Largest residual, as a fraction of `scale`.")
    rms_residual: float = Field(description="RMS residual, as a fraction of `scale`.")
    relative_to: str = Field(description="What the residuals are fractions of.")
    scale: float = Field(description="The value the residuals are divided by, in `unit`.")
    unit: str = Field(default="N m", description="Unit of `scale`.")
    max_residual_abs: float = Field(description="Largest residual, in `unit`.")
    energy_spread: float | None = Field(
        default=None, description="max - min of the total potential energy over the samples [J]."
    )
    tolerance: float = Field(description="Largest `max_residual` accepted as balanced.")
    passed: bool


class DesignWarning(Model):
    """A number an engineer would question, in a design that may still be feasible."""

    code: str = Field(description="Short machine-readable code, e.g. `attachment_off_link`.")
    message: str = Field(description="What is questionable and why, in a sentence.")
    value: float | None = Field(default=None, description="The questioned value (SI units).")
    limit: float | None = Field(default=None, description="The threshold it passes (SI units).")


class ResultBase(Model):
    """Fields every result carries (see the contract)."""

    feasible: bool = Field(description="True when the design meets the request.")
    code: str | None = Field(
        default=None,
        description="Machine-readable outcome, one of the family's documented codes "
        "(docs/conventions.md); null when the design is feasible and clean.",
    )
    reason: str | None = Field(default=None, description="Why not, when `feasible` is false.")
    verification: Verification | None = Field(
        default=None, description="Independent check; absent only when there is no design."
    )
    warnings: list[DesignWarning] = Field(
        default_factory=list,
        description="Numbers an engineer would question (a design can be feasible and warned).",
    )
