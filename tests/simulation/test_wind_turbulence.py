"""Wind models, gusts and turbulence: analytic checks, statistics, spectra, seeds."""

import math

import numpy as np
import pytest
from scipy import signal

from fdc_cli import simulate
from fdc_cli.errors import InputFileError
from fdc_cli.simulation import turbulence as turb
from fdc_cli.simulation import wind as w
from fdc_cli.simulation.disturbances import WindSection, encode_wind, mil_schedule
from fdc_cli.simulation.scenario import Scenario

TRIM = {"trim": {"speed": 45, "altitude": 609.6}}


def run(**fields):
    data = {"initial": TRIM, "time": {"duration": 10, "step": 0.01}}
    data.update(fields)
    return simulate(Scenario.model_validate(data))


# --- deterministic wind models ---------------------------------------------------------------


def earth(components, x, t=0.0, gusts=None):
    table, n = encode_wind(WindSection.model_validate({"components": components}))
    E = np.zeros(12)
    w.earth_wind(t, x, np.zeros(n) if gusts is None else np.asarray(gusts, float), table, E)
    return E


def level_state(H, V=45.0, theta=0.0, alpha=0.0):
    x = np.zeros(12)
    x[0], x[1], x[7], x[11] = V, alpha, theta, H
    return x


def test_boundary_layer_profile_values():
    comp = [{"type": "boundary_layer", "from_deg": 0}]  # from the north: blows south
    speed = lambda H: -earth(comp, level_state(H))[0]  # noqa: E731
    assert speed(0.0) == 0.0  # FDC's formula is -0.304 m/s there: clamped
    assert speed(100.0) == pytest.approx((100**0.2545 - 0.4097) / 1.3470, rel=1e-12)
    assert speed(300.0) == pytest.approx(2.8658, abs=1e-4)
    assert speed(800.0) == pytest.approx(2.8658, abs=1e-4)


def test_logarithmic_and_power_law_profiles():
    log = [{"type": "logarithmic", "speed_20ft": 10.0, "from_deg": 270, "roughness": 0.15}]
    assert earth(log, level_state(6.096))[1] == pytest.approx(10.0)  # W20 at 20 ft, toward east
    assert earth(log, level_state(0.1))[1] == 0.0  # below z0
    power = [
        {"type": "power_law", "speed_ref": 8.0, "height_ref": 10.0, "exponent": 0.2, "from_deg": 90}
    ]
    assert earth(power, level_state(40.0))[1] == pytest.approx(-8.0 * 4**0.2)


@pytest.mark.parametrize(
    "component",
    [
        {"type": "boundary_layer", "from_deg": 30},
        {"type": "logarithmic", "speed_20ft": 10.0, "from_deg": 200},
        {"type": "power_law", "speed_ref": 8.0, "exponent": 0.3, "from_deg": 120},
        {"type": "constant", "speed": 7.0, "from_deg": 45, "switch_on": 1.0, "ramp": 4.0},
    ],
)
def test_wind_rate_is_the_derivative_along_the_flight_path(component):
    # a climbing state: H changes at the ground-referenced climb rate; finite differences in t
    x = level_state(120.0, theta=0.15, alpha=0.05)
    E = earth([component], x, t=2.0)
    Hdot = w.air_climb_rate(x) - E[2]
    h = 1e-4
    xp, xm = x.copy(), x.copy()
    xp[11] += Hdot * h
    xm[11] -= Hdot * h
    numeric = (earth([component], xp, 2.0 + h)[:3] - earth([component], xm, 2.0 - h)[:3]) / (2 * h)
    np.testing.assert_allclose(E[3:6], numeric, rtol=1e-6, atol=1e-9)


def test_gust_shapes():
    ramp = [{"type": "gust", "axis": "up", "amplitude": 4.0, "length": 20.0}]
    x = level_state(500.0)
    assert earth(ramp, x, gusts=[10.0])[2] == pytest.approx(-2.0)  # half way: Vm/2, upward
    assert earth(ramp, x, gusts=[50.0])[2] == pytest.approx(-4.0)  # held
    pulse = [{"type": "gust", "axis": "u", "amplitude": 4.0, "length": 20.0, "shape": "pulse"}]
    assert earth(pulse, x, gusts=[20.0])[6] == pytest.approx(4.0)  # body axis, peak
    assert earth(pulse, x, gusts=[45.0])[6] == 0.0  # over


def test_constant_wind_switched_on_and_ramped():
    r = run(
        wind={
            "components": [
                {"type": "constant", "speed": 6.0, "from_deg": 270, "switch_on": 2.0, "ramp": 4.0}
            ]
        },
        record=["wind"],
    )
    WE = r["WE"]
    assert WE[np.searchsorted(r.time, 1.9)] == 0.0
    assert WE[np.searchsorted(r.time, 4.0)] == pytest.approx(3.0)
    assert WE[-1] == pytest.approx(6.0)


def test_vertical_gust_changes_alpha_by_dw_over_v():
    dw = 2.0
    r = run(
        wind={
            "components": [
                {"type": "gust", "axis": "up", "amplitude": dw, "length": 3.0, "start_time": 1.0}
            ]
        },
        time={"duration": 1.5, "step": 0.001, "output_interval": 0.001},
    )
    still = run(time={"duration": 1.5, "step": 0.001, "output_interval": 0.001})
    # the gust peaks 3 m (1/15 s) after t = 1 s: short against the short period (about 2 s)
    # and the heave response (1/Z_w about 0.7 s)
    k = np.searchsorted(r.time, 1.0 + 3.0 / 45.0)
    delta_alpha = r["alpha"][k] - still["alpha"][k]
    assert delta_alpha == pytest.approx(dw / 45.0, rel=0.10)


def test_headwind_loss_shows_as_airspeed_loss():
    # inertia keeps the ground speed at first: the airspeed falls by the headwind lost
    r = run(
        wind={
            "constant": {"speed": 8.0, "from_deg": 0},
            "components": [
                {"type": "constant", "speed": 8.0, "from_deg": 180, "switch_on": 1.0, "ramp": 0.5}
            ],
        },
        time={"duration": 1.6, "step": 0.01},
    )
    loss = r["V"][0] - r["V"][-1]
    assert loss == pytest.approx(8.0, rel=0.1)


def test_shear_descent_changes_airspeed_as_the_shear_implies():
    # descending at 3° through a linear headwind shear of 0.1 (m/s)/m
    shear = {
        "type": "power_law",
        "speed_ref": 30.0,
        "height_ref": 300.0,
        "exponent": 1.0,
        "from_deg": 0,
    }
    initial = {"trim": {"speed": 45, "altitude": 300.0, "gamma_deg": -3}}
    r = run(initial=initial, wind={"components": [shear]}, time={"duration": 2, "step": 0.01})
    still = run(initial=initial, time={"duration": 2, "step": 0.01})
    # at once: the airspeed falls at the rate the headwind is lost, k |Hdot| (along the path)
    sink = -still["derivatives/Hdot"][0]
    initial_rate = r["derivatives/Vdot"][0] - still["derivatives/Vdot"][0]
    assert initial_rate == pytest.approx(-0.1 * sink, rel=0.02)
    # over 2 s, by about the headwind lost (the aircraft has not yet responded much)
    lost_headwind = 0.1 * (r["H"][0] - r["H"][-1])
    change = (r["V"][-1] - r["V"][0]) - (still["V"][-1] - still["V"][0])
    assert change == pytest.approx(-lost_headwind, rel=0.15)


# --- turbulence ------------------------------------------------------------------------------


@pytest.mark.parametrize("model", ["dryden", "von_karman"])
@pytest.mark.parametrize("axis", ["u", "v"])
def test_filters_have_variance_sigma_squared(model, axis):
    omega = np.linspace(0.0, 400.0, 400_001)
    psd = turb.psd(model, axis, 1.7, 200.0, 50.0, omega)
    variance = 2.0 * np.trapezoid(psd, omega) / (2.0 * math.pi)
    assert variance == pytest.approx(1.7**2, rel=2e-3)


def test_dryden_rows_are_fdcs_airspeed_varying_forms():
    # spec 04 §4.2: a0 = (V/L)^2, a1 = 2V/L, b0 = sigma sqrt(L/V)(V/L)^2, b1 = sigma sqrt(3L/V)(V/L)
    V, L, sigma = 45.0, 150.0, 1.3
    row = turb.encode_axis("dryden", "v", sigma, L)
    ac = np.empty(6)
    turb._coefficients(row, V, ac)
    a, c = ac[:3], ac[3:]
    np.testing.assert_allclose(a[:2], [(V / L) ** 2, 2 * V / L], rtol=1e-14)
    np.testing.assert_allclose(
        c[:2],
        [sigma * math.sqrt(L / V) * (V / L) ** 2, sigma * math.sqrt(3 * L / V) * (V / L)],
        rtol=1e-14,
    )
    row = turb.encode_axis("dryden", "u", sigma, L)
    turb._coefficients(row, V, ac)
    assert a[0] == pytest.approx(V / L) and c[0] == pytest.approx(sigma * math.sqrt(2 * V / L))


TURBULENCE = {
    "model": "dryden",
    "sigma": [1.5, 1.0, 0.8],
    "scale_length": [200.0, 150.0, 100.0],
    "fixed_airspeed": 45.0,
}


def turbulent_ensemble(members=24, duration=240.0, step=0.01, **extra):
    return run(
        turbulence={**TURBULENCE, **extra},
        record=["turbulence"],
        seed=11,
        time={"duration": duration, "step": step, "output_interval": 0.05},
        ensemble={"members": members},
    )


@pytest.fixture(scope="module")
def ensemble():
    return turbulent_ensemble()


def test_turbulence_intensity_is_sigma(ensemble):
    for name, sigma in zip(("ug", "vg", "wg"), TURBULENCE["sigma"]):
        assert np.std(ensemble[name]) == pytest.approx(sigma, rel=0.03), name


def test_turbulence_follows_the_dryden_spectrum(ensemble):
    fs = 20.0
    for k, name in enumerate(("ug", "vg", "wg")):
        f, pxx = signal.welch(ensemble[name], fs=fs, nperseg=2048, axis=-1)
        pxx = pxx.mean(axis=0)  # one-sided, per Hz
        omega = 2 * math.pi * f
        axis = "u" if k == 0 else "v"
        L = TURBULENCE["scale_length"][k]
        # one-sided PSD per Hz of a two-sided |H(jw)|^2 (variance = integral of |H|^2 dw / 2pi)
        model = 2.0 * turb.psd("dryden", axis, TURBULENCE["sigma"][k], L, 45.0, omega)
        # over a decade around the break frequency V/L, in bands of a third of a decade
        centre = 45.0 / L
        for lo in centre * np.array([0.3, 0.6, 1.2, 2.4]):
            band = (omega >= lo) & (omega < 2 * lo)
            ratio = pxx[band].mean() / model[band].mean()
            assert ratio == pytest.approx(1.0, rel=0.15), (name, lo, ratio)


def test_intensity_independent_of_the_step():
    half = turbulent_ensemble(members=12, duration=200.0, step=0.005)
    for name, sigma in zip(("ug", "vg", "wg"), TURBULENCE["sigma"]):
        assert np.std(half[name]) == pytest.approx(sigma, rel=0.04), name


def test_seeds_reproduce_and_members_equal_single_runs():
    def once(seed, members=None):
        fields = {
            "turbulence": {"sigma": 1.0},
            "seed": seed,
            "record": ["turbulence", "states"],
            "time": {"duration": 5, "step": 0.01},
        }
        if members:
            fields["ensemble"] = {"members": members}
        return run(**fields)

    a, b, c = once(3), once(3), once(4)
    np.testing.assert_array_equal(a["wg"], b["wg"])
    assert not np.allclose(a["wg"], c["wg"])
    ensemble = once(5, members=3)
    seeds = ensemble.metadata["member_seed"]
    assert len(set(ensemble["wg"][:, -1])) == 3  # independent per member
    single = once(int(seeds[2]))
    np.testing.assert_allclose(ensemble["wg"][2], single["wg"], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(ensemble["V"][2], single["V"], rtol=1e-12)


def test_same_turbulence_whatever_the_integrator_and_output_interval():
    base = {"turbulence": {"sigma": 1.0}, "seed": 9, "record": ["turbulence"]}
    coarse = run(**base, time={"duration": 4, "step": 0.01, "output_interval": 0.1})
    fine = run(**base, time={"duration": 4, "step": 0.01, "output_interval": 0.02})
    np.testing.assert_array_equal(fine["ug"][::5], coarse["ug"])
    # an adaptive reference integrator sees the same held noise (it never steps over a sample)
    adaptive = run(
        **base,
        integrator={"method": "dop853", "rtol": 1e-9, "atol": 1e-9},
        time={"duration": 4, "step": 0.01, "output_interval": 0.1},
    )
    np.testing.assert_allclose(adaptive["ug"], coarse["ug"], atol=1e-5)


def test_fdc_noise_option_depends_on_the_step():
    common = {"model": "dryden", "sigma": 1.0, "fixed_airspeed": 45.0, "fdc_noise": True}
    a = run(
        turbulence=common,
        record=["turbulence"],
        time={"duration": 100, "step": 0.01},
        ensemble={"members": 8},
    )
    # variance-1 samples at 0.01 s carry 1/100 of the unit intensity: sigma/10
    assert np.std(a["ug"]) == pytest.approx(0.1, rel=0.1)


def test_mil_schedule_low_altitude():
    W20 = 15 * 0.514444
    sigma, L = mil_schedule(W20, 100 * 0.3048)
    factor = 0.177 + 0.000823 * 100
    assert sigma[2] == pytest.approx(0.1 * W20)
    assert sigma[0] == pytest.approx(0.1 * W20 / factor**0.4)
    assert L[2] == pytest.approx(100 * 0.3048)
    assert L[0] == pytest.approx(100 / factor**1.2 * 0.3048)
    sigma, L = mil_schedule(W20, 3000 * 0.3048, sigma_high=2.0)
    np.testing.assert_allclose(L, 1750 * 0.3048)
    np.testing.assert_allclose(sigma, 2.0)


@pytest.mark.parametrize(
    ("section", "message"),
    [
        ({"turbulence": {"sigma": -1.0}}, "greater than 0"),
        ({"turbulence": {"model": "karman"}}, "'dryden' or 'von_karman'"),
        (
            {"wind": {"components": [{"type": "gust", "axis": "up", "amplitude": 2, "length": 0}]}},
            "greater than 0",
        ),
        ({"wind": {"components": [{"type": "breeze"}]}}, "does not match any of the expected"),
    ],
)
def test_bad_disturbances_are_rejected(section, message):
    with pytest.raises(Exception) as info:
        Scenario.model_validate({"time": {"duration": 1}, **section})
    assert message in str(info.value)
    assert not isinstance(info.value, InputFileError)


def test_von_karman_turbulence_follows_its_own_spectrum():
    r = turbulent_ensemble(members=24, duration=240.0, model="von_karman")
    for k, name in enumerate(("ug", "vg", "wg")):
        sigma, L = TURBULENCE["sigma"][k], TURBULENCE["scale_length"][k]
        assert np.std(r[name]) == pytest.approx(sigma, rel=0.04), name
        f, pxx = signal.welch(r[name], fs=20.0, nperseg=2048, axis=-1)
        omega = 2 * math.pi * f
        model = 2.0 * turb.psd("von_karman", "u" if k == 0 else "v", sigma, L, 45.0, omega)
        centre = 45.0 / L
        # a decade from 0.6 V/L (the lowest bands carry few independent estimates)
        for lo in centre * np.array([0.6, 1.2, 2.4]):
            band = (omega >= lo) & (omega < 2 * lo)
            assert pxx.mean(axis=0)[band].mean() / model[band].mean() == pytest.approx(
                1.0, rel=0.15
            ), (name, lo)


def test_bad_turbulence_exits_2_through_the_cli(fdc, tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("time: {duration: 1}\nturbulence: {sigma: -1.0, model: dryden}\n")
    result = fdc("sim", path, "-o", tmp_path / "r.h5")
    assert result.code == 2
    assert ":2: turbulence.sigma" in result.err and "Traceback" not in result.err
