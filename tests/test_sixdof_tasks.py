"""Tasks of the 6-DOF Lynx (rotorcue.mte.courses, .sixdof_tasks, .scoring.score_sixdof): the
courses against closed forms, the controller's anticipation signs by hand, every task flown and
scored, the pirouette's heading rate and circle."""

import json
import math

import numpy as np
import pytest

from rotorcue.heli.sixdof import build_sixdof, trim_sixdof
from rotorcue.mte import TASKS
from rotorcue.mte.courses import Course, load_course, speed_profile
from rotorcue.mte.scoring import load_standards, score_sixdof
from rotorcue.mte.sixdof_control import controller, load_gains, trim_point
from rotorcue.mte.sixdof_tasks import fly_sixdof
from rotorcue.mte.tasks import load_mte_settings
from rotorcue.mte.turbulence import FOOT

LATERAL_COLUMNS = (
    "v",
    "p",
    "r",
    "phi",
    "psi",
    "y",
    "theta1s",
    "theta0T",
    "specific_force_y",
    "roll_acceleration",
    "yaw_acceleration",
)


KNOT = 0.514444


def reference_trajectory(task, settings, time):
    """The reference's trajectories written out on their own (the 3-DOF tasks as flown before
    they became courses): ground speed u_ref (m/s), distance x_ref (m), height h_ref (m).

    Take-off & abort: u_ref = V sin^2(pi tau / T), T = 2 D / V (so it covers D), tau = t - start.
    Hover: u_ref = V0 until the start, then V0 (1 + cos(pi tau / T)) / 2 over T, then 0;
    x is measured from the initial position, the target being where x_ref ends.
    """
    tau = np.asarray(time) - settings["start_s"]
    if task == "takeoff-abort":
        speed, distance = settings["peak_speed_kt"] * KNOT, settings["distance_ft"] * FOOT
        period = 2 * distance / speed
        phase = np.clip(tau / period, 0.0, 1.0)
        u_ref = speed * np.sin(math.pi * phase) ** 2
        x_ref = speed / 2 * period * (phase - np.sin(2 * math.pi * phase) / (2 * math.pi))
    else:
        speed, period = settings["start_speed_kt"] * KNOT, settings["deceleration_s"]
        phase = np.clip(tau / period, 0.0, 1.0)
        u_ref = speed * (1 + np.cos(math.pi * phase)) / 2
        before = np.minimum(tau, 0.0) + settings["start_s"]
        x_ref = speed * before + speed * period / 2 * (phase + np.sin(math.pi * phase) / math.pi)
    h_ref = np.full_like(u_ref, settings["altitude_ft"] * FOOT)
    return u_ref, x_ref, h_ref


@pytest.fixture(scope="module")
def model():
    return build_sixdof()


@pytest.fixture(scope="module")
def flights(model):
    return {task: fly_sixdof(model, task) for task in ("takeoff-abort", "lateral-reposition", "pirouette")}


def test_speed_profile_closed_forms():
    """Distance V (T_r + T_c) (the sin^2 ramps each cover V T_r / 2); s_dot and s_ddot are the
    derivatives of s (central differences, a second method); peak acceleration V pi / (2 T_r) at
    the ramp's middle; zero before the start and after the end."""
    v, ramp, cruise = 7.0, 4.0, 3.0
    tau = np.linspace(-1.0, 2 * ramp + cruise + 1.0, 24001)
    s, s_dot, s_ddot = speed_profile(tau, v, ramp, cruise)
    assert s[-1] == pytest.approx(v * (ramp + cruise), rel=1e-12)
    h = tau[1] - tau[0]
    np.testing.assert_allclose(np.gradient(s, h)[1:-1], s_dot[1:-1], atol=1e-5 * v)
    np.testing.assert_allclose(np.gradient(s_dot, h)[2:-2], s_ddot[2:-2], atol=2e-3 * v)
    assert speed_profile(ramp / 2, v, ramp, cruise)[2] == pytest.approx(v * math.pi / (2 * ramp), rel=1e-12)
    assert (
        speed_profile(-0.5, v, ramp, cruise)[1] == 0.0
        and speed_profile(2 * ramp + cruise + 0.5, v, ramp, cruise)[1] == 0.0
    )


def test_takeoff_abort_course_is_the_3dof_reference():
    """With T_c = 0 and T_r = D / V the profile is the 3-DOF task's u_ref = V sin^2(pi tau / T),
    T = 2 D / V (reference_trajectory above, the reference's formulas written out separately)."""
    course = load_course("takeoff-abort")
    t = np.linspace(0.0, course.duration, 4501)
    reference = course.reference(t)
    u_ref, x_ref, h_ref = reference_trajectory("takeoff-abort", load_mte_settings()["takeoff_abort"]["trajectory"], t)
    np.testing.assert_allclose(reference[4], u_ref, atol=1e-12)
    np.testing.assert_allclose(reference[0], x_ref, atol=1e-9)
    np.testing.assert_allclose(reference[2], h_ref, atol=1e-12)
    assert np.all(reference[[1, 3, 5, 7, 9]] == 0.0)


def test_3dof_hover_course_is_the_reference_approach():
    """The 3-DOF hover's course (an arriving course: cruise at V0, then cos^2 into the hover,
    ``load_longitudinal_course``) is the reference's u_ref = V0 (1 + cos(pi tau / T)) / 2 and its
    x_ref from the initial position (reference_trajectory above); the acceleration is the
    derivative of the speed, -V0 pi sin(pi tau / T) / (2 T) by hand."""
    from rotorcue.mte.courses import load_longitudinal_course

    course = load_longitudinal_course("hover")
    settings = load_mte_settings()["hover"]["trajectory"]
    t = np.linspace(0.0, course.duration, 4001)
    reference = course.reference(t)
    u_ref, x_ref, h_ref = reference_trajectory("hover", settings, t)
    np.testing.assert_allclose(reference[4], u_ref, atol=1e-12)
    np.testing.assert_allclose(reference[0], x_ref, atol=1e-9)
    np.testing.assert_allclose(reference[2], h_ref, atol=1e-12)
    tau, period, v0 = t - settings["start_s"], settings["deceleration_s"], settings["start_speed_kt"] * KNOT
    inside = (tau > 0) & (tau < period)
    np.testing.assert_allclose(
        reference[8][inside], -v0 * math.pi * np.sin(math.pi * tau[inside] / period) / (2 * period), atol=1e-12
    )
    assert np.all(reference[8][~inside] == 0.0)


def test_pirouette_course_geometry():
    """Every reference point lies on the circle (radius R = 100 ft about the centre R north of
    the start) with the nose at the centre; in the cruise the speed is V = 2 pi R / (lap - T_r),
    the heading rate -V / R (translating right: the nose turns left) and the acceleration V^2 / R
    toward the centre; rates and accelerations are the derivatives of the positions."""
    course = load_course("pirouette")
    r = 100 * FOOT
    assert course.radius == pytest.approx(r)
    t = np.linspace(0.0, course.duration, 55001)
    ref = course.reference(t)
    cn, ce = course.centre
    np.testing.assert_allclose(np.hypot(ref[0] - cn, ref[1] - ce), r, rtol=1e-12)
    to_centre = np.arctan2(ce - ref[1], cn - ref[0])
    np.testing.assert_allclose(np.angle(np.exp(1j * (ref[3] - to_centre))), 0.0, atol=1e-9)
    h = t[1] - t[0]
    for position, rate in ((0, 4), (1, 5), (3, 7), (4, 8), (5, 9)):
        np.testing.assert_allclose(np.gradient(ref[position], h)[1:-1], ref[rate][1:-1], atol=2e-3)
    cruise = (t > course.start + course.ramp + 0.1) & (t < course.start + course.ramp + course.cruise - 0.1)
    v = 2 * math.pi * r / (40.0 - 5.0)
    np.testing.assert_allclose(np.hypot(ref[4], ref[5])[cruise], v, rtol=1e-12)
    np.testing.assert_allclose(ref[7][cruise], -v / r, rtol=1e-12)
    np.testing.assert_allclose(np.hypot(ref[8], ref[9])[cruise], v**2 / r, rtol=1e-9)
    inward = (ref[8] * (cn - ref[0]) + ref[9] * (ce - ref[1])) / r
    np.testing.assert_allclose(inward[cruise], v**2 / r, rtol=1e-9)
    assert ref[0][-1] == pytest.approx(0.0, abs=1e-9) and ref[1][-1] == pytest.approx(0.0, abs=1e-9)
    assert ref[3][-1] == pytest.approx(-2 * math.pi)


def test_anticipation_signs_by_hand(model):
    """At the hover trim, a reference acceleration a alone changes only the cyclics, by the
    tilt that makes it: forward (north, nose north) a -> theta_c = theta* - atan(a/g), so
    theta1s moves by -k_theta atan(a/g) (M_theta1s > 0: nose down); rightward (east) a ->
    phi_c = phi* + atan(a/g), so theta1c moves by -k_phi atan(a/g) (L_theta1c < 0: right roll)."""
    point = trim_sixdof(model, 0.0)
    x0, trim = trim_point(point)
    gains, g, a = load_gains(), model.params["gravity"], 1.5
    reference = np.concatenate([x0[9:12], [x0[8]], np.zeros(6)])
    base = np.asarray(controller(x0, reference, trim, gains, g)).ravel()
    np.testing.assert_allclose(base, trim[:4], atol=1e-12)
    forward, right = reference.copy(), reference.copy()
    forward[8], right[9] = a, a
    change = np.asarray(controller(x0, forward, trim, gains, g)).ravel() - base
    np.testing.assert_allclose(change, [0.0, -gains.k_theta * math.atan(a / g), 0.0, 0.0], atol=1e-12)
    change = np.asarray(controller(x0, right, trim, gains, g)).ravel() - base
    np.testing.assert_allclose(change, [0.0, 0.0, -gains.k_phi * math.atan(a / g), 0.0], atol=1e-12)


def test_every_task_flies_and_is_scored(flights):
    """Each task completes and is scored against its section of models/ads33.toml, with every
    criterion of that section; the trace has the lateral columns; the take-off & abort reaches
    its peak speed of 45 kt within 5 % and ends within 20 ft of the end point; the lateral
    reposition ends within 10 ft of 400 ft to the right; the unverified standards say so."""
    standards = load_standards()
    sections = {
        "takeoff-abort": "takeoff_abort_6dof",
        "lateral-reposition": "lateral_reposition",
        "pirouette": "pirouette",
    }
    for task, (summary, trace) in flights.items():
        score = summary["ads33"]
        criteria = {k for k, v in standards[sections[task]].items() if isinstance(v, dict)}
        assert criteria == {k for k, v in score.items() if isinstance(v, dict)}, task
        assert all(np.isfinite(score[k]["value"]) for k in criteria), task
        assert score["verified"] == (task == "takeoff-abort")
        assert all(name in trace and np.all(np.isfinite(trace[name])) for name in LATERAL_COLUMNS)
    summary, trace = flights["takeoff-abort"]
    assert summary["max_speed_m_s"] == pytest.approx(45 * 0.514444, rel=0.05)
    assert np.hypot(trace["x"][-1] - 800 * FOOT, trace["y"][-1]) < 20 * FOOT
    summary, trace = flights["lateral-reposition"]
    assert np.hypot(trace["x"][-1], trace["y"][-1] - 400 * FOOT) < 10 * FOOT
    assert np.max(trace["phi"]) > math.radians(15)  # it banks right to go right


def test_pirouette_keeps_its_heading_rate_and_its_circle(flights):
    """Over the cruise the heading rate is the course's -V / R within 3 %, the aircraft stays
    within the desired 10 ft of the circle with its nose within 10 deg of the centre, and it
    comes back over the start point."""
    summary, trace = flights["pirouette"]
    course = load_course("pirouette")
    t = trace["t"]
    cruise = (t > course.start + course.ramp + 3.0) & (t < course.start + course.ramp + course.cruise)
    rate = np.gradient(np.unwrap(trace["psi"]), t)
    assert np.mean(rate[cruise]) == pytest.approx(-course.speed / course.radius, rel=0.03)
    cn, ce = course.centre
    assert np.max(np.abs(np.hypot(trace["x"] - cn, trace["y"] - ce) - course.radius)) < 10 * FOOT
    assert summary["ads33"]["heading"]["value"] < 10.0
    assert np.hypot(trace["x"][-1], trace["y"][-1]) < 10 * FOOT
    assert summary["ads33"]["time_to_complete"]["value"] < course.duration


def test_pirouette_score_of_a_known_path():
    """A synthetic trace on the circle of radius R + 2 m, nose at the centre, flown at the
    course's timing: the circle error is 2 m (6.56 ft) exactly, the heading error zero, altitude
    error 1 ft where the trace is 1 ft high."""
    course = load_course("pirouette")
    t = np.arange(0.0, course.duration + 1e-9, 0.01)
    ref = course.reference(t)
    cn, ce = course.centre
    scale = (course.radius + 2.0) / course.radius
    trace = {
        "t": t,
        "x": cn + (ref[0] - cn) * scale,
        "y": ce + (ref[1] - ce) * scale,
        "psi": ref[3],
        "altitude": ref[2] + FOOT,
        "x_ref": ref[0],
        "y_ref": ref[1],
        "altitude_ref": ref[2],
        "ground_speed": np.hypot(ref[4], ref[5]) * scale,
    }
    score = score_sixdof("pirouette", trace, course)
    assert score["circle"]["value"] == pytest.approx(2.0 / FOOT, rel=1e-9)
    assert score["heading"]["value"] == pytest.approx(0.0, abs=1e-9)
    assert score["altitude"]["value"] == pytest.approx(1.0, rel=1e-9)


def test_lateral_reposition_course_and_a_bad_direction(tmp_path):
    """The reposition course goes 400 ft east (to the right of the nose) at 35 kt peak; a course
    file whose direction is not +1 or -1 is refused, naming it."""
    from rotorcue.errors import RotorcueError

    course = load_course("lateral-reposition")
    ref = course.reference(np.array([course.duration]))
    assert ref[1, 0] == pytest.approx(400 * FOOT) and ref[0, 0] == pytest.approx(0.0, abs=1e-9)
    assert isinstance(course, Course) and course.speed == pytest.approx(35 * 0.514444)
    from rotorcue.config import default_path

    text = default_path("mte_6dof.toml").read_text()
    bad = tmp_path / "bad.toml"
    start = text.index("[courses.lateral_reposition]")
    bad.write_text(text[:start] + text[start:].replace("direction = { value = 1.0", "direction = { value = 0.5", 1))
    with pytest.raises(RotorcueError, match="direction"):
        load_course("lateral-reposition", bad)
    for task, key, value, named in (
        ("lateral-reposition", "peak_speed_kt", "0.0", "peak_speed_kt"),
        ("lateral-reposition", "duration_s", "10.0", "duration_s"),
        ("pirouette", "lap_s", "9.0", "lap_s"),
        ("pirouette", "hold_s", "-1.0", "hold_s"),
    ):
        section = text.index(f"[courses.{task.replace('-', '_')}]")
        line = text.index(f"{key} = {{ value = ", section)
        end = text.index(",", line)
        bad.write_text(text[:line] + f"{key} = {{ value = {value}" + text[end:])
        with pytest.raises(RotorcueError, match=f"courses.{task.replace('-', '_')}.{named}"):
            load_course(task, bad)
    assert set(TASKS) == {"hover", "takeoff-abort", "lateral-reposition", "pirouette"}


def test_command_line_six_dof_tasks(tmp_path, capsys):
    """``mte pirouette --model lynx-6dof --json`` writes a trace with the lateral columns; the
    3-DOF model refuses the two lateral tasks with exit 2, naming --model."""
    from rotorcue.cli import main
    from rotorcue.traces import read_trace

    path = tmp_path / "pirouette.csv"
    assert main(["mte", "pirouette", "--model", "lynx-6dof", "--out", str(path), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["task"] == "pirouette" and not summary["ads33"]["verified"]
    assert set(LATERAL_COLUMNS) <= set(read_trace(path))
    for task in ("lateral-reposition", "pirouette"):
        assert main(["mte", task]) == 2
        assert "--model lynx-6dof" in capsys.readouterr().err


def test_tailored_seeds_of_a_still_air_task(capsys):
    """Seeds change nothing in still air (the pirouette's default): the two runs' statistics
    have zero spread, and the output says why; with --turbulence the runs differ."""
    from rotorcue.cli import main

    common = [
        "tailored",
        "--mte",
        "pirouette",
        "--model",
        "lynx-6dof",
        "--seed",
        "1",
        "2",
        "--method",
        "analytic",
        "--json",
    ]
    assert main(common) == 0
    out = json.loads(capsys.readouterr().out)
    assert any("identical runs" in n for n in out["notes"])
    assert all(r["gain"] == pytest.approx(0.0, abs=1e-12) for r in out["std"]["frf"] if r["gain"] is not None)
    assert main(common + ["--turbulence"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert max(r["gain"] for r in out["std"]["frf"] if r["gain"] is not None) > 1e-3


def test_a_course_beyond_the_aircraft_is_a_clear_error(model):
    """A lateral reposition at 120 m/s reached in 2 s is beyond the Lynx: the flight loses the
    rotor (the fixed Newton steps stop converging) and says so with the time, instead of
    returning a trace of numbers that solve nothing."""
    import dataclasses

    from rotorcue.errors import RotorcueError

    course = dataclasses.replace(load_course("lateral-reposition"), speed=120.0, ramp=2.0)
    with pytest.raises(RotorcueError, match=r"did not converge at t = \d"):
        fly_sixdof(model, "lateral-reposition", course=course)
