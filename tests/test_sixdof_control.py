"""The 6-DOF Lynx controller (rotorcue.mte.sixdof_control): margins from the linearised closed
loop, and the nonlinear flight against the linear closed loop."""

import numpy as np
import pytest
from scipy.linalg import expm

from rotorcue.heli.sixdof import build_sixdof, trim_sixdof
from rotorcue.mte.sixdof_control import LOOPS, closed_loop_flight, linear_loops, load_gains, loop_margins

KT = 0.514444


@pytest.fixture(scope="module")
def model():
    return build_sixdof()


@pytest.mark.parametrize("speed_kt", [0.0, 40.0])
def test_every_loop_has_45_deg_phase_margin(model, speed_kt):
    """Loop-at-a-time margins (each actuator and each outer attitude command broken, the rest
    closed) from the exact linearisation: at least 45 deg on all six loops; the closed loop is
    stable; the cascade separates (attitude loops cross over at least 5x faster than position)."""
    point = trim_sixdof(model, speed_kt * KT)
    gains = load_gains()
    a, b, k, _ = linear_loops(model, point, gains)
    assert np.max(np.linalg.eigvals(a - b @ k).real) < 0
    margins = loop_margins(model, point, gains)
    assert set(margins) == set(LOOPS)
    for name, m in margins.items():
        assert m["phase_margin_deg"] >= 45.0, (speed_kt, name, m)
    inner = min(margins[n]["crossover_rad_s"] for n in ("theta1s", "theta1c"))
    outer = max(margins[n]["crossover_rad_s"] for n in ("theta_command", "phi_command"))
    assert inner > 5 * outer


def test_nonlinear_flight_follows_the_linear_closed_loop(model):
    """From hover with a small offset (0.3 m aft, 0.5 m right, 0.2 m up, 1 deg heading), the
    nonlinear 6-DOF flight (RK4, controller at every stage, mapaccum) against exp((A - BK) t)
    of the exact linear closed loop: within 2 % of the offset over 20 s, and back within 5 %."""
    point = trim_sixdof(model, 0.0)
    gains = load_gains()
    offset = np.zeros(12)
    offset[9], offset[10], offset[11], offset[8] = -0.3, 0.5, 0.2, np.radians(1.0)
    t, states = closed_loop_flight(model, point, gains, offset, 20.0)
    a, b, k, _ = linear_loops(model, point, gains)
    start = states[0] - offset
    for index in (200, 500, 1000, 2000):
        linear = expm((a - b @ k) * t[index]) @ offset
        np.testing.assert_allclose(states[index, 9:] - start[9:], linear[9:], atol=0.02 * 0.5)
    assert np.max(np.abs(states[-1, 9:12] - start[9:12])) < 0.05 * 0.5


def test_a_steady_gust_is_the_air_moving_not_the_aircraft(model):
    """Galilean check of the gust entry: with the rates zero (a trim), flying at u + d in a gust
    of d along x (and likewise v, w) gives the same rotor solution and the same accelerations as
    flying at u in still air, because every aerodynamic part sees u - gust and the kinematic
    term omega x V vanishes."""
    import casadi as ca

    point = trim_sixdof(model, 20.0)
    derivative, residual, _ = model.rotor_parts
    solver = ca.rootfinder("gust_check", "newton", residual, {"abstol": 1e-13})
    x, u = np.asarray(point.state, float), np.asarray(point.controls, float)
    still = np.zeros(3)
    z0 = np.asarray(solver(model.rotor_guess, np.concatenate([x, u, still]))).ravel()
    reference = np.asarray(derivative(x, u, z0, still)).ravel()
    for axis, index in ((0, 0), (1, 4), (2, 1)):  # gust_u -> u, gust_v -> v, gust_w -> w
        gust = np.zeros(3)
        gust[axis] = 1.5
        moved = x.copy()
        moved[index] += 1.5
        z = np.asarray(solver(z0, np.concatenate([moved, u, gust]))).ravel()
        np.testing.assert_allclose(z, z0, atol=1e-10)
        np.testing.assert_allclose(np.asarray(derivative(moved, u, z, gust)).ravel(), reference, atol=1e-8)


def test_hover_in_turbulence_on_all_axes(model, tmp_path, capsys):
    """Still air from trim stays at trim (an equilibrium: deviations below 1e-6 ft); in Dryden
    turbulence on u, v and w the hover is scored, the trace moves all six washout inputs, and the
    command line writes it and runs the six-axis tailored OMCT on it."""
    import json

    from rotorcue.cli import main
    from rotorcue.mte.sixdof_tasks import fly_sixdof
    from rotorcue.omct.tailored_six import present_axes

    summary, _ = fly_sixdof(model, "hover", turbulence=False, duration=10.0)
    for name in ("longitudinal_position", "lateral_position", "altitude"):
        assert summary["ads33"][name]["value"] < 1e-6
    path = tmp_path / "hover6.csv"
    assert main(["mte", "hover", "--model", "lynx-6dof", "--seed", "3", "--out", str(path), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["turbulence"] and summary["ads33"]["level"] in ("desired", "adequate", "not adequate")
    from rotorcue.traces import read_trace

    trace = read_trace(path)
    assert set(present_axes(trace)) == {"roll", "pitch", "yaw", "surge", "sway", "heave"}
    assert np.std(trace["gust_v"]) > 1.0
    assert main(["tailored", "--trace", str(path), "--method", "analytic", "--json"]) == 0
    frf = json.loads(capsys.readouterr().out)["frf"]
    assert {r["axis"] for r in frf if r["test"] is None} == {"roll", "pitch", "yaw", "surge", "sway", "heave"}


def test_fast_flight_is_the_exact_rotor_flight(model):
    """The fast step (three Newton steps per RK4 stage from the previous stage's rotor solution,
    compiled to C where a compiler is found) against the reference method (CasADi's rootfinder
    to 1e-12 at every stage): the same 60 s turbulent hover to 1e-9 in every state; and the
    compiled step against CasADi's virtual machine on the same expression to 1e-12."""
    from rotorcue.mte.tasks import load_mte_settings
    from rotorcue.mte.turbulence import DrydenSettings, dryden_gusts, dryden_lateral_gusts

    point, gains = trim_sixdof(model, 0.0), load_gains()
    n = 6000
    t = np.arange(n) * 0.01
    dryden = DrydenSettings(**load_mte_settings()["turbulence"])
    longitudinal = dryden_gusts(t, dryden, 3)
    gusts = np.vstack([longitudinal[:, 0], dryden_lateral_gusts(t, dryden, 3), longitudinal[:, 1]])
    _, exact = closed_loop_flight(model, point, gains, np.zeros(12), 60.0, gusts=gusts, rotor_iterations=None)
    _, fast = closed_loop_flight(model, point, gains, np.zeros(12), 60.0, gusts=gusts)
    assert np.max(np.abs(fast - exact)) < 1e-9
    assert np.max(np.abs(fast - exact)[:, 9:]) > 0  # it moved: the comparison is not of two copies
    _, machine = closed_loop_flight(model, point, gains, np.zeros(12), 5.0, gusts=gusts[:, :500], compile=False)
    np.testing.assert_allclose(fast[:501], machine, rtol=0, atol=1e-12)
