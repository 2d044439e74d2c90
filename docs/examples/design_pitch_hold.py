"""The worked design of docs/control-laws.md: a pitch-attitude hold for the Beaver designed
on the linear model with python-control, then checked in fdc.

    python docs/examples/design_pitch_hold.py

1. trim at 45 m/s, 609.6 m and linearise; keep the longitudinal states and the elevator;
2. close a pitch damper (q to the elevator) through the 0.05 s actuator and a PI attitude
   loop around it, and choose the gains from the closed-loop poles and the attitude loop's
   margins (python-control);
3. print the gains: they are those of scenarios/control/controllers/pitch-attitude-hold.yaml,
   which `fdc margins` and the nonlinear runs check (see the page).
"""

from __future__ import annotations

import control
import numpy as np

from fdc_cli import load_aircraft
from fdc_cli.analysis.linearize import linearize
from fdc_cli.analysis.trim import trim
from fdc_cli.analysis.trim_request import TrimRequest

LONGITUDINAL = ("V", "alpha", "q", "theta")


def plant() -> control.StateSpace:
    """Elevator to (q, theta) about the level trim at 45 m/s, 609.6 m, with the actuator."""
    aircraft = load_aircraft("beaver")
    point = trim(aircraft, TrimRequest(speed=45.0, altitude=609.6).condition())
    model = linearize(aircraft, point.x, point.u, outputs=())
    A = model.A[np.ix_(*(2 * [[model.states.index(s) for s in LONGITUDINAL]]))]
    B = model.B[[model.states.index(s) for s in LONGITUDINAL], model.inputs.index("deltae")]
    C = np.eye(4)[[2, 3]]  # q, theta
    aircraft_ss = control.ss(A, B.reshape(4, 1), C, np.zeros((2, 1)),
                             inputs=["deltae"], outputs=["q", "theta"])  # fmt: skip
    actuator = control.tf([1.0], [0.05, 1.0], inputs="command", outputs="deltae")
    return control.interconnect([aircraft_ss, control.ss(actuator)], inputs="command",
                                outputs=["q", "theta"])  # fmt: skip


def attitude_loop(P: control.StateSpace, kq: float, kp: float, ki: float):
    """(closed-loop poles, attitude-loop margins) of the pitch damper kq and the PI attitude
    law kp + ki/s (elevator = PI(theta_ref - theta) + kq q)."""
    damped = control.feedback(P, control.ss([], [], [], [[-kq, 0.0]]), sign=-1)  # +kq q
    theta = damped[1, 0]
    pi = control.tf([kp, ki], [1.0, 0.0])  # negative gains: a positive elevator pitches down
    loop = pi * theta
    closed = control.feedback(loop, 1)
    gm, pm, _, w180, wc, _ = control.stability_margins(loop, returnall=False)
    return control.poles(closed), (gm, pm, w180, wc)


def main() -> None:
    P = plant()
    print("open-loop poles:", np.round(control.poles(P), 3))
    for kq in (0.3, 0.6, 0.9):  # the pitch damper: short-period damping
        damped = control.feedback(P, control.ss([], [], [], [[-kq, 0.0]]), sign=-1)
        _, zeta, _ = control.damp(damped, doprint=False)
        print(f"kq = {kq}: damping ratios {np.round(np.unique(np.round(zeta, 3)), 3)}")
    kq, kp, ki = 0.6, -1.6, -0.5
    poles, (gm, pm, w180, wc) = attitude_loop(P, kq, kp, ki)
    print(f"kq = {kq}, kp = {kp}, ki = {ki}: closed-loop poles {np.round(poles, 3)}")
    print(f"attitude loop: gain margin {20 * np.log10(gm):.1f} dB at {w180:.2f} rad/s, "
          f"phase margin {pm:.1f} deg at {wc:.2f} rad/s")  # fmt: skip


if __name__ == "__main__":
    main()
