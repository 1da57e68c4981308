from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.approximation_anchor import ApproximationAnchor
  from ..models.verification import Verification





T = TypeVar("T", bound="Approximation")



@_attrs_define
class Approximation:
    """ The convex profile with the least worst residual torque over the requested range.

        Attributes:
            anchor (ApproximationAnchor): Anchor {x, y} in the base frame [m].
            exact_feasible (bool): Whether an exact profile exists for this setup.
            extension (list[float]): Spring extension at each grid point [m].
            history (list[float]): Model worst residual after each accepted step.
            iterations (int): SCP subproblems solved.
            max_radius (float): [m]
            min_moment_arm (float): [m]
            min_radius_of_curvature (float): min(h + h'') [m].
            model_residual_abs (float): Worst residual of the SCP model [N m].
            phi_deg (list[float]): Normal angles of the grid, pulley frame [deg].
            pitch_curve (list[list[float]]): [[x, y], ...] pulley frame [m].
            range_deg (list[float]): The requested range [deg].
            range_shortfall_deg (float): How much of the requested range the profile fails to cover [deg].
            residual (float): The same as a fraction of the peak torque.
            residual_abs (float): Worst residual by the statics simulation [N m].
            springs_in_parallel (int): Springs acting together [-].
            stroke_excess (float): How far the extension leaves [0, x_max] (soft constraint; 0 when met) [m].
            support_function (list[float]): h(phi) on the grid [m].
            surface_curve (list[list[float]]): Offset by half the cable [m].
            theta_deg (list[float]): Arm angle at each grid point [deg].
            verification (Verification): How far the design is from balance, computed by a route independent of the
                synthesis.

                Residuals are dimensionless: the residual joint torque divided by ``scale``
                (what ``relative_to`` names, in ``unit``). ``passed`` is ``max_residual <= tolerance``
                (and, where an energy is checked, the energy spread within its tolerance).
            part_number (None | str | Unset): Catalogue spring used.
     """

    anchor: ApproximationAnchor
    exact_feasible: bool
    extension: list[float]
    history: list[float]
    iterations: int
    max_radius: float
    min_moment_arm: float
    min_radius_of_curvature: float
    model_residual_abs: float
    phi_deg: list[float]
    pitch_curve: list[list[float]]
    range_deg: list[float]
    range_shortfall_deg: float
    residual: float
    residual_abs: float
    springs_in_parallel: int
    stroke_excess: float
    support_function: list[float]
    surface_curve: list[list[float]]
    theta_deg: list[float]
    verification: Verification
    part_number: None | str | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.approximation_anchor import ApproximationAnchor # noqa: PLC0415
        from ..models.verification import Verification # noqa: PLC0415
        anchor = self.anchor.to_dict()

        exact_feasible = self.exact_feasible

        extension = self.extension



        history = self.history



        iterations = self.iterations

        max_radius = self.max_radius

        min_moment_arm = self.min_moment_arm

        min_radius_of_curvature = self.min_radius_of_curvature

        model_residual_abs = self.model_residual_abs

        phi_deg = self.phi_deg



        pitch_curve = []
        for pitch_curve_item_data in self.pitch_curve:
            pitch_curve_item = pitch_curve_item_data


            pitch_curve.append(pitch_curve_item)



        range_deg = self.range_deg



        range_shortfall_deg = self.range_shortfall_deg

        residual = self.residual

        residual_abs = self.residual_abs

        springs_in_parallel = self.springs_in_parallel

        stroke_excess = self.stroke_excess

        support_function = self.support_function



        surface_curve = []
        for surface_curve_item_data in self.surface_curve:
            surface_curve_item = surface_curve_item_data


            surface_curve.append(surface_curve_item)



        theta_deg = self.theta_deg



        verification = self.verification.to_dict()

        part_number: None | str | Unset
        if isinstance(self.part_number, Unset):
            part_number = UNSET
        else:
            part_number = self.part_number


        field_dict: dict[str, Any] = {}

        field_dict.update({
            "anchor": anchor,
            "exact_feasible": exact_feasible,
            "extension": extension,
            "history": history,
            "iterations": iterations,
            "max_radius": max_radius,
            "min_moment_arm": min_moment_arm,
            "min_radius_of_curvature": min_radius_of_curvature,
            "model_residual_abs": model_residual_abs,
            "phi_deg": phi_deg,
            "pitch_curve": pitch_curve,
            "range_deg": range_deg,
            "range_shortfall_deg": range_shortfall_deg,
            "residual": residual,
            "residual_abs": residual_abs,
            "springs_in_parallel": springs_in_parallel,
            "stroke_excess": stroke_excess,
            "support_function": support_function,
            "surface_curve": surface_curve,
            "theta_deg": theta_deg,
            "verification": verification,
        })
        if part_number is not UNSET:
            field_dict["part_number"] = part_number

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.approximation_anchor import ApproximationAnchor # noqa: PLC0415
        from ..models.verification import Verification # noqa: PLC0415
        d = dict(src_dict)
        anchor = ApproximationAnchor.from_dict(d.pop("anchor"))




        exact_feasible = d.pop("exact_feasible")

        extension = cast(list[float], d.pop("extension"))


        history = cast(list[float], d.pop("history"))


        iterations = d.pop("iterations")

        max_radius = d.pop("max_radius")

        min_moment_arm = d.pop("min_moment_arm")

        min_radius_of_curvature = d.pop("min_radius_of_curvature")

        model_residual_abs = d.pop("model_residual_abs")

        phi_deg = cast(list[float], d.pop("phi_deg"))


        pitch_curve = []
        _pitch_curve = d.pop("pitch_curve")
        for pitch_curve_item_data in (_pitch_curve):
            pitch_curve_item = cast(list[float], pitch_curve_item_data)

            pitch_curve.append(pitch_curve_item)


        range_deg = cast(list[float], d.pop("range_deg"))


        range_shortfall_deg = d.pop("range_shortfall_deg")

        residual = d.pop("residual")

        residual_abs = d.pop("residual_abs")

        springs_in_parallel = d.pop("springs_in_parallel")

        stroke_excess = d.pop("stroke_excess")

        support_function = cast(list[float], d.pop("support_function"))


        surface_curve = []
        _surface_curve = d.pop("surface_curve")
        for surface_curve_item_data in (_surface_curve):
            surface_curve_item = cast(list[float], surface_curve_item_data)

            surface_curve.append(surface_curve_item)


        theta_deg = cast(list[float], d.pop("theta_deg"))


        verification = Verification.from_dict(d.pop("verification"))




        def _parse_part_number(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        part_number = _parse_part_number(d.pop("part_number", UNSET))


        approximation = cls(
            anchor=anchor,
            exact_feasible=exact_feasible,
            extension=extension,
            history=history,
            iterations=iterations,
            max_radius=max_radius,
            min_moment_arm=min_moment_arm,
            min_radius_of_curvature=min_radius_of_curvature,
            model_residual_abs=model_residual_abs,
            phi_deg=phi_deg,
            pitch_curve=pitch_curve,
            range_deg=range_deg,
            range_shortfall_deg=range_shortfall_deg,
            residual=residual,
            residual_abs=residual_abs,
            springs_in_parallel=springs_in_parallel,
            stroke_excess=stroke_excess,
            support_function=support_function,
            surface_curve=surface_curve,
            theta_deg=theta_deg,
            verification=verification,
            part_number=part_number,
        )

        return approximation

