from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="FitSphericalLink")



@_attrs_define
class FitSphericalLink:
    """ Link i of a spherical chain (modified Denavit-Hartenberg, as in ``spherical_chain``).

        Attributes:
            com (list[float]): Centre of mass in frame i [m].
            mass (float): Link mass [kg], > 0.
            twist_deg (float): Twist about x before joint i [deg].
            reach (float | None | Unset): Largest distance of an attachment from O [m]; default 2 |com| + 0.05.
     """

    com: list[float]
    mass: float
    twist_deg: float
    reach: float | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        com = self.com



        mass = self.mass

        twist_deg = self.twist_deg

        reach: float | None | Unset
        if isinstance(self.reach, Unset):
            reach = UNSET
        else:
            reach = self.reach


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "com": com,
            "mass": mass,
            "twist_deg": twist_deg,
        })
        if reach is not UNSET:
            field_dict["reach"] = reach

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        com = cast(list[float], d.pop("com"))


        mass = d.pop("mass")

        twist_deg = d.pop("twist_deg")

        def _parse_reach(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        reach = _parse_reach(d.pop("reach", UNSET))


        fit_spherical_link = cls(
            com=com,
            mass=mass,
            twist_deg=twist_deg,
            reach=reach,
        )

        return fit_spherical_link

