from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="JointRange")



@_attrs_define
class JointRange:
    """ The range one joint sweeps.

        Attributes:
            max_deg (float): Highest joint angle [deg], >= min_deg.
            min_deg (float): Lowest joint angle [deg].
     """

    max_deg: float
    min_deg: float





    def to_dict(self) -> dict[str, Any]:
        max_deg = self.max_deg

        min_deg = self.min_deg


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "max_deg": max_deg,
            "min_deg": min_deg,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        max_deg = d.pop("max_deg")

        min_deg = d.pop("min_deg")

        joint_range = cls(
            max_deg=max_deg,
            min_deg=min_deg,
        )

        return joint_range

