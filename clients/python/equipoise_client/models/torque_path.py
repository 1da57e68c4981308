from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="TorquePath")



@_attrs_define
class TorquePath:
    """ Torques along a straight path from the workspace's lowest to highest corner.

        Attributes:
            gravity (list[list[float]]): Gravity torque per point and joint [N m].
            joint_deg (list[list[float]]): Joint angles per path point [deg].
            residual (list[list[float]]): Gravity + spring torque [N m].
            ideal_residual (list[list[float]] | None | Unset): Residual of the zero-free-length design, if any [N m].
     """

    gravity: list[list[float]]
    joint_deg: list[list[float]]
    residual: list[list[float]]
    ideal_residual: list[list[float]] | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        gravity = []
        for gravity_item_data in self.gravity:
            gravity_item = gravity_item_data


            gravity.append(gravity_item)



        joint_deg = []
        for joint_deg_item_data in self.joint_deg:
            joint_deg_item = joint_deg_item_data


            joint_deg.append(joint_deg_item)



        residual = []
        for residual_item_data in self.residual:
            residual_item = residual_item_data


            residual.append(residual_item)



        ideal_residual: list[list[float]] | None | Unset
        if isinstance(self.ideal_residual, Unset):
            ideal_residual = UNSET
        elif isinstance(self.ideal_residual, list):
            ideal_residual = []
            for ideal_residual_type_0_item_data in self.ideal_residual:
                ideal_residual_type_0_item = ideal_residual_type_0_item_data


                ideal_residual.append(ideal_residual_type_0_item)


        else:
            ideal_residual = self.ideal_residual


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "gravity": gravity,
            "joint_deg": joint_deg,
            "residual": residual,
        })
        if ideal_residual is not UNSET:
            field_dict["ideal_residual"] = ideal_residual

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        gravity = []
        _gravity = d.pop("gravity")
        for gravity_item_data in (_gravity):
            gravity_item = cast(list[float], gravity_item_data)

            gravity.append(gravity_item)


        joint_deg = []
        _joint_deg = d.pop("joint_deg")
        for joint_deg_item_data in (_joint_deg):
            joint_deg_item = cast(list[float], joint_deg_item_data)

            joint_deg.append(joint_deg_item)


        residual = []
        _residual = d.pop("residual")
        for residual_item_data in (_residual):
            residual_item = cast(list[float], residual_item_data)

            residual.append(residual_item)


        def _parse_ideal_residual(data: object) -> list[list[float]] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                ideal_residual_type_0 = []
                _ideal_residual_type_0 = data
                for ideal_residual_type_0_item_data in (_ideal_residual_type_0):
                    ideal_residual_type_0_item = cast(list[float], ideal_residual_type_0_item_data)

                    ideal_residual_type_0.append(ideal_residual_type_0_item)

                return ideal_residual_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[list[float]] | None | Unset, data)

        ideal_residual = _parse_ideal_residual(d.pop("ideal_residual", UNSET))


        torque_path = cls(
            gravity=gravity,
            joint_deg=joint_deg,
            residual=residual,
            ideal_residual=ideal_residual,
        )

        return torque_path

