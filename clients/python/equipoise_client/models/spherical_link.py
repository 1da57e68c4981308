from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.spring_option import SpringOption





T = TypeVar("T", bound="SphericalLink")



@_attrs_define
class SphericalLink:
    """ One moving link of a spherical chain.

        Attributes:
            com (list[float]): Centre of mass {a_i, b_i, c_i} in the link's own frame [m], |.| <= 1000.
            mass (float): m_i [kg], > 0, <= 1e6 (link plus payload).
            twist_deg (float): Twist before this link's joint [deg], |.| <= 3600: right-handed rotation about the previous
                frame's x axis by +twist (the first sets the first axis; 0 = vertical).
            spring (None | SpringOption | Unset): Appendix B alternative for this link's spring; default none.
     """

    com: list[float]
    mass: float
    twist_deg: float
    spring: None | SpringOption | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.spring_option import SpringOption # noqa: PLC0415
        com = self.com



        mass = self.mass

        twist_deg = self.twist_deg

        spring: dict[str, Any] | None | Unset
        if isinstance(self.spring, Unset):
            spring = UNSET
        elif isinstance(self.spring, SpringOption):
            spring = self.spring.to_dict()
        else:
            spring = self.spring


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "com": com,
            "mass": mass,
            "twist_deg": twist_deg,
        })
        if spring is not UNSET:
            field_dict["spring"] = spring

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.spring_option import SpringOption # noqa: PLC0415
        d = dict(src_dict)
        com = cast(list[float], d.pop("com"))


        mass = d.pop("mass")

        twist_deg = d.pop("twist_deg")

        def _parse_spring(data: object) -> None | SpringOption | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                spring_type_0 = SpringOption.from_dict(data)



                return spring_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SpringOption | Unset, data)

        spring = _parse_spring(d.pop("spring", UNSET))


        spherical_link = cls(
            com=com,
            mass=mass,
            twist_deg=twist_deg,
            spring=spring,
        )

        return spherical_link

