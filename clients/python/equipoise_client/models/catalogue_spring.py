from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset






T = TypeVar("T", bound="CatalogueSpring")



@_attrs_define
class CatalogueSpring:
    """ One extension spring of a catalogue (SI units): F = rate * x + initial_tension.

        Attributes:
            free_length (float): Free (body) length L0 [m], > 0.
            initial_tension (float): Initial tension F0 [N], >= 0.
            mass (float): Mass of one spring [kg], >= 0.
            max_extension (float): Largest extension x_max [m], > 0.
            outer_diameter (float): Outer diameter [m], > 0.
            part_number (str): Part number.
            rate (float): Spring rate k [N/m], > 0.
            example (bool | Unset): True for an invented spring shipped only as an example. Default: False.
     """

    free_length: float
    initial_tension: float
    mass: float
    max_extension: float
    outer_diameter: float
    part_number: str
    rate: float
    example: bool | Unset = False





    def to_dict(self) -> dict[str, Any]:
        free_length = self.free_length

        initial_tension = self.initial_tension

        mass = self.mass

        max_extension = self.max_extension

        outer_diameter = self.outer_diameter

        part_number = self.part_number

        rate = self.rate

        example = self.example


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "free_length": free_length,
            "initial_tension": initial_tension,
            "mass": mass,
            "max_extension": max_extension,
            "outer_diameter": outer_diameter,
            "part_number": part_number,
            "rate": rate,
        })
        if example is not UNSET:
            field_dict["example"] = example

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        free_length = d.pop("free_length")

        initial_tension = d.pop("initial_tension")

        mass = d.pop("mass")

        max_extension = d.pop("max_extension")

        outer_diameter = d.pop("outer_diameter")

        part_number = d.pop("part_number")

        rate = d.pop("rate")

        example = d.pop("example", UNSET)

        catalogue_spring = cls(
            free_length=free_length,
            initial_tension=initial_tension,
            mass=mass,
            max_extension=max_extension,
            outer_diameter=outer_diameter,
            part_number=part_number,
            rate=rate,
            example=example,
        )

        return catalogue_spring

