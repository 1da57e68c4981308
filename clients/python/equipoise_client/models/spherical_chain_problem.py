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
  from ..models.spherical_limits import SphericalLimits
  from ..models.spherical_link import SphericalLink





T = TypeVar("T", bound="SphericalChainProblem")



@_attrs_define
class SphericalChainProblem:
    """ A serial chain whose revolute axes meet at O, balanced by one spring per link.

    Rates stated (``rate`` or ``rates``) are fixed, as the paper's; omitted, each link's
    is chosen within ``limits`` (the least peak force whose base point is within reach).
    Stated ``limits`` are checked either way.

        Attributes:
            links (list[SphericalLink]): Links 1..n from the base, 1 <= n <= 32.
            type_ (Literal['spherical_chain']):
            gravity (float | Unset): Magnitude of gravity [m/s^2]; it points along -y or -z. Default: 9.81.
            limits (None | SphericalLimits | Unset): Buildable limits; default SphericalLimits() when rates are chosen.
            posture_deg (list[float] | None | Unset): Joint angles theta_1..theta_n [deg], |.| <= 3600, of the posture drawn
                in springs.svg; default all zero.
            rate (float | None | Unset): k [N/m], > 0, <= 1e9: one stiffness for every spring (or give `rates`).
            rates (list[float] | None | Unset): k_i [N/m], each > 0, <= 1e9: one per link (unsprung links ignore theirs).
            samples (int | Unset): Random postures of the verification. Default: 1000.
            seed (int | Unset): Seed of the sampled postures. Default: 0.
     """

    links: list[SphericalLink]
    type_: Literal['spherical_chain']
    gravity: float | Unset = 9.81
    limits: None | SphericalLimits | Unset = UNSET
    posture_deg: list[float] | None | Unset = UNSET
    rate: float | None | Unset = UNSET
    rates: list[float] | None | Unset = UNSET
    samples: int | Unset = 1000
    seed: int | Unset = 0





    def to_dict(self) -> dict[str, Any]:
        from ..models.spherical_limits import SphericalLimits # noqa: PLC0415
        from ..models.spherical_link import SphericalLink # noqa: PLC0415
        links = []
        for links_item_data in self.links:
            links_item = links_item_data.to_dict()
            links.append(links_item)



        type_ = self.type_

        gravity = self.gravity

        limits: dict[str, Any] | None | Unset
        if isinstance(self.limits, Unset):
            limits = UNSET
        elif isinstance(self.limits, SphericalLimits):
            limits = self.limits.to_dict()
        else:
            limits = self.limits

        posture_deg: list[float] | None | Unset
        if isinstance(self.posture_deg, Unset):
            posture_deg = UNSET
        elif isinstance(self.posture_deg, list):
            posture_deg = self.posture_deg


        else:
            posture_deg = self.posture_deg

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

        samples = self.samples

        seed = self.seed


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "links": links,
            "type": type_,
        })
        if gravity is not UNSET:
            field_dict["gravity"] = gravity
        if limits is not UNSET:
            field_dict["limits"] = limits
        if posture_deg is not UNSET:
            field_dict["posture_deg"] = posture_deg
        if rate is not UNSET:
            field_dict["rate"] = rate
        if rates is not UNSET:
            field_dict["rates"] = rates
        if samples is not UNSET:
            field_dict["samples"] = samples
        if seed is not UNSET:
            field_dict["seed"] = seed

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.spherical_limits import SphericalLimits # noqa: PLC0415
        from ..models.spherical_link import SphericalLink # noqa: PLC0415
        d = dict(src_dict)
        links = []
        _links = d.pop("links")
        for links_item_data in (_links):
            links_item = SphericalLink.from_dict(links_item_data)



            links.append(links_item)


        type_ = cast(Literal['spherical_chain'] , d.pop("type"))
        if type_ != 'spherical_chain':
            raise ValueError(f"type must match const 'spherical_chain', got '{type_}'")

        gravity = d.pop("gravity", UNSET)

        def _parse_limits(data: object) -> None | SphericalLimits | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                limits_type_0 = SphericalLimits.from_dict(data)



                return limits_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | SphericalLimits | Unset, data)

        limits = _parse_limits(d.pop("limits", UNSET))


        def _parse_posture_deg(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                posture_deg_type_0 = cast(list[float], data)

                return posture_deg_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        posture_deg = _parse_posture_deg(d.pop("posture_deg", UNSET))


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


        samples = d.pop("samples", UNSET)

        seed = d.pop("seed", UNSET)

        spherical_chain_problem = cls(
            links=links,
            type_=type_,
            gravity=gravity,
            limits=limits,
            posture_deg=posture_deg,
            rate=rate,
            rates=rates,
            samples=samples,
            seed=seed,
        )

        return spherical_chain_problem

