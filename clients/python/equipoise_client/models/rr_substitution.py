from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.rr_substitution_axes import RRSubstitutionAxes
from ..types import UNSET, Unset
from typing import cast
from typing import Literal, cast

if TYPE_CHECKING:
  from ..models.axis_receiver import AxisReceiver





T = TypeVar("T", bound="RRSubstitution")



@_attrs_define
class RRSubstitution:
    """ An RR link of the mechanism replaced by two point masses given to its neighbours.

        Attributes:
            axes (RRSubstitutionAxes): How the joint axes R_i and R_{i+1} of the link lie.
            com (list[float]): Centre of mass {a_i, b_i, c_i} in the link frame [m].
            first (AxisReceiver): The link that takes one point mass of an RR substitution, and where it sits there.
            kind (Literal['rr']):
            mass (float): m_i [kg], > 0, <= 1e6.
            second (AxisReceiver): The link that takes one point mass of an RR substitution, and where it sits there.
            angle_deg (float | None | Unset): alpha [deg], |.| <= 3600: angle from R_i to R_{i+1} about x_i (intersecting
                and skew axes only).
            name (None | str | Unset): A label.
            t0 (float | None | Unset): t0 [m], > 0: distance between the axes (parallel and skew axes only).
            t2 (float | None | Unset): t2 [m], |.| <= 1000: where point 2 sits along R_{i+1} (parallel and intersecting
                axes; for skew axes eq. 27 fixes it).
     """

    axes: RRSubstitutionAxes
    com: list[float]
    first: AxisReceiver
    kind: Literal['rr']
    mass: float
    second: AxisReceiver
    angle_deg: float | None | Unset = UNSET
    name: None | str | Unset = UNSET
    t0: float | None | Unset = UNSET
    t2: float | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.axis_receiver import AxisReceiver # noqa: PLC0415
        axes = self.axes.value

        com = self.com



        first = self.first.to_dict()

        kind = self.kind

        mass = self.mass

        second = self.second.to_dict()

        angle_deg: float | None | Unset
        if isinstance(self.angle_deg, Unset):
            angle_deg = UNSET
        else:
            angle_deg = self.angle_deg

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name

        t0: float | None | Unset
        if isinstance(self.t0, Unset):
            t0 = UNSET
        else:
            t0 = self.t0

        t2: float | None | Unset
        if isinstance(self.t2, Unset):
            t2 = UNSET
        else:
            t2 = self.t2


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "axes": axes,
            "com": com,
            "first": first,
            "kind": kind,
            "mass": mass,
            "second": second,
        })
        if angle_deg is not UNSET:
            field_dict["angle_deg"] = angle_deg
        if name is not UNSET:
            field_dict["name"] = name
        if t0 is not UNSET:
            field_dict["t0"] = t0
        if t2 is not UNSET:
            field_dict["t2"] = t2

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.axis_receiver import AxisReceiver # noqa: PLC0415
        d = dict(src_dict)
        axes = RRSubstitutionAxes(d.pop("axes"))




        com = cast(list[float], d.pop("com"))


        first = AxisReceiver.from_dict(d.pop("first"))




        kind = cast(Literal['rr'] , d.pop("kind"))
        if kind != 'rr':
            raise ValueError(f"kind must match const 'rr', got '{kind}'")

        mass = d.pop("mass")

        second = AxisReceiver.from_dict(d.pop("second"))




        def _parse_angle_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        angle_deg = _parse_angle_deg(d.pop("angle_deg", UNSET))


        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))


        def _parse_t0(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        t0 = _parse_t0(d.pop("t0", UNSET))


        def _parse_t2(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        t2 = _parse_t2(d.pop("t2", UNSET))


        rr_substitution = cls(
            axes=axes,
            com=com,
            first=first,
            kind=kind,
            mass=mass,
            second=second,
            angle_deg=angle_deg,
            name=name,
            t0=t0,
            t2=t2,
        )

        return rr_substitution

