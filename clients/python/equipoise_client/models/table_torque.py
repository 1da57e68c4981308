from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast
from typing import Literal, cast






T = TypeVar("T", bound="TableTorque")



@_attrs_define
class TableTorque:
    """ tau(theta) from a table, interpolated by a C2 cubic spline (not-a-knot ends).

        Attributes:
            theta_deg (list[float]): Arm angles [deg], strictly increasing, 4 to 2000 rows.
            torque (list[float]): Desired torque at each angle [N m] (positive turns the arm clockwise).
            type_ (Literal['table']):
     """

    theta_deg: list[float]
    torque: list[float]
    type_: Literal['table']





    def to_dict(self) -> dict[str, Any]:
        theta_deg = self.theta_deg



        torque = self.torque



        type_ = self.type_


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "theta_deg": theta_deg,
            "torque": torque,
            "type": type_,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        theta_deg = cast(list[float], d.pop("theta_deg"))


        torque = cast(list[float], d.pop("torque"))


        type_ = cast(Literal['table'] , d.pop("type"))
        if type_ != 'table':
            raise ValueError(f"type must match const 'table', got '{type_}'")

        table_torque = cls(
            theta_deg=theta_deg,
            torque=torque,
            type_=type_,
        )

        return table_torque

