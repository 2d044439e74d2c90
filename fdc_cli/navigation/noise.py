"""Receiver noise: seeded, band-limited white noise through the noise models' filters.

Every noise model is a continuous linear filter H(s) driven by white noise of unit intensity
(autocorrelation δ(τ)), so that its output variance is ∫|H(jω)|² dω/2π. As for the turbulence
(spec 04 §4.2), the white noise is drawn at a fixed noise sample time Δt as a Gaussian sequence
of variance 1/Δt held over each interval (band-limited white noise of power 1); the filter is
discretised exactly for that held input (zero-order hold), and its state starts from the
stationary distribution, so the noise is stationary from t = 0. The result depends on time
only: a run's noise is computed once (signals.noise_sequences -> NoiseTable) and looked up in
the compiled loop (`noise_at(values, dt, count, channel, t)`, linear interpolation between
samples; the filters are strictly proper, their outputs continuous).

Models (spec 05 §5.3; outputs in µA for the ILS, rad or m for VOR and DME):

    agard  K/(τs + 1), K = σ·√(2L/V), τ = L/V            AGARD R-632 (LOC L = 130 m, GS L = 85 m,
                                                         σ = 15 µA, V = 40 m/s)
    nasa_gs   3.9875/(s + 0.25)                           NASA CR-2022 glideslope
    nasa_loc  5·(s + 1.5)/((s + 0.35)(s + 10))            NASA CR-2022 localizer
    markov σ·√(2τ)/(τs + 1)                               first-order Gauss-Markov (VOR, DME)

Streams: each noise channel has its own numpy Generator seeded from
SeedSequence(seed, spawn_key=(NAV_DOMAIN, crc32(aid name), component)), so that one aid's
noise does not change when other aids (or the turbulence) are added, and the first k samples do
not depend on the duration.
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass

import numpy as np

from ..model._jit import kernel, managed_kernel

NAV_DOMAIN = 0x4E4156  # "NAV": keeps navigation streams apart from other uses of the seed
DEFAULT_SAMPLE_TIME = 0.01  # [s], when neither the scenario nor the caller gives one

# component codes of the streams (spawn_key's last entry)
COMPONENT_LOC, COMPONENT_GS, COMPONENT_VOR, COMPONENT_DME = 0, 1, 2, 3


@dataclass(frozen=True)
class NoiseFilter:
    """A strictly proper transfer function num(s)/den(s) (highest power first)."""

    num: tuple[float, ...]
    den: tuple[float, ...]
    units: str

    def variance(self) -> float:
        """Output variance for unit-intensity white noise (the continuous Lyapunov equation)."""
        from scipy.linalg import solve_continuous_lyapunov

        A, B, C = self.state_space()
        P = solve_continuous_lyapunov(A, -B @ B.T)
        return float((C @ P @ C.T)[0, 0])

    def state_space(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        from scipy.signal import tf2ss

        A, B, C, D = tf2ss(self.num, self.den)
        if np.any(np.abs(D) > 0):
            raise ValueError("noise filters must be strictly proper")
        return A, B, C


def agard_filter(sigma: float, scale_length: float, speed: float, units: str = "uA"):
    """AGARD R-632: K/(τs + 1), K = σ·√(2L/V), τ = L/V; output standard deviation σ."""
    tau = scale_length / speed
    return NoiseFilter((sigma * math.sqrt(2.0 * tau),), (tau, 1.0), units)


def markov_filter(sigma: float, time_constant: float, units: str):
    """First-order Gauss-Markov noise σ·√(2τ)/(τs + 1): standard deviation σ, correlation τ."""
    return agard_filter(sigma, time_constant, 1.0, units)


NASA_GS = NoiseFilter((3.9875,), (1.0, 0.25), "uA")  # NASA CR-2022
NASA_LOC = NoiseFilter((5.0, 7.5), (1.0, 10.35, 3.5), "uA")  # 5(s + 1.5)/((s + 0.35)(s + 10))


def stream_seed(seed: int, aid: str, component: int) -> np.random.SeedSequence:
    """The SeedSequence of one aid's noise component."""
    return np.random.SeedSequence(
        int(seed), spawn_key=(NAV_DOMAIN, zlib.crc32(aid.encode("utf-8")), int(component))
    )


def discretise(noise_filter: NoiseFilter, dt: float):
    """Zero-order-hold discretisation (Ad, Bd, C) and the stationary state covariance for a held
    input of variance 1/dt."""
    from scipy.linalg import expm, solve_discrete_lyapunov

    A, B, C = noise_filter.state_space()
    n = A.shape[0]
    M = np.zeros((n + 1, n + 1))
    M[:n, :n], M[:n, n:] = A * dt, B * dt
    E = expm(M)
    Ad, Bd = E[:n, :n], E[:n, n:]
    P = solve_discrete_lyapunov(Ad, Bd @ Bd.T / dt)
    return Ad, Bd[:, 0].copy(), C[0].copy(), 0.5 * (P + P.T)


@managed_kernel
def _run_filter(Ad, Bd, C, x0, w, out):
    n = Ad.shape[0]
    x = x0.copy()
    xn = np.empty(n)
    for k in range(w.shape[0]):
        y = 0.0
        for i in range(n):
            y += C[i] * x[i]
        out[k] = y
        for i in range(n):
            s = Bd[i] * w[k]
            for j in range(n):
                s += Ad[i, j] * x[j]
            xn[i] = s
        for i in range(n):
            x[i] = xn[i]


def noise_sequence(
    noise_filter: NoiseFilter, dt: float, samples: int, seed: np.random.SeedSequence
) -> np.ndarray:
    """`samples` values of the filtered noise at t = 0, dt, 2dt, … (stationary from t = 0)."""
    Ad, Bd, C, P = discretise(noise_filter, dt)
    rng = np.random.Generator(np.random.PCG64(seed))
    n = Ad.shape[0]
    # draw the initial state first (a fixed number of values), then the white sequence
    z = rng.standard_normal(n)
    eigval, eigvec = np.linalg.eigh(P)
    x0 = eigvec @ (np.sqrt(np.clip(eigval, 0.0, None)) * z)
    w = rng.standard_normal(samples) / math.sqrt(dt)
    out = np.empty(samples)
    _run_filter(Ad, Bd, C, x0, w, out)
    return out


def samples_for(duration: float, dt: float) -> int:
    """Samples covering [0, duration] with one to spare for the interpolation."""
    return math.floor(duration / dt + 1e-9) + 2


@dataclass
class NoiseTable:
    """A run's precomputed noise: channel k has count[k] samples values[k, :count[k]] at
    t = 0, dt[k], 2·dt[k], … (rows padded to the longest)."""

    values: np.ndarray  # (channels, samples)
    dt: np.ndarray  # (channels,) [s]
    count: np.ndarray  # (channels,) int64

    @classmethod
    def empty(cls) -> NoiseTable:
        return cls(np.zeros((0, 1)), np.ones(0), np.zeros(0, dtype=np.int64))

    @classmethod
    def stack(cls, rows: list[tuple[np.ndarray, float]]) -> NoiseTable:
        if not rows:
            return cls.empty()
        width = max(len(v) for v, _ in rows)
        values = np.zeros((len(rows), width))
        for k, (v, _) in enumerate(rows):
            values[k, : len(v)] = v
        dt = np.array([d for _, d in rows], dtype=np.float64)
        count = np.array([len(v) for v, _ in rows], dtype=np.int64)
        return cls(values, dt, count)

    def at(self, channel: int, t) -> np.ndarray:
        """Noise of a channel at times t (the kernel lookup, vectorised)."""
        t = np.asarray(t, dtype=np.float64)
        flat = t.reshape(-1)
        out = np.array([noise_at(self.values, self.dt, self.count, channel, v) for v in flat])
        return out.reshape(t.shape)


@kernel
def noise_at(values, dt, count, channel, t):
    """Noise value of a channel (row of `values`) at time t; 0 for channel < 0 (no noise).

    Linear interpolation between the samples at k·dt[channel]; held constant beyond the ends."""
    if channel < 0:
        return 0.0
    ch = int(channel)
    n = count[ch]
    if n <= 0:
        return 0.0
    s = t / dt[ch]
    if s <= 0.0:
        return values[ch, 0]
    k = math.floor(s)
    if k >= n - 1:
        return values[ch, n - 1]
    f = s - k
    return values[ch, k] * (1.0 - f) + values[ch, k + 1] * f
