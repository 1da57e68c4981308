from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import Literal, cast






T = TypeVar("T", bound="GravityTorque")



@_attrs_define
class GravityTorque:
    """ tau(theta) = ratio * m g l sin(theta + phase) [N m].

    ``ratio`` is the compensation ratio: 1 balances the mass exactly; 1.25 leaves the
    net lifting force of m g / 4 at the end of the arm that the paper gives as an
    example of a torque profile other than pure compensation (Sec. II.A).

        Attributes:
            length (float): Length [m], > 0.
            mass (float): Mass [kg], > 0.
            type_ (Literal['gravity']):
            phase_deg (float | Unset): Phase added to theta [deg], in [-360, 360]. Default: 0.0.
            ratio (float | Unset): Compensation ratio [-], in (0, 100]. Default: 1.0.
     """

    length: float
    mass: float
    type_: Literal['gravity']
    phase_deg: float | Unset = 0.0
    ratio: float | Unset = 1.0





    def to_dict(self) -> dict[str, Any]:
        length = self.length

        mass = self.mass

        type_ = self.type_

        phase_deg = self.phase_deg

        ratio = self.ratio


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "length": length,
            "mass": mass,
            "type": type_,
        })
        if phase_deg is not UNSET:
            field_dict["phase_deg"] = phase_deg
        if ratio is not UNSET:
            field_dict["ratio"] = ratio

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        length = d.pop("length")

        mass = d.pop("mass")

        type_ = cast(Literal['gravity'] , d.pop("type"))
        if type_ != 'gravity':
            raise ValueError(f"type must match const 'gravity', got '{type_}'")

        phase_deg = d.pop("phase_deg", UNSET)

        ratio = d.pop("ratio", UNSET)

        gravity_torque = cls(
            length=length,
            mass=mass,
            type_=type_,
            phase_deg=phase_deg,
            ratio=ratio,
        )

        return gravity_torque

