from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.augmented_link import AugmentedLink
  from ..models.design_warning import DesignWarning
  from ..models.mass_substitution_result import MassSubstitutionResult
  from ..models.spherical_chain_result import SphericalChainResult
  from ..models.verification import Verification





T = TypeVar("T", bound="SphericalCompositionResult")



@_attrs_define
class SphericalCompositionResult:
    """ 
        Attributes:
            feasible (bool): True when the design meets the request.
            augmented (list[AugmentedLink] | Unset):
            buildable (bool | None | Unset): True when the design can be built as it stands: `feasible` (balanced and
                verified), a design rather than a listing, and no `blocking` warning. Every result a solver returns has it; null
                on a result nested in another (the outer result's verdict covers it) and on results stored before it was given.
            code (None | str | Unset): Machine-readable outcome, one of the family's documented codes (docs/conventions.md);
                null when the design is feasible and clean.
            energy (float | Unset): Constant total potential energy [J]. Default: 0.0.
            ground_mass (float | Unset): Point mass given to the ground [kg]. Default: 0.0.
            reason (None | str | Unset): Why not, when `feasible` is false.
            status (str | Unset): Short code of the outcome. Default: 'ok'.
            substitutions (list[MassSubstitutionResult] | Unset):
            units (list[SphericalChainResult] | Unset):
            verification (None | Unset | Verification): Independent check; absent only when there is no design.
            warnings (list[DesignWarning] | Unset): Numbers an engineer would question (a design can be feasible and
                warned).
     """

    feasible: bool
    augmented: list[AugmentedLink] | Unset = UNSET
    buildable: bool | None | Unset = UNSET
    code: None | str | Unset = UNSET
    energy: float | Unset = 0.0
    ground_mass: float | Unset = 0.0
    reason: None | str | Unset = UNSET
    status: str | Unset = 'ok'
    substitutions: list[MassSubstitutionResult] | Unset = UNSET
    units: list[SphericalChainResult] | Unset = UNSET
    verification: None | Unset | Verification = UNSET
    warnings: list[DesignWarning] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.augmented_link import AugmentedLink # noqa: PLC0415
        from ..models.design_warning import DesignWarning # noqa: PLC0415
        from ..models.mass_substitution_result import MassSubstitutionResult # noqa: PLC0415
        from ..models.spherical_chain_result import SphericalChainResult # noqa: PLC0415
        from ..models.verification import Verification # noqa: PLC0415
        feasible = self.feasible

        augmented: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.augmented, Unset):
            augmented = []
            for augmented_item_data in self.augmented:
                augmented_item = augmented_item_data.to_dict()
                augmented.append(augmented_item)



        buildable: bool | None | Unset
        if isinstance(self.buildable, Unset):
            buildable = UNSET
        else:
            buildable = self.buildable

        code: None | str | Unset
        if isinstance(self.code, Unset):
            code = UNSET
        else:
            code = self.code

        energy = self.energy

        ground_mass = self.ground_mass

        reason: None | str | Unset
        if isinstance(self.reason, Unset):
            reason = UNSET
        else:
            reason = self.reason

        status = self.status

        substitutions: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.substitutions, Unset):
            substitutions = []
            for substitutions_item_data in self.substitutions:
                substitutions_item = substitutions_item_data.to_dict()
                substitutions.append(substitutions_item)



        units: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.units, Unset):
            units = []
            for units_item_data in self.units:
                units_item = units_item_data.to_dict()
                units.append(units_item)



        verification: dict[str, Any] | None | Unset
        if isinstance(self.verification, Unset):
            verification = UNSET
        elif isinstance(self.verification, Verification):
            verification = self.verification.to_dict()
        else:
            verification = self.verification

        warnings: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.warnings, Unset):
            warnings = []
            for warnings_item_data in self.warnings:
                warnings_item = warnings_item_data.to_dict()
                warnings.append(warnings_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "feasible": feasible,
        })
        if augmented is not UNSET:
            field_dict["augmented"] = augmented
        if buildable is not UNSET:
            field_dict["buildable"] = buildable
        if code is not UNSET:
            field_dict["code"] = code
        if energy is not UNSET:
            field_dict["energy"] = energy
        if ground_mass is not UNSET:
            field_dict["ground_mass"] = ground_mass
        if reason is not UNSET:
            field_dict["reason"] = reason
        if status is not UNSET:
            field_dict["status"] = status
        if substitutions is not UNSET:
            field_dict["substitutions"] = substitutions
        if units is not UNSET:
            field_dict["units"] = units
        if verification is not UNSET:
            field_dict["verification"] = verification
        if warnings is not UNSET:
            field_dict["warnings"] = warnings

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.augmented_link import AugmentedLink # noqa: PLC0415
        from ..models.design_warning import DesignWarning # noqa: PLC0415
        from ..models.mass_substitution_result import MassSubstitutionResult # noqa: PLC0415
        from ..models.spherical_chain_result import SphericalChainResult # noqa: PLC0415
        from ..models.verification import Verification # noqa: PLC0415
        d = dict(src_dict)
        feasible = d.pop("feasible")

        _augmented = d.pop("augmented", UNSET)
        augmented: list[AugmentedLink] | Unset = UNSET
        if _augmented is not UNSET:
            augmented = []
            for augmented_item_data in _augmented:
                augmented_item = AugmentedLink.from_dict(augmented_item_data)



                augmented.append(augmented_item)


        def _parse_buildable(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        buildable = _parse_buildable(d.pop("buildable", UNSET))


        def _parse_code(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        code = _parse_code(d.pop("code", UNSET))


        energy = d.pop("energy", UNSET)

        ground_mass = d.pop("ground_mass", UNSET)

        def _parse_reason(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        reason = _parse_reason(d.pop("reason", UNSET))


        status = d.pop("status", UNSET)

        _substitutions = d.pop("substitutions", UNSET)
        substitutions: list[MassSubstitutionResult] | Unset = UNSET
        if _substitutions is not UNSET:
            substitutions = []
            for substitutions_item_data in _substitutions:
                substitutions_item = MassSubstitutionResult.from_dict(substitutions_item_data)



                substitutions.append(substitutions_item)


        _units = d.pop("units", UNSET)
        units: list[SphericalChainResult] | Unset = UNSET
        if _units is not UNSET:
            units = []
            for units_item_data in _units:
                units_item = SphericalChainResult.from_dict(units_item_data)



                units.append(units_item)


        def _parse_verification(data: object) -> None | Unset | Verification:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                verification_type_0 = Verification.from_dict(data)



                return verification_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | Verification, data)

        verification = _parse_verification(d.pop("verification", UNSET))


        _warnings = d.pop("warnings", UNSET)
        warnings: list[DesignWarning] | Unset = UNSET
        if _warnings is not UNSET:
            warnings = []
            for warnings_item_data in _warnings:
                warnings_item = DesignWarning.from_dict(warnings_item_data)



                warnings.append(warnings_item)


        spherical_composition_result = cls(
            feasible=feasible,
            augmented=augmented,
            buildable=buildable,
            code=code,
            energy=energy,
            ground_mass=ground_mass,
            reason=reason,
            status=status,
            substitutions=substitutions,
            units=units,
            verification=verification,
            warnings=warnings,
        )

        return spherical_composition_result

