from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="Verification")



@_attrs_define
class Verification:
    """ How far the design is from balance, computed by a route independent of the synthesis.

    Residuals are dimensionless: the residual joint torque divided by ``scale``
    (what ``relative_to`` names, in ``unit``). ``passed`` is ``max_residual <= tolerance``
    (and, where an energy is checked, the energy spread within its tolerance).

        Attributes:
            max_residual (float): Largest residual, as a fraction of `scale`.
            max_residual_abs (float): Largest residual, in `unit`.
            method (str): The independent route used, in a sentence.
            passed (bool):
            relative_to (str): What the residuals are fractions of.
            rms_residual (float): RMS residual, as a fraction of `scale`.
            samples (int): Number of postures or angles checked.
            scale (float): The value the residuals are divided by, in `unit`.
            tolerance (float): Largest `max_residual` accepted as balanced.
            energy_spread (float | None | Unset): max - min of the total potential energy over the samples [J].
            unit (str | Unset): Unit of `scale`. Default: 'N m'.
     """

    max_residual: float
    max_residual_abs: float
    method: str
    passed: bool
    relative_to: str
    rms_residual: float
    samples: int
    scale: float
    tolerance: float
    energy_spread: float | None | Unset = UNSET
    unit: str | Unset = 'N m'





    def to_dict(self) -> dict[str, Any]:
        max_residual = self.max_residual

        max_residual_abs = self.max_residual_abs

        method = self.method

        passed = self.passed

        relative_to = self.relative_to

        rms_residual = self.rms_residual

        samples = self.samples

        scale = self.scale

        tolerance = self.tolerance

        energy_spread: float | None | Unset
        if isinstance(self.energy_spread, Unset):
            energy_spread = UNSET
        else:
            energy_spread = self.energy_spread

        unit = self.unit


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "max_residual": max_residual,
            "max_residual_abs": max_residual_abs,
            "method": method,
            "passed": passed,
            "relative_to": relative_to,
            "rms_residual": rms_residual,
            "samples": samples,
            "scale": scale,
            "tolerance": tolerance,
        })
        if energy_spread is not UNSET:
            field_dict["energy_spread"] = energy_spread
        if unit is not UNSET:
            field_dict["unit"] = unit

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        max_residual = d.pop("max_residual")

        max_residual_abs = d.pop("max_residual_abs")

        method = d.pop("method")

        passed = d.pop("passed")

        relative_to = d.pop("relative_to")

        rms_residual = d.pop("rms_residual")

        samples = d.pop("samples")

        scale = d.pop("scale")

        tolerance = d.pop("tolerance")

        def _parse_energy_spread(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        energy_spread = _parse_energy_spread(d.pop("energy_spread", UNSET))


        unit = d.pop("unit", UNSET)

        verification = cls(
            max_residual=max_residual,
            max_residual_abs=max_residual_abs,
            method=method,
            passed=passed,
            relative_to=relative_to,
            rms_residual=rms_residual,
            samples=samples,
            scale=scale,
            tolerance=tolerance,
            energy_spread=energy_spread,
            unit=unit,
        )

        return verification

