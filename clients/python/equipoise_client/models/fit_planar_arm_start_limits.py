from enum import StrEnum

class FitPlanarArmStartLimits(StrEnum):
    BUILDABLE = "buildable"
    NONE = "none"

    def __str__(self) -> str:
        return str(self.value)
