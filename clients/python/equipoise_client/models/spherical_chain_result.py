from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.design_warning import DesignWarning
  from ..models.spherical_build_sheet import SphericalBuildSheet
  from ..models.spherical_link_report import SphericalLinkReport
  from ..models.spherical_spring import SphericalSpring
  from ..models.verification import Verification





T = TypeVar("T", bound="SphericalChainResult")



@_attrs_define
class SphericalChainResult:
    """ Springs, unsprung links, constant energies and the verification.

        Attributes:
            feasible (bool): True when the design meets the request.
            build (None | SphericalBuildSheet | Unset): Each spring's ends in mm (link frame, and the base frame at a stated
                posture), length and force ranges, and how to make it real.
            buildable (bool | None | Unset): True when the design can be built as it stands: `feasible` (balanced and
                verified), a design rather than a listing, and no `blocking` warning. Every result a solver returns has it; null
                on a result nested in another (the outer result's verdict covers it) and on results stored before it was given.
            code (None | str | Unset): Machine-readable outcome, one of the family's documented codes (docs/conventions.md);
                null when the design is feasible and clean.
            energy (float | Unset): Constant total potential energy [J]. Default: 0.0.
            link_energies (list[float] | Unset): V_i per link [J].
            links (list[SphericalLinkReport] | Unset):
            max_joint_torque (float | Unset): Largest |joint torque| over the sampled postures [N m]. Default: 0.0.
            reason (None | str | Unset): Why not, when `feasible` is false.
            springs (list[SphericalSpring] | Unset):
            status (str | Unset): Short code of the outcome (see `reason`). Default: 'ok'.
            unsprung_links (list[int] | Unset): 1-based.
            verification (None | Unset | Verification): Independent check; absent only when there is no design.
            warnings (list[DesignWarning] | Unset): Numbers an engineer would question (a design can be feasible and
                warned).
     """

    feasible: bool
    build: None | SphericalBuildSheet | Unset = UNSET
    buildable: bool | None | Unset = UNSET
    code: None | str | Unset = UNSET
    energy: float | Unset = 0.0
    link_energies: list[float] | Unset = UNSET
    links: list[SphericalLinkReport] | Unset = UNSET
    max_joint_torque: float | Unset = 0.0
    reason: None | str | Unset = UNSET
    springs: list[SphericalSpring] | Unset = UNSET
    status: str | Unset = 'ok'
    unsprung_links: list[int] | Unset = UNSET
    verification: None | Unset | Verification = UNSET
    warnings: list[DesignWarning] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.design_warning import DesignWarning # noqa: PLC0415
        from ..models.spherical_build_sheet import SphericalBuildSheet # noqa: PLC0415
        from ..models.spherical_link_report import SphericalLinkReport # noqa: PLC0415
        from ..models.spherical_spring import SphericalSpring # noqa: PLC0415
        from ..models.verification import Verification # noqa: PLC0415
        feasible = self.feasible

        build: dict[str, Any] | None | Unset
        if isinstance(self.build, Unset):
            build = UNSET
        elif isinstance(self.build, SphericalBuildSheet):
            build = self.build.to_dict()
        else:
            build = self.build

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

        link_energies: list[float] | Unset = UNSET
        if not isinstance(self.link_energies, Unset):
            link_energies = self.link_energies



        links: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.links, Unset):
            links = []
            for links_item_data in self.links:
                links_item = links_item_data.to_dict()
                links.append(links_item)



        max_joint_torque = self.max_joint_torque

        reason: None | str | Unset
        if isinstance(self.reason, Unset):
            reason = UNSET
        else:
            reason = self.reason

        springs: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.springs, Unset):
            springs = []
            for springs_item_data in self.springs:
                springs_item = springs_item_data.to_dict()
                springs.append(springs_item)



        status = self.status

        unsprung_links: list[int] | Unset = UNSET
        if not isinstance(self.unsprung_links, Unset):
            unsprung_links = self.unsprung_links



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
        if build is not UNSET:
            field_dict["build"] = build
        if buildable is not UNSET:
            field_dict["buildable"] = buildable
        if code is not UNSET:
            field_dict["code"] = code
        if energy is not UNSET:
            field_dict["energy"] = energy
        if link_energies is not UNSET:
            field_dict["link_energies"] = link_energies
        if links is not UNSET:
            field_dict["links"] = links
        if max_joint_torque is not UNSET:
            field_dict["max_joint_torque"] = max_joint_torque
        if reason is not UNSET:
            field_dict["reason"] = reason
        if springs is not UNSET:
            field_dict["springs"] = springs
        if status is not UNSET:
            field_dict["status"] = status
        if unsprung_links is not UNSET:
            field_dict["unsprung_links"] = unsprung_links
        if verification is not UNSET:
            field_dict["verification"] = verification
        if warnings is not UNSET:
            field_dict["warnings"] = warnings

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design_warning import DesignWarning # noqa: PLC0415
        from ..models.spherical_build_sheet import SphericalBuildSheet # noqa: PLC0415
        from ..models.spherical_link_report import SphericalLinkReport # noqa: PLC0415
        from ..models.spherical_spring import SphericalSpring # noqa: PLC0415
        from ..models.verification import Verification # noqa: PLC0415
        d = dict(src_dict)
        feasible = d.pop("feasible")

        def _parse_build(data: object) -> None | SphericalBuildSheet | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                build_type_0 = SphericalBuildSheet.from_dict(data)



                return build_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SphericalBuildSheet | Unset, data)

        build = _parse_build(d.pop("build", UNSET))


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

        link_energies = cast(list[float], d.pop("link_energies", UNSET))


        _links = d.pop("links", UNSET)
        links: list[SphericalLinkReport] | Unset = UNSET
        if _links is not UNSET:
            links = []
            for links_item_data in _links:
                links_item = SphericalLinkReport.from_dict(links_item_data)



                links.append(links_item)


        max_joint_torque = d.pop("max_joint_torque", UNSET)

        def _parse_reason(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        reason = _parse_reason(d.pop("reason", UNSET))


        _springs = d.pop("springs", UNSET)
        springs: list[SphericalSpring] | Unset = UNSET
        if _springs is not UNSET:
            springs = []
            for springs_item_data in _springs:
                springs_item = SphericalSpring.from_dict(springs_item_data)



                springs.append(springs_item)


        status = d.pop("status", UNSET)

        unsprung_links = cast(list[int], d.pop("unsprung_links", UNSET))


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


        spherical_chain_result = cls(
            feasible=feasible,
            build=build,
            buildable=buildable,
            code=code,
            energy=energy,
            link_energies=link_energies,
            links=links,
            max_joint_torque=max_joint_torque,
            reason=reason,
            springs=springs,
            status=status,
            unsprung_links=unsprung_links,
            verification=verification,
            warnings=warnings,
        )

        return spherical_chain_result

