from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset







T = TypeVar("T", bound="Robustness")



@_attrs_define
class Robustness:
    """ Worst residual torque when rate and initial tension are off by their tolerances.

        Attributes:
            method (str): How it was computed.
            rate_tolerance (float): Relative rate tolerance [-].
            tension_tolerance (float): Relative initial-tension tolerance [-].
            worst_residual (float): The same, as a fraction of max |tau|.
            worst_residual_abs (float): Worst over the four corners [N m].
     """

    method: str
    rate_tolerance: float
    tension_tolerance: float
    worst_residual: float
    worst_residual_abs: float





    def to_dict(self) -> dict[str, Any]:
        method = self.method

        rate_tolerance = self.rate_tolerance

        tension_tolerance = self.tension_tolerance

        worst_residual = self.worst_residual

        worst_residual_abs = self.worst_residual_abs


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "method": method,
            "rate_tolerance": rate_tolerance,
            "tension_tolerance": tension_tolerance,
            "worst_residual": worst_residual,
            "worst_residual_abs": worst_residual_abs,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        method = d.pop("method")

        rate_tolerance = d.pop("rate_tolerance")

        tension_tolerance = d.pop("tension_tolerance")

        worst_residual = d.pop("worst_residual")

        worst_residual_abs = d.pop("worst_residual_abs")

        robustness = cls(
            method=method,
            rate_tolerance=rate_tolerance,
            tension_tolerance=tension_tolerance,
            worst_residual=worst_residual,
            worst_residual_abs=worst_residual_abs,
        )

        return robustness

