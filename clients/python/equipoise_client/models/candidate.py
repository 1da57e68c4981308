from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Candidate")



@_attrs_define
class Candidate:
    """ One spring and parallel count, how it fares, and why it fails when it does.

        Attributes:
            feasible (bool): Whether it meets the requirement (on the search grid).
            part_number (str): The catalogue's part number.
            springs_in_parallel (int): Identical springs acting together [-].
            anchor_distance (float | None | Unset): [m]
            condition (None | str | Unset): Short code of the failure.
            example (bool | Unset): An invented example spring. Default: False.
            largest_radius (float | None | Unset): [m]
            objective_value (float | None | Unset): Its value of the objective (see objective_unit).
            peak_energy (float | None | Unset): Peak stored energy [J].
            range_deg (list[float] | None | Unset): Range reached [deg].
            reason (None | str | Unset): Why not, with the angle.
            worst_residual (float | None | Unset): Worst residual under the tolerances [N m] (first-order).
     """

    feasible: bool
    part_number: str
    springs_in_parallel: int
    anchor_distance: float | None | Unset = UNSET
    condition: None | str | Unset = UNSET
    example: bool | Unset = False
    largest_radius: float | None | Unset = UNSET
    objective_value: float | None | Unset = UNSET
    peak_energy: float | None | Unset = UNSET
    range_deg: list[float] | None | Unset = UNSET
    reason: None | str | Unset = UNSET
    worst_residual: float | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        feasible = self.feasible

        part_number = self.part_number

        springs_in_parallel = self.springs_in_parallel

        anchor_distance: float | None | Unset
        if isinstance(self.anchor_distance, Unset):
            anchor_distance = UNSET
        else:
            anchor_distance = self.anchor_distance

        condition: None | str | Unset
        if isinstance(self.condition, Unset):
            condition = UNSET
        else:
            condition = self.condition

        example = self.example

        largest_radius: float | None | Unset
        if isinstance(self.largest_radius, Unset):
            largest_radius = UNSET
        else:
            largest_radius = self.largest_radius

        objective_value: float | None | Unset
        if isinstance(self.objective_value, Unset):
            objective_value = UNSET
        else:
            objective_value = self.objective_value

        peak_energy: float | None | Unset
        if isinstance(self.peak_energy, Unset):
            peak_energy = UNSET
        else:
            peak_energy = self.peak_energy

        range_deg: list[float] | None | Unset
        if isinstance(self.range_deg, Unset):
            range_deg = UNSET
        elif isinstance(self.range_deg, list):
            range_deg = self.range_deg


        else:
            range_deg = self.range_deg

        reason: None | str | Unset
        if isinstance(self.reason, Unset):
            reason = UNSET
        else:
            reason = self.reason

        worst_residual: float | None | Unset
        if isinstance(self.worst_residual, Unset):
            worst_residual = UNSET
        else:
            worst_residual = self.worst_residual


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "feasible": feasible,
            "part_number": part_number,
            "springs_in_parallel": springs_in_parallel,
        })
        if anchor_distance is not UNSET:
            field_dict["anchor_distance"] = anchor_distance
        if condition is not UNSET:
            field_dict["condition"] = condition
        if example is not UNSET:
            field_dict["example"] = example
        if largest_radius is not UNSET:
            field_dict["largest_radius"] = largest_radius
        if objective_value is not UNSET:
            field_dict["objective_value"] = objective_value
        if peak_energy is not UNSET:
            field_dict["peak_energy"] = peak_energy
        if range_deg is not UNSET:
            field_dict["range_deg"] = range_deg
        if reason is not UNSET:
            field_dict["reason"] = reason
        if worst_residual is not UNSET:
            field_dict["worst_residual"] = worst_residual

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        feasible = d.pop("feasible")

        part_number = d.pop("part_number")

        springs_in_parallel = d.pop("springs_in_parallel")

        def _parse_anchor_distance(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        anchor_distance = _parse_anchor_distance(d.pop("anchor_distance", UNSET))


        def _parse_condition(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        condition = _parse_condition(d.pop("condition", UNSET))


        example = d.pop("example", UNSET)

        def _parse_largest_radius(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        largest_radius = _parse_largest_radius(d.pop("largest_radius", UNSET))


        def _parse_objective_value(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        objective_value = _parse_objective_value(d.pop("objective_value", UNSET))


        def _parse_peak_energy(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        peak_energy = _parse_peak_energy(d.pop("peak_energy", UNSET))


        def _parse_range_deg(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                range_deg_type_0 = cast(list[float], data)

                return range_deg_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        range_deg = _parse_range_deg(d.pop("range_deg", UNSET))


        def _parse_reason(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        reason = _parse_reason(d.pop("reason", UNSET))


        def _parse_worst_residual(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        worst_residual = _parse_worst_residual(d.pop("worst_residual", UNSET))


        candidate = cls(
            feasible=feasible,
            part_number=part_number,
            springs_in_parallel=springs_in_parallel,
            anchor_distance=anchor_distance,
            condition=condition,
            example=example,
            largest_radius=largest_radius,
            objective_value=objective_value,
            peak_energy=peak_energy,
            range_deg=range_deg,
            reason=reason,
            worst_residual=worst_residual,
        )

        return candidate

