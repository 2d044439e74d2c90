"""A simulation stepped from Python, with Python controllers in the loop.

    sim = Simulation("scenarios/oloop1-elevator-block.yaml", members=8)
    sim.step()                         # one model step of every member
    sim.signals["alpha"]               # (members,) [rad], at sim.t
    sim.run(until=20, controller=f, rate_hz=50)   # f(t, signals) -> {"deltae": ...}
    results = sim.results()            # the Results `fdc sim` builds (so far)

The compiled loop of `fdc sim` runs between the Python calls (simulation/step_kernel.py),
so that a stepped run records exactly what `fdc sim` records. docs/python-api.md.
"""

from .simulation import Simulation

__all__ = ["Simulation"]
