"""The Beaver's engine and propeller model (LR-556, FDC's FMPROP).

The engine parameters form a vector (kernel order: ENGINE_PARAMETERS); the thrust and
slipstream effects act only through the propulsive coefficients CXp ... Cnp, which are terms in
the variable dpt (see aerodynamics.py).

  P   = k_kW * [c0 + c1 (pz + pz_offset)(n + n_offset) + (c2 + c3 n)(1 - rho / rho_ref)]   [kW]
  dpt = d0 + d1 * P / (rho V^3 / 2)
"""

from __future__ import annotations

from dataclasses import dataclass

from ._jit import kernel
from .signals import JET_ENGINE_INPUTS, JET_ENGINE_STATES, PISTON_ENGINE_INPUTS, Signal

ENGINE_PARAMETERS = {
    "power_unit_kW": "kW per unit of the power bracket (0.7355: metric horsepower)",
    "c0": "constant term of the power bracket",
    "c1": "manifold-pressure x engine-speed factor [1/(inHg rpm)]",
    "pz_offset_inHg": "manifold-pressure offset [inHg]",
    "n_offset_rpm": "engine-speed offset [rpm]",
    "c2": "altitude-loss constant",
    "c3": "altitude-loss engine-speed factor [1/rpm]",
    "rho_ref": "reference density of the altitude loss [kg/m^3]",
    "d0": "constant of the dpt relation",
    "d1": "power factor of the dpt relation (P in kW, as LR-556 writes it)",
}
N_ENGINE = len(ENGINE_PARAMETERS)
#: the index of each parameter in the engine vector, in ENGINE_PARAMETERS order
(E_UNIT, E_C0, E_C1, E_PZ_OFFSET, E_N_OFFSET, E_C2, E_C3, E_RHO_REF, E_D0, E_D1) = (
    list(ENGINE_PARAMETERS).index(name)
    for name in ("power_unit_kW", "c0", "c1", "pz_offset_inHg", "n_offset_rpm", "c2", "c3",
                 "rho_ref", "d0", "d1")
)  # fmt: skip

#: The Beaver's values (FDC FMPROP / LR-556; spec 01 §1.3).
BEAVER_ENGINE = {
    "power_unit_kW": 0.7355,
    "c0": -326.5,
    "c1": 0.00412,
    "pz_offset_inHg": 7.4,
    "n_offset_rpm": 2010.0,
    "c2": 408.0,
    "c3": -0.0965,
    "rho_ref": 1.225,
    "d0": 0.08696,
    "d1": 191.18,
}


@dataclass(frozen=True)
class PropulsionModel:
    """What a propulsion model adds to an aircraft: its inputs (after the control surfaces, in
    this order) and its own states (after the rigid body's twelve)."""

    type: str  # the aircraft file's propulsion.engine.type
    inputs: tuple[Signal, ...]
    states: tuple[Signal, ...] = ()
    description: str = ""


PISTON_PROPELLER = PropulsionModel(
    "piston-dpt", PISTON_ENGINE_INPUTS, (),
    "piston engine and propeller of LR-556: power from n and pz, thrust through dpt",
)  # fmt: skip
JET_POWER_LAG = PropulsionModel(
    "jet-power-lag", JET_ENGINE_INPUTS, JET_ENGINE_STATES,
    "jet engine: throttle gearing, first-order power lag, thrust tables in altitude and Mach "
    "(model/jet_engine.py)",
)  # fmt: skip
#: the propulsion models by type
PROPULSION_MODELS = {model.type: model for model in (PISTON_PROPELLER, JET_POWER_LAG)}


@kernel
def engine(n, pz, rho, V, e):
    """Return (P [kW], dpt) for engine speed n [rpm], manifold pressure pz [inHg].

    rho [kg/m^3] air density, V [m/s] true airspeed, e the engine parameter vector.
    """
    bracket = (
        e[E_C0]
        + e[E_C1] * (pz + e[E_PZ_OFFSET]) * (n + e[E_N_OFFSET])
        + (e[E_C2] + e[E_C3] * n) * (1.0 - rho / e[E_RHO_REF])
    )
    P = e[E_UNIT] * bracket
    dpt = e[E_D0] + e[E_D1] * P / (0.5 * rho * V * V * V)
    return P, dpt
