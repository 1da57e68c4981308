from enum import StrEnum

class JointPulleyMethod(StrEnum):
    ENDO2010 = "endo2010"
    ENVELOPE = "envelope"

    def __str__(self) -> str:
        return str(self.value)
