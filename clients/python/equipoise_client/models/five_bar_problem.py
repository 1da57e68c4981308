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
  from ..models.five_bar_lengths import FiveBarLengths
  from ..models.joint_pulley import JointPulley
  from ..models.pulley_point_mass import PulleyPointMass





T = TypeVar("T", bound="FiveBarProblem")



@_attrs_define
class FiveBarProblem:
    """ A linkage decomposed into one equivalent 1-DOF pendulum per joint (Endo 2010, eq. 8).

    Either the paper's six point masses (``masses`` and ``lengths``) or, generally,
    ``point_masses`` whose positions are fixed combinations of the joints' unit vectors.

        Attributes:
            type_ (Literal['five_bar']):
            equivalent_length (float | None | Unset): Equivalent pendulum length [m]; default l_a (paper) or the largest
                |c_j|.
            gravity (float | Unset): Magnitude of gravity [m/s^2]; it points along -y or -z. Default: 9.81.
            lengths (FiveBarLengths | None | Unset):
            masses (list[float] | None | Unset): m1..m6 [kg] of Fig. 7.
            point_masses (list[PulleyPointMass] | None | Unset): General linkage: point masses as combinations of the
                joints' unit vectors.
            pulleys (list[JointPulley | None] | None | Unset): An optional pulley synthesis per joint.
     """

    type_: Literal['five_bar']
    equivalent_length: float | None | Unset = UNSET
    gravity: float | Unset = 9.81
    lengths: FiveBarLengths | None | Unset = UNSET
    masses: list[float] | None | Unset = UNSET
    point_masses: list[PulleyPointMass] | None | Unset = UNSET
    pulleys: list[JointPulley | None] | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.five_bar_lengths import FiveBarLengths # noqa: PLC0415
        from ..models.joint_pulley import JointPulley # noqa: PLC0415
        from ..models.pulley_point_mass import PulleyPointMass # noqa: PLC0415
        type_ = self.type_

        equivalent_length: float | None | Unset
        if isinstance(self.equivalent_length, Unset):
            equivalent_length = UNSET
        else:
            equivalent_length = self.equivalent_length

        gravity = self.gravity

        lengths: dict[str, Any] | None | Unset
        if isinstance(self.lengths, Unset):
            lengths = UNSET
        elif isinstance(self.lengths, FiveBarLengths):
            lengths = self.lengths.to_dict()
        else:
            lengths = self.lengths

        masses: list[float] | None | Unset
        if isinstance(self.masses, Unset):
            masses = UNSET
        elif isinstance(self.masses, list):
            masses = self.masses


        else:
            masses = self.masses

        point_masses: list[dict[str, Any]] | None | Unset
        if isinstance(self.point_masses, Unset):
            point_masses = UNSET
        elif isinstance(self.point_masses, list):
            point_masses = []
            for point_masses_type_0_item_data in self.point_masses:
                point_masses_type_0_item = point_masses_type_0_item_data.to_dict()
                point_masses.append(point_masses_type_0_item)


        else:
            point_masses = self.point_masses

        pulleys: list[dict[str, Any] | None] | None | Unset
        if isinstance(self.pulleys, Unset):
            pulleys = UNSET
        elif isinstance(self.pulleys, list):
            pulleys = []
            for pulleys_type_0_item_data in self.pulleys:
                pulleys_type_0_item: dict[str, Any] | None
                if isinstance(pulleys_type_0_item_data, JointPulley):
                    pulleys_type_0_item = pulleys_type_0_item_data.to_dict()
                else:
                    pulleys_type_0_item = pulleys_type_0_item_data
                pulleys.append(pulleys_type_0_item)


        else:
            pulleys = self.pulleys


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "type": type_,
        })
        if equivalent_length is not UNSET:
            field_dict["equivalent_length"] = equivalent_length
        if gravity is not UNSET:
            field_dict["gravity"] = gravity
        if lengths is not UNSET:
            field_dict["lengths"] = lengths
        if masses is not UNSET:
            field_dict["masses"] = masses
        if point_masses is not UNSET:
            field_dict["point_masses"] = point_masses
        if pulleys is not UNSET:
            field_dict["pulleys"] = pulleys

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.five_bar_lengths import FiveBarLengths # noqa: PLC0415
        from ..models.joint_pulley import JointPulley # noqa: PLC0415
        from ..models.pulley_point_mass import PulleyPointMass # noqa: PLC0415
        d = dict(src_dict)
        type_ = cast(Literal['five_bar'] , d.pop("type"))
        if type_ != 'five_bar':
            raise ValueError(f"type must match const 'five_bar', got '{type_}'")

        def _parse_equivalent_length(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        equivalent_length = _parse_equivalent_length(d.pop("equivalent_length", UNSET))


        gravity = d.pop("gravity", UNSET)

        def _parse_lengths(data: object) -> FiveBarLengths | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                lengths_type_0 = FiveBarLengths.from_dict(data)



                return lengths_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(FiveBarLengths | None | Unset, data)

        lengths = _parse_lengths(d.pop("lengths", UNSET))


        def _parse_masses(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                masses_type_0 = cast(list[float], data)

                return masses_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        masses = _parse_masses(d.pop("masses", UNSET))


        def _parse_point_masses(data: object) -> list[PulleyPointMass] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                point_masses_type_0 = []
                _point_masses_type_0 = data
                for point_masses_type_0_item_data in (_point_masses_type_0):
                    point_masses_type_0_item = PulleyPointMass.from_dict(point_masses_type_0_item_data)



                    point_masses_type_0.append(point_masses_type_0_item)

                return point_masses_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[PulleyPointMass] | None | Unset, data)

        point_masses = _parse_point_masses(d.pop("point_masses", UNSET))


        def _parse_pulleys(data: object) -> list[JointPulley | None] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                pulleys_type_0 = []
                _pulleys_type_0 = data
                for pulleys_type_0_item_data in (_pulleys_type_0):
                    def _parse_pulleys_type_0_item(data: object) -> JointPulley | None:
                        if data is None:
                            return data
                        try:
                            if not isinstance(data, dict):
                                raise TypeError()
                            pulleys_type_0_item_type_0 = JointPulley.from_dict(data)



                            return pulleys_type_0_item_type_0
                        except (TypeError, ValueError, AttributeError, KeyError):
                            pass
                        return cast(JointPulley | None, data)

                    pulleys_type_0_item = _parse_pulleys_type_0_item(pulleys_type_0_item_data)

                    pulleys_type_0.append(pulleys_type_0_item)

                return pulleys_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[JointPulley | None] | None | Unset, data)

        pulleys = _parse_pulleys(d.pop("pulleys", UNSET))


        five_bar_problem = cls(
            type_=type_,
            equivalent_length=equivalent_length,
            gravity=gravity,
            lengths=lengths,
            masses=masses,
            point_masses=point_masses,
            pulleys=pulleys,
        )

        return five_bar_problem

