from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.failure_side import FailureSide






T = TypeVar("T", bound="Failure")



@_attrs_define
class Failure:
    """ The first condition that fails, and where.

        Attributes:
            condition (str): Short code, a key of solvers.pulley.REASONS.
            side (FailureSide): Which end of the range it limits.
            theta_deg (float): Angle where it fails [deg].
     """

    condition: str
    side: FailureSide
    theta_deg: float





    def to_dict(self) -> dict[str, Any]:
        condition = self.condition

        side = self.side.value

        theta_deg = self.theta_deg


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "condition": condition,
            "side": side,
            "theta_deg": theta_deg,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        condition = d.pop("condition")

        side = FailureSide(d.pop("side"))




        theta_deg = d.pop("theta_deg")

        failure = cls(
            condition=condition,
            side=side,
            theta_deg=theta_deg,
        )

        return failure

