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
  from ..models.planar_configuration import PlanarConfiguration
  from ..models.planar_topology_result_robustness_counts import PlanarTopologyResultRobustnessCounts
  from ..models.verification import Verification





T = TypeVar("T", bound="PlanarTopologyResult")



@_attrs_define
class PlanarTopologyResult:
    """ N* and the page of admissible configuration matrices, ranked by R.

        Attributes:
            count (int): Configurations on this page.
            feasible (bool): True when the design meets the request.
            minimum_springs (int): N* (eq. 19).
            total (int | None): All admissible matrices; null when too many to list (n = 10).
            buildable (bool | None | Unset): True when the design can be built as it stands: `feasible` (balanced and
                verified), a design rather than a listing, and no `blocking` warning. Every result a solver returns has it; null
                on a result nested in another (the outer result's verdict covers it) and on results stored before it was given.
            code (None | str | Unset): Machine-readable outcome, one of the family's documented codes (docs/conventions.md);
                null when the design is feasible and clean.
            configurations (list[PlanarConfiguration] | Unset):
            next_offset (int | None | Unset): Offset of the next page.
            offset (int | Unset):  Default: 0.
            reason (None | str | Unset): Why not, when `feasible` is false.
            remark (None | str | Unset): What the paper's count does not say, where it matters.
            robustness_counts (PlanarTopologyResultRobustnessCounts | Unset): R -> number of admissible matrices.
            verification (None | Unset | Verification): Independent check; absent only when there is no design.
            warnings (list[DesignWarning] | Unset): Numbers an engineer would question (a design can be feasible and
                warned).
     """

    count: int
    feasible: bool
    minimum_springs: int
    total: int | None
    buildable: bool | None | Unset = UNSET
    code: None | str | Unset = UNSET
    configurations: list[PlanarConfiguration] | Unset = UNSET
    next_offset: int | None | Unset = UNSET
    offset: int | Unset = 0
    reason: None | str | Unset = UNSET
    remark: None | str | Unset = UNSET
    robustness_counts: PlanarTopologyResultRobustnessCounts | Unset = UNSET
    verification: None | Unset | Verification = UNSET
    warnings: list[DesignWarning] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.design_warning import DesignWarning # noqa: PLC0415
        from ..models.planar_configuration import PlanarConfiguration # noqa: PLC0415
        from ..models.planar_topology_result_robustness_counts import PlanarTopologyResultRobustnessCounts # noqa: PLC0415
        from ..models.verification import Verification # noqa: PLC0415
        count = self.count

        feasible = self.feasible

        minimum_springs = self.minimum_springs

        total: int | None
        total = self.total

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

        configurations: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.configurations, Unset):
            configurations = []
            for configurations_item_data in self.configurations:
                configurations_item = configurations_item_data.to_dict()
                configurations.append(configurations_item)



        next_offset: int | None | Unset
        if isinstance(self.next_offset, Unset):
            next_offset = UNSET
        else:
            next_offset = self.next_offset

        offset = self.offset

        reason: None | str | Unset
        if isinstance(self.reason, Unset):
            reason = UNSET
        else:
            reason = self.reason

        remark: None | str | Unset
        if isinstance(self.remark, Unset):
            remark = UNSET
        else:
            remark = self.remark

        robustness_counts: dict[str, Any] | Unset = UNSET
        if not isinstance(self.robustness_counts, Unset):
            robustness_counts = self.robustness_counts.to_dict()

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
            "count": count,
            "feasible": feasible,
            "minimum_springs": minimum_springs,
            "total": total,
        })
        if buildable is not UNSET:
            field_dict["buildable"] = buildable
        if code is not UNSET:
            field_dict["code"] = code
        if configurations is not UNSET:
            field_dict["configurations"] = configurations
        if next_offset is not UNSET:
            field_dict["next_offset"] = next_offset
        if offset is not UNSET:
            field_dict["offset"] = offset
        if reason is not UNSET:
            field_dict["reason"] = reason
        if remark is not UNSET:
            field_dict["remark"] = remark
        if robustness_counts is not UNSET:
            field_dict["robustness_counts"] = robustness_counts
        if verification is not UNSET:
            field_dict["verification"] = verification
        if warnings is not UNSET:
            field_dict["warnings"] = warnings

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.design_warning import DesignWarning # noqa: PLC0415
        from ..models.planar_configuration import PlanarConfiguration # noqa: PLC0415
        from ..models.planar_topology_result_robustness_counts import PlanarTopologyResultRobustnessCounts # noqa: PLC0415
        from ..models.verification import Verification # noqa: PLC0415
        d = dict(src_dict)
        count = d.pop("count")

        feasible = d.pop("feasible")

        minimum_springs = d.pop("minimum_springs")

        def _parse_total(data: object) -> int | None:
            if data is None:
                return data
            return cast(int | None, data)

        total = _parse_total(d.pop("total"))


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


        _configurations = d.pop("configurations", UNSET)
        configurations: list[PlanarConfiguration] | Unset = UNSET
        if _configurations is not UNSET:
            configurations = []
            for configurations_item_data in _configurations:
                configurations_item = PlanarConfiguration.from_dict(configurations_item_data)



                configurations.append(configurations_item)


        def _parse_next_offset(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        next_offset = _parse_next_offset(d.pop("next_offset", UNSET))


        offset = d.pop("offset", UNSET)

        def _parse_reason(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        reason = _parse_reason(d.pop("reason", UNSET))


        def _parse_remark(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        remark = _parse_remark(d.pop("remark", UNSET))


        _robustness_counts = d.pop("robustness_counts", UNSET)
        robustness_counts: PlanarTopologyResultRobustnessCounts | Unset
        if isinstance(_robustness_counts,  Unset):
            robustness_counts = UNSET
        else:
            robustness_counts = PlanarTopologyResultRobustnessCounts.from_dict(_robustness_counts)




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


        planar_topology_result = cls(
            count=count,
            feasible=feasible,
            minimum_springs=minimum_springs,
            total=total,
            buildable=buildable,
            code=code,
            configurations=configurations,
            next_offset=next_offset,
            offset=offset,
            reason=reason,
            remark=remark,
            robustness_counts=robustness_counts,
            verification=verification,
            warnings=warnings,
        )

        return planar_topology_result

