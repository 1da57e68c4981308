from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.design_warning import DesignWarning
  from ..models.spherical_point_mass import SphericalPointMass
  from ..models.verification import Verification





T = TypeVar("T", bound="MassSubstitutionResult")



@_attrs_define
class MassSubstitutionResult:
    """ The point masses and how well they reproduce mass and first moment.

        Attributes:
            feasible (bool): True when the design meets the request.
            buildable (bool | None | Unset): True when the design can be built as it stands: `feasible` (balanced and
                verified), a design rather than a listing, and no `blocking` warning. Every result a solver returns has it; null
                on a result nested in another (the outer result's verdict covers it) and on results stored before it was given.
            code (None | str | Unset): Machine-readable outcome, one of the family's documented codes (docs/conventions.md);
                null when the design is feasible and clean.
            mass_error (float | None | Unset): |sum m_k - m| [kg].
            moment_error (float | None | Unset): |sum m_k p_k - m P| [kg m].
            points (list[SphericalPointMass] | Unset):
            reason (None | str | Unset): Why not, when `feasible` is false.
            status (str | Unset): Short code of the outcome. Default: 'ok'.
            t1 (float | None | Unset): t1 [m].
            t2 (float | None | Unset): t2 [m].
            verification (None | Unset | Verification): Independent check; absent only when there is no design.
            warnings (list[DesignWarning] | Unset): Numbers an engineer would question (a design can be feasible and
                warned).
     """

    feasible: bool
    buildable: bool | None | Unset = UNSET
    code: None | str | Unset = UNSET
    mass_error: float | None | Unset = UNSET
    moment_error: float | None | Unset = UNSET
    points: list[SphericalPointMass] | Unset = UNSET
    reason: None | str | Unset = UNSET
    status: str | Unset = 'ok'
    t1: float | None | Unset = UNSET
    t2: float | None | Unset = UNSET
    verification: None | Unset | Verification = UNSET
    warnings: list[DesignWarning] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.design_warning import DesignWarning # noqa: PLC0415
        from ..models.spherical_point_mass import SphericalPointMass # noqa: PLC0415
        from ..models.verification import Verification # noqa: PLC0415
        feasible = self.feasible

        buildable: bool | None | Unset
        if isinstance(self.buildable, Unset):
            buildable = UNSET
        else:
            buildable = self.buildable

        code: None | str | Unset
        if isinstance(self.code, Unset):
            code = UNSET
        else:
            code = self.code

        mass_error: float | None | Unset
        if isinstance(self.mass_error, Unset):
            mass_error = UNSET
        else:
            mass_error = self.mass_error

        moment_error: float | None | Unset
        if isinstance(self.moment_error, Unset):
            moment_error = UNSET
        else:
            moment_error = self.moment_error

        points: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.points, Unset):
            points = []
            for points_item_data in self.points:
                points_item = points_item_data.to_dict()
                points.append(points_item)



        reason: None | str | Unset
        if isinstance(self.reason, Unset):
            reason = UNSET
        else:
            reason = self.reason

        status = self.status

        t1: float | None | Unset
        if isinstance(self.t1, Unset):
            t1 = UNSET
        else:
            t1 = self.t1

        t2: float | None | Unset
        if isinstance(self.t2, Unset):
            t2 = UNSET
        else:
            t2 = self.t2

        verification: dict[str, Any] | None | Unset
        if isinstance(self.verification, Unset):
            verification = UNSET
        elif isinstance(self.verification, Verification):
            verification = self.verification.to_dict()
        else:
            verification = self.verification

        warnings: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.warnings, Unset):
            warnings = []
            for warnings_item_data in self.warnings:
                warnings_item = warnings_item_data.to_dict()
                warnings.append(warnings_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "feasible": feasible,
        })
        if buildable is not UNSET:
            field_dict["buildable"] = buildable
        if code is not UNSET:
            field_dict["code"] = code
        if mass_error is not UNSET:
            field_dict["mass_error"] = mass_error
        if moment_error is not UNSET:
            field_dict["moment_error"] = moment_error
        if points is not UNSET:
            field_dict["points"] = points
        if reason is not UNSET:
            field_dict["reason"] = reason
        if status is not UNSET:
            field_dict["status"] = status
        if t1 is not UNSET:
            field_dict["t1"] = t1
        if t2 is not UNSET:
            field_dict["t2"] = t2
        if verification is not UNSET:
            field_dict["verification"] = verification
        if warnings is not UNSET:
            field_dict["warnings"] = warnings

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design_warning import DesignWarning # noqa: PLC0415
        from ..models.spherical_point_mass import SphericalPointMass # noqa: PLC0415
        from ..models.verification import Verification # noqa: PLC0415
        d = dict(src_dict)
        feasible = d.pop("feasible")

        def _parse_buildable(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        buildable = _parse_buildable(d.pop("buildable", UNSET))


        def _parse_code(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        code = _parse_code(d.pop("code", UNSET))


        def _parse_mass_error(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        mass_error = _parse_mass_error(d.pop("mass_error", UNSET))


        def _parse_moment_error(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        moment_error = _parse_moment_error(d.pop("moment_error", UNSET))


        _points = d.pop("points", UNSET)
        points: list[SphericalPointMass] | Unset = UNSET
        if _points is not UNSET:
            points = []
            for points_item_data in _points:
                points_item = SphericalPointMass.from_dict(points_item_data)



                points.append(points_item)


        def _parse_reason(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        reason = _parse_reason(d.pop("reason", UNSET))


        status = d.pop("status", UNSET)

        def _parse_t1(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        t1 = _parse_t1(d.pop("t1", UNSET))


        def _parse_t2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        t2 = _parse_t2(d.pop("t2", UNSET))


        def _parse_verification(data: object) -> None | Unset | Verification:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                verification_type_0 = Verification.from_dict(data)



                return verification_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | Verification, data)

        verification = _parse_verification(d.pop("verification", UNSET))


        _warnings = d.pop("warnings", UNSET)
        warnings: list[DesignWarning] | Unset = UNSET
        if _warnings is not UNSET:
            warnings = []
            for warnings_item_data in _warnings:
                warnings_item = DesignWarning.from_dict(warnings_item_data)



                warnings.append(warnings_item)


        mass_substitution_result = cls(
            feasible=feasible,
            buildable=buildable,
            code=code,
            mass_error=mass_error,
            moment_error=moment_error,
            points=points,
            reason=reason,
            status=status,
            t1=t1,
            t2=t2,
            verification=verification,
            warnings=warnings,
        )

        return mass_substitution_result

