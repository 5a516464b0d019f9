"""Pitt and Peters' first-harmonic inflow (a model file's ``inflow = "pitt-peters"``).

Quasi-steady in trims and derivatives (two more rotor unknowns), states in flight
(:attr:`SixDofModel.inflow_dynamics`, ``linearise(..., inflow_states=True)``). Each check is a
second method or a closed form: the textbook wind-axis matrix turned into shaft axes, Glauert's
uniform solution, the hover time constant, the reduced Lock number of local momentum theory, and
the wake-skew gradient's sign.
"""

import math

import casadi as ca
import numpy as np
import pytest
import sympy as sp
import test_sixdof as lynx_tests  # tests/ is on the path (pytest, rootdir without __init__)

import rotorcue as rc
from rotorcue.errors import RotorcueError
from rotorcue.heli.sixdof import trim_sixdof
from rotorcue.heli.sixdof_analysis import principal
from rotorcue.heli.sixdof_equations import PITT_PETERS_MASS, pitt_peters_gain

KT = 0.514444
AIRCRAFT = ["lynx-6dof", "bo105"]


@pytest.fixture(scope="module", params=AIRCRAFT)
def pair(request):
    """(uniform, Pitt-Peters) versions of one packaged aircraft."""
    uniform = rc.helicopter(request.param)
    return uniform, uniform.with_values(inflow="pitt-peters")


def _rotor(model, point):
    return np.asarray(model.rotor_solver(model.rotor_guess, np.concatenate([point.state, point.controls]))).ravel()


def _inflow(model, z):
    return z[[model.rotor_unknowns.index(n) for n in ("lambda0", "lambda1c", "lambda1s")]]


@pytest.mark.parametrize(
    "mu_x, mu_y, lam",
    [(0.2, 0.0, 0.02), (0.15, -0.08, 0.03), (0.05, 0.1, -0.01), (0.0, 0.03, 0.06), (0.3, 0.2, 0.005)],
)
def test_the_shaft_axis_gain_is_the_wind_axis_matrix_turned(mu_x, mu_y, lam):
    """Peters and HaQuang's matrix in wind axes (azimuth from downwind), rows and columns (mean,
    cos, sin) in the conjugate loads' signs: [[1/(2 V_T), -k/V, 0], [k/V_T, 4 cos chi/(V (1 + cos chi)),
    0], [0, 0, 4/(V (1 + cos chi))]], k = (15 pi/64) tan(chi/2), chi = atan2(mu, lambda), V_T =
    sqrt(mu^2 + lambda^2), V = (mu^2 + lambda (lambda + lambda_0)) / V_T. Downwind lies at the shaft
    azimuth psi_d with (cos, sin) psi_d = (mu_x, -mu_y) / mu (psi from the tail, the rear blade at
    psi = 0), so a harmonic pair turns by R(psi_d) and the gain is T L_w T^T, T = diag(1, R). The
    shaft-axis form (smooth through hover) agrees to 1e-12, with sideslip and in a descent."""
    lam0 = 0.04
    mu = math.hypot(mu_x, mu_y)
    chi = math.atan2(mu, lam)
    v_t = math.hypot(mu, lam)
    v = (mu**2 + lam * (lam + lam0)) / v_t
    k = 15 * math.pi / 64 * math.tan(chi / 2)
    wind = np.array(
        [
            [1 / (2 * v_t), -k / v, 0.0],
            [k / v_t, 4 * math.cos(chi) / (v * (1 + math.cos(chi))), 0.0],
            [0.0, 0.0, 4 / (v * (1 + math.cos(chi)))],
        ]
    )
    c, s = mu_x / mu, -mu_y / mu
    turn = np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    shaft = np.array(pitt_peters_gain((mu_x, mu_y, 0), sp.Float(lam0), sp.Float(lam)).evalf(), dtype=float)
    np.testing.assert_allclose(shaft, turn @ wind @ turn.T, rtol=1e-12, atol=1e-12)


def test_in_hover_the_mean_inflow_is_glauerts(pair):
    """In hover the wake is not skewed, so the mean row is Glauert's C_T = 2 lambda_0 V_T alone.
    At the uniform model's hover trim, with the harmonics set to zero (the uniform rotor exactly),
    the Pitt-Peters inflow's mean rate is zero, and the accelerations and flapping are the
    uniform model's."""
    uniform, pitt = pair
    point = trim_sixdof(uniform, 0.0)
    z = _rotor(uniform, point)
    der, rate, zp = pitt.inflow_dynamics(point.state, point.controls, [z[0], 0.0, 0.0], np.zeros(3))
    assert abs(float(rate[0])) < 1e-12
    derivative, _ = uniform.evaluate(point.state, point.controls)
    np.testing.assert_allclose(np.asarray(der).ravel(), derivative, atol=1e-12)
    np.testing.assert_allclose(np.asarray(zp).ravel()[:5], z, atol=1e-12)


@pytest.mark.parametrize("speed_kt", [0.0, 60.0, 120.0])
def test_the_inflow_states_settle_on_the_quasi_steady_solution(pair, speed_kt):
    """At a Pitt-Peters trim, the inflow the rotor unknowns hold makes the inflow states' rates
    zero, and the flight's accelerations and flapping are the quasi-steady model's: the dynamic
    form's steady state is the quasi-steady solution (two ways of solving the same equations)."""
    _, pitt = pair
    point = trim_sixdof(pitt, speed_kt * KT)
    z = _rotor(pitt, point)
    der, rate, zp = pitt.inflow_dynamics(point.state, point.controls, _inflow(pitt, z), np.zeros(3))
    assert np.max(np.abs(np.asarray(rate))) < 1e-12
    derivative, _ = pitt.evaluate(point.state, point.controls)
    np.testing.assert_allclose(np.asarray(der).ravel(), derivative, atol=1e-10)
    np.testing.assert_allclose(np.asarray(zp).ravel(), z, atol=1e-10)


def test_the_mean_inflow_time_constant_in_hover(pair):
    """Hover, the body held, the flapping quasi-steady: (8 / (3 pi)) lambda_0' = C_T - 2 lambda_0^2
    (' = d/d psi) and, from the blade element, dC_T/dlambda_0 = -a s / 4 (the flapping's harmonics
    average out of the thrust), so d(lambda_0 dot)/d lambda_0 = -(3 pi Omega / 8)(a s / 4 +
    4 lambda_0): about -13 /s (a time constant of 0.07 s) for the Lynx. Exact (AD)."""
    _, pitt = pair
    point = trim_sixdof(pitt, 0.0)
    lam = _inflow(pitt, _rotor(pitt, point))
    symbol = ca.MX.sym("inflow", 3)
    _, rate, _ = pitt.inflow_dynamics(point.state, point.controls, symbol, np.zeros(3))
    jacobian = np.asarray(ca.Function("j", [symbol], [ca.jacobian(rate, symbol)])(lam))
    p = pitt.params
    a_s = p["lift_curve_slope"] * p["blade_count"] * p["blade_chord"] / (math.pi * p["rotor_radius"])
    assert PITT_PETERS_MASS[0] == pytest.approx(8 / (3 * math.pi), rel=1e-15)
    expected = -(3 * math.pi * p["rotor_speed"] / 8) * (a_s / 4 + 4 * lam[0])
    assert jacobian[0, 0] == pytest.approx(expected, rel=1e-9)


def test_first_harmonic_inflow_lowers_the_effective_lock_number(pair):
    """Hover, local momentum theory (Pitt-Peters with chi = 0): lambda_1 = C_1 / lambda_0 for each
    harmonic, and C_1 = (a s / 4) M_1 for the flap moment's harmonic M_1 = (F_1 - lambda_1) / 4
    (F_1 the uniform inflow's forcing). So M_1 = F_1 / (4 (1 + a s / (16 lambda_0))): the blade's
    aerodynamic moment, and with it the Lock number, is divided by 1 + a s / (16 lambda_0)
    (1.57 for the Lynx). The disc then lags a rate more, and the spring hub's damping closed form
    (tests/test_sixdof.py) holds with gamma* = gamma / (1 + a s / (16 lambda_0)): within 5 %, and
    the ratio to the uniform model's M_q and L_p within 2 %."""
    uniform, pitt = pair
    point = trim_sixdof(pitt, 0.0)
    d = principal(*pitt.jacobians(point.state, point.controls))
    p = pitt.params
    a_s = p["lift_curve_slope"] * p["blade_count"] * p["blade_chord"] / (math.pi * p["rotor_radius"])
    gamma = p["lock_number"] / (1 + a_s / (16 * point.outputs["lambda0"]))
    lynx_tests.test_hover_roll_and_pitch_damping_of_the_spring_hub(pitt.with_values(lock_number=gamma), (point, d))
    base = trim_sixdof(uniform, 0.0)
    d0 = principal(*uniform.jacobians(base.state, base.controls))

    def shape(lock):
        s_beta = 8 * (p["flap_frequency_ratio_squared"] - 1) / lock
        return (16 / lock + s_beta) / (1 + s_beta**2)

    ratio = shape(gamma) / shape(p["lock_number"])
    assert ratio > 1.3  # the test is not vacuous: the damping grows by a third or more
    assert d["Mq"] / d0["Mq"] == pytest.approx(ratio, rel=0.02)
    assert d["Lp"] / d0["Lp"] == pytest.approx(ratio, rel=0.02)


@pytest.mark.parametrize("speed_kt", [60.0, 100.0, 140.0])
def test_the_wake_skew_puts_more_inflow_at_the_rear(pair, speed_kt):
    """Glauert's gradient: in forward flight the rear of the disc (psi = 0) sees more downwash,
    lambda_1c = (15 pi / 32) tan(chi / 2) lambda_0 from the thrust alone (C_T = 2 lambda_0 V_T), and
    almost nothing across the wind. A trimmed rotor's own first-harmonic loads add little (its hub
    moment balances the c.g. offset): lambda_1c within 20 % of the thrust's part, |lambda_1s| below
    a tenth of it."""
    _, pitt = pair
    p = pitt.params
    point = trim_sixdof(pitt, speed_kt * KT)
    z = _rotor(pitt, point)
    lam0, l1c, l1s = _inflow(pitt, z)
    tip, tilt = p["rotor_speed"] * p["rotor_radius"], p["shaft_forward_tilt"]
    u, w = point.state[0], point.state[1]
    mu_x = (math.cos(tilt) * u + math.sin(tilt) * w) / tip
    through = lam0 - (-math.sin(tilt) * u + math.cos(tilt) * w) / tip
    thrust_part = 15 * math.pi / 32 * lam0 * mu_x / (math.hypot(mu_x, through) + through)
    assert l1c > 0
    assert l1c == pytest.approx(thrust_part, rel=0.2)
    assert abs(l1s) < 0.1 * thrust_part


def test_the_heave_closed_forms_hold_with_pitt_peters(pair):
    """Hover's heave derivatives only see the mean inflow, which is Glauert's there: the momentum
    and blade-element closed forms of tests/test_sixdof.py hold for the Pitt-Peters model too."""
    _, pitt = pair
    point = trim_sixdof(pitt, 0.0)
    lynx_tests.test_hover_heave_derivatives_by_momentum_and_blade_element(
        pitt, (point, principal(*pitt.jacobians(point.state, point.controls)))
    )


def test_a_clockwise_pitt_peters_rotor_is_the_mirror_image():
    """The exact mirror of tests/test_aircraft.py, with the first-harmonic inflow: A' = S A S and
    B' = S B T to 1e-9 (the harmonics are the mirrored rotor's own, as the flapping is)."""
    model = rc.helicopter("lynx-6dof").with_values(inflow="pitt-peters")
    mirrored = model.with_values(rotation=-1.0, fin_incidence=-model.params["fin_incidence"])
    s, t = np.diag([1, 1, 1, 1, -1, -1, -1, -1.0]), np.diag([1, 1, -1, 1.0])
    for speed in (0.0, 30.0):
        a, b = model.trim(speed), mirrored.trim(speed)
        assert b.phi == pytest.approx(-a.phi, abs=1e-9)
        la, lb = model.linearise(a), mirrored.linearise(b)
        assert np.max(np.abs(np.asarray(lb.A) - s @ np.asarray(la.A) @ s)) < 1e-9 * np.max(np.abs(la.A))
        assert np.max(np.abs(np.asarray(lb.B) - s @ np.asarray(la.B) @ t)) < 1e-9 * np.max(np.abs(la.B))


def test_the_inflow_states_linearise_beside_the_body(pair, monkeypatch):
    """With the inflow as states the linear model has 11 states (12 with psi), labelled. Its slow
    modes (|lambda| < 1 /s) tend to the quasi-steady model's as the inflow's apparent mass M goes
    to zero (singular perturbation: the error is of order M): with M / 10 the largest error falls
    at least fivefold, and with Pitt-Peters' own M it is under 6 % (the heave subsidence, which the
    mean inflow lags; the others within 2 %)."""
    import rotorcue.heli.sixdof as sixdof

    _, pitt = pair
    point = trim_sixdof(pitt, 0.0)
    full = pitt.linearise(point, inflow_states=True)
    assert full.state_labels[-3:] == ["lambda0", "lambda1c", "lambda1s"] and full.nstates == 11
    assert pitt.linearise(point, heading=True, inflow_states=True).nstates == 12
    quasi = np.linalg.eigvals(np.asarray(pitt.linearise(point).A))
    expected = sorted((e for e in quasi if abs(e) < 1), key=lambda e: (e.real, e.imag))
    assert len(expected) >= 5

    def error(model):
        modes = np.linalg.eigvals(np.asarray(model.linearise(point, inflow_states=True).A))
        slow = sorted((e for e in modes if abs(e) < 1), key=lambda e: (e.real, e.imag))
        assert len(slow) == len(expected)
        return max(abs(m - e) / abs(e) for m, e in zip(slow, expected))

    own = error(pitt)
    monkeypatch.setattr(sixdof, "PITT_PETERS_MASS", tuple(m / 10 for m in sixdof.PITT_PETERS_MASS))
    lighter = error(pitt.with_values())  # a new model: its inflow dynamics built with M / 10
    assert own < 0.06
    assert lighter < own / 5


def test_the_inflow_key_is_checked(tmp_path):
    """A model file's inflow is one of the models; a file without the key has the uniform inflow;
    the uniform model has no inflow states to give."""
    from test_aircraft import _file

    with pytest.raises(RotorcueError, match="inflow"):
        rc.helicopter(str(_file(tmp_path, [('value = "uniform"', 'value = "pitt peters"')])))
    with pytest.raises(RotorcueError, match="inflow"):
        rc.helicopter(str(_file(tmp_path, [('value = "uniform"', "value = 1.0")])))
    assert rc.helicopter(str(_file(tmp_path, [], drop=("inflow",)))).inflow == "uniform"
    with pytest.raises(RotorcueError, match="inflow"):
        _ = rc.helicopter("lynx-6dof").inflow_dynamics
    for bad in ("vortex", "", ["uniform"], None):
        with pytest.raises(RotorcueError, match="inflow"):
            rc.helicopter("lynx-6dof").with_values(inflow=bad)


def test_a_bad_inflow_in_a_model_file_is_exit_2_with_one_line(tmp_path, monkeypatch, capsys):
    from test_aircraft import _trim_refusal

    status, err, left = _trim_refusal(tmp_path, monkeypatch, capsys, [('value = "uniform"', 'value = "Pitt-Peters"')])
    assert status == 2
    assert len(err) == 1 and "inflow" in err[0] and "pitt-peters" in err[0], err
    assert left == ["model.toml"]  # nothing written


def test_a_pitt_peters_aircraft_flies_the_closed_loop_from_its_trim():
    """The task flight carries the model's own rotor unknowns (seven here): from the Pitt-Peters
    hover trim with no offset, in still air, the controlled aircraft stays at the trim (2 s: within
    1e-6 m and 1e-7 rad), and the rotor it carries is the trim's. Had the flight solved a
    five-unknown rotor, or left the harmonics at zero, the trim would not balance it."""
    from rotorcue.mte.sixdof_control import closed_loop_flight, load_gains

    model = rc.helicopter("lynx-6dof").with_values(inflow="pitt-peters")
    point = trim_sixdof(model, 0.0)
    _, states, rotor = closed_loop_flight(model, point, load_gains(), np.zeros(12), 2.0, return_rotor=True)
    assert rotor.shape[1] == 7
    np.testing.assert_allclose(rotor[-1], _rotor(model, point), atol=1e-9)
    assert np.max(np.abs(states[:, 9:] - states[0, 9:])) < 1e-6
    assert np.max(np.abs(states[:, :9] - states[0, :9])) < 1e-7


@pytest.fixture(scope="module")
def pitt_hover():
    from rotorcue.mte.sixdof_control import load_gains

    model = rc.helicopter("lynx-6dof").with_values(inflow="pitt-peters")
    return model, trim_sixdof(model, 0.0), load_gains()


def test_the_inflow_states_fly_the_closed_loop(pitt_hover):
    """With the inflow integrated as states (closed_loop_flight(..., inflow_states=True)): from the
    trim the flight stays there to round-off (the states' steady state is the quasi-steady trim);
    with the mean inflow started 10 % high, its first 0.01 s step decays as the hover closed form
    exp(-(3 pi Omega / 8)(a s / 4 + 4 lambda_0) dt) to 2e-3 (the body has not moved yet); and from a
    position offset (0.3 m aft, 0.5 m right, 0.2 m up, 1 deg) the positions stay within 1 % of the
    offset of the quasi-steady flight's over 20 s (the inflow settles in tenths of a second)."""
    from rotorcue.mte.sixdof_control import closed_loop_flight

    model, point, gains = pitt_hover
    _, held, rotor = closed_loop_flight(model, point, gains, np.zeros(12), 2.0, return_rotor=True, inflow_states=True)
    assert np.max(np.abs(held - held[0])) < 1e-12 and np.max(np.abs(rotor - rotor[0])) < 1e-12
    lam = rotor[0, 0]
    _, _, kicked = closed_loop_flight(
        model, point, gains, np.zeros(12), 0.1, return_rotor=True, inflow_states=True, inflow_offset=[0.1 * lam, 0, 0]
    )
    p = model.params
    a_s = p["lift_curve_slope"] * p["blade_count"] * p["blade_chord"] / (math.pi * p["rotor_radius"])
    rate = (3 * math.pi * p["rotor_speed"] / 8) * (a_s / 4 + 4 * lam)
    assert (kicked[1, 0] - lam) / (kicked[0, 0] - lam) == pytest.approx(math.exp(-rate * 0.01), rel=2e-3)
    offset = np.zeros(12)
    offset[9], offset[10], offset[11], offset[8] = -0.3, 0.5, 0.2, np.radians(1.0)
    _, quasi = closed_loop_flight(model, point, gains, offset, 20.0, inflow_states=False)
    _, dynamic = closed_loop_flight(model, point, gains, offset, 20.0)  # the model's own: states
    assert np.max(np.abs(dynamic[:, 9:] - quasi[:, 9:])) < 0.01 * 0.5


def test_inflow_states_need_the_pitt_peters_inflow(pitt_hover):
    from rotorcue.mte.sixdof_control import closed_loop_flight

    model, point, gains = pitt_hover
    with pytest.raises(RotorcueError, match="inflow_offset"):
        closed_loop_flight(model, point, gains, np.zeros(12), 0.1, inflow_states=False, inflow_offset=[0.01, 0, 0])
    with pytest.raises(RotorcueError, match="inflow_states"):
        closed_loop_flight(model, point, gains, np.zeros(12), 0.1, inflow_states="yes")
    for bad in ([0.01, 0.0], [0.01, 0.0, float("nan")], [True, 0.0, 0.0], "0.01", []):
        with pytest.raises(RotorcueError, match="inflow_offset"):
            closed_loop_flight(model, point, gains, np.zeros(12), 0.1, inflow_offset=bad)
    with pytest.raises(RotorcueError, match="inflow_states"):
        model.linearise(point, inflow_states="yes")
    uniform = rc.helicopter("lynx-6dof")
    with pytest.raises(RotorcueError, match="inflow"):
        closed_loop_flight(uniform, uniform.trim(0.0), gains, np.zeros(12), 0.1, inflow_states=True)


def test_a_pitt_peters_task_is_flown_with_the_inflow_as_states(pitt_hover):
    """A task flown by a Pitt-Peters model integrates its inflow (the flight's default) and its
    trace samples the flapping given that inflow: the lateral reposition starts at the trim, whose
    specific forces the first sample has (to 1e-9: the inflow starts at its quasi-steady value),
    and it flies to the end with every sample's rotor converged (the sampler refuses otherwise),
    arriving over the course's end point."""
    model, point, _ = pitt_hover
    trace = rc.fly("lateral-reposition", model=model)
    _, outputs = model.evaluate(point.state, point.controls)
    for axis in ("x", "y", "z"):
        assert trace[f"specific_force_{axis}"][0] == pytest.approx(outputs[f"specific_force_{axis}"], abs=1e-9)
    assert trace["y"][-1] == pytest.approx(trace["y_ref"][-1], abs=0.1)  # 121.9 m (400 ft) to the right
