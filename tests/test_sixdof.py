"""The 6-DOF Lynx: hover closed forms, AD against finite differences, trim, Padfield's matrices."""

import math

import numpy as np
import pytest

from rotorcue.cli import main
from rotorcue.config import default_path
from rotorcue.errors import RotorcueError
from rotorcue.heli.modes import name_modes_6dof
from rotorcue.heli.padfield import KNOT, load_padfield
from rotorcue.heli.sixdof import build_sixdof, linearise_sixdof, load_sixdof_parameters, trim_sixdof
from rotorcue.heli.sixdof_analysis import principal, reduced_to_3dof_physics, sixdof_report
from rotorcue.heli.sixdof_equations import CONTROLS, STATES


@pytest.fixture(scope="module")
def lynx6():
    return build_sixdof()


@pytest.fixture(scope="module")
def hover(lynx6):
    point = trim_sixdof(lynx6, 0.0)
    a, b = lynx6.jacobians(point.state, point.controls)
    return point, principal(a, b)


def test_hover_heave_derivatives_by_momentum_and_blade_element(lynx6, hover):
    """Hover, uniform inflow, linear twist: C_T = (a s / 2)(theta0/3 + theta_tw/4 - lambda/2) and
    C_T = 2 lambda^2 give dC_T/dlambda_c = -2 a s lambda / (16 lambda + a s) and
    dC_T/dtheta0 = (8/3) a s lambda / (16 lambda + a s) (the 3-DOF closed forms; twist shifts theta0
    only). Z_w, Z_theta0 follow with rho pi R^2 (Omega R)^2 / m, the shaft tilt gamma_s resolving
    them into body axes (cos gamma_s) at the trimmed inflow."""
    point, d = hover
    p = lynx6.params
    lam = point.outputs["lambda0"]
    a_s = p["lift_curve_slope"] * p["blade_count"] * p["blade_chord"] / (math.pi * p["rotor_radius"])
    tip = p["rotor_speed"] * p["rotor_radius"]
    scale = p["air_density"] * math.pi * p["rotor_radius"] ** 2 * tip**2 / p["mass"]
    tilt = p["shaft_forward_tilt"]
    zw = -2 * a_s * lam / (16 * lam + a_s) * scale / tip * math.cos(tilt) ** 2
    z_theta0 = -(8 / 3) * a_s * lam / (16 * lam + a_s) * scale * math.cos(tilt)
    assert d["Zw"] == pytest.approx(zw, rel=5e-3)
    assert d["Z_theta0"] == pytest.approx(z_theta0, rel=5e-3)
    assert lam == pytest.approx(math.sqrt(point.outputs["ct"] / 2), rel=1e-9)  # Glauert in hover


def test_hover_roll_and_pitch_damping_of_the_spring_hub(lynx6, hover):
    """Hover, quasi-steady flapping under a pitch rate qbar = q / Omega (rotorcue's flap equation):
    beta'' + lambda_beta^2 beta = -2 qbar sin + (gamma/8)(-beta' + qbar cos); with
    S = 8 (lambda_beta^2 - 1) / gamma the cos and sin harmonics give S b1c + b1s = qbar and
    -b1c + S b1s = -16 qbar / gamma, so b1c = qbar (16/gamma + S) / (1 + S^2) (the disc lags,
    tilting forward). The hub moment -(T h_R + N_b K_beta / 2) b1c makes
    M_q = -(T h_R + N_b K_beta / 2)(16/gamma + S) / (Omega I_yy (1 + S^2)); L_p the same with the
    roll inertia coupled through I_xz (L' = (I_zz L + I_xz N) / (I_xx I_zz - I_xz^2)). Within 5 %
    (the closed form leaves out the in-plane forces, the hub offset and the shaft tilt).
    docs/design.md §11b's -(16/gamma)/(1 + S^2) omits the S term: -1.67 against this -1.84."""
    point, d = hover
    p = lynx6.params
    s_beta = 8 * (p["flap_frequency_ratio_squared"] - 1) / p["lock_number"]
    moment = point.outputs["thrust"] * p["hub_height"] + p["blade_count"] / 2 * p["hub_stiffness"]
    damping = moment * (16 / p["lock_number"] + s_beta) / (p["rotor_speed"] * (1 + s_beta**2))
    ixx, izz, ixz = p["roll_inertia"], p["yaw_inertia"], p["product_of_inertia"]
    assert d["Mq"] == pytest.approx(-damping / p["pitch_inertia"], rel=0.05)
    assert d["Lp"] == pytest.approx(-damping * izz / (ixx * izz - ixz**2), rel=0.05)


def test_hover_side_force_per_roll_rate_is_the_blade_elements(lynx6):
    """The rotor's side force per roll rate in hover, by hand (articulated: lambda_beta = 1, no
    spring, twist, profile drag, hub offset or shaft tilt; tail off; pbar = p / Omega).

    In the hub frame U_T = x + x beta0 pbar cos, U_P = lambda + x (beta' - pbar sin). The flap
    equation's cos harmonic, -2 pbar - (gamma/2) int x dL = 0 with dL = dU_T (2 x theta - lambda)
    - x dU_P, gives beta1s = A pbar, A = 16/gamma + 2 beta0 theta - (4/3) lambda beta0, and its sin
    harmonic beta1c + pbar = 0 to first order, so dU_P = A pbar x cos. The side force is the lift
    along the blade normal (up - beta e_r) and the in-plane force -(U_P U_T theta - U_P^2) e_t,
    e_t = (sin, cos, 0), averaged over the azimuth and the span (x in [0, 1]):
    Y / (rho (Omega R)^2 pi R^2 a s / 2) = -(A pbar / 2)(2 theta / 3 - 3 lambda / 2)
    - lambda beta0 theta pbar / 4. The first half is the disc's tilt acting on the thrust
    (T = ... (theta / 3 - lambda / 2)); the in-plane half is nearly nothing in hover, because the
    wake's inflow angle tilts the lift back as much as the flapping tilts it forward. So the rotor
    force is not perpendicular to the tip-path plane under a rate: here 0.55 of -T dbeta1s/dp,
    which Helisim's Y_p follows (docs/design.md section 11b). Also beta0 = (gamma/2)(theta/4 -
    lambda/3). To 1e-7 (central differences)."""
    m = lynx6.with_values(
        flap_frequency_ratio_squared=1.0,
        spring_on=0.0,
        blade_twist=0.0,
        profile_drag_delta0=0.0,
        profile_drag_delta2=0.0,
        hub_height=0.0,
        hub_forward_offset=0.0,
        shaft_forward_tilt=0.0,
        tail_on=0.0,
    )
    p = m.params
    theta, h = 0.2, 1e-4
    controls = np.array([theta, 0.0, 0.0, 0.0])

    def outputs(rate):
        x = np.zeros(len(STATES))
        x[STATES.index("p")] = rate
        return m.evaluate(x, controls)[1]

    still, plus, minus = outputs(0.0), outputs(h), outputs(-h)
    lam, beta0, gamma, omega = still["lambda0"], still["beta0"], p["lock_number"], p["rotor_speed"]
    assert beta0 == pytest.approx(gamma / 2 * (theta / 4 - lam / 3), rel=1e-9)
    a = 16 / gamma + 2 * beta0 * theta - 4 / 3 * lam * beta0
    assert (plus["beta1s"] - minus["beta1s"]) / (2 * h) * omega == pytest.approx(a, rel=1e-7)
    solidity = p["blade_count"] * p["blade_chord"] / (math.pi * p["rotor_radius"])
    scale = p["air_density"] * (omega * p["rotor_radius"]) ** 2 * math.pi * p["rotor_radius"] ** 2
    scale *= p["lift_curve_slope"] * solidity / 2
    assert still["thrust"] == pytest.approx(scale * (theta / 3 - lam / 2), rel=1e-9)
    y_p = scale / omega * (-(a / 2) * (2 * theta / 3 - 1.5 * lam) - lam * beta0 * theta / 4)
    dy = (plus["specific_force_y"] - minus["specific_force_y"]) * p["mass"] / (2 * h)
    assert dy == pytest.approx(y_p, rel=1e-7)
    tilted_thrust = -still["thrust"] * a / omega
    assert 0.5 < dy / tilted_thrust < 0.6


def test_hover_trim_attitudes_are_padfields(hover):
    """Padfield's hover A matrix holds Theta_e (gravity column: -g cos Theta_e) and Phi_e
    (theta_dot row: -sin Phi_e in the r column); the trim reproduces both to 0.05 deg."""
    point, _ = hover
    a = np.array(load_padfield()["A"]["0"])
    theta_e = math.acos(-a[0, 3] / 9.81)
    phi_e = -math.asin(a[3, 7])
    assert math.degrees(point.theta) == pytest.approx(math.degrees(theta_e), abs=0.05)
    assert math.degrees(point.phi) == pytest.approx(math.degrees(phi_e), abs=0.05)


@pytest.mark.parametrize("kt", [0, 40, 80, 140])
def test_trim_residual_and_level_flight(lynx6, kt):
    point = trim_sixdof(lynx6, kt * KNOT)
    assert point.residual < 1e-9
    u, w, q, theta, v, p, phi, r = point.state
    # Earth velocity (V, 0, 0): body components V (cos theta, sin phi sin theta, cos phi sin theta).
    assert math.hypot(math.hypot(u, v), w) == pytest.approx(kt * KNOT, abs=1e-12)
    assert p == q == r == 0


@pytest.mark.parametrize("kt", [0, 80])
def test_ad_equals_central_differences(lynx6, kt):
    point = trim_sixdof(lynx6, kt * KNOT)
    a, b = lynx6.jacobians(point.state, point.controls)
    step = 1e-6
    for matrix, base, is_state in ((a, point.state, True), (b, point.controls, False)):
        for k in range(len(base)):
            dx = np.zeros(len(base))
            dx[k] = step
            plus = (
                lynx6.evaluate(point.state + dx, point.controls)
                if is_state
                else lynx6.evaluate(point.state, point.controls + dx)
            )
            minus = (
                lynx6.evaluate(point.state - dx, point.controls)
                if is_state
                else lynx6.evaluate(point.state, point.controls - dx)
            )
            column = (plus[0] - minus[0])[: len(STATES)] / (2 * step)
            scale = np.maximum(np.abs(matrix[:, k]), 1e-3 * np.abs(matrix).max())
            assert np.max(np.abs(column - matrix[:, k]) / scale) < 1e-6, (is_state, k)


def test_modes_of_padfields_hover_matrix_are_named():
    """docs/design.md §11b: Padfield's hover roots -10.87 (roll subsidence), -2.22, -0.31, -0.245,
    -0.17 +/- 0.60j, +0.24 +/- 0.53j."""
    modes = {m["mode"]: m["eigenvalue"] for m in name_modes_6dof(np.array(load_padfield()["A"]["0"]))}
    assert modes["roll subsidence"][0] == pytest.approx(-10.87, abs=0.01)
    assert modes["pitch subsidence"][0] == pytest.approx(-2.22, abs=0.01)
    assert modes["Dutch roll"] == pytest.approx([-0.17, 0.60], abs=0.01)
    assert modes["phugoid"] == pytest.approx([0.24, 0.53], abs=0.01)


def test_report_compares_one_to_one_and_refuses_untabulated_speeds(lynx6):
    report = sixdof_report(lynx6, 80 * KNOT, compare_padfield=True)
    assert report["speed_kt"] == 80 and report["states"] == list(STATES) and report["controls"] == list(CONTROLS)
    pa = np.array(report["padfield_A"])
    assert pa.shape == (8, 8) and np.array(report["B"]).shape == (8, 4)
    k = STATES.index("w"), STATES.index("w")
    assert report["relative_error_A"][k[0]][k[1]] == pytest.approx(
        abs(report["A"][k[0]][k[1]] - pa[k]) / abs(pa[k]), rel=1e-12
    )
    with pytest.raises(RotorcueError, match=r"speed = 30 m/s is not a speed Padfield tabulates"):
        sixdof_report(lynx6, 30.0, compare_padfield=True)


def _model_file(tmp_path, key, value):
    text = default_path("lynx_6dof.toml").read_text()
    start = text.index(f"[{key}]\nvalue = ") + len(f"[{key}]\nvalue = ")
    end = text.index("\n", start)
    path = tmp_path / "heli6.toml"
    path.write_text(text[:start] + value + text[end:])
    return path


@pytest.mark.parametrize(
    "key, value, named",
    [
        ("roll_inertia", "-1.0", "roll_inertia"),
        ("rotor_speed", "0.0", "rotor_speed"),
        ("product_of_inertia", "9000.0", "product_of_inertia"),
    ],
)
def test_bad_model_files_are_named(tmp_path, capsys, key, value, named):
    path = _model_file(tmp_path, key, value)
    with pytest.raises(RotorcueError, match=named):
        load_sixdof_parameters(path)
    assert main(["trim", "--model", str(path)]) == 2
    assert named in capsys.readouterr().err


def test_missing_and_unknown_keys_are_named(tmp_path):
    text = default_path("lynx_6dof.toml").read_text()
    path = tmp_path / "heli6.toml"
    path.write_text(text.replace("[fin_height]", "[fin_heigth]"))
    with pytest.raises(RotorcueError, match=r"unknown parameter\(s\) \['fin_heigth'\]"):
        load_sixdof_parameters(path)


def test_cli_trim_and_derivatives_json(capsys):
    assert main(["trim", "--model", "lynx-6dof", "--speed", "0", "20", "--json"]) == 0
    import json

    points = json.loads(capsys.readouterr().out)
    assert [p["speed_m_s"] for p in points] == [0.0, 20.0] and all(p["residual"] < 1e-9 for p in points)
    assert {
        "theta0_rad",
        "theta1s_rad",
        "theta1c_rad",
        "theta0T_rad",
        "theta_rad",
        "phi_rad",
        "beta1c",
        "lambda0",
        "thrust",
        "tail_rotor_thrust",
    } <= set(points[0])
    assert main(["derivatives", "--model", "lynx-6dof", "--speed", "20.578", "--compare", "padfield", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)[0]
    assert {
        "speed_m_s",
        "states",
        "controls",
        "A",
        "B",
        "padfield_A",
        "padfield_B",
        "relative_error_A",
        "relative_error_B",
        "eigenvalues",
        "padfield_eigenvalues",
        "modes",
        "padfield_modes",
    } <= set(report)


def test_reduced_to_the_3dof_physics_it_agrees_in_hover(lynx):
    """Tail rotor, fin, tailplane, fuselage drag, twist, shaft tilt, hub offset, profile drag and
    hub spring removed (lambda_beta = 1): the hover trim and the thrust, inflow and control-tilt
    derivatives are the 3-DOF model's to 1e-6 (the same momentum and blade-element physics).
    Rate and speed derivatives part, by design: the 6-DOF rotor carries the blade-element
    in-plane (H) force of the lagging disc, which the 3-DOF model leaves out (X_q 0.28 against
    0.62, and through h_R, M_q -0.11 against -0.24; X_u, M_u by 3 %)."""
    from rotorcue.heli.linearise import derivative_table
    from rotorcue.heli.trim import numeric_trim

    reduced = reduced_to_3dof_physics(build_sixdof())
    point = trim_sixdof(reduced, 0.0, longitudinal=True)
    a, b = reduced.jacobians(point.state, point.controls)
    ours = principal(a, b)
    trim3 = numeric_trim(lynx, 0.0)
    stability, control = derivative_table(lynx, trim3)
    assert point.controls[0] == pytest.approx(trim3.theta0_rad, rel=1e-9)
    assert ours["Zw"] == pytest.approx(stability["Zw"], rel=1e-6)
    assert ours["Z_theta0"] == pytest.approx(control["Z_theta0"], rel=1e-6)
    assert ours["M_theta1s"] == pytest.approx(control["M_theta1s"], rel=1e-6)  # both models: Padfield's theta1s
    assert ours["X_theta1s"] == pytest.approx(control["X_theta1s"], rel=1e-6)


def test_nine_state_form_adds_the_heading(lynx6):
    """psi_dot = (q sin phi + r cos phi) / cos theta: in trim its row has sin(phi_e)/cos(theta_e)
    in q and cos(phi_e)/cos(theta_e) in r; the heading drives nothing."""
    point = trim_sixdof(lynx6, 40 * KNOT)
    nine = linearise_sixdof(lynx6, point, heading=True)
    eight = linearise_sixdof(lynx6, point)
    a = np.asarray(nine.A)
    assert nine.nstates == 9 and list(nine.state_labels)[-1] == "psi"
    np.testing.assert_array_equal(a[:8, :8], np.asarray(eight.A))
    assert a[8, STATES.index("q")] == pytest.approx(math.sin(point.phi) / math.cos(point.theta), rel=1e-12)
    assert a[8, STATES.index("r")] == pytest.approx(math.cos(point.phi) / math.cos(point.theta), rel=1e-12)
    assert not np.any(a[:, 8])


def test_fit_is_reproducible_and_hits_its_one_speed(lynx6):
    """The file's fitted unknowns are what fit_unknowns finds (to the 4 decimals written), and
    they make Y_v, M_w, N_theta0T, N_v, N_r and L_r Padfield's at the fit speed, 100 kt, to 1e-3 relative."""
    from rotorcue.heli.sixdof_analysis import FIT_SPEED_KT, FITTED, fit_unknowns, padfield_matrices

    found = fit_unknowns(lynx6)
    for name in FITTED:
        assert found[name] == pytest.approx(lynx6.params[name], abs=1e-4), name
    point = trim_sixdof(lynx6, FIT_SPEED_KT * KNOT)
    ours = principal(*lynx6.jacobians(point.state, point.controls))
    theirs = principal(*padfield_matrices(FIT_SPEED_KT * KNOT)[:2])
    for derivative in FITTED.values():
        assert ours[derivative] == pytest.approx(theirs[derivative], rel=1e-3), derivative


def test_climb_and_sideslip_trim_by_hand(lynx6):
    """Climbing at 5 m/s at 30 m/s: the earth-frame velocity has -5 m/s down; 5 deg sideslip puts
    V_h sin(5 deg) to the right of the heading. Both are read back from the trimmed body state
    through L_Eb; a climb needs more collective than level flight."""
    level = trim_sixdof(lynx6, 30.0)
    climb = trim_sixdof(lynx6, 30.0, climb_rate=5.0, sideslip=math.radians(5.0))
    u, w, q, theta, v, p, phi, r = climb.state
    c_t, s_t, c_p, s_p = math.cos(theta), math.sin(theta), math.cos(phi), math.sin(phi)
    earth = np.array([[c_t, s_p * s_t, c_p * s_t], [0, c_p, -s_p], [-s_t, s_p * c_t, c_p * c_t]]) @ [u, v, w]
    horizontal = math.sqrt(30.0**2 - 5.0**2)
    np.testing.assert_allclose(
        earth, [horizontal * math.cos(math.radians(5)), horizontal * math.sin(math.radians(5)), -5.0], atol=1e-9
    )
    assert climb.residual < 1e-9 and climb.controls[0] > level.controls[0]
    with pytest.raises(RotorcueError, match="climb_rate"):
        trim_sixdof(lynx6, 3.0, climb_rate=5.0)


def test_equal_models_share_their_equations_and_a_variant_does_not(lynx6):
    """Loaded twice, the 6-DOF Lynx is one parameter set: the second load reuses the first's CasADi
    expressions (the same objects), which evaluate to the bits of expressions built afresh; a
    variant (the fin off) has its own, and its yaw moment differs."""
    import casadi as ca

    from rotorcue.heli import sixdof

    again = build_sixdof(default_path("lynx_6dof.toml"))
    assert again == lynx6 and again is not lynx6
    assert again._gusty_functions[5] is lynx6._gusty_functions[5]
    x, u = np.zeros(len(STATES)), np.array([0.1, 0.0, 0.0, 0.05])
    x[0] = 20.0  # u = 20 m/s, level: any point serves
    z, gust = np.array(lynx6.rotor_guess), np.zeros(3)

    def derivative(gusty):
        xs, us, zs, gs, _, der, _ = gusty
        return np.asarray(ca.Function("f", [xs, us, zs, gs], [der])(x, u, z, gust))

    fresh = sixdof._expressions.__wrapped__(lynx6)[1]
    np.testing.assert_array_equal(derivative(again._gusty_functions), derivative(fresh))
    finless = lynx6.with_values(fin_area=0.0)
    assert finless._gusty_functions[5] is not lynx6._gusty_functions[5]
    yaw = STATES.index("r")
    assert derivative(finless._gusty_functions)[yaw] != derivative(lynx6._gusty_functions)[yaw]
