"""Deterministic wind: Earth-axis wind models, gusts, and the body-axis wind input.

The model takes w = [uw, vw, ww, uwdot, vwdot, wwdot], the body-axis components of the air's
velocity over the ground and their time derivatives. From an Earth-axis wind W (north, east,
down) and its total time derivative along the flight path dW/dt (spec 02 §2.3):

    w_b = T_EB W,    dw_b/dt = T_EB dW/dt - omega x w_b

with T_EB the 3-2-1 Earth-to-body rotation and omega = [p, q, r]. A constant, uniform wind then
produces no wind forces: the aircraft flies through the moving air mass as through still air.
Every model below has an analytic derivative: dW/dt = dW/dH * Hdot (+ dW/dt of a schedule),
where Hdot is the ground-referenced climb rate (which depends on W, not on dW/dt: no loop).

Wind components are encoded as rows of a float table (COMPONENT_WIDTH columns, below); several
are summed. Each row may be switched on at `on` [s] and ramped in linearly over `ramp` [s].
Gusts along body axes are added directly to w_b (no rotation, no omega x term).
"""

from __future__ import annotations

import math

import numpy as np

from ..layout import Layout
from ..model._jit import kernel
from ..units import FT

CONSTANT, BOUNDARY_LAYER, LOGARITHMIC, POWER_LAW, GUST = 0, 1, 2, 3, 4
#: a component row: type, parameters (by type, below), switch-on time, ramp time
ROW = Layout("type", ("params", 10), "on", "ramp")
COL_TYPE, COL_P, COL_ON, COL_RAMP = ROW.offsets()
COMPONENT_WIDTH = ROW.size
#: the parameters of each type (column numbers of the row)
CONSTANT_ROW = Layout(("vector", 3), start=COL_P)  # Earth-axis wind [north, east, down]
PROFILE_TOWARD = Layout(("toward", 2), start=COL_P)  # (north, east) unit vector blown toward
BOUNDARY_LAYER_ROW = Layout("scale", start=PROFILE_TOWARD.stop)
LOGARITHMIC_ROW = Layout("speed_20ft", "roughness", start=PROFILE_TOWARD.stop)
POWER_LAW_ROW = Layout("speed_ref", "height_ref", "exponent", start=PROFILE_TOWARD.stop)
GUST_ROW = Layout(("axis", 3), "body_axes", "amplitude", "length", "index", "pulse",
                  "start_time", "start_distance", start=COL_P)  # fmt: skip
C_VECTOR = CONSTANT_ROW.offset("vector")
P_NORTH, P_EAST = PROFILE_TOWARD.offset("toward"), PROFILE_TOWARD.offset("toward") + 1
BL_SCALE = BOUNDARY_LAYER_ROW.offset("scale")
LOG_W20, LOG_Z0 = LOGARITHMIC_ROW.offset("speed_20ft"), LOGARITHMIC_ROW.offset("roughness")
PL_WREF, PL_HREF, PL_EXPONENT = POWER_LAW_ROW.offsets()
(G_AXIS, G_BODY, G_AMPLITUDE, G_LENGTH, G_INDEX, G_PULSE, G_START_TIME,
 G_START_DISTANCE) = GUST_ROW.offsets()  # fmt: skip
for _params in (CONSTANT_ROW, BOUNDARY_LAYER_ROW, LOGARITHMIC_ROW, POWER_LAW_ROW, GUST_ROW):
    assert _params.stop <= ROW["params"].stop, "a component's parameters overflow the row"
#: what earth_wind returns: the Earth-axis wind, its rate along the flight path, and the
#: body-axis gusts (added to the body-axis wind directly) with their rates
EARTH = Layout(("wind", 3), ("rate", 3), ("body_gust", 3), ("body_gust_rate", 3))
E_WIND, E_RATE, E_BODY, E_BODY_RATE = EARTH.offsets()
EARTH_SIZE = EARTH.size
BL_TOP = 300.0  # FDC's boundary-layer profile is constant above 300 m


def from_direction(from_deg: float) -> tuple[float, float]:
    """(north, east) unit vector of the direction a wind blowing FROM `from_deg` blows TO."""
    towards = math.radians(from_deg) + math.pi
    return math.cos(towards), math.sin(towards)


def constant_wind_vector(speed: float, from_deg: float, vertical: float = 0.0) -> np.ndarray:
    """Earth-axis wind [north, east, down] [m/s] of a wind blowing FROM `from_deg`.

    A 270° wind of 10 m/s blows from the west toward the east: [0, 10, 0]. `vertical` is
    positive upward (an updraught), so the down component is -vertical.
    """
    north, east = from_direction(from_deg)
    return np.array([speed * north, speed * east, -vertical])


@kernel
def schedule(t, on, ramp):
    """Schedule factor f(t) and its derivative: 0 before `on`, linear to 1 over `ramp`."""
    if t < on:
        return 0.0, 0.0
    if ramp <= 0.0 or t >= on + ramp:
        return 1.0, 0.0
    return (t - on) / ramp, 1.0 / ramp


@kernel
def profile(kind, row, H):
    """Horizontal wind speed [m/s] of a shear profile at height H [m] and dW/dH [1/s]."""
    if kind == BOUNDARY_LAYER:
        # FDC's BLwind: (H^0.2545 - 0.4097) / 1.3470 up to 300 m, clamped at zero near the ground
        scale = row[BL_SCALE]
        h = min(max(H, 0.0), BL_TOP)
        speed = (h**0.2545 - 0.4097) / 1.3470
        if speed <= 0.0:
            return 0.0, 0.0
        slope = 0.2545 * h ** (0.2545 - 1.0) / 1.3470 if 0.0 < H < BL_TOP else 0.0
        return scale * speed, scale * slope
    if kind == LOGARITHMIC:
        # MIL-F-8785C: W(H) = W20 ln(H / z0) / ln(20 ft / z0), zero below z0
        W20, z0 = row[LOG_W20], row[LOG_Z0]
        if H <= z0:
            return 0.0, 0.0
        denominator = math.log(20.0 * FT / z0)
        return W20 * math.log(H / z0) / denominator, W20 / (H * denominator)
    # POWER_LAW: W(H) = Wref (H / Href)^k, zero at and below the ground
    Wref, Href, k = row[PL_WREF], row[PL_HREF], row[PL_EXPONENT]
    if H <= 0.0:
        return 0.0, 0.0
    speed = Wref * (H / Href) ** k
    return speed, k * speed / H


@kernel
def gust_shape(s, length, pulse):
    """1 - cos gust factor g(s) in [0, 1] and dg/ds at distance s [m] into the gust.

    Ramp-and-hold: (1 - cos(pi s / length)) / 2 up to `length`, then 1. Pulse (pulse != 0):
    the full 1 - cos over 2 length, back to zero.
    """
    if s <= 0.0:
        return 0.0, 0.0
    end = 2.0 * length if pulse != 0.0 else length
    if s >= end:
        return (0.0 if pulse != 0.0 else 1.0), 0.0
    a = math.pi / length
    return 0.5 * (1.0 - math.cos(a * s)), 0.5 * a * math.sin(a * s)


@kernel
def air_climb_rate(x):
    """Climb rate [m/s] of the air-relative velocity (Hdot = this - W_down)."""
    V, alpha, beta, theta, phi = x[0], x[1], x[2], x[7], x[8]
    u = V * math.cos(alpha) * math.cos(beta)
    v = V * math.sin(beta)
    w = V * math.sin(alpha) * math.cos(beta)
    return u * math.sin(theta) - (v * math.sin(phi) + w * math.cos(phi)) * math.cos(theta)


@kernel
def earth_wind(t, x, gusts, table, E):
    """Sum the wind components at time t [s] and state x.

    Fills E (EARTH): [W north, east, down [m/s], dW/dt (3) [m/s^2], body-axis gust [u, v, w]
    [m/s] and its rate (3)]. gusts: the distance [m] flown through each gust so far (states).
    """
    for j in range(EARTH_SIZE):
        E[j] = 0.0
    H = x[11]
    # pass 1: the wind itself (the climb rate over the ground depends on it)
    for i in range(table.shape[0]):
        row = table[i]
        kind = int(row[COL_TYPE])
        f, _ = schedule(t, row[COL_ON], row[COL_RAMP])
        if f == 0.0:
            continue
        if kind == CONSTANT:
            for j in range(3):
                E[E_WIND + j] += f * row[C_VECTOR + j]
        elif kind == GUST:
            g, _ = gust_shape(gusts[int(row[G_INDEX])], row[G_LENGTH], row[G_PULSE])
            base = E_BODY if row[G_BODY] != 0.0 else E_WIND
            for j in range(3):
                E[base + j] += f * row[G_AMPLITUDE] * g * row[G_AXIS + j]
        else:
            speed, _ = profile(kind, row, H)
            E[E_WIND] += f * speed * row[P_NORTH]
            E[E_WIND + 1] += f * speed * row[P_EAST]
    Hdot = air_climb_rate(x) - E[E_WIND + 2]
    V = x[0]
    # pass 2: the derivatives along the flight path
    for i in range(table.shape[0]):
        row = table[i]
        kind = int(row[COL_TYPE])
        f, fdot = schedule(t, row[COL_ON], row[COL_RAMP])
        if f == 0.0 and fdot == 0.0:
            continue
        if kind == CONSTANT:
            for j in range(3):
                E[E_RATE + j] += fdot * row[C_VECTOR + j]
        elif kind == GUST:
            s = gusts[int(row[G_INDEX])]
            g, dg = gust_shape(s, row[G_LENGTH], row[G_PULSE])
            rate = dg * V if s > 0.0 else 0.0  # the gust is frozen in the air mass
            base = E_BODY_RATE if row[G_BODY] != 0.0 else E_RATE
            for j in range(3):
                E[base + j] += row[G_AMPLITUDE] * row[G_AXIS + j] * (f * rate + fdot * g)
        else:
            speed, slope = profile(kind, row, H)
            rate = f * slope * Hdot + fdot * speed
            E[E_RATE] += rate * row[P_NORTH]
            E[E_RATE + 1] += rate * row[P_EAST]


@kernel
def gust_rates(t, x, ground_distance, table, rates):
    """Rates of the gust-distance states: the airspeed once a gust has started, else 0."""
    for i in range(table.shape[0]):
        row = table[i]
        if int(row[COL_TYPE]) == GUST:
            started = t >= row[G_START_TIME] and ground_distance >= row[G_START_DISTANCE]
            rates[int(row[G_INDEX])] = x[0] if started else 0.0


@kernel
def body_wind(x, E, w):
    """Fill w (6,) with the body-axis wind and its derivative from E (see earth_wind)."""
    W0, W1, W2 = E[E_WIND], E[E_WIND + 1], E[E_WIND + 2]
    D0, D1, D2 = E[E_RATE], E[E_RATE + 1], E[E_RATE + 2]
    p, q, r = x[3], x[4], x[5]
    spsi, cpsi = np.sin(x[6]), np.cos(x[6])
    sth, cth = np.sin(x[7]), np.cos(x[7])
    sphi, cphi = np.sin(x[8]), np.cos(x[8])
    # rows of T_EB = R_x(phi) R_y(theta) R_z(psi)
    t11, t12, t13 = cth * cpsi, cth * spsi, -sth
    t21 = sphi * sth * cpsi - cphi * spsi
    t22 = sphi * sth * spsi + cphi * cpsi
    t23 = sphi * cth
    t31 = cphi * sth * cpsi + sphi * spsi
    t32 = cphi * sth * spsi - sphi * cpsi
    t33 = cphi * cth
    uw = t11 * W0 + t12 * W1 + t13 * W2
    vw = t21 * W0 + t22 * W1 + t23 * W2
    ww = t31 * W0 + t32 * W1 + t33 * W2
    G, R = E_BODY, E_BODY_RATE
    w[0], w[1], w[2] = uw + E[G], vw + E[G + 1], ww + E[G + 2]
    w[3] = t11 * D0 + t12 * D1 + t13 * D2 - (q * ww - r * vw) + E[R]
    w[4] = t21 * D0 + t22 * D1 + t23 * D2 - (r * uw - p * ww) + E[R + 1]
    w[5] = t31 * D0 + t32 * D1 + t33 * D2 - (p * vw - q * uw) + E[R + 2]
