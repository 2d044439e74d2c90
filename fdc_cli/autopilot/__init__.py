"""The Beaver autopilot of FDC (APILOT1–3) as compiled components (spec 07).

- `schema.AutopilotSection`: the scenario section `autopilot:`
- `encode.encode_autopilot`: the section → parameter vector, initial states, discrete state
- `arrays.stack_autopilots`: the members' encoded autopilots → `AutopilotArrays`, the named
  record the integration loop takes; `modes.mode_changes`: the mode-change log of a member
- `mode_table`: the modes (names, codes, aliases, phases) that everything else derives from
- `kernels`: autopilot_deflections, autopilot_derivative, autopilot_update, autopilot_signals
  (called by the integration loop; see docs/autopilot.md)
- the components: sensors, schedules, symmetric and asymmetric laws, modes, references,
  limiters, delay, actuators; the vector layouts in `layout`
"""

from .arrays import AutopilotArrays, stack_autopilots
from .encode import EncodedAutopilot, encode_autopilot
from .modes import mode_changes
from .schema import AutopilotSection, check_navaids

__all__ = [
    "AutopilotArrays",
    "AutopilotSection",
    "EncodedAutopilot",
    "check_navaids",
    "encode_autopilot",
    "mode_changes",
    "stack_autopilots",
]
