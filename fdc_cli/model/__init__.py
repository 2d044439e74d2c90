"""The physics: atmosphere, air data, aerodynamics, propulsion and equations of motion.

Pure computation, no file or terminal I/O.
"""

from .aircraft import Aircraft, Envelope, Term
from .signals import INPUT_NAMES, OUTPUT_NAMES, STATE_NAMES, WIND_NAMES

__all__ = [
    "INPUT_NAMES",
    "OUTPUT_NAMES",
    "STATE_NAMES",
    "WIND_NAMES",
    "Aircraft",
    "Envelope",
    "Term",
]
