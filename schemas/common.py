"""The base every request and result is built on.

Every model forbids unknown fields and non-finite numbers, so a typo or a NaN is
a 422 naming the field rather than a silently ignored value. Angles are degrees
in fields whose names end in ``_deg``; solvers convert them to radians once.
"""

from __future__ import annotations

from enum import Enum
from typing import Annotated, Any, Literal, Self, get_args, get_origin

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator
from pydantic.fields import FieldInfo
from pydantic_core import InitErrorDetails, PydanticCustomError

GRAVITY_DEFAULT = 9.81
"""Standard gravity [m/s^2] used when a request does not give one."""

DEFAULT_BEHIND_JOINT = 0.5
"""Default tail of a planar link behind its proximal joint, a fraction of its length: the
region ``planar_arm`` attaches in (``schemas.planar.PlanarLimits``) and the fit's planar arms
start from, here because both families' warnings judge ends against it. Strictly
between the joints, every term of an off-diagonal block (u, v), u >= 2, of Lin's eq. (17)
has the same sign except the lateral k Im(A) Im(B) (solvers/planar/limits.py), so arms of
three or more moving links balance there only with one stiff bracket-offset spring per
inner block (n = 4: 5 springs at 5.8 times the weight; n = 5, 6: none found); a
counter-lever of half the link (Table III itself puts b 0.71 r behind J34) makes them
balance with fewer springs and lower forces (docs/conventions.md, "Buildable limits")."""


class Model(BaseModel):
    """Base for all schemas: unknown fields, non-finite numbers and NUL characters are
    rejected."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, populate_by_name=True)

    @model_validator(mode="after")
    def _no_nul(self) -> Self:
        # PostgreSQL's text and jsonb cannot hold U+0000 (psycopg raises DataError), and
        # SQLite would store it: refused here, so both databases (and `equipoise solve`)
        # answer the same 422, located at the string that holds it. One call per model,
        # over the fields that can hold text: a 20,000-row catalogue pays a few ms.
        for name in _text_fields(type(self)):
            where = nul_location(getattr(self, name))
            if where is not None:
                raise field_error(
                    (name, *where),
                    "nul_character",
                    "text must not contain the NUL character (U+0000)",
                    None,
                    title=type(self).__name__,
                )
        return self


_TEXT_FIELDS: dict[type, frozenset[str]] = {}


def _text_fields(model: type[BaseModel]) -> frozenset[str]:
    """The fields of ``model`` whose values can hold a string outside a nested model."""
    names = _TEXT_FIELDS.get(model)
    if names is None:
        names = frozenset(n for n, f in model.model_fields.items() if _holds_text(f.annotation))
        _TEXT_FIELDS[model] = names
    return names


def _holds_text(annotation: Any) -> bool:
    """Whether a value of this type can hold a string of its own (a model's are its own)."""
    if annotation is str or annotation is Any:
        return True
    if isinstance(annotation, type):
        # a model checks its fields itself; an enum's or a number's values are fixed
        return not issubclass(
            annotation, BaseModel | Enum | int | float | bool | bytes
        ) and issubclass(annotation, str | list | tuple | dict)
    if get_origin(annotation) is Literal:
        return False
    return any(_holds_text(a) for a in get_args(annotation) if not isinstance(a, FieldInfo))


def nul_location(value: Any) -> tuple[str | int, ...] | None:
    """Where in ``value`` a string (or a mapping's key) holds U+0000, relative to it.

    Lists, tuples and dicts are walked; a nested :class:`Model` is not, since its own
    fields were checked when it was validated.
    """
    if isinstance(value, str):
        return () if "\x00" in value else None
    if isinstance(value, list | tuple):
        for i, item in enumerate(value):
            if isinstance(item, str | list | tuple | dict):
                inner = nul_location(item)
                if inner is not None:
                    return (i, *inner)
        return None
    if isinstance(value, dict):
        for key, item in value.items():
            if isinstance(key, str) and "\x00" in key:
                return (key,)
            inner = nul_location(item)
            if inner is not None:
                return (key, *inner)
    return None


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


Severity = Literal["blocking", "advice"]
"""How much a warning weighs: ``blocking`` when the design cannot be built as it stands,
``advice`` when it can, though a number deserves a look."""


class DesignWarning(Model):
    """A number an engineer would question, in a design that may still be feasible."""

    code: str = Field(description="Short machine-readable code, e.g. `attachment_off_link`.")
    severity: Severity = Field(
        default="advice",
        description="`blocking`: the design cannot be built as it stands, so the result is "
        "not `buildable`; `advice`: it can, but the number deserves a look. Each code has "
        'one severity (docs/conventions.md, "Warning codes"); a warning stored before '
        "severities were given reads as advice.",
    )
    message: str = Field(description="What is questionable and why, in a sentence.")
    value: float | None = Field(default=None, description="The questioned value (SI units).")
    limit: float | None = Field(default=None, description="The threshold it passes (SI units).")


class ResultBase(Model):
    """Fields every result carries (see the contract)."""

    feasible: bool = Field(description="True when the design meets the request.")
    buildable: bool | None = Field(
        default=None,
        description="True when the design can be built as it stands: `feasible` (balanced "
        "and verified), a design rather than a listing, and no `blocking` warning. Every "
        "result a solver returns has it; null on a result nested in another (the outer "
        "result's verdict covers it) and on results stored before it was given.",
    )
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
