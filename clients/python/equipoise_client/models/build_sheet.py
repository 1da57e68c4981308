from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast

if TYPE_CHECKING:
  from ..models.build_link import BuildLink
  from ..models.build_posture import BuildPosture
  from ..models.build_spring import BuildSpring





T = TypeVar("T", bound="BuildSheet")



@_attrs_define
class BuildSheet:
    """ Everything a builder measures: holes per link, spring ranges, realisations.

        Attributes:
            links (list[BuildLink]):
            posture (BuildPosture): The posture the world coordinates are given at.
            postures (int): Number of postures sampled for the ranges.
            springs (list[BuildSpring]):
            workspace (str): The postures the ranges are taken over.
     """

    links: list[BuildLink]
    posture: BuildPosture
    postures: int
    springs: list[BuildSpring]
    workspace: str





    def to_dict(self) -> dict[str, Any]:
        from ..models.build_link import BuildLink # noqa: PLC0415
        from ..models.build_posture import BuildPosture # noqa: PLC0415
        from ..models.build_spring import BuildSpring # noqa: PLC0415
        links = []
        for links_item_data in self.links:
            links_item = links_item_data.to_dict()
            links.append(links_item)



        posture = self.posture.to_dict()

        postures = self.postures

        springs = []
        for springs_item_data in self.springs:
            springs_item = springs_item_data.to_dict()
            springs.append(springs_item)



        workspace = self.workspace


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "links": links,
            "posture": posture,
            "postures": postures,
            "springs": springs,
            "workspace": workspace,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.build_link import BuildLink # noqa: PLC0415
        from ..models.build_posture import BuildPosture # noqa: PLC0415
        from ..models.build_spring import BuildSpring # noqa: PLC0415
        d = dict(src_dict)
        links = []
        _links = d.pop("links")
        for links_item_data in (_links):
            links_item = BuildLink.from_dict(links_item_data)



            links.append(links_item)


        posture = BuildPosture.from_dict(d.pop("posture"))




        postures = d.pop("postures")

        springs = []
        _springs = d.pop("springs")
        for springs_item_data in (_springs):
            springs_item = BuildSpring.from_dict(springs_item_data)



            springs.append(springs_item)


        workspace = d.pop("workspace")

        build_sheet = cls(
            links=links,
            posture=posture,
            postures=postures,
            springs=springs,
            workspace=workspace,
        )

        return build_sheet

