from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast






T = TypeVar("T", bound="KeyNumber")



@_attrs_define
class KeyNumber:
    """ One tile of the key numbers; left out when its value is absent (or null, unless
    ``when_null`` says what to show).

        Attributes:
            label (str): The tile's label; `{n}` is the item's 1-based index.
            path (list[str]): Where in the result; `*` shows one tile per item.
            key (None | str | Unset): The tile's `data-key`; default: the path, dotted, items by their 0-based index.
            largest (bool | Unset): One tile: the largest value over the `*` items. Default: False.
            percent (bool | Unset): A fraction shown as a percentage. Default: False.
            text (None | str | Unset): A sentence of the item's fields, each `{field}` shown with its unit, in place of the
                value.
            unit (None | str | Unset): Unit shown; default: the result schema's for the path; empty: none.
            unit_at (list[str] | None | Unset): A result path holding the unit, shown as the result states it (no mm).
            when_null (None | str | Unset): What a null value shows.
     """

    label: str
    path: list[str]
    key: None | str | Unset = UNSET
    largest: bool | Unset = False
    percent: bool | Unset = False
    text: None | str | Unset = UNSET
    unit: None | str | Unset = UNSET
    unit_at: list[str] | None | Unset = UNSET
    when_null: None | str | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        label = self.label

        path = self.path



        key: None | str | Unset
        if isinstance(self.key, Unset):
            key = UNSET
        else:
            key = self.key

        largest = self.largest

        percent = self.percent

        text: None | str | Unset
        if isinstance(self.text, Unset):
            text = UNSET
        else:
            text = self.text

        unit: None | str | Unset
        if isinstance(self.unit, Unset):
            unit = UNSET
        else:
            unit = self.unit

        unit_at: list[str] | None | Unset
        if isinstance(self.unit_at, Unset):
            unit_at = UNSET
        elif isinstance(self.unit_at, list):
            unit_at = self.unit_at


        else:
            unit_at = self.unit_at

        when_null: None | str | Unset
        if isinstance(self.when_null, Unset):
            when_null = UNSET
        else:
            when_null = self.when_null


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "label": label,
            "path": path,
        })
        if key is not UNSET:
            field_dict["key"] = key
        if largest is not UNSET:
            field_dict["largest"] = largest
        if percent is not UNSET:
            field_dict["percent"] = percent
        if text is not UNSET:
            field_dict["text"] = text
        if unit is not UNSET:
            field_dict["unit"] = unit
        if unit_at is not UNSET:
            field_dict["unit_at"] = unit_at
        if when_null is not UNSET:
            field_dict["when_null"] = when_null

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        label = d.pop("label")

        path = cast(list[str], d.pop("path"))


        def _parse_key(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        key = _parse_key(d.pop("key", UNSET))


        largest = d.pop("largest", UNSET)

        percent = d.pop("percent", UNSET)

        def _parse_text(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        text = _parse_text(d.pop("text", UNSET))


        def _parse_unit(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        unit = _parse_unit(d.pop("unit", UNSET))


        def _parse_unit_at(data: object) -> list[str] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                unit_at_type_0 = cast(list[str], data)

                return unit_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[str] | None | Unset, data)

        unit_at = _parse_unit_at(d.pop("unit_at", UNSET))


        def _parse_when_null(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        when_null = _parse_when_null(d.pop("when_null", UNSET))


        key_number = cls(
            label=label,
            path=path,
            key=key,
            largest=largest,
            percent=percent,
            text=text,
            unit=unit,
            unit_at=unit_at,
            when_null=when_null,
        )

        return key_number

