"""Solvers of the trim equations: root solve with Newton polish, FDC's Nelder–Mead, and a
continuation from the aircraft's nominal straight flight for hard conditions.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from .trim_condition import TrimCondition
from .trim_equations import TrimEquations


def solve_root(problem: TrimEquations, z0: np.ndarray) -> np.ndarray:
    """Root solve (MINPACK hybrd with our Jacobian), then Newton polish to round-off."""
    from scipy.optimize import root

    sol = root(problem.fun_and_jac, z0, jac=True, method="hybr", options={"xtol": 1e-13})
    z = sol.x
    return newton(problem, z, iterations=4)


def newton(problem: TrimEquations, z: np.ndarray, iterations: int) -> np.ndarray:
    """A few damped Newton steps; keeps the best point."""
    best_z, best = z, np.linalg.norm(problem.fun(z))
    for _ in range(iterations):
        if not np.all(np.isfinite(z)) or best <= 1e-14:
            break
        f, J = problem.fun_and_jac(z)
        try:
            dz = np.linalg.solve(J, -f)
        except np.linalg.LinAlgError:
            break
        step = 1.0
        for _ in range(20):
            trial = z + step * dz
            norm = np.linalg.norm(problem.fun(trial))
            if np.isfinite(norm) and norm < np.linalg.norm(f):
                break
            step *= 0.5
        else:
            break
        z = trial
        if norm < best:
            best_z, best = z, norm
    return best_z


def solve_fdc(problem: TrimEquations, z0: np.ndarray) -> np.ndarray:
    """FDC's ACTRIM: Nelder–Mead on J = V̇² + 2(α̇² + β̇²) + 5(ṗ² + q̇² + ṙ²)."""
    from scipy.optimize import minimize

    weights = np.array([1.0, 2.0, 2.0, 5.0, 5.0, 5.0] + [1.0] * (problem.size - 6))

    def cost(z):
        f = problem.fun(z)
        return float(np.dot(weights, f * f)) if np.all(np.isfinite(f)) else 1e30

    sol = minimize(
        cost,
        z0,
        method="Nelder-Mead",
        options={"xatol": 1e-10, "fatol": 1e-10, "maxiter": 20000, "maxfev": 20000},
    )
    return sol.x


def continuation(
    problem_for, condition: TrimCondition, solve, start_speed: float, stages: int = 8
) -> np.ndarray:
    """The unknowns z of `condition`, reached in `stages` warm-started steps from straight
    flight at `start_speed` (the aircraft's nominal true airspeed [m/s]).

    problem_for(condition) gives the TrimEquations of a condition; solve(equations, z0) the z.
    """
    nominal = replace(
        condition,
        speed=start_speed,
        speed_type="true",
        turn_rate=None,
        radius=None,
        bank=None,
        pitch_rate=0.0,
        roll_rate=0.0,
    )
    nominal_problem = problem_for(nominal)
    z = solve(nominal_problem, nominal_problem.guess())
    target = problem_for(condition)
    V_target = target.V
    for s in np.linspace(0.0, 1.0, stages + 1)[1:]:
        stage = replace(
            condition,
            speed=start_speed + s * (V_target - start_speed),
            speed_type="true",
            turn_rate=None if condition.turn_rate is None else s * condition.turn_rate,
            radius=None if condition.radius is None else condition.radius / s,
            bank=None if condition.bank is None else s * condition.bank,
            pitch_rate=s * condition.pitch_rate,
            roll_rate=s * condition.roll_rate,
        )
        problem = problem_for(stage)
        if problem.size > z.size:
            z = np.append(z, problem.g * math.tan(stage.bank) / problem.V)
        z = solve(problem, z)
    return z
