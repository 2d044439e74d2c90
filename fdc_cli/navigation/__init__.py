"""Radio navigation: ILS localizer and glideslope, VOR and DME (spec 05; docs/navigation.md).

Physics in compiled scalar kernels (`ils_signals`, `vor_signals`, `dme_signals`, and the
dispatcher `navaid_signals`/`all_navaid_signals`) working on float64 parameter vectors
(layout.py); the scenario section `navaids:` (navaids.NavaidsSection); encoding, seeded noise
and evaluation on recorded states (signals.py).
"""

from .dme import dme, dme_signals
from .ils import category_errors, ils, ils_signals, sensitivities
from .layout import DME_SIGNALS, ILS_SIGNALS, N_OUT, N_PARAMS, SIGNALS_OF, VOR_SIGNALS, NavSignal
from .navaids import NavaidsSection
from .noise import NoiseTable, noise_at
from .signals import (
    EncodedNavaids,
    all_navaid_signals,
    descriptions,
    encode_navaids,
    navaid_signals,
    navigation_signals,
    noise_sequences,
    signal_info,
    units,
)
from .vor import vor, vor_signals

__all__ = [
    "DME_SIGNALS",
    "ILS_SIGNALS",
    "N_OUT",
    "N_PARAMS",
    "SIGNALS_OF",
    "VOR_SIGNALS",
    "EncodedNavaids",
    "NavSignal",
    "NavaidsSection",
    "NoiseTable",
    "all_navaid_signals",
    "category_errors",
    "descriptions",
    "dme",
    "dme_signals",
    "encode_navaids",
    "ils",
    "ils_signals",
    "navaid_signals",
    "navigation_signals",
    "noise_at",
    "noise_sequences",
    "sensitivities",
    "signal_info",
    "units",
    "vor",
    "vor_signals",
]
