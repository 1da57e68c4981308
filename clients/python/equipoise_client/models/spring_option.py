from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="SpringOption")



@_attrs_define
class SpringOption:
    """ Where the spring of one link goes, when not at the default (the paper's Appendix B).

    The default is the paper's design: attachment at the centre of mass, base point
    H_i = (0, 0, m_i g / k_i) right above O (eq. 12). For a link on the fixed first
    axis (link 1, and any link whose twists after the first are all 0 or 180 deg) the
    attachment may be anywhere on a line from a point T of that axis through the
    centre of mass, with the base point at height m g r / (k b) right above a point Q
    of the axis (Appendix B, r and b the distances of the centre of mass and of the
    attachment from the axis). An attachment off those lines on such a link is balanced
    too: the base point then sits at h from Q along the vertical turned about the axis
    by the angle from the centre of mass to the attachment (``base_turn_deg`` in the
    result), which Appendix B does not cover. For every other link only the line
    through O and the
    centre of mass is valid; any other attachment, or a base point not above O, is
    refused (``feasible`` false) and the verification shows the energy it leaves.

        Attributes:
            attachment (list[float] | None | Unset): Attachment point B in the link's frame [m], |x| <= 1000; default the
                centre of mass.
            base_offset (float | Unset): q [m], |q| <= 1000: the base point sits right above the point Q = q u_1 of the
                first joint axis (u_1 its unit vector, O at q = 0). Only links on the fixed first axis may use q != 0. Default:
                0.0.
     """

    attachment: list[float] | None | Unset = UNSET
    base_offset: float | Unset = 0.0





    def to_dict(self) -> dict[str, Any]:
        attachment: list[float] | None | Unset
        if isinstance(self.attachment, Unset):
            attachment = UNSET
        elif isinstance(self.attachment, list):
            attachment = self.attachment


        else:
            attachment = self.attachment

        base_offset = self.base_offset


        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if attachment is not UNSET:
            field_dict["attachment"] = attachment
        if base_offset is not UNSET:
            field_dict["base_offset"] = base_offset

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        def _parse_attachment(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                attachment_type_0 = cast(list[float], data)

                return attachment_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        attachment = _parse_attachment(d.pop("attachment", UNSET))


        base_offset = d.pop("base_offset", UNSET)

        spring_option = cls(
            attachment=attachment,
            base_offset=base_offset,
        )

        return spring_option

