from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset






T = TypeVar("T", bound="SphericalLinkReport")



@_attrs_define
class SphericalLinkReport:
    """ Whether a link needs a spring, and why.

        Attributes:
            energy (float): The link's design potential energy (gravity + spring) [J].
            energy_spread (float): max - min of the link's potential energy over the sampled postures [J].
            height_max (float): Highest height of the centre of mass [m].
            height_min (float): Lowest height of the centre of mass [m].
            link (int):
            needs_spring (bool):
            why (str):
            energy_sampled (float | Unset): Mean of the link's potential energy over the sampled postures, from point
                positions [J]; equals `energy` when the design holds. Default: 0.0.
     """

    energy: float
    energy_spread: float
    height_max: float
    height_min: float
    link: int
    needs_spring: bool
    why: str
    energy_sampled: float | Unset = 0.0





    def to_dict(self) -> dict[str, Any]:
        energy = self.energy

        energy_spread = self.energy_spread

        height_max = self.height_max

        height_min = self.height_min

        link = self.link

        needs_spring = self.needs_spring

        why = self.why

        energy_sampled = self.energy_sampled


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "energy": energy,
            "energy_spread": energy_spread,
            "height_max": height_max,
            "height_min": height_min,
            "link": link,
            "needs_spring": needs_spring,
            "why": why,
        })
        if energy_sampled is not UNSET:
            field_dict["energy_sampled"] = energy_sampled

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        energy = d.pop("energy")

        energy_spread = d.pop("energy_spread")

        height_max = d.pop("height_max")

        height_min = d.pop("height_min")

        link = d.pop("link")

        needs_spring = d.pop("needs_spring")

        why = d.pop("why")

        energy_sampled = d.pop("energy_sampled", UNSET)

        spherical_link_report = cls(
            energy=energy,
            energy_spread=energy_spread,
            height_max=height_max,
            height_min=height_min,
            link=link,
            needs_spring=needs_spring,
            why=why,
            energy_sampled=energy_sampled,
        )

        return spherical_link_report

