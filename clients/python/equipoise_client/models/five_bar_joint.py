from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.five_bar_joint_kind import FiveBarJointKind
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.pulley_result import PulleyResult





T = TypeVar("T", bound="FiveBarJoint")



@_attrs_define
class FiveBarJoint:
    """ One joint's equivalent pendulum: tau_j = coefficient * g * sin theta_j.

        Attributes:
            coefficient (float): sum_i m_i c_ij [kg m].
            equivalent_length (float): [m]
            equivalent_mass (float): |coefficient| / equivalent_length [kg].
            kind (FiveBarJointKind):
            pulley (None | PulleyResult | Unset):
     """

    coefficient: float
    equivalent_length: float
    equivalent_mass: float
    kind: FiveBarJointKind
    pulley: None | PulleyResult | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.pulley_result import PulleyResult # noqa: PLC0415
        coefficient = self.coefficient

        equivalent_length = self.equivalent_length

        equivalent_mass = self.equivalent_mass

        kind = self.kind.value

        pulley: dict[str, Any] | None | Unset
        if isinstance(self.pulley, Unset):
            pulley = UNSET
        elif isinstance(self.pulley, PulleyResult):
            pulley = self.pulley.to_dict()
        else:
            pulley = self.pulley


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "coefficient": coefficient,
            "equivalent_length": equivalent_length,
            "equivalent_mass": equivalent_mass,
            "kind": kind,
        })
        if pulley is not UNSET:
            field_dict["pulley"] = pulley

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pulley_result import PulleyResult # noqa: PLC0415
        d = dict(src_dict)
        coefficient = d.pop("coefficient")

        equivalent_length = d.pop("equivalent_length")

        equivalent_mass = d.pop("equivalent_mass")

        kind = FiveBarJointKind(d.pop("kind"))




        def _parse_pulley(data: object) -> None | PulleyResult | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                pulley_type_0 = PulleyResult.from_dict(data)



                return pulley_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PulleyResult | Unset, data)

        pulley = _parse_pulley(d.pop("pulley", UNSET))


        five_bar_joint = cls(
            coefficient=coefficient,
            equivalent_length=equivalent_length,
            equivalent_mass=equivalent_mass,
            kind=kind,
            pulley=pulley,
        )

        return five_bar_joint

