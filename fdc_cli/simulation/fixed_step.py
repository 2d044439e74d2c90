"""The fixed-step methods of the compiled loop (kernel.py): RK4, Euler and the Adams-Bashforth
methods AB2 and AB3, which start with RK4 steps until their history holds the derivatives
they need.

    y_{k+1} = y_k + h/6 (f1 + 2 f2 + 2 f3 + f4)              RK4
    y_{k+1} = y_k + h f_k                                     Euler
    y_{k+1} = y_k + h (3/2 f_k - 1/2 f_{k-1})                 AB2
    y_{k+1} = y_k + h (23 f_k - 16 f_{k-1} + 5 f_{k-2}) / 12  AB3
"""

from __future__ import annotations

from ..model._jit import inline_kernel

EULER, RK4, AB2, AB3 = range(4)
METHODS = {"euler": EULER, "rk4": RK4, "ab2": AB2, "ab3": AB3}


@inline_kernel
def rk4_step(method, history):
    """Whether the step is an RK4 step: RK4 itself, or the start of an Adams-Bashforth method
    that has fewer derivatives in its history than it needs (AB2: 1, AB3: 2)."""
    return method == RK4 or (method == AB2 and history < 1) or (method == AB3 and history < 2)


@inline_kernel
def _push(hist, f):
    """Shift the Adams-Bashforth history and store the newest derivative."""
    for j in range(f.shape[0]):
        hist[2, j] = hist[1, j]
        hist[1, j] = hist[0, j]
        hist[0, j] = f[j]


@inline_kernel
def take_step(y, stages, hist, method, h, rk):
    """y from t_k to t_k + h from the step's evaluations (stages: f1..f4) by RK4 (rk: RK4, or
    an Adams-Bashforth method's start: rk4_step), Euler, AB2 or AB3 (hist: their history,
    newest first). Returns the number of derivatives it added to the history (0 or 1)."""
    ny = y.shape[0]
    f1, f2, f3, f4 = stages[0], stages[1], stages[2], stages[3]
    if rk:
        for j in range(ny):
            y[j] += h / 6.0 * (f1[j] + 2.0 * f2[j] + 2.0 * f3[j] + f4[j])
        if method == RK4:
            return 0
        _push(hist, f1)  # keep f(t_k) for the multistep methods
        return 1
    if method == EULER:
        for j in range(ny):
            y[j] += h * f1[j]
        return 0
    _push(hist, f1)
    if method == AB2:
        for j in range(ny):
            y[j] += h * (1.5 * hist[0, j] - 0.5 * hist[1, j])
    else:
        for j in range(ny):
            y[j] += h * (23.0 * hist[0, j] - 16.0 * hist[1, j] + 5.0 * hist[2, j]) / 12.0
    return 1
