from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.mass_substitution_problem_axes import MassSubstitutionProblemAxes
from ..types import UNSET, Unset
from typing import cast
from typing import Literal, cast






T = TypeVar("T", bound="MassSubstitutionProblem")



@_attrs_define
class MassSubstitutionProblem:
    """ Two point masses on the joint axes of an RR link (eqs. 19-27); see the frame above.

        Attributes:
            axes (MassSubstitutionProblemAxes): How the joint axes R_i and R_{i+1} of the link lie.
            com (list[float]): Centre of mass {a_i, b_i, c_i} in the link frame [m].
            mass (float): m_i [kg], > 0, <= 1e6.
            type_ (Literal['mass_substitution']):
            angle_deg (float | None | Unset): alpha [deg], |.| <= 3600: angle from R_i to R_{i+1} about x_i (intersecting
                and skew axes only).
            t0 (float | None | Unset): t0 [m], > 0: distance between the axes (parallel and skew axes only).
            t2 (float | None | Unset): t2 [m], |.| <= 1000: where point 2 sits along R_{i+1} (parallel and intersecting
                axes; for skew axes eq. 27 fixes it).
     """

    axes: MassSubstitutionProblemAxes
    com: list[float]
    mass: float
    type_: Literal['mass_substitution']
    angle_deg: float | None | Unset = UNSET
    t0: float | None | Unset = UNSET
    t2: float | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        axes = self.axes.value

        com = self.com



        mass = self.mass

        type_ = self.type_

        angle_deg: float | None | Unset
        if isinstance(self.angle_deg, Unset):
            angle_deg = UNSET
        else:
            angle_deg = self.angle_deg

        t0: float | None | Unset
        if isinstance(self.t0, Unset):
            t0 = UNSET
        else:
            t0 = self.t0

        t2: float | None | Unset
        if isinstance(self.t2, Unset):
            t2 = UNSET
        else:
            t2 = self.t2


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "axes": axes,
            "com": com,
            "mass": mass,
            "type": type_,
        })
        if angle_deg is not UNSET:
            field_dict["angle_deg"] = angle_deg
        if t0 is not UNSET:
            field_dict["t0"] = t0
        if t2 is not UNSET:
            field_dict["t2"] = t2

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        axes = MassSubstitutionProblemAxes(d.pop("axes"))




        com = cast(list[float], d.pop("com"))


        mass = d.pop("mass")

        type_ = cast(Literal['mass_substitution'] , d.pop("type"))
        if type_ != 'mass_substitution':
            raise ValueError(f"type must match const 'mass_substitution', got '{type_}'")

        def _parse_angle_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        angle_deg = _parse_angle_deg(d.pop("angle_deg", UNSET))


        def _parse_t0(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        t0 = _parse_t0(d.pop("t0", UNSET))


        def _parse_t2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        t2 = _parse_t2(d.pop("t2", UNSET))


        mass_substitution_problem = cls(
            axes=axes,
            com=com,
            mass=mass,
            type_=type_,
            angle_deg=angle_deg,
            t0=t0,
            t2=t2,
        )

        return mass_substitution_problem

