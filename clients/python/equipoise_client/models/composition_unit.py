from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.spherical_link import SphericalLink





T = TypeVar("T", bound="CompositionUnit")



@_attrs_define
class CompositionUnit:
    """ One spherical chain unit: its own base frame (z up, origin at its O).

        Attributes:
            links (list[SphericalLink]): Links 1..n from the base, 1 <= n <= 32.
            name (None | str | Unset): A label.
            rate (float | None | Unset): k [N/m], > 0, <= 1e9: one stiffness for every spring (or give `rates`).
            rates (list[float] | None | Unset): k_i [N/m], each > 0, <= 1e9: one per link (unsprung links ignore theirs).
     """

    links: list[SphericalLink]
    name: None | str | Unset = UNSET
    rate: float | None | Unset = UNSET
    rates: list[float] | None | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.spherical_link import SphericalLink # noqa: PLC0415
        links = []
        for links_item_data in self.links:
            links_item = links_item_data.to_dict()
            links.append(links_item)



        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name

        rate: float | None | Unset
        if isinstance(self.rate, Unset):
            rate = UNSET
        else:
            rate = self.rate

        rates: list[float] | None | Unset
        if isinstance(self.rates, Unset):
            rates = UNSET
        elif isinstance(self.rates, list):
            rates = self.rates


        else:
            rates = self.rates


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "links": links,
        })
        if name is not UNSET:
            field_dict["name"] = name
        if rate is not UNSET:
            field_dict["rate"] = rate
        if rates is not UNSET:
            field_dict["rates"] = rates

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.spherical_link import SphericalLink # noqa: PLC0415
        d = dict(src_dict)
        links = []
        _links = d.pop("links")
        for links_item_data in (_links):
            links_item = SphericalLink.from_dict(links_item_data)



            links.append(links_item)


        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))


        def _parse_rate(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        rate = _parse_rate(d.pop("rate", UNSET))


        def _parse_rates(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                rates_type_0 = cast(list[float], data)

                return rates_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        rates = _parse_rates(d.pop("rates", UNSET))


        composition_unit = cls(
            links=links,
            name=name,
            rate=rate,
            rates=rates,
        )

        return composition_unit

