from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="ResidualStats")



@_attrs_define
class ResidualStats:
    """ Residual joint torque over a set of postures.

        Attributes:
            gravity_max (float): Worst |unbalanced gravity joint torque| [N m].
            gravity_rms (float): RMS unbalanced gravity joint torque [N m].
            max_abs (float): Worst |residual joint torque| [N m].
            max_fraction (float): max_abs / gravity_max.
            postures (int): Number of postures.
            rms_abs (float): RMS residual joint torque [N m].
            rms_fraction (float): rms_abs / gravity_rms.
            rms_torque_reduction (float): 1 - rms_fraction.
            torque_reduction (float): 1 - max_fraction (papers' 'torque reduction').
     """

    gravity_max: float
    gravity_rms: float
    max_abs: float
    max_fraction: float
    postures: int
    rms_abs: float
    rms_fraction: float
    rms_torque_reduction: float
    torque_reduction: float





    def to_dict(self) -> dict[str, Any]:
        gravity_max = self.gravity_max

        gravity_rms = self.gravity_rms

        max_abs = self.max_abs

        max_fraction = self.max_fraction

        postures = self.postures

        rms_abs = self.rms_abs

        rms_fraction = self.rms_fraction

        rms_torque_reduction = self.rms_torque_reduction

        torque_reduction = self.torque_reduction


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "gravity_max": gravity_max,
            "gravity_rms": gravity_rms,
            "max_abs": max_abs,
            "max_fraction": max_fraction,
            "postures": postures,
            "rms_abs": rms_abs,
            "rms_fraction": rms_fraction,
            "rms_torque_reduction": rms_torque_reduction,
            "torque_reduction": torque_reduction,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        gravity_max = d.pop("gravity_max")

        gravity_rms = d.pop("gravity_rms")

        max_abs = d.pop("max_abs")

        max_fraction = d.pop("max_fraction")

        postures = d.pop("postures")

        rms_abs = d.pop("rms_abs")

        rms_fraction = d.pop("rms_fraction")

        rms_torque_reduction = d.pop("rms_torque_reduction")

        torque_reduction = d.pop("torque_reduction")

        residual_stats = cls(
            gravity_max=gravity_max,
            gravity_rms=gravity_rms,
            max_abs=max_abs,
            max_fraction=max_fraction,
            postures=postures,
            rms_abs=rms_abs,
            rms_fraction=rms_fraction,
            rms_torque_reduction=rms_torque_reduction,
            torque_reduction=torque_reduction,
        )

        return residual_stats

