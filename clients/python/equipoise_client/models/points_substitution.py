from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast
from typing import Literal, cast

if TYPE_CHECKING:
  from ..models.substitution_point import SubstitutionPoint





T = TypeVar("T", bound="PointsSubstitution")



@_attrs_define
class PointsSubstitution:
    """ A body (e.g. the platform of a 3-RRS mechanism) replaced by point masses (eqs. 28-30).

    The point masses reproduce the body's mass and first moment; with three points
    the centre of mass must lie in their plane, with four (not coplanar) anywhere.

        Attributes:
            com (list[float]): Centre of mass in the body's frame [m].
            kind (Literal['points']):
            mass (float): m_u [kg], > 0, <= 1e6.
            points (list[SubstitutionPoint]):
            name (None | str | Unset): A label.
     """

    com: list[float]
    kind: Literal['points']
    mass: float
    points: list[SubstitutionPoint]
    name: None | str | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.substitution_point import SubstitutionPoint # noqa: PLC0415
        com = self.com



        kind = self.kind

        mass = self.mass

        points = []
        for points_item_data in self.points:
            points_item = points_item_data.to_dict()
            points.append(points_item)



        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "com": com,
            "kind": kind,
            "mass": mass,
            "points": points,
        })
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.substitution_point import SubstitutionPoint # noqa: PLC0415
        d = dict(src_dict)
        com = cast(list[float], d.pop("com"))


        kind = cast(Literal['points'] , d.pop("kind"))
        if kind != 'points':
            raise ValueError(f"kind must match const 'points', got '{kind}'")

        mass = d.pop("mass")

        points = []
        _points = d.pop("points")
        for points_item_data in (_points):
            points_item = SubstitutionPoint.from_dict(points_item_data)



            points.append(points_item)


        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))


        points_substitution = cls(
            com=com,
            kind=kind,
            mass=mass,
            points=points,
            name=name,
        )

        return points_substitution

