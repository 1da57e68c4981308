from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, BinaryIO, TextIO, TYPE_CHECKING, Generator

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

from ..models.pulley_design_result_objective import PulleyDesignResultObjective
from ..types import UNSET, Unset
from typing import cast

if TYPE_CHECKING:
  from ..models.approximation import Approximation
  from ..models.candidate import Candidate
  from ..models.design_variable import DesignVariable
  from ..models.design_warning import DesignWarning
  from ..models.pulley_problem import PulleyProblem
  from ..models.pulley_result import PulleyResult
  from ..models.robustness import Robustness
  from ..models.tradeoff_row import TradeoffRow
  from ..models.verification import Verification





T = TypeVar("T", bound="PulleyDesignResult")



@_attrs_define
class PulleyDesignResult:
    """ The best design for the objective, the design variables, trade-off and candidates.

    ``verification`` is the chosen design's (or the approximation's) statics simulation.

        Attributes:
            feasible (bool): True when the design meets the request.
            objective (PulleyDesignResultObjective):
            anchor_clearance_deg (float | None | Unset): Smallest angle between the anchor direction and the arm.
            anchor_direction_deg (float | None | Unset): Polar angle of the anchor chosen for clearance [deg].
            approximation (Approximation | None | Unset): Convex best approximation where no exact design exists.
            buildable (bool | None | Unset): True when the design can be built as it stands: `feasible` (balanced and
                verified), a design rather than a listing, and no `blocking` warning. Every result a solver returns has it; null
                on a result nested in another (the outer result's verdict covers it) and on results stored before it was given.
            candidates (list[Candidate] | Unset): Every spring and count, ranked; rejected ones say why.
            code (None | str | Unset): Machine-readable outcome, one of the family's documented codes (docs/conventions.md);
                null when the design is feasible and clean.
            design (None | PulleyResult | Unset): The best design, verified.
            design_problem (None | PulleyProblem | Unset): The `pulley` request that reproduces the design.
            example_choice (bool | Unset): True when the chosen catalogue spring is an invented example, not a part that can
                be bought (a warning `example_part` says so too; `exclude_examples` avoids it). Default: False.
            min_moment_arm (float | None | Unset): [m]
            notes (list[str] | Unset): Assumptions and warnings.
            objective_unit (None | str | Unset): Unit of objective_value.
            objective_value (float | None | Unset): The design's objective: range [deg], largest radius [m], peak energy [J]
                or worst residual [N m].
            part_number (None | str | Unset): Catalogue spring chosen.
            peak_energy (float | None | Unset): Peak stored energy [J].
            reason (None | str | Unset): Why not, when `feasible` is false.
            robustness (None | Robustness | Unset): The design under the tolerances (when given).
            springs_in_parallel (int | None | Unset): Springs chosen [-].
            tradeoff (list[TradeoffRow] | Unset): Widest range per cap on the largest radius.
            variables (list[DesignVariable] | Unset): Which quantities matter and which are free.
            verification (None | Unset | Verification): Independent check; absent only when there is no design.
            warnings (list[DesignWarning] | Unset): Numbers an engineer would question (a design can be feasible and
                warned).
     """

    feasible: bool
    objective: PulleyDesignResultObjective
    anchor_clearance_deg: float | None | Unset = UNSET
    anchor_direction_deg: float | None | Unset = UNSET
    approximation: Approximation | None | Unset = UNSET
    buildable: bool | None | Unset = UNSET
    candidates: list[Candidate] | Unset = UNSET
    code: None | str | Unset = UNSET
    design: None | PulleyResult | Unset = UNSET
    design_problem: None | PulleyProblem | Unset = UNSET
    example_choice: bool | Unset = False
    min_moment_arm: float | None | Unset = UNSET
    notes: list[str] | Unset = UNSET
    objective_unit: None | str | Unset = UNSET
    objective_value: float | None | Unset = UNSET
    part_number: None | str | Unset = UNSET
    peak_energy: float | None | Unset = UNSET
    reason: None | str | Unset = UNSET
    robustness: None | Robustness | Unset = UNSET
    springs_in_parallel: int | None | Unset = UNSET
    tradeoff: list[TradeoffRow] | Unset = UNSET
    variables: list[DesignVariable] | Unset = UNSET
    verification: None | Unset | Verification = UNSET
    warnings: list[DesignWarning] | Unset = UNSET





    def to_dict(self) -> dict[str, Any]:
        from ..models.approximation import Approximation # noqa: PLC0415
        from ..models.candidate import Candidate # noqa: PLC0415
        from ..models.design_variable import DesignVariable # noqa: PLC0415
        from ..models.design_warning import DesignWarning # noqa: PLC0415
        from ..models.pulley_problem import PulleyProblem # noqa: PLC0415
        from ..models.pulley_result import PulleyResult # noqa: PLC0415
        from ..models.robustness import Robustness # noqa: PLC0415
        from ..models.tradeoff_row import TradeoffRow # noqa: PLC0415
        from ..models.verification import Verification # noqa: PLC0415
        feasible = self.feasible

        objective = self.objective.value

        anchor_clearance_deg: float | None | Unset
        if isinstance(self.anchor_clearance_deg, Unset):
            anchor_clearance_deg = UNSET
        else:
            anchor_clearance_deg = self.anchor_clearance_deg

        anchor_direction_deg: float | None | Unset
        if isinstance(self.anchor_direction_deg, Unset):
            anchor_direction_deg = UNSET
        else:
            anchor_direction_deg = self.anchor_direction_deg

        approximation: dict[str, Any] | None | Unset
        if isinstance(self.approximation, Unset):
            approximation = UNSET
        elif isinstance(self.approximation, Approximation):
            approximation = self.approximation.to_dict()
        else:
            approximation = self.approximation

        buildable: bool | None | Unset
        if isinstance(self.buildable, Unset):
            buildable = UNSET
        else:
            buildable = self.buildable

        candidates: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.candidates, Unset):
            candidates = []
            for candidates_item_data in self.candidates:
                candidates_item = candidates_item_data.to_dict()
                candidates.append(candidates_item)



        code: None | str | Unset
        if isinstance(self.code, Unset):
            code = UNSET
        else:
            code = self.code

        design: dict[str, Any] | None | Unset
        if isinstance(self.design, Unset):
            design = UNSET
        elif isinstance(self.design, PulleyResult):
            design = self.design.to_dict()
        else:
            design = self.design

        design_problem: dict[str, Any] | None | Unset
        if isinstance(self.design_problem, Unset):
            design_problem = UNSET
        elif isinstance(self.design_problem, PulleyProblem):
            design_problem = self.design_problem.to_dict()
        else:
            design_problem = self.design_problem

        example_choice = self.example_choice

        min_moment_arm: float | None | Unset
        if isinstance(self.min_moment_arm, Unset):
            min_moment_arm = UNSET
        else:
            min_moment_arm = self.min_moment_arm

        notes: list[str] | Unset = UNSET
        if not isinstance(self.notes, Unset):
            notes = self.notes



        objective_unit: None | str | Unset
        if isinstance(self.objective_unit, Unset):
            objective_unit = UNSET
        else:
            objective_unit = self.objective_unit

        objective_value: float | None | Unset
        if isinstance(self.objective_value, Unset):
            objective_value = UNSET
        else:
            objective_value = self.objective_value

        part_number: None | str | Unset
        if isinstance(self.part_number, Unset):
            part_number = UNSET
        else:
            part_number = self.part_number

        peak_energy: float | None | Unset
        if isinstance(self.peak_energy, Unset):
            peak_energy = UNSET
        else:
            peak_energy = self.peak_energy

        reason: None | str | Unset
        if isinstance(self.reason, Unset):
            reason = UNSET
        else:
            reason = self.reason

        robustness: dict[str, Any] | None | Unset
        if isinstance(self.robustness, Unset):
            robustness = UNSET
        elif isinstance(self.robustness, Robustness):
            robustness = self.robustness.to_dict()
        else:
            robustness = self.robustness

        springs_in_parallel: int | None | Unset
        if isinstance(self.springs_in_parallel, Unset):
            springs_in_parallel = UNSET
        else:
            springs_in_parallel = self.springs_in_parallel

        tradeoff: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.tradeoff, Unset):
            tradeoff = []
            for tradeoff_item_data in self.tradeoff:
                tradeoff_item = tradeoff_item_data.to_dict()
                tradeoff.append(tradeoff_item)



        variables: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.variables, Unset):
            variables = []
            for variables_item_data in self.variables:
                variables_item = variables_item_data.to_dict()
                variables.append(variables_item)



        verification: dict[str, Any] | None | Unset
        if isinstance(self.verification, Unset):
            verification = UNSET
        elif isinstance(self.verification, Verification):
            verification = self.verification.to_dict()
        else:
            verification = self.verification

        warnings: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.warnings, Unset):
            warnings = []
            for warnings_item_data in self.warnings:
                warnings_item = warnings_item_data.to_dict()
                warnings.append(warnings_item)




        field_dict: dict[str, Any] = {}

        field_dict.update({
            "feasible": feasible,
            "objective": objective,
        })
        if anchor_clearance_deg is not UNSET:
            field_dict["anchor_clearance_deg"] = anchor_clearance_deg
        if anchor_direction_deg is not UNSET:
            field_dict["anchor_direction_deg"] = anchor_direction_deg
        if approximation is not UNSET:
            field_dict["approximation"] = approximation
        if buildable is not UNSET:
            field_dict["buildable"] = buildable
        if candidates is not UNSET:
            field_dict["candidates"] = candidates
        if code is not UNSET:
            field_dict["code"] = code
        if design is not UNSET:
            field_dict["design"] = design
        if design_problem is not UNSET:
            field_dict["design_problem"] = design_problem
        if example_choice is not UNSET:
            field_dict["example_choice"] = example_choice
        if min_moment_arm is not UNSET:
            field_dict["min_moment_arm"] = min_moment_arm
        if notes is not UNSET:
            field_dict["notes"] = notes
        if objective_unit is not UNSET:
            field_dict["objective_unit"] = objective_unit
        if objective_value is not UNSET:
            field_dict["objective_value"] = objective_value
        if part_number is not UNSET:
            field_dict["part_number"] = part_number
        if peak_energy is not UNSET:
            field_dict["peak_energy"] = peak_energy
        if reason is not UNSET:
            field_dict["reason"] = reason
        if robustness is not UNSET:
            field_dict["robustness"] = robustness
        if springs_in_parallel is not UNSET:
            field_dict["springs_in_parallel"] = springs_in_parallel
        if tradeoff is not UNSET:
            field_dict["tradeoff"] = tradeoff
        if variables is not UNSET:
            field_dict["variables"] = variables
        if verification is not UNSET:
            field_dict["verification"] = verification
        if warnings is not UNSET:
            field_dict["warnings"] = warnings

        return field_dict



    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.approximation import Approximation # noqa: PLC0415
        from ..models.candidate import Candidate # noqa: PLC0415
        from ..models.design_variable import DesignVariable # noqa: PLC0415
        from ..models.design_warning import DesignWarning # noqa: PLC0415
        from ..models.pulley_problem import PulleyProblem # noqa: PLC0415
        from ..models.pulley_result import PulleyResult # noqa: PLC0415
        from ..models.robustness import Robustness # noqa: PLC0415
        from ..models.tradeoff_row import TradeoffRow # noqa: PLC0415
        from ..models.verification import Verification # noqa: PLC0415
        d = dict(src_dict)
        feasible = d.pop("feasible")

        objective = PulleyDesignResultObjective(d.pop("objective"))




        def _parse_anchor_clearance_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        anchor_clearance_deg = _parse_anchor_clearance_deg(d.pop("anchor_clearance_deg", UNSET))


        def _parse_anchor_direction_deg(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        anchor_direction_deg = _parse_anchor_direction_deg(d.pop("anchor_direction_deg", UNSET))


        def _parse_approximation(data: object) -> Approximation | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                approximation_type_0 = Approximation.from_dict(data)



                return approximation_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Approximation | None | Unset, data)

        approximation = _parse_approximation(d.pop("approximation", UNSET))


        def _parse_buildable(data: object) -> bool | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        buildable = _parse_buildable(d.pop("buildable", UNSET))


        _candidates = d.pop("candidates", UNSET)
        candidates: list[Candidate] | Unset = UNSET
        if _candidates is not UNSET:
            candidates = []
            for candidates_item_data in _candidates:
                candidates_item = Candidate.from_dict(candidates_item_data)



                candidates.append(candidates_item)


        def _parse_code(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        code = _parse_code(d.pop("code", UNSET))


        def _parse_design(data: object) -> None | PulleyResult | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                design_type_0 = PulleyResult.from_dict(data)



                return design_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PulleyResult | Unset, data)

        design = _parse_design(d.pop("design", UNSET))


        def _parse_design_problem(data: object) -> None | PulleyProblem | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                design_problem_type_0 = PulleyProblem.from_dict(data)



                return design_problem_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PulleyProblem | Unset, data)

        design_problem = _parse_design_problem(d.pop("design_problem", UNSET))


        example_choice = d.pop("example_choice", UNSET)

        def _parse_min_moment_arm(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        min_moment_arm = _parse_min_moment_arm(d.pop("min_moment_arm", UNSET))


        notes = cast(list[str], d.pop("notes", UNSET))


        def _parse_objective_unit(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        objective_unit = _parse_objective_unit(d.pop("objective_unit", UNSET))


        def _parse_objective_value(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        objective_value = _parse_objective_value(d.pop("objective_value", UNSET))


        def _parse_part_number(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        part_number = _parse_part_number(d.pop("part_number", UNSET))


        def _parse_peak_energy(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        peak_energy = _parse_peak_energy(d.pop("peak_energy", UNSET))


        def _parse_reason(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        reason = _parse_reason(d.pop("reason", UNSET))


        def _parse_robustness(data: object) -> None | Robustness | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                robustness_type_0 = Robustness.from_dict(data)



                return robustness_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Robustness | Unset, data)

        robustness = _parse_robustness(d.pop("robustness", UNSET))


        def _parse_springs_in_parallel(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        springs_in_parallel = _parse_springs_in_parallel(d.pop("springs_in_parallel", UNSET))


        _tradeoff = d.pop("tradeoff", UNSET)
        tradeoff: list[TradeoffRow] | Unset = UNSET
        if _tradeoff is not UNSET:
            tradeoff = []
            for tradeoff_item_data in _tradeoff:
                tradeoff_item = TradeoffRow.from_dict(tradeoff_item_data)



                tradeoff.append(tradeoff_item)


        _variables = d.pop("variables", UNSET)
        variables: list[DesignVariable] | Unset = UNSET
        if _variables is not UNSET:
            variables = []
            for variables_item_data in _variables:
                variables_item = DesignVariable.from_dict(variables_item_data)



                variables.append(variables_item)


        def _parse_verification(data: object) -> None | Unset | Verification:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                verification_type_0 = Verification.from_dict(data)



                return verification_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Unset | Verification, data)

        verification = _parse_verification(d.pop("verification", UNSET))


        _warnings = d.pop("warnings", UNSET)
        warnings: list[DesignWarning] | Unset = UNSET
        if _warnings is not UNSET:
            warnings = []
            for warnings_item_data in _warnings:
                warnings_item = DesignWarning.from_dict(warnings_item_data)



                warnings.append(warnings_item)


        pulley_design_result = cls(
            feasible=feasible,
            objective=objective,
            anchor_clearance_deg=anchor_clearance_deg,
            anchor_direction_deg=anchor_direction_deg,
            approximation=approximation,
            buildable=buildable,
            candidates=candidates,
            code=code,
            design=design,
            design_problem=design_problem,
            example_choice=example_choice,
            min_moment_arm=min_moment_arm,
            notes=notes,
            objective_unit=objective_unit,
            objective_value=objective_value,
            part_number=part_number,
            peak_energy=peak_energy,
            reason=reason,
            robustness=robustness,
            springs_in_parallel=springs_in_parallel,
            tradeoff=tradeoff,
            variables=variables,
            verification=verification,
            warnings=warnings,
        )

        return pulley_design_result

