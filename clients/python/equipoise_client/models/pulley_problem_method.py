from enum import StrEnum

class PulleyProblemMethod(StrEnum):
    ENDO2010 = "endo2010"
    ENVELOPE = "envelope"

    def __str__(self) -> str:
        return str(self.value)
