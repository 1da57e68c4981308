from enum import StrEnum

class MassSubstitutionProblemAxes(StrEnum):
    INTERSECTING = "intersecting"
    PARALLEL = "parallel"
    SKEW = "skew"

    def __str__(self) -> str:
        return str(self.value)
