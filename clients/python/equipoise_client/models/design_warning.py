from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.design_warning_severity import DesignWarningSeverity
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="DesignWarning")



@_attrs_define
class DesignWarning:
    """ A number an engineer would question, in a design that may still be feasible.

        Attributes:
            code (str): Short machine-readable code, e.g. `attachment_off_link`.
            message (str): What is questionable and why, in a sentence.
            limit (float | None | Unset): The threshold it passes (SI units).
            severity (DesignWarningSeverity | Unset): `blocking`: the design cannot be built as it stands, so the result is
                not `buildable`; `advice`: it can, but the number deserves a look. Each code has one severity
                (docs/conventions.md, "Warning codes"); a warning stored before severities were given reads as advice. Default:
                DesignWarningSeverity.ADVICE.
            value (float | None | Unset): The questioned value (SI units).
     """

    code: str
    message: str
    limit: float | None | Unset = UNSET
    severity: DesignWarningSeverity | Unset = DesignWarningSeverity.ADVICE
    value: float | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        code = self.code

        message = self.message

        limit: float | None | Unset
        if isinstance(self.limit, Unset):
            limit = UNSET
        else:
            limit = self.limit

        severity: str | Unset = UNSET
        if not isinstance(self.severity, Unset):
            severity = self.severity.value


        value: float | None | Unset
        if isinstance(self.value, Unset):
            value = UNSET
        else:
            value = self.value


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "code": code,
            "message": message,
        })
        if limit is not UNSET:
            field_dict["limit"] = limit
        if severity is not UNSET:
            field_dict["severity"] = severity
        if value is not UNSET:
            field_dict["value"] = value

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        code = d.pop("code")

        message = d.pop("message")

        def _parse_limit(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        limit = _parse_limit(d.pop("limit", UNSET))


        _severity = d.pop("severity", UNSET)
        severity: DesignWarningSeverity | Unset
        if isinstance(_severity,  Unset):
            severity = UNSET
        else:
            severity = DesignWarningSeverity(_severity)




        def _parse_value(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        value = _parse_value(d.pop("value", UNSET))


        design_warning = cls(
            code=code,
            message=message,
            limit=limit,
            severity=severity,
            value=value,
        )

        return design_warning

