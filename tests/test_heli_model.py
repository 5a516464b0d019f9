"""Helicopter model: hover closed forms, AD vs finite differences, trim, modes."""

import math

import numpy as np
import pytest

from rotorcue.heli.linearise import derivative_table, jacobians, linearise
from rotorcue.heli.modes import name_modes
from rotorcue.heli.trim import analytic_trim, numeric_trim


def hover_closed_forms(p):
    """Momentum/blade-element hover closed forms, independent of the model code.

    Hover: mu = lambda_c = a1 = 0, T = W, C_T = W / (rho (Omega R)^2 pi R^2), lambda_i = sqrt(C_T / 2).
    Z_w: d(C_T)/d(lambda_c) with C_T = (a sigma / 4)(2/3 theta0 - lambda_c - lambda_i) and
    C_T = 2 lambda_i (lambda_c + lambda_i) -> dC_T/dlambda_c = -2 a sigma lambda_i / (16 lambda_i + a sigma);
    Z_w = dC_T/dlambda_c * rho pi R^2 Omega R / m (w down reduces lambda_c by w / Omega R, force is -T).
    Z_theta0: dC_T/dtheta0 = (a sigma / 6) * 8 lambda_i / (8 lambda_i + a sigma)... written out below.
    M_q = -T h_R (16 / gamma) / (Omega I_yy), from a1's -16/gamma q/Omega term.
    M_theta1s = +T h_R / I_yy (thrust tilts with the disc; Padfield's theta1s is aft cyclic, the
    reference's forward theta1c = -theta1s has M_theta1c = -T h_R / I_yy).
    """
    weight = p.mass * p.gravity
    ct = weight / (p.air_density * p.tip_speed**2 * p.disk_area)
    lam = math.sqrt(ct / 2)
    a_sigma = p.lift_curve_slope * p.solidity
    scale = p.air_density * p.disk_area * p.tip_speed**2 / p.mass  # C_T -> specific force
    # theta0: (a sigma/4)(2/3 d theta0 - d lam) = 4 lam d lam  -> d lam = (a sigma/6) d theta0 / (4 lam + a sigma/4)
    dlam_dtheta0 = a_sigma / 6 / (4 * lam + a_sigma / 4)
    dct_dtheta0 = 4 * lam * dlam_dtheta0
    return {
        "Zw": -2 * a_sigma * lam / (16 * lam + a_sigma) * scale / p.tip_speed,
        "Z_theta0": -dct_dtheta0 * scale,
        "Mq": -weight * p.hub_height * (16 / p.lock_number) / (p.rotor_speed * p.pitch_inertia),
        "M_theta1s": weight * p.hub_height / p.pitch_inertia,
    }


def test_hover_closed_forms(lynx):
    stability, control = derivative_table(lynx, numeric_trim(lynx, 0.0))
    expected = hover_closed_forms(lynx.params)
    ours = {**stability, **control}
    # The issue quotes -0.309, -93.9, -0.245 and M_theta1c = -3.88 (the reference's forward cyclic,
    # so M_theta1s = +3.88): the closed forms above reproduce them.
    for name, quoted in (("Zw", -0.309), ("Z_theta0", -93.9), ("Mq", -0.245), ("M_theta1s", 3.88)):
        assert ours[name] == pytest.approx(expected[name], rel=5e-3), name
        assert expected[name] == pytest.approx(quoted, rel=5e-3), name


@pytest.mark.parametrize("speed", [0.0, 15.0, 40.0, 65.0])
@pytest.mark.parametrize("hub", [False, True])
def test_ad_equals_central_differences(lynx, lynx_hub, speed, hub):
    model = lynx_hub if hub else lynx
    point = numeric_trim(model, speed)
    a, b, dy_dx, dy_du = jacobians(model, point.state, point.controls)
    step = 1e-6

    def fd(of_controls):
        cols_xdot, cols_y = [], []
        for k in range(2 if of_controls else 4):
            dx = np.zeros(2 if of_controls else 4)
            dx[k] = step
            plus = model.evaluate(point.state + (0 if of_controls else dx), point.controls + (dx if of_controls else 0))
            minus = model.evaluate(
                point.state - (0 if of_controls else dx), point.controls - (dx if of_controls else 0)
            )
            cols_xdot.append((plus[0] - minus[0]) / (2 * step))
            cols_y.append((np.array(list(plus[1].values())) - np.array(list(minus[1].values()))) / (2 * step))
        return np.array(cols_xdot).T, np.array(cols_y).T

    for exact_xdot, exact_y, of_controls in ((a, dy_dx, False), (b, dy_du, True)):
        fd_xdot, fd_y = fd(of_controls)
        for exact, approx in ((exact_xdot, fd_xdot), (exact_y, fd_y)):
            scale = np.maximum(np.abs(exact), 1e-3 * np.abs(exact).max())
            assert np.max(np.abs(exact - approx) / scale) < 1e-6


def test_analytic_and_numeric_trim_agree_at_low_speed_and_part_beyond_mu_02(lynx):
    tip = lynx.params.tip_speed
    for mu in (0.0, 0.05, 0.1):
        a, n = analytic_trim(lynx, mu * tip), numeric_trim(lynx, mu * tip)
        assert abs(a.theta0_rad - n.theta0_rad) < math.radians(0.05)
        assert abs(a.theta1c_rad - n.theta1c_rad) < math.radians(0.05)
    for mu in (0.25, 0.3):
        a, n = analytic_trim(lynx, mu * tip), numeric_trim(lynx, mu * tip)
        assert abs(a.theta1c_rad - n.theta1c_rad) > math.radians(1.0)
        assert a.residual > 0.1  # the small-angle trim no longer balances the nonlinear model


@pytest.mark.parametrize("speed", [0.0, 10.0, 30.0, 50.0, 68.0])
def test_numeric_trim_is_level_and_balanced(lynx, speed):
    point = numeric_trim(lynx, speed)
    x_dot, out = lynx.evaluate(point.state, point.controls)
    assert np.max(np.abs(x_dot[[0, 1, 3]])) < 1e-9
    g = lynx.params.gravity
    # Level flight: earth vertical velocity zero; specific force is -g rotated into body axes.
    u, w, theta, _ = point.state
    assert -u * math.sin(theta) + w * math.cos(theta) == pytest.approx(0.0, abs=1e-12)
    assert out["specific_force_x"] == pytest.approx(g * math.sin(theta), abs=1e-9)
    assert out["specific_force_z"] == pytest.approx(-g * math.cos(theta), abs=1e-9)


def test_hover_thrust_equals_weight(lynx):
    point = numeric_trim(lynx, 0.0)
    assert point.thrust_n == pytest.approx(lynx.params.mass * lynx.params.gravity, rel=1e-12)


def test_forward_cyclic_pitches_nose_down_and_accelerates_forward(lynx):
    """Sign check by hand: forward cyclic (the reference's theta1c > 0, Padfield's theta1s < 0)
    tilts the disc forward -> +X force, nose-down moment; aft cyclic the opposite."""
    point = numeric_trim(lynx, 0.0)
    x_dot, _ = lynx.evaluate(point.state, point.controls + [0.0, -math.radians(1)])
    assert x_dot[0] > 0 and x_dot[3] < 0
    x_dot, _ = lynx.evaluate(point.state, point.controls + [0.0, math.radians(1)])
    assert x_dot[0] < 0 and x_dot[3] > 0


@pytest.mark.parametrize("speed", np.arange(0.0, 61.0, 10.0))
def test_phugoid_unstable_other_modes_stable(lynx, speed):
    modes = name_modes(linearise(lynx, numeric_trim(lynx, speed)).A)
    phugoid = [m for m in modes if m["mode"] == "phugoid"]
    assert len(phugoid) == 1 and phugoid[0]["eigenvalue"][0] > 0
    others = [m for m in modes if m["mode"] != "phugoid"]
    assert len(others) == 2 and all(m["eigenvalue"][0] < 0 for m in others)


def test_hover_heave_subsidence_is_zw(lynx):
    """In hover w decouples: the heave root is exactly Z_w."""
    point = numeric_trim(lynx, 0.0)
    stability, _ = derivative_table(lynx, point)
    heave = [m for m in name_modes(linearise(lynx, point).A) if m["mode"] == "heave subsidence"]
    assert heave[0]["eigenvalue"][0] == pytest.approx(stability["Zw"], rel=1e-9)


@pytest.fixture(scope="module")
def lynx_no_drag(lynx):
    from rotorcue.heli.model import HelicopterModel

    return HelicopterModel(lynx.params.with_values(drag_coefficient=0.0))


@pytest.mark.parametrize("u, w", [(10.0, 0.0), (-10.0, 0.0), (0.0, 5.0), (0.0, -5.0), (-8.0, 6.0)])
def test_drag_opposes_the_airflow(lynx, lynx_no_drag, u, w):
    """At one state and control the rotor is the same with and without drag, so the difference of
    the specific forces is the drag alone: -(1/2) C_D rho S V (u, w) / m, by hand. It reverses with
    the airflow (backward flight), which the reference's -D (cos theta, sin theta) does not."""
    p = lynx.params
    state, controls = np.array([u, w, math.radians(5.0), 0.0]), np.array([0.14, 0.0])
    with_drag, without = lynx.evaluate(state, controls)[1], lynx_no_drag.evaluate(state, controls)[1]
    k = 0.5 * p.drag_coefficient * p.air_density * p.drag_area / p.mass
    speed = math.hypot(u, w)
    for axis, component in (("x", u), ("z", w)):
        drag = with_drag[f"specific_force_{axis}"] - without[f"specific_force_{axis}"]
        assert drag == pytest.approx(-k * speed * component, rel=1e-9, abs=1e-12), axis


@pytest.mark.parametrize("speed", [20.0, 40.0, 60.0])
def test_drag_derivatives_in_trim_by_hand(lynx, lynx_no_drag, speed):
    """At the trim state (u, w) = V (cos theta, sin theta) the drag part of the Jacobian of
    (f_x, f_z) over (u, w) is, from -k V (u, w): d/du = -k (V + u^2/V), d/dw = -k u w / V,
    and the same with u, w swapped. In level trim the force equals the reference's -D (cos, sin)
    (to 1e-12 relative), so the trims are unchanged; the derivatives are not: X_u differs from the
    reference form's -2 k V cos^2 theta by -k V sin^2 theta."""
    point = numeric_trim(lynx, speed)
    u, w, theta, _ = point.state
    v = math.hypot(u, w)
    p = lynx.params
    k = 0.5 * p.drag_coefficient * p.air_density * p.drag_area / p.mass
    from rotorcue.heli.equations import OUTPUTS

    x_rows = [OUTPUTS.index("specific_force_x"), OUTPUTS.index("specific_force_z")]
    jac = jacobians(lynx, point.state, point.controls)[2] - jacobians(lynx_no_drag, point.state, point.controls)[2]
    expected = -k * np.array([[v + u**2 / v, u * w / v], [u * w / v, v + w**2 / v]])
    np.testing.assert_allclose(jac[np.ix_(x_rows, [0, 1])], expected, rtol=1e-9)
    force = -k * v * np.array([u, w])
    np.testing.assert_allclose(force, -k * v**2 * np.array([math.cos(theta), math.sin(theta)]), rtol=1e-12)


def test_mode_names_follow_one_rule_at_every_speed(lynx):
    """The 3-DOF Lynx has four roots at every speed: the phugoid pair and two stable real roots,
    so every speed has one phugoid, one heave subsidence and one pitch subsidence (no
    "aperiodic" between speeds where the same root had a name)."""
    for speed in np.arange(0.0, 61.0, 5.0):
        a = linearise(lynx, numeric_trim(lynx, float(speed))).A
        names = sorted(m["mode"] for m in name_modes(a))
        assert names == ["heave subsidence", "phugoid", "pitch subsidence"], speed
