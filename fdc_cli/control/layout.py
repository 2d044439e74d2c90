"""The rows of an encoded controller, described by name (read by kernels.py).

A block row says what the block is and where its numbers are:

    kind      the block kind code (KINDS)
    phase     continuous controllers: 0 computed before the aircraft model, 1 after it
    wire      first row of its inputs in the wire table; n_wires how many
    param     first of its parameters in the parameter vector; n_params how many
    state     first of its continuous states (from the controller's first state); n_states
    disc      first of its discrete states in the discrete-state vector; n_disc
    out       its output's place in the bus

A wire row is (bus index, factor ±1). An output row connects a bus value to an aircraft
input, directly or through an actuator (ACTUATOR columns).
The discrete-state vector starts with the sample clock and the held references and outputs
(discrete controllers: the values computed at the last sample).
"""

from __future__ import annotations

from ..layout import Layout

KINDS = (
    "gain", "sum", "product", "integrator", "pid", "linear", "saturation", "rate_limit",
    "dead_zone", "switch", "lookup", "gain_schedule", "delay_samples", "sample_hold",
    "quantizer", "noise", "polynomial", "function",
)  # fmt: skip
(GAIN, SUM, PRODUCT, INTEGRATOR, PID, LINEAR, SATURATION, RATE_LIMIT, DEAD_ZONE, SWITCH,
 LOOKUP, SCHEDULE, DELAY_SAMPLES, SAMPLE_HOLD, QUANTIZER, NOISE, POLYNOMIAL,
 FUNCTION) = range(len(KINDS))  # fmt: skip

BLOCK_ROW = Layout("kind", "phase", "wire", "n_wires", "param", "n_params", "state",
                   "n_states", "disc", "n_disc", "out")  # fmt: skip
(B_KIND, B_PHASE, B_WIRE, B_N_WIRES, B_PARAM, B_N_PARAMS, B_STATE, B_N_STATES, B_DISC,
 B_N_DISC, B_OUT) = BLOCK_ROW.offsets()  # fmt: skip
WIRE_ROW = Layout("bus", "factor")
W_BUS, W_FACTOR = WIRE_ROW.offsets()

#: kind-specific parameters, in order (LINEAR: n, m, then A, B, C, D row by row; the tables:
#: dims, n1, n2, breakpoints, values; POLYNOMIAL: n, then c0 … c(n-1))
PARAMETERS = {
    "gain": ("gain",),
    "sum": ("bias",),
    "integrator": ("gain", "low", "high", "initial"),
    "pid": ("kp", "ki", "kd", "tau", "low", "high", "anti_windup", "tracking"),
    "saturation": ("low", "high"),
    "rate_limit": ("rate", "tau"),
    "dead_zone": ("width",),
    "switch": ("threshold", "above", "latch"),
    "delay_samples": ("samples",),
    "sample_hold": ("period",),
    "quantizer": ("resolution",),
    "noise": ("sigma", "sample_time", "stream"),
    "function": ("function",),  # its place in blocks.FUNCTIONS
}
AW_NONE, AW_CLAMPING, AW_BACK_CALCULATION = 0, 1, 2
ANTI_WINDUP = {"none": AW_NONE, "clamping": AW_CLAMPING, "back_calculation": AW_BACK_CALCULATION}

ACTUATOR = Layout("input", "bus", "factor", "type", "tau", "omega", "zeta", "rate", "low",
                  "high", "state")  # fmt: skip
(A_INPUT, A_BUS, A_FACTOR, A_TYPE, A_TAU, A_OMEGA, A_ZETA, A_RATE, A_LOW, A_HIGH,
 A_STATE) = ACTUATOR.offsets()  # fmt: skip
DIRECT, FIRST_ORDER, SECOND_ORDER = 0, 1, 2
ACTUATOR_TYPES = {"first_order": FIRST_ORDER, "second_order": SECOND_ORDER}
ACTUATOR_STATES = {DIRECT: (), FIRST_ORDER: ("position",), SECOND_ORDER: ("position", "rate")}

#: the call frame of a controller's compiled blocks (generated.py), filled by kernels.py: the
#: addresses of the member's arrays they read (aux: the body-axis wind before the aircraft
#: model, its outputs after it) and the index of the controller's first state
FRAME = Layout("bus", "params", "disc", "refs", "pieces", "table_time", "table_value",
               "actuators", "aux", "offset")  # fmt: skip
(F_BUS, F_PARAMS, F_DISC, F_REFS, F_PIECES, F_TABLE_TIME, F_TABLE_VALUE, F_ACTUATORS, F_AUX,
 F_OFFSET) = FRAME.offsets()  # fmt: skip

#: the head of the discrete-state vector; the held references and outputs follow
DISC_HEAD = Layout("next_sample")
D_NEXT_SAMPLE = DISC_HEAD.offset("next_sample")
D_HELD = DISC_HEAD.stop
