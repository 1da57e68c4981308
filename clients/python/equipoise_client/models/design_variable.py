from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.design_variable_role import DesignVariableRole
from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="DesignVariable")



@_attrs_define
class DesignVariable:
    """ A quantity of the design and whether it changes the compensated range.

        Attributes:
            name (str): The quantity.
            role (DesignVariableRole): 'matters': changes the compensated range and was searched; 'free': only moves the
                profile (used for clearance); 'given': fixed by the request.
            why (str): Why, from the synthesis' equations.
            unit (None | str | Unset): Unit of value.
            value (float | None | str | Unset): Its value in the design.
     """

    name: str
    role: DesignVariableRole
    why: str
    unit: None | str | Unset = UNSET
    value: float | None | str | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        name = self.name

        role = self.role.value

        why = self.why

        unit: None | str | Unset
        if isinstance(self.unit, Unset):
            unit = UNSET
        else:
            unit = self.unit

        value: float | None | str | Unset
        if isinstance(self.value, Unset):
            value = UNSET
        else:
            value = self.value


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "name": name,
            "role": role,
            "why": why,
        })
        if unit is not UNSET:
            field_dict["unit"] = unit
        if value is not UNSET:
            field_dict["value"] = value

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        name = d.pop("name")

        role = DesignVariableRole(d.pop("role"))




        why = d.pop("why")

        def _parse_unit(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        unit = _parse_unit(d.pop("unit", UNSET))


        def _parse_value(data: object) -> float | None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | str | Unset, data)

        value = _parse_value(d.pop("value", UNSET))


        design_variable = cls(
            name=name,
            role=role,
            why=why,
            unit=unit,
            value=value,
        )

        return design_variable

