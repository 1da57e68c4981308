from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from typing import cast
from typing import Literal, cast

if TYPE_CHECKING:
  from ..models.gravity_torque import GravityTorque
  from ..models.table_torque import TableTorque





T = TypeVar("T", bound="SumTorque")



@_attrs_define
class SumTorque:
    """ The sum of several torque profiles (e.g. two masses, or gravity plus a correction).

        Attributes:
            terms (list[GravityTorque | TableTorque]): 1 to 16 profiles.
            type_ (Literal['sum']):
     """

    terms: list[GravityTorque | TableTorque]
    type_: Literal['sum']





    def to_dict(self) -> dict[str, Any]:
        from ..models.gravity_torque import GravityTorque # noqa: PLC0415
        from ..models.table_torque import TableTorque # noqa: PLC0415
        terms = []
        for terms_item_data in self.terms:
            terms_item: dict[str, Any]
            if isinstance(terms_item_data, GravityTorque):
                terms_item = terms_item_data.to_dict()
            else:
                terms_item = terms_item_data.to_dict()

            terms.append(terms_item)



        type_ = self.type_


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "terms": terms,
            "type": type_,
        })

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.gravity_torque import GravityTorque # noqa: PLC0415
        from ..models.table_torque import TableTorque # noqa: PLC0415
        d = dict(src_dict)
        terms = []
        _terms = d.pop("terms")
        for terms_item_data in (_terms):
            def _parse_terms_item(data: object) -> GravityTorque | TableTorque:
                try:
                    if not isinstance(data, dict):
                        raise TypeError()
                    terms_item_type_0 = GravityTorque.from_dict(data)



                    return terms_item_type_0
                except (TypeError, ValueError, AttributeError, KeyError):
                    pass
                if not isinstance(data, dict):
                    raise TypeError()
                terms_item_type_1 = TableTorque.from_dict(data)



                return terms_item_type_1

            terms_item = _parse_terms_item(terms_item_data)

            terms.append(terms_item)


        type_ = cast(Literal['sum'] , d.pop("type"))
        if type_ != 'sum':
            raise ValueError(f"type must match const 'sum', got '{type_}'")

        sum_torque = cls(
            terms=terms,
            type_=type_,
        )

        return sum_torque

