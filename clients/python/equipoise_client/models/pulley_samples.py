from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="PulleySamples")



@_attrs_define
class PulleySamples:
    """ Parallel arrays along the designed range.

        Attributes:
            extension (list[float]): Spring extension x [m].
            force (list[float]): Cable force, all springs together [N].
            moment_arm (list[float]): Distance r from O to the cable line [m].
            theta_deg (list[float]): Arm angle [deg].
            torque (list[float]): Desired torque tau [N m].
     """

    extension: list[float]
    force: list[float]
    moment_arm: list[float]
    theta_deg: list[float]
    torque: list[float]





    def to_dict(self) -> dict[str, Any]:
        extension = self.extension



        force = self.force



        moment_arm = self.moment_arm



        theta_deg = self.theta_deg



        torque = self.torque




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "extension": extension,
            "force": force,
            "moment_arm": moment_arm,
            "theta_deg": theta_deg,
            "torque": torque,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        extension = cast(list[float], d.pop("extension"))


        force = cast(list[float], d.pop("force"))


        moment_arm = cast(list[float], d.pop("moment_arm"))


        theta_deg = cast(list[float], d.pop("theta_deg"))


        torque = cast(list[float], d.pop("torque"))


        pulley_samples = cls(
            extension=extension,
            force=force,
            moment_arm=moment_arm,
            theta_deg=theta_deg,
            torque=torque,
        )

        return pulley_samples

