"""The linear blocks as state-space realisations (A, B, C, D), and their discretisation.

Transfer functions, lead-lags, washouts, first- and second-order filters and Padé delays are
realised in controllable canonical form (scipy.signal.tf2ss); a discrete controller uses the
Tustin or zero-order-hold equivalent at its sample period (scipy.signal.cont2discrete).
"""

from __future__ import annotations

import math

import numpy as np

LINEAR_TYPES = (
    "transfer_function", "state_space", "lead_lag", "washout", "first_order", "lag",
    "low_pass", "second_order", "transport_delay",
)  # fmt: skip

Realisation = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]


def transfer_function(block) -> tuple[np.ndarray, np.ndarray]:
    """(num, den) of a single-input linear block, descending powers of s."""
    kind = block.type
    if kind == "transfer_function":
        return np.trim_zeros(np.asarray(block.num, float), "f"), np.trim_zeros(
            np.asarray(block.den, float), "f"
        )
    if kind == "lead_lag":
        return (
            block.gain * np.array([block.lead_time_constant, 1.0]),
            np.array([block.lag_time_constant, 1.0]),
        )
    if kind == "washout":
        T = block.time_constant
        return np.array([block.gain * T, 0.0]), np.array([T, 1.0])
    if kind in ("first_order", "lag", "low_pass"):
        T = block.time_constant or 1.0 / (2.0 * math.pi * block.cutoff_hz)
        return np.array([block.gain]), np.array([T, 1.0])
    if kind == "second_order":
        w = 2.0 * math.pi * block.natural_frequency_hz
        return np.array([block.gain * w * w]), np.array([1.0, 2.0 * block.damping * w, w * w])
    if kind == "transport_delay":
        return pade(block.delay, block.pade_order)
    raise KeyError(kind)


def pade(delay: float, order: int) -> tuple[np.ndarray, np.ndarray]:
    """(num, den) of the Padé approximation of exp(-delay s) (python-control's control.pade)."""
    import control

    num, den = control.pade(delay, order)
    return np.asarray(num, float), np.asarray(den, float)


def realisation(block) -> Realisation:
    """(A n×n, B n×m, C 1×n, D 1×m) of a linear block with m inputs."""
    if block.type == "state_space":
        A = np.asarray(block.A, float).reshape(len(block.A), -1)
        n, m = A.shape[0], len(block.inputs)
        B = np.asarray(block.B, float).reshape(n, m)
        C = np.asarray(block.C, float).reshape(1, n)
        D = np.zeros((1, m)) if block.D is None else np.asarray(block.D, float).reshape(1, m)
        return A, B, C, D
    from scipy.signal import tf2ss

    num, den = transfer_function(block)
    if len(den) == 1:  # a pure gain
        return np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), np.array([[num[0] / den[0]]])
    A, B, C, D = tf2ss(num, den)
    return A, B, C.reshape(1, -1), D.reshape(1, 1)


def discretised(real: Realisation, period: float, method: str) -> Realisation:
    """The discrete equivalent x[k+1] = Ad x[k] + Bd u[k], y = Cd x + Dd u (method: tustin,
    zoh)."""
    A, B, C, D = real
    if A.shape[0] == 0:
        return real
    from scipy.signal import cont2discrete

    Ad, Bd, Cd, Dd, _ = cont2discrete(
        (A, B, C, D), period, method="bilinear" if method == "tustin" else "zoh"
    )
    return Ad, Bd, Cd.reshape(1, -1), Dd.reshape(1, -1)


def linear_problems(block) -> list[tuple[tuple, str]]:
    """Improper, unstable or misshapen linear blocks: (location within the block, message)."""
    if block.type == "state_space":
        return _state_space_problems(block)
    if block.type != "transfer_function":
        return []  # the others are proper and stable by construction
    num, den = transfer_function(block)
    if len(den) == 0:
        return [(("den",), "the denominator is zero")]
    if len(num) == 0:
        return [(("num",), "the numerator is zero")]
    if len(num) > len(den):
        return [
            (
                ("num",),
                f"improper: numerator degree {len(num) - 1} exceeds the denominator's "
                f"{len(den) - 1} (add poles, e.g. a derivative filter)",
            )
        ]
    return _unstable(np.roots(den), ("den",))


def _unstable(poles: np.ndarray, loc: tuple) -> list[tuple[tuple, str]]:
    bad = [p for p in poles if p.real > 1e-9 * max(1.0, abs(p))]
    if not bad:
        return []
    shown = ", ".join(f"{p.real:.4g}{p.imag:+.4g}j" if p.imag else f"{p.real:.4g}" for p in bad)
    return [(loc, f"unstable: poles at {shown} (right half plane)")]


def _state_space_problems(block) -> list[tuple[tuple, str]]:
    n, m = len(block.A), len(block.inputs)
    checks = [
        ("A", [len(row) for row in block.A] == [n] * n, f"{n} × {n}"),
        ("B", len(block.B) == n and all(len(row) == m for row in block.B), f"{n} × {m}"),
        ("C", len(block.C) == n, f"{n} values"),
        ("D", block.D is None or len(block.D) == m, f"{m} values (one per input)"),
    ]
    problems = [((name,), f"must be {shape}") for name, ok, shape in checks if not ok]
    if problems or n == 0:
        return problems
    return _unstable(np.linalg.eigvals(np.asarray(block.A, float)), ("A",))
