from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="SearchReport")



@_attrs_define
class SearchReport:
    """ What the outer search did.

        Attributes:
            enabled (bool):
            evaluations (int): Linear programs solved.
            message (str):
            objective (float | None): Search objective at the best point found.
            start_objective (float | None): Search objective at the start [N m, or N/m for min_stiffness]; where the length
                constraints fail it includes their price (10^6 x the gravity torque per metre).
     """

    enabled: bool
    evaluations: int
    message: str
    objective: float | None
    start_objective: float | None





    def to_dict(self) -> dict[str, Any]:
        enabled = self.enabled

        evaluations = self.evaluations

        message = self.message

        objective: float | None
        objective = self.objective

        start_objective: float | None
        start_objective = self.start_objective


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "enabled": enabled,
            "evaluations": evaluations,
            "message": message,
            "objective": objective,
            "start_objective": start_objective,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        enabled = d.pop("enabled")

        evaluations = d.pop("evaluations")

        message = d.pop("message")

        def _parse_objective(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        objective = _parse_objective(d.pop("objective"))


        def _parse_start_objective(data: object) -> float | None:
            if data is None:
                return data
            return cast(float | None, data)

        start_objective = _parse_start_objective(d.pop("start_objective"))


        search_report = cls(
            enabled=enabled,
            evaluations=evaluations,
            message=message,
            objective=objective,
            start_objective=start_objective,
        )

        return search_report

