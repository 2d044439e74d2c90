"""Modal properties of a linear model (spec 06 §6.3, FDC's SYSTPROP, with correct formulas).

For an eigenvalue λ = σ + jω [1/s]: time constant τ = −1/σ [s]; undamped natural frequency
ω0 = |λ| [rad/s]; damping ratio ζ = −σ/ω0; damped frequency ωd = |ω| [rad/s]; period
P = 2π/ωd [s]; peak time π/ωd; settling time 4τ; time to half amplitude ln 0.5/σ (σ < 0) or to
double amplitude ln 2/σ (σ > 0); overshoot 100·exp(−πζ/√(1 − ζ²)) [%] (oscillatory, |ζ| < 1).

Mode names come from the eigenvectors, through participation factors p_k = |l_k·r_k| (left
and right eigenvectors; independent of the states' units): oscillatory modes dominated by
α and q are the short period, by V and θ the phugoid, by lateral states the Dutch roll; real
lateral modes dominated by p are roll subsidence, otherwise spiral; modes dominated by H are
the altitude (density) mode, by an engine's own state (the jet engine's power level pow) the
engine's power lag. States that only integrate others and feed nothing back (ψ, xe,
ye in the full model) are split off first: their zero eigenvalues are the heading and
position modes.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

_LONG = ("V", "alpha", "q", "theta", "u", "w")
_LAT = ("beta", "p", "r", "phi", "psi", "v")
_ENGINE = ("pow",)
_INTEGRATOR_NAMES = {
    "psi": "heading",
    "xe": "position north (xe)",
    "ye": "position east (ye)",
    "H": "altitude",
}
_ZERO = 1e-9  # |λ| below this (relative to the largest |A| entry) counts as zero


@dataclass
class Mode:
    """One mode: a real eigenvalue or a complex pair (eigenvalue with ω ≥ 0 stored)."""

    name: str
    eigenvalue: complex
    participation: dict[str, float] = field(default_factory=dict)

    @property
    def pair(self) -> bool:
        return self.eigenvalue.imag > 0.0

    @property
    def sigma(self) -> float:
        return float(self.eigenvalue.real)

    @property
    def wn(self) -> float:
        return float(abs(self.eigenvalue))

    @property
    def zeta(self) -> float | None:
        return -self.sigma / self.wn if self.wn > 0.0 else None

    @property
    def wd(self) -> float:
        return float(abs(self.eigenvalue.imag))

    @property
    def tau(self) -> float | None:
        return -1.0 / self.sigma if self.sigma != 0.0 else None

    @property
    def period(self) -> float | None:
        return 2.0 * math.pi / self.wd if self.wd > 0.0 else None

    @property
    def peak_time(self) -> float | None:
        return math.pi / self.wd if self.wd > 0.0 else None

    @property
    def settling_time(self) -> float | None:
        tau = self.tau
        return 4.0 * tau if tau is not None and tau > 0.0 else None

    @property
    def t_half(self) -> float | None:
        return math.log(0.5) / self.sigma if self.sigma < 0.0 else None

    @property
    def t_double(self) -> float | None:
        return math.log(2.0) / self.sigma if self.sigma > 0.0 else None

    @property
    def overshoot(self) -> float | None:
        zeta = self.zeta
        if not self.pair or zeta is None or abs(zeta) >= 1.0:
            return None
        return 100.0 * math.exp(-math.pi * zeta / math.sqrt(1.0 - zeta * zeta))

    @property
    def stable(self) -> bool:
        return self.sigma < 0.0

    def to_dict(self) -> dict:
        return {
            "name": self.name,
            "eigenvalue": [self.sigma, float(self.eigenvalue.imag)],
            "pair": self.pair,
            "wn": self.wn,
            "zeta": self.zeta,
            "wd": self.wd,
            "tau": self.tau,
            "period": self.period,
            "peak_time": self.peak_time,
            "settling_time": self.settling_time,
            "t_half": self.t_half,
            "t_double": self.t_double,
            "overshoot": self.overshoot,
            "participation": self.participation,
        }


@dataclass
class ModalAnalysis:
    """Modes of A with the controllability and observability ranks (PBH test)."""

    modes: list[Mode]
    eigenvalues: np.ndarray
    states: tuple[str, ...]
    controllability_rank: int | None = None
    observability_rank: int | None = None

    def to_dict(self) -> dict:
        return {
            "states": list(self.states),
            "eigenvalues": [[float(v.real), float(v.imag)] for v in self.eigenvalues],
            "modes": [m.to_dict() for m in self.modes],
            "controllability_rank": self.controllability_rank,
            "observability_rank": self.observability_rank,
            "order": len(self.states),
        }


def _integrator_states(A: np.ndarray) -> list[int]:
    """States (in a nilpotent order) whose columns only feed states already collected."""
    n = A.shape[0]
    tol = 1e-12 * max(1.0, float(np.max(np.abs(A))) if A.size else 1.0)
    chosen: list[int] = []
    grown = True
    while grown:
        grown = False
        for j in range(n):
            if j in chosen:
                continue
            others = [i for i in range(n) if i not in chosen]
            if np.all(np.abs(A[others, j]) <= tol):
                chosen.append(j)
                grown = True
    return chosen


def _participation(A: np.ndarray):
    """Eigenvalues and normalised participation factors (columns sum to 1)."""
    from scipy.linalg import eig

    lam, left, right = eig(A, left=True, right=True)
    P = np.abs(left.conj() * right)
    P /= np.maximum(P.sum(axis=0, keepdims=True), 1e-300)
    return lam, P


def _name(lam: complex, share: dict[str, float], scale: float) -> str:
    def total(names):
        return sum(share.get(n, 0.0) for n in names)

    long, lat, alt = total(_LONG), total(_LAT), share.get("H", 0.0)
    if abs(lam) <= _ZERO * scale:
        best = max(share, key=share.get)
        return _INTEGRATOR_NAMES.get(best, f"{best} integrator")
    if alt > max(long, lat):
        return "altitude"
    if total(_ENGINE) > max(long, lat):
        return "engine power lag"
    if lam.imag != 0.0:
        if lat > long:
            return "Dutch roll"
        return (
            "short period" if total(("alpha", "q", "w")) > total(("V", "theta", "u")) else "phugoid"
        )
    if lat > long:
        return "roll subsidence" if share.get("p", 0.0) >= share.get("phi", 0.0) else "spiral"
    return (
        "short period (real)"
        if total(("alpha", "q", "w")) > total(("V", "theta", "u"))
        else "phugoid (real)"
    )


def modes(A, states: Sequence[str]) -> list[Mode]:
    """The modes of A (states named as in `states`), fastest first; pairs listed once."""
    A = np.asarray(A, dtype=float)
    states = tuple(states)
    scale = max(1.0, float(np.max(np.abs(A)))) if A.size else 1.0
    integ = _integrator_states(A)
    rest = [i for i in range(len(states)) if i not in integ]
    found: list[Mode] = []
    for i in integ:
        found.append(
            Mode(_INTEGRATOR_NAMES.get(states[i], f"{states[i]} integrator"), 0j, {states[i]: 1.0})
        )
    if rest:
        sub = A[np.ix_(rest, rest)]
        lam, P = _participation(sub)
        names = [states[i] for i in rest]
        for k, value in enumerate(lam):
            value = complex(value)
            if value.imag < 0.0:
                continue
            share = {n: float(P[m, k]) for m, n in enumerate(names)}
            if abs(value.imag) <= 1e-12 * scale:
                value = complex(value.real, 0.0)
            found.append(Mode(_name(value, share, scale), value, share))
    found.sort(key=lambda m: (-abs(m.eigenvalue), m.name))
    _disambiguate(found)
    return found


def _disambiguate(found: list[Mode]) -> None:
    seen: dict[str, int] = {}
    for m in found:
        seen[m.name] = seen.get(m.name, 0) + 1
        if seen[m.name] > 1:
            m.name = f"{m.name} {seen[m.name]}"


def _pbh_rank(A: np.ndarray, M: np.ndarray, stack: str) -> int:
    """Dimension of the controllable (stack 'h': M = B) or observable (stack 'v': M = C)
    subspace, by an orthogonal Krylov staircase: robust where A has repeated eigenvalues or
    Jordan blocks (a PBH count of eigen-directions is not)."""
    if M.size == 0:
        return 0
    if stack == "v":
        A, M = A.T, M.T
    n = A.shape[0]
    scale = max(1.0, float(np.linalg.norm(A, 2)))
    tolerance = 1e-10 * scale * max(1.0, float(np.linalg.norm(M, 2)))
    basis = np.zeros((n, 0))
    new = M.astype(float)
    while basis.shape[1] < n:
        for _ in range(2):  # orthogonalise twice against the basis found so far
            new = new - basis @ (basis.T @ new)
        u, s, _ = np.linalg.svd(new, full_matrices=False)
        directions = u[:, s > tolerance]
        if directions.shape[1] == 0:
            break
        basis = np.hstack([basis, directions])
        new = A @ directions
    return int(basis.shape[1])


def analyse(model, controls_only: bool = True) -> ModalAnalysis:
    """Modes, eigenvalues and ranks of a LinearModel (controllability from the controls)."""
    A = np.asarray(model.A, dtype=float)
    if controls_only:
        cols = [k for k, n in enumerate(model.inputs) if n in model.controls]
    else:
        cols = list(range(len(model.inputs)))
    B = np.asarray(model.B, dtype=float)[:, cols]
    C = np.asarray(model.C, dtype=float)
    return ModalAnalysis(
        modes=modes(A, model.states),
        eigenvalues=np.linalg.eigvals(A),
        states=tuple(model.states),
        controllability_rank=_pbh_rank(A, B, "h"),
        observability_rank=_pbh_rank(A, C, "v"),
    )


__all__ = ["ModalAnalysis", "Mode", "analyse", "modes"]
