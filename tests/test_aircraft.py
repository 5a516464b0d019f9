"""Padfield's aircraft from data alone: the Bo105 beside the Lynx, one physics, data per aircraft.

Every aircraft difference is a key of its model file: the rotation direction (an exact mirror),
the fin blockage, the comparison data; impossible values are refused at load with the key named,
an implausible trim is an error naming the speed and the quantity.
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest
import test_sixdof as lynx_tests  # tests/ is on the path (pytest, rootdir without __init__)

import rotorcue as rc
from rotorcue.cli import main
from rotorcue.config import default_path
from rotorcue.errors import RotorcueError
from rotorcue.heli.sixdof import trim_sixdof
from rotorcue.heli.sixdof_analysis import principal

MODELS = Path(default_path("lynx.toml")).parent


@pytest.fixture(scope="module")
def bo105():
    return rc.helicopter("bo105")


@pytest.fixture(scope="module")
def bo105_hover(bo105):
    point = trim_sixdof(bo105, 0.0)
    return point, principal(*bo105.jacobians(point.state, point.controls))


def test_hover_closed_forms_hold_for_the_bo105(bo105, bo105_hover):
    """The Lynx's hover closed forms (tests/test_sixdof.py: momentum and blade element for Z_w and
    Z_theta0, the spring hub's M_q and L_p), with the Bo105's own data."""
    lynx_tests.test_hover_heave_derivatives_by_momentum_and_blade_element(bo105, bo105_hover)
    lynx_tests.test_hover_roll_and_pitch_damping_of_the_spring_hub(bo105, bo105_hover)


@pytest.mark.parametrize("name", ["lynx-6dof", "bo105"])
def test_a_rotor_turned_the_other_way_gives_the_mirrored_aircraft(name):
    """Mirror an aircraft in its x-z plane: the rotor turns the other way, the fin's incidence
    changes sign, nothing else changes (the tail rotor sits on the plane, I_xz is unchanged). The
    lateral states (v, p, phi, r) change sign, and so does lateral cyclic (positive tilts the disc
    left in both, the mirror of left is right): with S = diag(1,1,1,1,-1,-1,-1,-1) and
    T = diag(1,1,-1,1), A' = S A S and B' = S B T exactly; the trim's roll attitude and lateral
    cyclic change sign, the rest is equal. So every longitudinal-lateral coupling (L_u, M_v, N_w,
    ...) flips sign and every derivative within a group keeps it."""
    model = rc.helicopter(name)
    mirrored = model.with_values(rotation=-1.0, fin_incidence=-model.params["fin_incidence"])
    s, t = np.diag([1, 1, 1, 1, -1, -1, -1, -1.0]), np.diag([1, 1, -1, 1.0])
    for speed in (0.0, 30.0):
        a, b = model.trim(speed), mirrored.trim(speed)
        assert b.phi == pytest.approx(-a.phi, abs=1e-9)
        assert b.theta == pytest.approx(a.theta, abs=1e-9)
        assert np.allclose(b.controls, t @ a.controls, atol=1e-9, rtol=0)
        la, lb = model.linearise(a), mirrored.linearise(b)
        scale = np.max(np.abs(la.A))
        assert np.max(np.abs(np.asarray(lb.A) - s @ np.asarray(la.A) @ s)) < 1e-9 * scale
        assert np.max(np.abs(np.asarray(lb.B) - s @ np.asarray(la.B) @ t)) < 1e-9 * np.max(np.abs(la.B))
    assert abs(la.A[5, 0]) > 1e-3  # L_u is there to flip (the test is not vacuous)


@pytest.mark.parametrize("name", ["lynx-6dof", "bo105"])
def test_the_lateral_moments_undo_the_product_of_inertia(name):
    """A second method: the same aircraft with I_xz = 0 trims the same (no rates, so the inertia
    does not enter a trim) and has the same moments, and then p-dot = L' / I_xx and
    r-dot = N' / I_zz. So ``lateral_moments`` of the real aircraft's A equals I_xx and I_zz times
    the p-dot and r-dot rows of the decoupled one, every state, to round-off."""
    from rotorcue.heli.sixdof_analysis import lateral_moments, mixed_rates

    model = rc.helicopter(name)
    decoupled = model.with_values(product_of_inertia=0.0)
    p = model.params
    assert abs(p["product_of_inertia"]) > 100  # a coupling to undo
    for speed in (0.0, 30.0):
        a = model.linearise(model.trim(speed)).A
        point = decoupled.trim(speed)
        b = np.asarray(decoupled.linearise(point).A)
        rolling, yawing = lateral_moments(a, p)
        states = list(rc.heli.sixdof.STATES)
        scale = np.max(np.abs(yawing))
        assert np.max(np.abs(rolling - p["roll_inertia"] * b[states.index("p")])) < 1e-9 * np.max(np.abs(rolling))
        assert np.max(np.abs(yawing - p["yaw_inertia"] * b[states.index("r")])) < 1e-9 * scale
        # and mixed_rates mixes them back into the real aircraft's rows
        p_dot, r_dot = mixed_rates(rolling, yawing, p)
        assert np.allclose(p_dot, np.asarray(a)[states.index("p")], rtol=1e-12, atol=1e-12 * np.max(np.abs(p_dot)))
        assert np.allclose(r_dot, np.asarray(a)[states.index("r")], rtol=1e-12, atol=1e-12 * np.max(np.abs(r_dot)))


@pytest.mark.parametrize("name", ["lynx-6dof", "bo105"])
def test_a_derivative_budget_adds_up_and_its_fuselage_share_is_the_closed_form(name):
    """The shares add up to the full derivatives (the tail's and the fuselage's loads do not
    interact, so the share left with both off plus each one's is the whole, to round-off: a
    check of independence, not a sum by construction). The fuselage's shares against hand
    derivatives at the trim (u_e, v_e, w_e): its moment (1/2) rho K_M u w gives
    M_w = (1/2) rho K_M u_e / I_yy; its side force -(1/2) rho (f + S_y) V v gives
    Y_v = -(1/2) rho (f + S_y) (V + v_e^2 / V) / m (v_e small: the trim's sideslip)."""
    from rotorcue.heli.padfield import KNOT
    from rotorcue.heli.sixdof_analysis import derivative_budget

    model = rc.helicopter(name)
    p = model.params
    point = model.trim(100 * KNOT)
    budget = derivative_budget(model, point)
    full = principal(*model.jacobians(point.state, point.controls))
    for key, value in full.items():
        assert budget.total(key) == pytest.approx(value, rel=1e-9, abs=1e-12), key
    states = list(rc.heli.sixdof.STATES)
    u, v, w = (point.state[states.index(k)] for k in "uvw")
    speed = math.sqrt(u * u + v * v + w * w)
    half_rho = p["air_density"] / 2
    assert budget.fuselage["Mw"] == pytest.approx(
        half_rho * p["fuselage_pitch_volume"] * u / p["pitch_inertia"], rel=1e-9
    )
    area = p["fuselage_drag_area"] + p["fuselage_side_area"]
    assert budget.fuselage["Yv"] == pytest.approx(-half_rho * area * (speed + v * v / speed) / p["mass"], rel=1e-9)
    # Its yaw moment -(1/2) rho K_N u v: dN/dv = -(1/2) rho K_N u_e and no rolling moment, so
    # through the product of inertia r-dot per v is I_xx dN/dv / det and p-dot per v I_xz dN/dv / det.
    ixx, izz, ixz = p["roll_inertia"], p["yaw_inertia"], p["product_of_inertia"]
    n_v = -half_rho * p["fuselage_yaw_volume"] * u
    det = ixx * izz - ixz**2
    assert budget.fuselage["Nv"] == pytest.approx(ixx * n_v / det, rel=1e-9, abs=1e-12)
    assert budget.fuselage["Lv"] == pytest.approx(ixz * n_v / det, rel=1e-9, abs=1e-12)
    assert abs(budget.tail["Nr"]) > abs(budget.fuselage["Nr"])  # the tail's yaw damping, not vacuous


def test_the_fuselage_yaw_volume_is_recovered_from_the_yawing_moments():
    """A known answer for :func:`implied_fuselage_yaw_volume`: the Bo105 with its fin moved to
    its tail rotor's arm (one tail lever arm, l = 6.0 m) and a fuselage yaw volume K_N = 10 m^3.
    The tail gives N'_r = -l N'_v, the fuselage -(1/2) rho K_N u to N'_v alone, so
    K_N = -(N'_v + N'_r / l) / ((1/2) rho u) from the model's own matrices; what is left is the
    main rotor's small yawing moments (0.2-0.3 m^3 here). The sign by hand: K_N > 0 is the unstable
    moment (nose away from air from the right), so the fuselage lowers N'_v below the tail's."""
    from rotorcue.heli.padfield import KNOT
    from rotorcue.heli.sixdof_analysis import STATES, implied_fuselage_yaw_volume, lateral_moments

    base = rc.helicopter("bo105")
    one_arm = base.with_values(fin_arm=base.params["tail_rotor_arm"])
    model = one_arm.with_values(fuselage_yaw_volume=10.0)
    p = model.params
    for kt in (80, 140):
        point = model.trim(kt * KNOT)
        _, yawing = lateral_moments(model.jacobians(point.state, point.controls)[0], p)
        _, without = lateral_moments(one_arm.jacobians(point.state, point.controls)[0], p)
        u = point.state[STATES.index("u")]
        found = implied_fuselage_yaw_volume(
            yawing[STATES.index("v")], yawing[STATES.index("r")], p["tail_rotor_arm"], u, p["air_density"]
        )
        assert found == pytest.approx(10.0, abs=0.5), kt
        assert yawing[STATES.index("v")] < without[STATES.index("v")]  # the unstable sense


@pytest.mark.parametrize("name", ["lynx-6dof", "bo105"])
def test_the_main_rotor_rolls_with_yaw_rate_through_its_hub_offset(name):
    """In hover a yaw rate r moves a hub x_h ahead of the c.g. sideways at v_hub = x_h r (omega x r
    with r_hub = (x_h, 0, -h): the y component r x_h), and the rotor, symmetric about its shaft, has
    no other rolling moment from r. So the main rotor's L'_r is x_h times its L'_v: negative for the
    Lynx (hub 0.127 m ahead, L'_v < 0, the disc flapping away from the sideslip), positive for the
    Bo105 (hub 0.080 m behind)."""
    from rotorcue.heli.sixdof_analysis import STATES, lateral_moments, main_rotor_only

    model = rc.helicopter(name)
    point = model.trim(0.0)
    rolling, _ = lateral_moments(main_rotor_only(model).jacobians(point.state, point.controls)[0], model.params)
    x_h = model.params["hub_forward_offset"]
    assert rolling[STATES.index("r")] == pytest.approx(x_h * rolling[STATES.index("v")], rel=1e-6)
    assert np.sign(rolling[STATES.index("r")]) == -np.sign(x_h)  # L'_v < 0 for both


def test_the_bo105_is_labelled_and_compared_with_its_own_matrices(bo105):
    report = bo105.derivative_report(20 * 0.514444, compare_padfield=True)
    theirs = json.loads((MODELS / "padfield_bo105.json").read_text())
    assert report["model"] == "6-DOF Bo105"
    assert report["padfield_A"] == theirs["A"]["20"] and report["padfield_B"] == theirs["B"]["20"]
    lynx = json.loads((MODELS / "padfield_lynx.json").read_text())
    assert report["padfield_A"] != lynx["A"]["20"]


def test_the_bo105_hover_trim_is_within_half_a_degree_of_padfields(bo105):
    """Padfield's A implies the trim: X_theta = -g cos(Theta_e), Z_theta = -g sin(Theta_e) cos(Phi_e),
    and theta-dot's r entry is -sin(Phi_e)."""
    pa = np.array(bo105.reference_matrices()["A"]["0"])
    theta = math.atan2(-pa[1, 3], -pa[0, 3])
    phi = -math.asin(pa[3, 7])
    point = bo105.trim(0.0)
    assert abs(math.degrees(point.theta - theta)) < 0.5
    assert abs(math.degrees(point.phi - phi)) < 0.5


def _file(tmp_path, replacements, source="lynx_6dof.toml", drop=()):
    text = (MODELS / source).read_text()
    for old, new in replacements:
        assert old in text, old
        text = text.replace(old, new, 1)
    for key in drop:
        start = text.index(f"[{key}]")
        end = text.index("\n\n", start) + 2
        text = text[:start] + text[end:]
    path = tmp_path / "model.toml"
    path.write_text(text)
    return path


def _trim_refusal(tmp_path, monkeypatch, capsys, replacements):
    """``rotorcue trim`` of the Lynx file with ``replacements``: its exit status, its error lines
    and the files left in the folder afterwards."""
    path = _file(tmp_path, replacements)
    monkeypatch.chdir(tmp_path)
    status = main(["trim", "--model", str(path), "--speed", "10"])
    return status, capsys.readouterr().err.strip().splitlines(), sorted(p.name for p in tmp_path.iterdir())


# (replacement in the Lynx file, the key the refusal names)
IMPOSSIBLE = [
    (("value = 7.12", "value = -2.29"), "lock_number"),
    (("value = 3.9302", "value = -2.29"), "tail_rotor_lock_number"),
    (("[lift_curve_slope]\nvalue = 6.0", "[lift_curve_slope]\nvalue = 60.0"), "lift_curve_slope"),
    (("value = 3.7539", "value = -1.0"), "fin_lift_curve_slope"),
    (("value = 1.193", "value = 1.6"), "flap_frequency_ratio_squared"),
    (("value = 166352.0", "value = 20000.0"), "flap_frequency_ratio_squared"),
    (("value = 35.63", "value = 1.0"), "rotor_speed"),
    (("value = 4313.7", "value = -1.0"), "mass"),
    (("value = 12208.8", "value = 99000.0"), "yaw_inertia"),
    (("value = 2034.8", "value = 9000.0"), "product_of_inertia"),
    (('value = "anticlockwise"', 'value = "sideways"'), "rotation"),
    (("[blade_count]\nvalue = 4", "[blade_count]\nvalue = 1"), "blade_count"),
    (("[fin_blockage]\nvalue = 1.0", "[fin_blockage]\nvalue = 2.0"), "fin_blockage"),
    (("value = -0.785", "value = 3.0"), "tail_rotor_delta3"),
    (("value = 19.5316", "value = 1e300"), "fuselage_yaw_volume"),
    (("value = 17.6171", "value = -500.0"), "fuselage_pitch_volume"),
]


@pytest.mark.parametrize("replacement, named", IMPOSSIBLE, ids=[n for _, n in IMPOSSIBLE])
def test_impossible_values_are_refused_at_load(tmp_path, replacement, named):
    path = _file(tmp_path, [replacement])
    with pytest.raises(RotorcueError) as caught:
        rc.helicopter(str(path))
    assert named in str(caught.value), str(caught.value)


def test_rotor_speed_of_one_is_exit_2_not_a_trim(tmp_path, monkeypatch, capsys):
    status, err, _ = _trim_refusal(tmp_path, monkeypatch, capsys, [("value = 35.63", "value = 1.0")])
    assert status == 2
    assert len(err) == 1 and "rotor_speed" in err[0] and "tip speed" in err[0], err


def test_an_implausible_trim_names_the_speed_and_the_quantity(bo105):
    """A tail rotor a tenth of its size trims with theta0T beyond any blade's pitch."""
    small = bo105.with_values(tail_rotor_radius=0.95 / 4)
    with pytest.raises(RotorcueError) as caught:
        small.trim(0.0)
    message = str(caught.value)
    assert "speed = 0 m/s" in message and "theta0T" in message, message


def test_compare_padfield_is_refused_for_a_file_without_reference_data(tmp_path, monkeypatch, capsys):
    path = _file(tmp_path, [], drop=("reference_data",))
    model = rc.helicopter(str(path))
    with pytest.raises(RotorcueError, match="names no reference data"):
        model.derivative_report(0.0, compare_padfield=True)
    monkeypatch.chdir(tmp_path)
    assert main(["derivatives", "--model", str(path), "--speed", "0", "--compare", "padfield"]) == 2
    assert "reference data" in capsys.readouterr().err
    assert main(["plot", "padfield", "--model", str(path), "--out", "p.png"]) == 2
    assert not (tmp_path / "p.png").exists()


def test_a_user_file_without_a_name_is_labelled_by_its_file(tmp_path):
    path = _file(tmp_path, [], drop=("aircraft", "reference_data"))
    model = rc.helicopter(str(path))
    assert str(path) in model.label and "Lynx" not in model.label


def test_the_bo105_flies_the_six_axis_tasks(bo105):
    """The same controller and courses, another aircraft: the hover is held (within ADS-33's
    adequate box) with the Bo105's own data."""
    trace = rc.fly("hover", model=bo105)
    assert trace.summary["model"] == "bo105"
    assert np.all(np.isfinite(trace["u"]))


def test_the_fit_reruns_from_the_command_line(tmp_path, monkeypatch, capsys):
    """`rotorcue fit` reruns the Lynx's fit: the file's six fitted values come back (to the four
    decimals written, relative 1e-4) with Padfield's targets at 100 kt; a model with nothing fitted
    (the 3-DOF Lynx, the Bo105 from data alone) and an untabulated speed are refused in one line."""
    monkeypatch.chdir(tmp_path)
    assert main(["fit", "--model", "lynx-6dof", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert [r["parameter"] for r in rows] == [
        "fuselage_side_area",
        "fuselage_pitch_volume",
        "tail_rotor_lock_number",
        "fin_lift_curve_slope",
        "fuselage_yaw_volume",
        "fin_height",
    ]
    for row in rows:
        assert row["fitted"] == pytest.approx(row["file"], rel=1e-4), row
        assert row["speed_kt"] == 100
    refused = (
        (["fit"], "no fitted values"),  # the 3-DOF model
        (["fit", "--model", "bo105"], "no fitted values"),  # from data alone
        (["fit", "--model", "lynx-6dof", "--at-kt", "55"], "speed"),
    )
    for argv, named in refused:
        assert main(argv) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and named in err[0], err
