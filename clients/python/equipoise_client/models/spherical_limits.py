from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="SphericalLimits")



@_attrs_define
class SphericalLimits:
    """ What a buildable chain design must respect; the defaults mean "buildable".

    ``base_reach`` bounds |H_i|, the base point's distance from O (default: twice the
    largest |P_i| plus 5 cm, the reach spring_fit accepts for attachments); a base point
    nanometres above O (a stiff spring, h = m g / k) or metres away (a soft one) is no
    bracket anyone builds.

        Attributes:
            attachment_reach (float | None | Unset): With rates chosen: the attachment B_i = lambda P_i on the line through
                O and the centre of mass is placed this far from O [m] (a link whose spring option gives an attachment keeps
                it); default none: at the centre of mass (eq. 12).
            base_height_min (float | Unset): Least height of a base point above O [m] (a spring end needs room); default 5
                mm. Default: 0.005.
            base_reach (float | None | Unset): Largest |H_i| [m]; default 2 max |P_i| + 0.05.
            force_max (float | None | Unset): Largest spring force over the workspace [N].
            rate_max (float | Unset): Stiffest k [N/m]. Default: 50000.0.
            rate_min (float | Unset): Softest k [N/m]. Default: 50.0.
     """

    attachment_reach: float | None | Unset = UNSET
    base_height_min: float | Unset = 0.005
    base_reach: float | None | Unset = UNSET
    force_max: float | None | Unset = UNSET
    rate_max: float | Unset = 50000.0
    rate_min: float | Unset = 50.0





    def to_dict(self) -> dict[str, Any]:
        attachment_reach: float | None | Unset
        if isinstance(self.attachment_reach, Unset):
            attachment_reach = UNSET
        else:
            attachment_reach = self.attachment_reach

        base_height_min = self.base_height_min

        base_reach: float | None | Unset
        if isinstance(self.base_reach, Unset):
            base_reach = UNSET
        else:
            base_reach = self.base_reach

        force_max: float | None | Unset
        if isinstance(self.force_max, Unset):
            force_max = UNSET
        else:
            force_max = self.force_max

        rate_max = self.rate_max

        rate_min = self.rate_min


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if attachment_reach is not UNSET:
            field_dict["attachment_reach"] = attachment_reach
        if base_height_min is not UNSET:
            field_dict["base_height_min"] = base_height_min
        if base_reach is not UNSET:
            field_dict["base_reach"] = base_reach
        if force_max is not UNSET:
            field_dict["force_max"] = force_max
        if rate_max is not UNSET:
            field_dict["rate_max"] = rate_max
        if rate_min is not UNSET:
            field_dict["rate_min"] = rate_min

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_attachment_reach(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        attachment_reach = _parse_attachment_reach(d.pop("attachment_reach", UNSET))


        base_height_min = d.pop("base_height_min", UNSET)

        def _parse_base_reach(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        base_reach = _parse_base_reach(d.pop("base_reach", UNSET))


        def _parse_force_max(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        force_max = _parse_force_max(d.pop("force_max", UNSET))


        rate_max = d.pop("rate_max", UNSET)

        rate_min = d.pop("rate_min", UNSET)

        spherical_limits = cls(
            attachment_reach=attachment_reach,
            base_height_min=base_height_min,
            base_reach=base_reach,
            force_max=force_max,
            rate_max=rate_max,
            rate_min=rate_min,
        )

        return spherical_limits

