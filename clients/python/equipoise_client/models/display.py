from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.key_number import KeyNumber
  from ..models.table import Table





T = TypeVar("T", bound="Display")



@_attrs_define
class Display:
    """ The key numbers and tables of a problem type's results.

    After ``tables``, every other top-level list of objects in the result is shown as a
    table of its own (``warnings`` aside: they have their box).

        Attributes:
            key_numbers (list[KeyNumber] | None | Unset): Default: every top-level scalar of the result.
            tables (list[Table] | Unset):
     """

    key_numbers: list[KeyNumber] | None | Unset = UNSET
    tables: list[Table] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.key_number import KeyNumber # noqa: PLC0415
        from ..models.table import Table # noqa: PLC0415
        key_numbers: list[dict[str, Any]] | None | Unset
        if isinstance(self.key_numbers, Unset):
            key_numbers = UNSET
        elif isinstance(self.key_numbers, list):
            key_numbers = []
            for key_numbers_type_0_item_data in self.key_numbers:
                key_numbers_type_0_item = key_numbers_type_0_item_data.to_dict()
                key_numbers.append(key_numbers_type_0_item)


        else:
            key_numbers = self.key_numbers

        tables: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.tables, Unset):
            tables = []
            for tables_item_data in self.tables:
                tables_item = tables_item_data.to_dict()
                tables.append(tables_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
        })
        if key_numbers is not UNSET:
            field_dict["key_numbers"] = key_numbers
        if tables is not UNSET:
            field_dict["tables"] = tables

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.key_number import KeyNumber # noqa: PLC0415
        from ..models.table import Table # noqa: PLC0415
        d = dict(src_dict)
        def _parse_key_numbers(data: object) -> list[KeyNumber] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                key_numbers_type_0 = []
                _key_numbers_type_0 = data
                for key_numbers_type_0_item_data in (_key_numbers_type_0):
                    key_numbers_type_0_item = KeyNumber.from_dict(key_numbers_type_0_item_data)



                    key_numbers_type_0.append(key_numbers_type_0_item)

                return key_numbers_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[KeyNumber] | None | Unset, data)

        key_numbers = _parse_key_numbers(d.pop("key_numbers", UNSET))


        _tables = d.pop("tables", UNSET)
        tables: list[Table] | Unset = UNSET
        if _tables is not UNSET:
            tables = []
            for tables_item_data in _tables:
                tables_item = Table.from_dict(tables_item_data)



                tables.append(tables_item)


        display = cls(
            key_numbers=key_numbers,
            tables=tables,
        )

        return display

