from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="Boundary")



@_attrs_define
class Boundary:
    """ The spring's extension at one angle of the range (the paper's theta_0 and x_0).

        Attributes:
            extension (float): Spring extension x at theta_deg [m], >= 0.
            theta_deg (float): Angle [deg].
     """

    extension: float
    theta_deg: float





    def to_dict(self) -> dict[str, Any]:
        extension = self.extension

        theta_deg = self.theta_deg


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "extension": extension,
            "theta_deg": theta_deg,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        extension = d.pop("extension")

        theta_deg = d.pop("theta_deg")

        boundary = cls(
            extension=extension,
            theta_deg=theta_deg,
        )

        return boundary

