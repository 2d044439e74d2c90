"""Atmospheric turbulence: Dryden and von Kármán filters driven by band-limited white noise.

Each body axis (ug, vg, wg) is a linear filter H(s) = K N(τs)/D(τs) of unit-intensity white
noise, τ = L/V, K = σ g √τ with g chosen so that the output variance is exactly σ²
(∫|H(jω)|² dω/2π = σ²). The filter is realised in controllable canonical form in s with
τ-dependent coefficients, which for the Dryden forms is exactly FDC's airspeed-varying
UDRYD2/VDRYD2/WDRYD2 (spec 04 §4.2):

    x' = A(τ) x + B w,    y = C(τ) x,    y' = C(τ) x'     (white noise w feeds through y')

With V fixed (constant-coefficient forms), τ = L/V_fixed.

Forms (p = τ s):
  Dryden u:      N = 1,              D = 1 + p                        (g = √2)
  Dryden v, w:   N = 1 + √3 p,       D = (1 + p)²                     (g = 1)
  von Kármán u:  N = 1 + 0.25 p,     D = 1 + 1.357 p + 0.1987 p²
  von Kármán v, w: N = 1 + 2.7478 p + 0.3398 p²,
                 D = 1 + 2.9958 p + 1.9754 p² + 0.1539 p³
(MIL-HDBK-1797 rational approximations, as in the MathWorks Aerospace Blockset; g computed
numerically, which also removes the approximations' own variance error.)

Scale lengths L are in the MIL-F-8785C convention, FDC's: the Dryden lateral and vertical
forms use L where MIL-HDBK-1797 writes 2L with half the length (the von Kármán v, w forms
above, written with 2L_1797/V in the handbook, have τ = L/V here). The scenario converts a
MIL-HDBK-1797 length once, at the boundary.

The rates ug', vg', wg' contain the white noise itself (relative degree one), so their sampled
variance grows as 1/Δt; the velocities, and the airspeed and attitudes they drive, do not.

White noise: a Gaussian sequence held over a fixed noise sample time Δt with variance 1/Δt
(Simulink's band-limited white noise of power 1), an independent seeded stream per axis, so the
turbulence depends on the seed and Δt only, not on the integrator or the output interval.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..model._jit import kernel

MAX_ORDER = 3
#: row layout of one axis: order n, gain g·σ, scale length L_eff [m], fixed speed (0: use V),
#: denominator d0..d3 (d_n the highest), numerator n0..n2
COL_ORDER, COL_GAIN, COL_LENGTH, COL_FIXED_V, COL_D, COL_N = 0, 1, 2, 3, 4, 8
AXIS_WIDTH = 11


@dataclass(frozen=True)
class FilterForm:
    numerator: tuple[float, ...]  # n0, n1, ... in p = τ s
    denominator: tuple[float, ...]  # d0, d1, ..., d_n
    length_factor: float = 1.0  # τ = length_factor · L / V
    unit_gain: float | None = None  # exact g when known


SQ3 = math.sqrt(3.0)
FORMS = {
    ("dryden", "u"): FilterForm((1.0,), (1.0, 1.0), unit_gain=math.sqrt(2.0)),
    ("dryden", "v"): FilterForm((1.0, SQ3), (1.0, 2.0, 1.0), unit_gain=1.0),
    ("von_karman", "u"): FilterForm((1.0, 0.25), (1.0, 1.357, 0.1987)),
    ("von_karman", "v"): FilterForm((1.0, 2.7478, 0.3398), (1.0, 2.9958, 1.9754, 0.1539)),
}


def _form(model: str, axis: str) -> FilterForm:
    return FORMS[(model, "u" if axis == "u" else "v")]


def unit_variance_gain(form: FilterForm) -> float:
    """g such that σ g √τ N(τs)/D(τs) has variance σ² for unit-intensity white noise."""
    if form.unit_gain is not None:
        return form.unit_gain
    from scipy.integrate import quad

    def power(x):
        s = 1j * x
        num = sum(c * s**k for k, c in enumerate(form.numerator))
        den = sum(c * s**k for k, c in enumerate(form.denominator))
        return abs(num / den) ** 2

    integral = 2.0 * quad(power, 0.0, np.inf, limit=400)[0] / (2.0 * math.pi)
    return 1.0 / math.sqrt(integral)


def encode_axis(model: str, axis: str, sigma: float, length: float, fixed_speed: float = 0.0):
    """One axis row for the kernel (sigma [m/s], scale length [m]; fixed_speed 0 = use V)."""
    form = _form(model, axis)
    row = np.zeros(AXIS_WIDTH)
    n = len(form.denominator) - 1
    row[COL_ORDER] = n
    row[COL_GAIN] = sigma * unit_variance_gain(form)
    row[COL_LENGTH] = form.length_factor * length
    row[COL_FIXED_V] = fixed_speed
    row[COL_D : COL_D + n + 1] = form.denominator
    row[COL_N : COL_N + len(form.numerator)] = form.numerator
    return row


def psd(model: str, axis: str, sigma: float, length: float, V: float, omega: np.ndarray):
    """Two-sided power spectral density |H(jω)|² [(m/s)² s/rad · 2π] of an axis' output.

    The variance is ∫ psd dω / 2π over all ω (both signs).
    """
    form = _form(model, axis)
    tau = form.length_factor * length / V
    K = sigma * unit_variance_gain(form) * math.sqrt(tau)
    s = 1j * omega * tau
    num = sum(c * s**k for k, c in enumerate(form.numerator))
    den = sum(c * s**k for k, c in enumerate(form.denominator))
    return np.abs(K * num / den) ** 2


def white_noise(seed: int, samples: int, dt: float, fdc_compatible: bool = False) -> np.ndarray:
    """Band-limited white noise (samples, 3): variance 1/dt per sample, a stream per axis.

    fdc_compatible: variance 1 per sample, as FDC (its turbulence strength then depends on dt).
    """
    streams = np.random.SeedSequence(seed).spawn(3)
    scale = 1.0 if fdc_compatible else 1.0 / math.sqrt(dt)
    columns = [np.random.default_rng(s).standard_normal(samples) * scale for s in streams]
    return np.ascontiguousarray(np.column_stack(columns))


@kernel
def _coefficients(row, V, ac):
    """Companion coefficients a_i = (d_i/d_n) τ^(i-n) into ac[i] and output coefficients
    c_i = K n_i τ^(i-n) / d_n into ac[MAX_ORDER + i]."""
    n = int(row[COL_ORDER])
    speed = row[COL_FIXED_V] if row[COL_FIXED_V] > 0.0 else V
    inverse = speed / row[COL_LENGTH]  # 1/τ
    K = row[COL_GAIN] / math.sqrt(inverse)
    scale = 1.0 / row[COL_D + n]
    for i in range(n - 1, -1, -1):  # scale = τ^(i-n) / d_n
        scale *= inverse
        ac[i] = row[COL_D + i] * scale
        ac[MAX_ORDER + i] = K * row[COL_N + i] * scale
    return n


@kernel
def turbulence(y, offset, rows, noise, ydot, gust, ac):
    """Filter state derivatives into ydot[offset:] and gust (6,) = [ug, vg, wg, rates].

    y: the combined state (V = y[0]); rows (3, AXIS_WIDTH) the u, v, w filters; noise (3,)
    the white-noise samples held over this step; ac (2 MAX_ORDER,) scratch space.
    """
    V = y[0]
    k = offset
    for axis in range(3):
        n = _coefficients(rows[axis], V, ac)
        # x_j' = x_{j+1}; x_n' = w - sum a_i x_{i+1}
        last = noise[axis]
        for i in range(n):
            last -= ac[i] * y[k + i]
        out = 0.0
        rate = 0.0
        for i in range(n):
            derivative = y[k + i + 1] if i < n - 1 else last
            ydot[k + i] = derivative
            out += ac[MAX_ORDER + i] * y[k + i]
            rate += ac[MAX_ORDER + i] * derivative
        gust[axis] = out
        gust[3 + axis] = rate
        k += n


def stationary_initial_state(
    rows: np.ndarray, V: float, rng: np.random.Generator, intensity: float = 1.0
) -> np.ndarray:
    """A draw from the filters' stationary distribution (so turbulence is stationary at t = 0).

    Solves the Lyapunov equation A P + P Aᵀ + q B Bᵀ = 0 for each axis at airspeed V, with q
    the intensity of the driving white noise.
    """
    from scipy.linalg import solve_continuous_lyapunov

    states = []
    for row in rows:
        n = int(row[COL_ORDER])
        ac = np.empty(2 * MAX_ORDER)
        _coefficients(row, V, ac)
        a = ac[:MAX_ORDER]
        A = np.zeros((n, n))
        A[:-1, 1:] = np.eye(n - 1)
        A[-1, :] = -a[:n]
        B = np.zeros((n, 1))
        B[-1, 0] = 1.0
        P = solve_continuous_lyapunov(A, -intensity * (B @ B.T))
        L = np.linalg.cholesky(P + 1e-300 * np.eye(n))
        states.append(L @ rng.standard_normal(n))
    return np.concatenate(states)
