from enum import StrEnum

class SpringFitProblemObjective(StrEnum):
    MINIMAX = "minimax"
    MIN_STIFFNESS = "min_stiffness"
    RMS = "rms"

    def __str__(self) -> str:
        return str(self.value)
