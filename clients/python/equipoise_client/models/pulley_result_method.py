from enum import StrEnum

class PulleyResultMethod(StrEnum):
    ENDO2010 = "endo2010"
    ENVELOPE = "envelope"

    def __str__(self) -> str:
        return str(self.value)
