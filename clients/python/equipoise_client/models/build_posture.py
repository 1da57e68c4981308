from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast






T = TypeVar("T", bound="BuildPosture")



@_attrs_define
class BuildPosture:
    """ The posture the world coordinates are given at.

        Attributes:
            joint_deg (list[float]): Joint angles of links 2..n, each from the link before, CCW [deg].
            link_angles_deg (list[float]): Absolute angle of q_u from +x for links 1..n (the ground's first) [deg].
            source (str): Where the posture came from (the request or a default).
     """

    joint_deg: list[float]
    link_angles_deg: list[float]
    source: str





    def to_dict(self) -> dict[str, Any]:
        joint_deg = self.joint_deg



        link_angles_deg = self.link_angles_deg



        source = self.source


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "joint_deg": joint_deg,
            "link_angles_deg": link_angles_deg,
            "source": source,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        joint_deg = cast(list[float], d.pop("joint_deg"))


        link_angles_deg = cast(list[float], d.pop("link_angles_deg"))


        source = d.pop("source")

        build_posture = cls(
            joint_deg=joint_deg,
            link_angles_deg=link_angles_deg,
            source=source,
        )

        return build_posture

