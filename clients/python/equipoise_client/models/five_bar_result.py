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
  from ..models.five_bar_joint import FiveBarJoint
  from ..models.verification import Verification





T = TypeVar("T", bound="FiveBarResult")



@_attrs_define
class FiveBarResult:
    """ Eq. (8): each joint's gravity torque depends on its own angle only.

        Attributes:
            feasible (bool): True when the design meets the request.
            joints (list[FiveBarJoint]):
            buildable (bool | None | Unset): True when the design can be built as it stands: `feasible` (balanced and
                verified), a design rather than a listing, and no `blocking` warning. Every result a solver returns has it; null
                on a result nested in another (the outer result's verdict covers it) and on results stored before it was given.
            code (None | str | Unset): Machine-readable outcome, one of the family's documented codes (docs/conventions.md);
                null when the design is feasible and clean.
            reason (None | str | Unset): Why not, when `feasible` is false.
            verification (None | Unset | Verification): Independent check; absent only when there is no design.
            warnings (list[DesignWarning] | Unset): Numbers an engineer would question (a design can be feasible and
                warned).
     """

    feasible: bool
    joints: list[FiveBarJoint]
    buildable: bool | None | Unset = UNSET
    code: None | str | Unset = UNSET
    reason: None | str | Unset = UNSET
    verification: None | Unset | Verification = UNSET
    warnings: list[DesignWarning] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.design_warning import DesignWarning # noqa: PLC0415
        from ..models.five_bar_joint import FiveBarJoint # noqa: PLC0415
        from ..models.verification import Verification # noqa: PLC0415
        feasible = self.feasible

        joints = []
        for joints_item_data in self.joints:
            joints_item = joints_item_data.to_dict()
            joints.append(joints_item)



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

        reason: None | str | Unset
        if isinstance(self.reason, Unset):
            reason = UNSET
        else:
            reason = self.reason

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
            "joints": joints,
        })
        if buildable is not UNSET:
            field_dict["buildable"] = buildable
        if code is not UNSET:
            field_dict["code"] = code
        if reason is not UNSET:
            field_dict["reason"] = reason
        if verification is not UNSET:
            field_dict["verification"] = verification
        if warnings is not UNSET:
            field_dict["warnings"] = warnings

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design_warning import DesignWarning # noqa: PLC0415
        from ..models.five_bar_joint import FiveBarJoint # noqa: PLC0415
        from ..models.verification import Verification # noqa: PLC0415
        d = dict(src_dict)
        feasible = d.pop("feasible")

        joints = []
        _joints = d.pop("joints")
        for joints_item_data in (_joints):
            joints_item = FiveBarJoint.from_dict(joints_item_data)



            joints.append(joints_item)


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


        def _parse_reason(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        reason = _parse_reason(d.pop("reason", UNSET))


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


        five_bar_result = cls(
            feasible=feasible,
            joints=joints,
            buildable=buildable,
            code=code,
            reason=reason,
            verification=verification,
            warnings=warnings,
        )

        return five_bar_result

