"""Transport delays: Padé approximations as continuous states, and a sample queue (spec 07
§7.1, §7.6).

FDC represents the flight-control computer by a pure 0.03 s transport delay and APILOT3's
sensors by 0.4 s (V, H) and 0.8 s (Ḣ) delays. Here:

- continuous: the (n, n) Padé approximant of e^(−sT),
  N(s)/D(s) with D(s) = Σ c_k (sT)^k, N(s) = Σ c_k (−sT)^k, c_k = (2n−k)! n! / ((2n)! k! (n−k)!),
  realised in controllable canonical form (n states, zero initial state: output 0 for a
  deviation input that starts at 0). Its phase at low frequency is ≈ −ωT; the order (1..4)
  trades accuracy against stiffness (order 2 at T = 0.03 s has poles at −100 ± 57.7j rad/s,
  inside RK4's stability region for steps up to 0.02 s).
- discrete: a queue of (effective time, values) entries, for the discrete FCC: a command
  computed at a sample instant t_k takes effect at the first update at or after t_k + T.

Block layout in prm (DELAY_WIDTH): order n, T, a_0..a_{MAX−1} (monic denominator
s^n + Σ a_k s^k), r_0..r_{MAX−1} (numerator of the strictly proper part), d (feedthrough).
Order 0 is a unit gain (no delay).
"""

from __future__ import annotations

import math

import numpy as np

from ..layout import Layout
from ..model._jit import kernel

MAX_ORDER = 4
#: a delay block: order n, T [s], denominator a_0.., numerator r_0.., feedthrough d
PADE = Layout("order", "T", ("a", MAX_ORDER), ("r", MAX_ORDER), "d")
PD_ORDER, PD_T, PD_D = PADE.offset("order"), PADE.offset("T"), PADE.offset("d")
PD_A, PD_R = PADE.offset("a"), PADE.offset("r")
DELAY_WIDTH = PADE.size


def pade_polynomials(T: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    """(numerator, denominator) coefficients in ascending powers of s of the (n, n) Padé
    approximant of e^(−sT)."""
    c = np.array(
        [
            math.factorial(2 * n - k)
            * math.factorial(n)
            / (math.factorial(2 * n) * math.factorial(k) * math.factorial(n - k))
            for k in range(n + 1)
        ]
    )
    powers = T ** np.arange(n + 1)
    den = c * powers
    num = c * powers * (-1.0) ** np.arange(n + 1)
    return num, den


def encode_delay(T: float, n: int) -> np.ndarray:
    """The block (DELAY_WIDTH,) of a Padé delay of T [s] and order n (0: no delay)."""
    if not 0 <= n <= MAX_ORDER:
        raise ValueError(f"Padé order {n} outside 0..{MAX_ORDER}")
    block = np.zeros(DELAY_WIDTH)
    block[PD_T] = T
    if n == 0 or T <= 0.0:
        block[PD_D] = 1.0
        return block
    num, den = pade_polynomials(T, n)
    num, den = num / den[n], den / den[n]
    d = num[n]
    block[PD_ORDER] = n
    block[PD_A : PD_A + n] = den[:n]
    block[PD_R : PD_R + n] = num[:n] - d * den[:n]
    block[PD_D] = d
    return block


def state_space(block: np.ndarray):
    """(A, B, C, D) of a delay block (for linear analysis and tests)."""
    n = int(block[PD_ORDER])
    A = np.zeros((n, n))
    if n:
        A[:-1, 1:] = np.eye(n - 1)
        A[-1, :] = -block[PD_A : PD_A + n]
    B = np.zeros((n, 1))
    if n:
        B[-1, 0] = 1.0
    C = block[PD_R : PD_R + n].reshape(1, n).copy()
    D = np.array([[block[PD_D]]])
    return A, B, C, D


@kernel
def pade_output(y, k, block, u):
    """Delayed output of the block with states y[k:k+n] and input u."""
    n = int(block[PD_ORDER])
    out = block[PD_D] * u
    for i in range(n):
        out += block[PD_R + i] * y[k + i]
    return out


@kernel
def pade_derivative(y, k, block, u, ydot):
    """State derivatives of the block into ydot[k:k+n]; returns n."""
    n = int(block[PD_ORDER])
    if n == 0:
        return 0
    last = u
    for i in range(n):
        last -= block[PD_A + i] * y[k + i]
    for i in range(n - 1):
        ydot[k + i] = y[k + i + 1]
    ydot[k + n - 1] = last
    return n


@kernel
def queue_push(disc, base, capacity, width, count_index, t_effective, values):
    """Append (t_effective, values[:width−1]) to the queue at disc[base:]; drops the oldest
    entry when full. The entry count lives in disc[count_index]."""
    count = int(disc[count_index])
    if count >= capacity:  # shift out the oldest
        for e in range(capacity - 1):
            for j in range(width):
                disc[base + e * width + j] = disc[base + (e + 1) * width + j]
        count = capacity - 1
    row = base + count * width
    disc[row] = t_effective
    for j in range(width - 1):
        disc[row + 1 + j] = values[j]
    disc[count_index] = count + 1


@kernel
def queue_pop_due(disc, base, width, count_index, t, held):
    """Remove the entries due at time t (effective time ≤ t, with a 1e-9 s tolerance); the
    newest of them is copied into held[:width−1]. Returns the number removed."""
    count = int(disc[count_index])
    due = 0
    while due < count and disc[base + due * width] <= t + 1e-9:
        due += 1
    if due == 0:
        return 0
    row = base + (due - 1) * width
    for j in range(width - 1):
        held[j] = disc[row + 1 + j]
    for e in range(count - due):
        for j in range(width):
            disc[base + e * width + j] = disc[base + (e + due) * width + j]
    disc[count_index] = count - due
    return due
