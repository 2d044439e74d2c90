"""The Beaver autopilot of FDC (APILOT1–3) as compiled components (spec 07).

- `schema.AutopilotSection`: the scenario section `autopilot:`
- `encode.encode_autopilot`: the section → parameter vector, initial states, discrete state
- `kernels`: autopilot_deflections, autopilot_derivative, autopilot_update, autopilot_signals
  (called by the integration loop; see docs/autopilot.md)
- the components: sensors, schedules, symmetric and asymmetric laws, modes, references,
  limiters, delay, actuators; the vector layouts in `layout`
"""

from .encode import EncodedAutopilot, encode_autopilot
from .schema import AutopilotSection, check_navaids

__all__ = ["AutopilotSection", "EncodedAutopilot", "check_navaids", "encode_autopilot"]
