from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.planar_limits_objective import PlanarLimitsObjective
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.attachment_region import AttachmentRegion





T = TypeVar("T", bound="PlanarLimits")



@_attrs_define
class PlanarLimits:
    """ What a buildable design must respect; the defaults mean "buildable".

    Default regions: on each moving link, from ``behind_joint`` of its length behind its
    proximal joint (a counter-lever) to its distal joint, at most ``bracket`` off its line;
    on the ground, within ``ground_reach`` (default: the longest link) of J12 along
    and across q_1. ``regions`` replaces the default of the links it names.

        Attributes:
            behind_joint (float | Unset): Default tail behind a link's proximal joint, a fraction of its length. Default:
                0.5.
            bracket (float | Unset): Default lateral offset allowed on a link [m]. Default: 0.05.
            force_max (float | None | Unset): Largest spring force over the workspace [N].
            ground_reach (float | None | Unset): Default ground region half-width [m]; default: longest link.
            length_min (float | None | Unset): Shortest spring length over the workspace [m].
            objective (PlanarLimitsObjective | Unset): What the chosen rates minimize: the largest spring force, the stored
                (pretensile, eq. 31) energy, or (search) the spring count, then the largest force. Default:
                PlanarLimitsObjective.MAX_FORCE.
            rate_max (float | Unset): Stiffest rate [N/m]. Default: 50000.0.
            rate_min (float | Unset): Softest rate [N/m]. Default: 50.0.
            regions (list[AttachmentRegion] | Unset): Per-link regions (override).
     """

    behind_joint: float | Unset = 0.5
    bracket: float | Unset = 0.05
    force_max: float | None | Unset = UNSET
    ground_reach: float | None | Unset = UNSET
    length_min: float | None | Unset = UNSET
    objective: PlanarLimitsObjective | Unset = PlanarLimitsObjective.MAX_FORCE
    rate_max: float | Unset = 50000.0
    rate_min: float | Unset = 50.0
    regions: list[AttachmentRegion] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.attachment_region import AttachmentRegion # noqa: PLC0415
        behind_joint = self.behind_joint

        bracket = self.bracket

        force_max: float | None | Unset
        if isinstance(self.force_max, Unset):
            force_max = UNSET
        else:
            force_max = self.force_max

        ground_reach: float | None | Unset
        if isinstance(self.ground_reach, Unset):
            ground_reach = UNSET
        else:
            ground_reach = self.ground_reach

        length_min: float | None | Unset
        if isinstance(self.length_min, Unset):
            length_min = UNSET
        else:
            length_min = self.length_min

        objective: str | Unset = UNSET
        if not isinstance(self.objective, Unset):
            objective = self.objective.value


        rate_max = self.rate_max

        rate_min = self.rate_min

        regions: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.regions, Unset):
            regions = []
            for regions_item_data in self.regions:
                regions_item = regions_item_data.to_dict()
                regions.append(regions_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if behind_joint is not UNSET:
            field_dict["behind_joint"] = behind_joint
        if bracket is not UNSET:
            field_dict["bracket"] = bracket
        if force_max is not UNSET:
            field_dict["force_max"] = force_max
        if ground_reach is not UNSET:
            field_dict["ground_reach"] = ground_reach
        if length_min is not UNSET:
            field_dict["length_min"] = length_min
        if objective is not UNSET:
            field_dict["objective"] = objective
        if rate_max is not UNSET:
            field_dict["rate_max"] = rate_max
        if rate_min is not UNSET:
            field_dict["rate_min"] = rate_min
        if regions is not UNSET:
            field_dict["regions"] = regions

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.attachment_region import AttachmentRegion # noqa: PLC0415
        d = dict(src_dict)
        behind_joint = d.pop("behind_joint", UNSET)

        bracket = d.pop("bracket", UNSET)

        def _parse_force_max(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        force_max = _parse_force_max(d.pop("force_max", UNSET))


        def _parse_ground_reach(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        ground_reach = _parse_ground_reach(d.pop("ground_reach", UNSET))


        def _parse_length_min(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        length_min = _parse_length_min(d.pop("length_min", UNSET))


        _objective = d.pop("objective", UNSET)
        objective: PlanarLimitsObjective | Unset
        if isinstance(_objective,  Unset):
            objective = UNSET
        else:
            objective = PlanarLimitsObjective(_objective)




        rate_max = d.pop("rate_max", UNSET)

        rate_min = d.pop("rate_min", UNSET)

        _regions = d.pop("regions", UNSET)
        regions: list[AttachmentRegion] | Unset = UNSET
        if _regions is not UNSET:
            regions = []
            for regions_item_data in _regions:
                regions_item = AttachmentRegion.from_dict(regions_item_data)



                regions.append(regions_item)


        planar_limits = cls(
            behind_joint=behind_joint,
            bracket=bracket,
            force_max=force_max,
            ground_reach=ground_reach,
            length_min=length_min,
            objective=objective,
            rate_max=rate_max,
            rate_min=rate_min,
            regions=regions,
        )

        return planar_limits

