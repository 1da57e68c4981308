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
  from ..models.composition_unit import CompositionUnit
  from ..models.points_substitution import PointsSubstitution
  from ..models.rr_substitution import RRSubstitution





T = TypeVar("T", bound="SphericalCompositionProblem")



@_attrs_define
class SphericalCompositionProblem:
    """ A mechanism reduced to spherical chain units by mass substitution (section 4).

    The links of ``units`` carry their own mass; the substituted bodies' point masses
    are added to the links that take them (eqs. 22-23), and each augmented unit is
    balanced as a spherical chain. The worked examples are the Bennett plano-spherical
    linkage (section 4.2) and the 3-RRS parallel mechanism (section 4.3).

        Attributes:
            type_ (Literal['spherical_composition']):
            units (list[CompositionUnit]):
            gravity (float | Unset): Magnitude of gravity [m/s^2]; it points along -y or -z. Default: 9.81.
            samples (int | Unset): Random postures of the verification. Default: 1000.
            seed (int | Unset): Seed of the sampled postures. Default: 0.
            substitutions (list[PointsSubstitution | RRSubstitution] | Unset):
     """

    type_: Literal['spherical_composition']
    units: list[CompositionUnit]
    gravity: float | Unset = 9.81
    samples: int | Unset = 1000
    seed: int | Unset = 0
    substitutions: list[PointsSubstitution | RRSubstitution] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.composition_unit import CompositionUnit # noqa: PLC0415
        from ..models.points_substitution import PointsSubstitution # noqa: PLC0415
        from ..models.rr_substitution import RRSubstitution # noqa: PLC0415
        type_ = self.type_

        units = []
        for units_item_data in self.units:
            units_item = units_item_data.to_dict()
            units.append(units_item)



        gravity = self.gravity

        samples = self.samples

        seed = self.seed

        substitutions: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.substitutions, Unset):
            substitutions = []
            for substitutions_item_data in self.substitutions:
                substitutions_item: dict[str, Any]
                if isinstance(substitutions_item_data, RRSubstitution):
                    substitutions_item = substitutions_item_data.to_dict()
                else:
                    substitutions_item = substitutions_item_data.to_dict()

                substitutions.append(substitutions_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "type": type_,
            "units": units,
        })
        if gravity is not UNSET:
            field_dict["gravity"] = gravity
        if samples is not UNSET:
            field_dict["samples"] = samples
        if seed is not UNSET:
            field_dict["seed"] = seed
        if substitutions is not UNSET:
            field_dict["substitutions"] = substitutions

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.composition_unit import CompositionUnit # noqa: PLC0415
        from ..models.points_substitution import PointsSubstitution # noqa: PLC0415
        from ..models.rr_substitution import RRSubstitution # noqa: PLC0415
        d = dict(src_dict)
        type_ = cast(Literal['spherical_composition'] , d.pop("type"))
        if type_ != 'spherical_composition':
            raise ValueError(f"type must match const 'spherical_composition', got '{type_}'")

        units = []
        _units = d.pop("units")
        for units_item_data in (_units):
            units_item = CompositionUnit.from_dict(units_item_data)



            units.append(units_item)


        gravity = d.pop("gravity", UNSET)

        samples = d.pop("samples", UNSET)

        seed = d.pop("seed", UNSET)

        _substitutions = d.pop("substitutions", UNSET)
        substitutions: list[PointsSubstitution | RRSubstitution] | Unset = UNSET
        if _substitutions is not UNSET:
            substitutions = []
            for substitutions_item_data in _substitutions:
                def _parse_substitutions_item(data: object) -> PointsSubstitution | RRSubstitution:
                    try:
                        if not isinstance(data, dict):
                            raise TypeError()
                        substitutions_item_type_0 = RRSubstitution.from_dict(data)



                        return substitutions_item_type_0
                    except (TypeError, ValueError, AttributeError, KeyError):
                        pass
                    if not isinstance(data, dict):
                        raise TypeError()
                    substitutions_item_type_1 = PointsSubstitution.from_dict(data)



                    return substitutions_item_type_1

                substitutions_item = _parse_substitutions_item(substitutions_item_data)

                substitutions.append(substitutions_item)


        spherical_composition_problem = cls(
            type_=type_,
            units=units,
            gravity=gravity,
            samples=samples,
            seed=seed,
            substitutions=substitutions,
        )

        return spherical_composition_problem

