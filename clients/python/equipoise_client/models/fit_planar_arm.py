from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.fit_planar_arm_start_limits import FitPlanarArmStartLimits
from ..types import UNSET, Unset
from typing import cast
from typing import Literal, cast

if TYPE_CHECKING:
  from ..models.fit_planar_link import FitPlanarLink





T = TypeVar("T", bound="FitPlanarArm")



@_attrs_define
class FitPlanarArm:
    """ Lin 2012's planar serial arm; link 1 is the ground.

        Attributes:
            kind (Literal['planar_arm']):
            links (list[FitPlanarLink]): Links 2..n, in order (1 to 8).
            ground_angle_deg (float | Unset): Direction of q1 from +x [deg]; 270 = straight down. Default: 270.0.
            start_limits (FitPlanarArmStartLimits | Unset): The planar_arm start for springs given by `between`: rates
                chosen in their bounds with attachments in the links' default regions (buildable), or the paper's problem at
                each bound's geometric mean, attachments anywhere (none). Default: FitPlanarArmStartLimits.BUILDABLE.
     """

    kind: Literal['planar_arm']
    links: list[FitPlanarLink]
    ground_angle_deg: float | Unset = 270.0
    start_limits: FitPlanarArmStartLimits | Unset = FitPlanarArmStartLimits.BUILDABLE





    def to_dict(self) -> dict[str, Any]:
        from ..models.fit_planar_link import FitPlanarLink # noqa: PLC0415
        kind = self.kind

        links = []
        for links_item_data in self.links:
            links_item = links_item_data.to_dict()
            links.append(links_item)



        ground_angle_deg = self.ground_angle_deg

        start_limits: str | Unset = UNSET
        if not isinstance(self.start_limits, Unset):
            start_limits = self.start_limits.value



        field_dict: dict[str, Any] = {}

        field_dict.update({
            "kind": kind,
            "links": links,
        })
        if ground_angle_deg is not UNSET:
            field_dict["ground_angle_deg"] = ground_angle_deg
        if start_limits is not UNSET:
            field_dict["start_limits"] = start_limits

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.fit_planar_link import FitPlanarLink # noqa: PLC0415
        d = dict(src_dict)
        kind = cast(Literal['planar_arm'] , d.pop("kind"))
        if kind != 'planar_arm':
            raise ValueError(f"kind must match const 'planar_arm', got '{kind}'")

        links = []
        _links = d.pop("links")
        for links_item_data in (_links):
            links_item = FitPlanarLink.from_dict(links_item_data)



            links.append(links_item)


        ground_angle_deg = d.pop("ground_angle_deg", UNSET)

        _start_limits = d.pop("start_limits", UNSET)
        start_limits: FitPlanarArmStartLimits | Unset
        if isinstance(_start_limits,  Unset):
            start_limits = UNSET
        else:
            start_limits = FitPlanarArmStartLimits(_start_limits)




        fit_planar_arm = cls(
            kind=kind,
            links=links,
            ground_angle_deg=ground_angle_deg,
            start_limits=start_limits,
        )

        return fit_planar_arm

