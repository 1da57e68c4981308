from enum import StrEnum

class PulleyDesignProblemObjective(StrEnum):
    LEAST_ENERGY = "least_energy"
    MOST_ROBUST = "most_robust"
    SMALLEST_RADIUS = "smallest_radius"
    WIDEST_RANGE = "widest_range"

    def __str__(self) -> str:
        return str(self.value)
