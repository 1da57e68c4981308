from enum import StrEnum

class PlanarLimitsObjective(StrEnum):
    ENERGY = "energy"
    MAX_FORCE = "max_force"
    SPRINGS = "springs"

    def __str__(self) -> str:
        return str(self.value)
