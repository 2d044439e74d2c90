"""Trim and linearisation of the F-16 (aircraft/f16.yaml) against Stevens & Lewis's published
trims and linear models, hand calculations and finite differences.

The book's numbers (Aircraft Control and Simulation, 3rd ed. with Johnson, 2015; the same
tables in the 2nd ed.), as two public reimplementations print them:
- Table 3.6-3 (Vt = 502 ft/s, sea level, level flight, xcg 0.35, 0.30, 0.38; and a coordinated
  turn at 0.3 rad/s, xcg 0.30): AlexS12/FlightMechanicsSimulator.jl test/f16/trimmer.jl and
  PineTreeLabs/archimedes docs/source/tutorials/f16/_static/trim_cases.yaml (commit
  8278337b); the two agree in every digit used here.
- Table 3.6-2 (level flight, sea level, xcg 0.35, 130 to 800 ft/s): AlexS12's trimmer.jl
  (its 500 ft/s row agrees with Table 3.6-3's 502 ft/s column of the other source).
- Example 3.8-1 (xcg 0.30, 502 ft/s, the longitudinal model [Vt, alpha, theta, q]): short
  period -1.2039 ± 1.4922j (zeta 0.628), phugoid -0.0087 ± 0.0740j, as two public
  reimplementations quote it.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from fdc_cli.analysis.linearize import linearize
from fdc_cli.analysis.linearize import units as signal_units
from fdc_cli.analysis.modes import analyse
from fdc_cli.analysis.trim import trim
from fdc_cli.analysis.trim_condition import TrimCondition
from fdc_cli.errors import TrimError, UsageError
from fdc_cli.units import DEG, FT
from tests.model.test_f16 import model

# Table 3.6-2: speed [ft/s] -> printed (throttle, alpha [deg], elevator [deg]); xcg 0.35
TABLE_362 = {
    130: ("0.816", "45.6", "20.1"), 140: ("0.736", "40.3", "-1.36"),
    150: ("0.619", "34.6", "0.173"), 170: ("0.464", "27.2", "0.621"),
    200: ("0.287", "19.7", "0.723"), 260: ("0.148", "11.6", "-0.09"),
    300: ("0.122", "8.49", "-0.591"), 350: ("0.107", "5.87", "-0.539"),
    400: ("0.108", "4.16", "-0.591"), 440: ("0.113", "3.19", "-0.671"),
    500: ("0.137", "2.14", "-0.756"), 540: ("0.16", "1.63", "-0.798"),
    600: ("0.2", "1.04", "-0.846"), 640: ("0.23", "0.742", "-0.871"),
    700: ("0.282", "0.382", "-0.9"), 800: ("0.378", "-0.045", "-0.943"),
}  # fmt: skip
# Table 3.6-3, level flight at 502 ft/s: xcg -> (alpha [rad], throttle, elevator [deg])
TABLE_363 = {
    0.35: ("0.03691", "0.1385", "-0.7588"),
    0.30: ("0.03936", "0.1485", "-1.931"),
    0.38: ("0.03544", "0.1325", "-0.05590"),
}
# Table 3.6-3, coordinated turn at 0.3 rad/s, xcg 0.30
TURN = {"alpha": "0.2485", "beta": "4.8e-4", "phi": "1.367", "theta": "0.05185",
        "p": "-0.01555", "q": "0.2934", "r": "0.06071", "throttle": "0.8499",
        "deltae_deg": "-6.256", "deltar_deg": "-0.4218"}  # fmt: skip
AILERON_TURN_DEG = 0.09891


def printed(value: float, text: str) -> bool:
    """Whether `value` rounds to the printed number `text` (within half its last digit)."""
    mantissa = text.lower().split("e")[0]
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    exponent = int(text.lower().split("e")[1]) if "e" in text.lower() else 0
    return abs(value - float(text)) <= 0.5 * 10.0 ** (exponent - decimals) * (1 + 1e-9)


@pytest.fixture(scope="module")
def f16():
    return model(xcg=0.35)


@pytest.fixture(scope="module")
def f16_30():
    return model(xcg=0.30)


def test_level_flight_across_the_speed_range_matches_table_3_6_2(f16):
    for speed, (throttle, alpha, elevator) in TABLE_362.items():
        result = trim(f16, TrimCondition(speed=speed * FT))
        assert result.residual_norm <= 1e-10
        values = (result.inputs["throttle"], result.state["alpha"] / DEG,
                  result.inputs["deltae"] / DEG)  # fmt: skip
        assert all(map(printed, values, (throttle, alpha, elevator))), (speed, values)


@pytest.mark.parametrize("altitude_ft", [0.0, 10000.0, 20000.0, 30000.0])
def test_level_flight_converges_over_the_envelope(f16, altitude_ft):
    """From the lowest speed that trims (130 ft/s at sea level, 150 at 10 000 ft, 200 at
    20 000 ft, 300 at 30 000 ft; below, a limit: the next test) to 900 ft/s: residual at most
    1e-10, the engine's power level at the equilibrium of the throttle (pow the commanded
    power of the gearing, powdot exactly 0)."""
    low = {0.0: 130, 10000.0: 150, 20000.0: 200, 30000.0: 300}[altitude_ft]
    for speed in (*range(low, 900, 50), 900):
        result = trim(f16, TrimCondition(speed=speed * FT, altitude=altitude_ft * FT))
        assert result.converged and result.residual_norm <= 1e-10
        throttle = result.inputs["throttle"]
        commanded = 64.94 * throttle if throttle <= 0.77 else 217.38 * throttle - 117.38
        assert result.state["pow"] == pytest.approx(commanded, rel=1e-12)
        assert result.residual_names[-1] == "powdot" and result.residual[-1] == 0.0


def test_beyond_the_envelope_a_trim_says_which_limit(f16):
    with pytest.raises(TrimError, match=r"elevator limit is 25\.0°"):
        trim(f16, TrimCondition(speed=130 * FT, altitude=10000 * FT))
    with pytest.raises(TrimError, match=r"throttle limit is 1\.0000"):
        trim(f16, TrimCondition(speed=260 * FT, altitude=30000 * FT))


@pytest.mark.parametrize("xcg", sorted(TABLE_363))
def test_the_books_trims_at_502_ft_s_to_the_printed_digits(xcg):
    alpha, throttle, elevator = TABLE_363[xcg]
    result = trim(model(xcg=xcg), TrimCondition(speed=502 * FT))
    assert result.residual_norm <= 1e-10
    assert printed(result.state["alpha"], alpha)
    assert printed(result.state["theta"], alpha)  # level: theta = alpha
    assert printed(result.inputs["throttle"], throttle)
    assert printed(result.inputs["deltae"] / DEG, elevator)
    assert abs(result.state["beta"]) < 1e-12 and abs(result.inputs["deltaa"]) < 1e-12


def test_the_books_coordinated_turn(f16_30):
    """0.3 rad/s at 502 ft/s, xcg 0.3: every printed digit, but the aileron's fourth
    (0.09889° against 0.09891°, 2e-4 relative)."""
    result = trim(f16_30, TrimCondition(speed=502 * FT, turn_rate=0.3))
    assert result.residual_norm <= 1e-10
    values = {**result.state, **result.inputs}
    for name, text in TURN.items():
        value = values[name.removesuffix("_deg")] / (DEG if name.endswith("_deg") else 1.0)
        assert printed(value, text), (name, value, text)
    assert result.inputs["deltaa"] / DEG == pytest.approx(AILERON_TURN_DEG, abs=3e-5)


def test_the_turns_kinematics_by_hand(f16_30):
    """The body rates of a steady turn psidot about the vertical: p = -psidot sin(theta),
    q = psidot sin(phi) cos(theta), r = psidot cos(phi) cos(theta); the bank of a level
    coordinated turn: tan(phi) = G cos(beta) / (cos(alpha) - G sin(alpha) sin(beta)),
    G = psidot V / g (Stevens & Lewis, eq. 3.6-5 with gamma = 0); the motion: psidot, Hdot = 0,
    the ground speed V."""
    psidot = 0.3
    result = trim(f16_30, TrimCondition(speed=502 * FT, turn_rate=psidot))
    s, d = result.state, dict(zip(result.derivative_names, result.xdot))
    theta, phi, alpha, beta = s["theta"], s["phi"], s["alpha"], s["beta"]
    assert s["p"] == pytest.approx(-psidot * math.sin(theta), rel=1e-12)
    assert s["q"] == pytest.approx(psidot * math.sin(phi) * math.cos(theta), rel=1e-12)
    assert s["r"] == pytest.approx(psidot * math.cos(phi) * math.cos(theta), rel=1e-12)
    G = psidot * s["V"] / (32.17 * FT)  # the model's constant gravity
    tan_phi = G * math.cos(beta) / (math.cos(alpha) - G * math.sin(alpha) * math.sin(beta))
    assert math.tan(phi) == pytest.approx(tan_phi, rel=1e-10)
    assert d["psidot"] == pytest.approx(psidot, rel=1e-12)
    assert abs(d["Hdot"]) < 1e-9 and abs(d["thetadot"]) < 1e-12 and abs(d["phidot"]) < 1e-12
    assert math.hypot(d["xedot"], d["yedot"]) == pytest.approx(s["V"], rel=1e-12)


def test_a_climb_holds_its_flight_path_angle(f16):
    result = trim(f16, TrimCondition(speed=600 * FT, altitude=3000.0, gamma=5 * DEG))
    assert result.residual_norm <= 1e-10
    assert result.gamma == pytest.approx(5 * DEG, rel=1e-12)
    level = trim(f16, TrimCondition(speed=600 * FT, altitude=3000.0))
    assert result.inputs["throttle"] > level.inputs["throttle"]


def test_what_the_f16_has_no_input_for_is_refused(f16):
    for condition, text in ((TrimCondition(rpm=1800.0), "no engine-speed input"),
                            (TrimCondition(pz=20.0), "no manifold-pressure input"),
                            (TrimCondition(flaps=10 * DEG), "no flaps"),
                            (TrimCondition(speed=150.0, speed_type="indicated"),
                             "give a true airspeed")):  # fmt: skip
        with pytest.raises(UsageError, match=text):
            trim(f16, condition)


@pytest.fixture(scope="module")
def linear_30(f16_30):
    point = trim(f16_30, TrimCondition(speed=502 * FT))
    return point, linearize(f16_30, point.x, point.u)


def test_the_linear_model_is_the_model_derivatives_central_differences(f16_30, linear_30):
    point, lin = linear_30
    assert lin.states == f16_30.state_names and lin.inputs[:5] == f16_30.input_names
    v0 = np.concatenate([point.x, point.u])
    n_x = len(point.x)
    for j in range(v0.size):
        h = 1e-5 * max(1.0, abs(v0[j]))
        plus, minus = v0.copy(), v0.copy()
        plus[j] += h
        minus[j] -= h
        column = (f16_30.derivatives(plus[:n_x], plus[n_x:])
                  - f16_30.derivatives(minus[:n_x], minus[n_x:])) / (2 * h)  # fmt: skip
        J = lin.A[:, j] if j < n_x else lin.B[:, j - n_x]
        assert J == pytest.approx(column, rel=1e-5, abs=1e-7), lin.states[j] if j < n_x else j


def test_the_engine_lag_by_hand(linear_30):
    """Below military power with the commanded power close by, the lag's rate is 1 1/s
    and the gearing's slope 64.94 %: d powdot / d pow = -1, d powdot / d throttle = 64.94."""
    _, lin = linear_30
    k = lin.states.index("pow")
    assert lin.A[k, k] == pytest.approx(-1.0, rel=1e-9)
    assert lin.B[k, lin.inputs.index("throttle")] == pytest.approx(64.94, rel=1e-9)
    assert np.count_nonzero(np.abs(lin.A[k]) > 1e-9) == 1


def test_the_short_period_and_phugoid_of_example_3_8_1(linear_30):
    """The book's longitudinal model [Vt, alpha, theta, q] (the engine apart): short period
    -1.2039 ± 1.4922j, phugoid -0.0087 ± 0.0740j, to 2e-4 1/s (the book's rounded
    constants); named so in the full model."""
    _, lin = linear_30
    four = lin.subset(("V", "alpha", "q", "theta"))
    eig = sorted((v for v in np.linalg.eigvals(four.A) if v.imag > 0), key=abs)
    assert eig[1] == pytest.approx(-1.2039 + 1.4922j, abs=2e-4)
    assert eig[0] == pytest.approx(-0.0087 + 0.0740j, abs=1e-4)
    wn, zeta = abs(eig[1]), -eig[1].real / abs(eig[1])
    assert zeta == pytest.approx(0.628, abs=5e-4) and wn == pytest.approx(1.917, abs=1e-3)
    names = {m.name for m in analyse(lin).modes}
    wanted = {"short period", "phugoid", "Dutch roll", "roll subsidence", "spiral",
              "engine power lag"}  # fmt: skip
    assert wanted <= names


def test_the_linear_model_files_keep_the_f16s_names(tmp_path, linear_30):
    from fdc_cli.formats.linear_file import read_linear, write_linear

    _, lin = linear_30
    longitudinal = lin.longitudinal()
    assert longitudinal.states == ("V", "alpha", "q", "theta", "pow")
    assert "throttle" in longitudinal.inputs and "n" not in longitudinal.inputs
    for suffix in ("json", "h5", "mat"):
        path = tmp_path / f"lin.{suffix}"
        write_linear(path, longitudinal)
        back = read_linear(path)
        assert back.states == longitudinal.states and back.inputs == longitudinal.inputs
        assert np.array_equal(back.B, longitudinal.B)
    units = json.loads((tmp_path / "lin.json").read_text())["units"]
    assert units["pow"] == "%" and units["throttle"] == "1"
    assert signal_units("powdot") == "%/s"


def run(capsys, *args):
    from fdc_cli.cli.main import main

    with pytest.raises(SystemExit) as info:
        main([str(a) for a in args])
    out, err = capsys.readouterr()
    return info.value.code, out, err


def test_the_command_line_trims_and_linearises_the_f16(tmp_path, capsys):
    """`fdc trim f16 -o`, the trim file read back in the F-16's names, `fdc linearize` of
    it; the table and the JSON name the throttle, the power level and its derivative."""
    path = tmp_path / "f16.yaml"
    code, out, err = run(capsys, "trim", "f16", "--speed", 502 * FT, "-o", path)
    assert code == 0, err
    assert "throttle" in out and "pow" in out and "powdot]|" in out
    code, out, err = run(capsys, "trim", "-a", "f16", "--speed", 502 * FT, "--json")
    data = json.loads(out)
    assert printed(data["inputs"]["throttle"], "0.1385") and "n" not in data["inputs"]
    assert data["residual"]["powdot"] == 0.0 and data["aircraft"]["name"].startswith("F-16")
    from fdc_cli.formats.trim_file import read_trim

    point = read_trim(path)
    assert point.state_names[-1] == "pow" and point.input_names[-1] == "throttle"
    assert point.u == pytest.approx(list(data["inputs"].values()), rel=1e-15)
    code, out, err = run(capsys, "linearize", path, "--json")
    assert code == 0, err
    lin = json.loads(out)
    assert lin["states"][-1] == "pow" and "throttle" in lin["inputs"]
    assert lin["residual_norm"] <= 1e-10 and "engine power lag" in {m["name"] for m in lin["modes"]}
    code, _, err = run(capsys, "trim", "f16", "--pz", 20)
    assert code == 2 and "--pz: F-16 (Stevens & Lewis) has no manifold-pressure input" in err


def test_a_trim_file_mixing_two_engines_is_refused(tmp_path):
    from fdc_cli.errors import InputFileError
    from fdc_cli.formats.trim_file import read_trim

    path = tmp_path / "mixed.yaml"
    from fdc_cli.model.signals import STATE_NAMES

    state = dict.fromkeys(STATE_NAMES, 0.0)
    state["V"] = 150.0
    inputs = {"deltae": 0.0, "deltaa": 0.0, "deltar": 0.0, "deltaf": 0.0, "n": 1800.0,
              "throttle": 0.2}  # fmt: skip
    path.write_text(json.dumps({"state": state, "inputs": inputs}))
    with pytest.raises(InputFileError, match="those of one engine"):
        read_trim(path)


def test_the_linear_model_outputs_the_f16s_own_outputs(f16):
    """Outputs the model defines, by hand at a wings-level trim: dqdyn/dV = rho V,
    dgamma/dtheta = 1, dgamma/dalpha = -1 (gamma = theta - alpha there); the piston engine's
    dpt is refused with the reason."""
    point = trim(f16, TrimCondition(speed=502 * FT))
    lin = linearize(f16, point.x, point.u, outputs=("qdyn", "gamma", "Az"))
    row = {name: k for k, name in enumerate(lin.outputs)}
    col = {name: k for k, name in enumerate(lin.states)}
    rho = f16.outputs(point.x, point.u)["rho"]
    assert lin.C[row["qdyn"], col["V"]] == pytest.approx(rho * point.x[0], rel=1e-7)
    assert lin.C[row["gamma"], col["theta"]] == pytest.approx(1.0, rel=1e-7)
    assert lin.C[row["gamma"], col["alpha"]] == pytest.approx(-1.0, rel=1e-7)
    with pytest.raises(UsageError, match="does not define dpt"):
        linearize(f16, point.x, point.u, outputs=("dpt",))
