"""The two mission task elements flown by the cascaded controller.

Integration: fixed-step RK4 at the model file's dt (100 Hz) of the closed loop, the
controller evaluated at every RK4 stage (a continuous controller, so the closed loop is
one smooth ODE and derivatives of the trace are consistent with its specific forces);
gusts are held over each step. Fixed steps give evenly sampled traces for the motion
system and the FFT; the fastest closed-loop mode (~5 rad/s) is far inside RK4's range.

State (u, w, theta, q, x, h): body velocities (m/s), pitch (rad), pitch rate (rad/s),
ground distance x (m, forward) and height h (m, up):
x_dot = u cos(theta) + w sin(theta), h_dot = u sin(theta) - w cos(theta).
"""

import functools
import math

import casadi as ca
import numpy as np

from ..config import load_values
from ..errors import RotorcueError, out_of_range
from ..integrate import rk4_step
from .engine import chained, fly_chain, stage_references
from .turbulence import DrydenSettings, dryden_gusts

KNOT = 0.514444
LONGITUDINAL_TASKS = ("hover", "takeoff-abort")  # the reference's two, flown by the 3-DOF model


def load_mte_settings(path=None):
    """Controller gains, trajectories, limits and turbulence (``models/mte.toml``)."""
    return load_values(path, "mte.toml")


def _describe(state):
    """``u = ... m/s, w = ..., theta = ... deg, q = ... deg/s`` of a (u, w, theta, q, ...) state."""
    u, w, theta, q = state[:4]
    return (
        f"state u = {u:.3g} m/s, w = {w:.3g} m/s, theta = {np.degrees(theta):.3g} deg, "
        f"q = {np.degrees(q):.3g} deg/s (speed {np.hypot(u, w):.3g} m/s)"
    )


def _controller(state, reference, trim, gains, limits):
    """Cascaded controller (sign convention in ``models/mte.toml``), CasADi or numeric.

    The law is the reference's, in its forward cyclic theta1c = -theta1s (``models/mte.toml``);
    the controls it returns are the model's (theta0, theta1s).

    Returns
    -------
    controls : (theta0, theta1s) after the control limits
    demanded : (theta0, theta1s) before them
    """
    u, w, theta, q, x, h = (state[i] for i in range(6))
    u_ref, x_ref, h_ref = (reference[i] for i in range(3))
    ground = u * ca.cos(theta) + w * ca.sin(theta)
    climb = u * ca.sin(theta) - w * ca.cos(theta)
    theta0 = trim[0] + gains["altitude_gain"] * (h_ref - h) + gains["climb_rate_gain"] * (0.0 - climb)
    command = gains["speed_gain"] * (u_ref - ground) + gains["position_gain"] * (x_ref - x)
    command = ca.fmin(ca.fmax(command, -limits["pitch"]), limits["pitch"])
    theta1c = -trim[1] + gains["pitch_gain"] * (command - theta) + gains["pitch_rate_gain"] * (0.0 - q)
    limited = ca.vertcat(
        ca.fmin(ca.fmax(theta0, limits["theta0"][0]), limits["theta0"][1]),
        -ca.fmin(ca.fmax(theta1c, -limits["theta1c"]), limits["theta1c"]),
    )
    return limited, ca.vertcat(theta0, -theta1c)


@functools.lru_cache(maxsize=8)
def _closed_loop(model, dt, gains, limits, n):
    """The closed loop for one gain set, built once per model, gains and record length.

    step(state, stages (the reference at t, t + dt/2, t + dt: 3 x 3, stage-major), gust, trim)
    -> next state; flight: the step chained over n steps (:mod:`.engine`); control(state,
    reference, trim) -> (controls, demanded controls).
    """
    gains, limits = dict(gains), dict(limits)
    s, refs, gust, trim = ca.MX.sym("s", 6), ca.MX.sym("refs", 9), ca.MX.sym("gust", 2), ca.MX.sym("trim", 2)

    def f(state, reference):
        controls, _ = _controller(state, reference, trim, gains, limits)
        x_dot, _ = model.gusty_dynamics(state[:4], controls, gust)
        theta = state[2]
        ground = state[0] * ca.cos(theta) + state[1] * ca.sin(theta)
        climb = state[0] * ca.sin(theta) - state[1] * ca.cos(theta)
        return ca.vertcat(x_dot, ground, climb)

    step = ca.Function(
        "mte_step", [s, refs, gust, trim], [rk4_step(lambda state, k: f(state, refs[3 * k : 3 * k + 3]), s, dt)]
    )
    ref = ca.MX.sym("ref", 3)
    control = ca.Function("mte_controller", [s, ref, trim], list(_controller(s, ref, trim, gains, limits)))
    return step, chained(step, n), control


def _longitudinal_reference(course):
    """(ground speed u_ref, distance x_ref, height h_ref) of a straight course north, at times t."""
    return lambda t: course.reference(t)[[4, 0, 2]]


def fly_task(model, task, seed=0, turbulence=None, settings=None, course=None):
    """Fly a mission task element with the cascaded controller along its course.

    Parameters
    ----------
    model : Helicopter
        The 3-DOF model (its states u, w, theta, q and controls theta0, theta1s).
    task : {"takeoff-abort", "hover"}
    seed : int
        Turbulence seed.
    turbulence : bool, optional
        Dryden gusts on u and w (default: on for hover, off for take-off & abort, as the reference).
    settings : dict, optional
        Loaded ``models/mte.toml``.
    course : Course, optional
        Default :func:`rotorcue.mte.courses.load_longitudinal_course` of the task.

    Returns
    -------
    dict of ndarray
        ``t, u, w, theta, q, theta0, theta1s, x, altitude, ground_speed, u_ref, x_ref,
        altitude_ref, thrust, drag, specific_force_x, specific_force_z, pitch_acceleration,
        gust_u, gust_w`` and ``saturated`` (bool per sample: a control at its limit).
    """
    from .courses import load_longitudinal_course

    if task not in LONGITUDINAL_TASKS:
        raise out_of_range("task", task, " | ".join(LONGITUDINAL_TASKS))
    settings = settings or load_mte_settings()
    course = course or load_longitudinal_course(task, settings)
    key = task.replace("-", "_")
    gains, limits = settings[key]["controller"], settings["limits"]
    turbulence = (task == "hover") if turbulence is None else turbulence
    dt = settings["simulation"]["dt"]
    n = int(round(course.duration / dt))
    time = np.arange(n + 1) * dt
    reference = _longitudinal_reference(course)
    u_ref, x_ref, h_ref = reference(time)
    gusts = (
        dryden_gusts(time, DrydenSettings(**settings["turbulence"]), seed) if turbulence else np.zeros((len(time), 2))
    )
    trim = model.trim(float(u_ref[0]))
    state = np.concatenate([trim.state, [0.0, h_ref[0]]])
    bounds = (
        ("pitch", math.radians(limits["pitch_command_deg"])),
        ("theta0", (math.radians(limits["theta0_min_deg"]), math.radians(limits["theta0_max_deg"]))),
        ("theta1c", math.radians(limits["theta1c_max_deg"])),
    )
    step, flight, control = _closed_loop(model, dt, tuple(sorted(gains.items())), bounds, n)
    trim_controls = trim.controls
    stages = stage_references(reference, n, dt)
    try:
        states = fly_chain(step, state, stages, gusts[:-1].T, np.tile(trim_controls[:, None], (1, n)), flight=flight)
    except RuntimeError:
        states = None
    bad = None if states is None else np.flatnonzero(~np.all(np.isfinite(states), axis=1))
    if states is None or bad.size:
        _locate_failure(task, step, state, stages, gusts, trim_controls, time)
    references = np.stack([u_ref, x_ref, h_ref])
    limited, demanded = control.map(len(time))(states.T, references, trim_controls)
    controls, demanded = np.asarray(limited).T, np.asarray(demanded).T
    saturated = np.any(np.abs(controls - demanded) > 0, axis=1)
    _, outputs = model.gusty_dynamics.map(len(time))(states[:, :4].T, controls.T, gusts.T)
    out = dict(zip(model.outputs, np.asarray(outputs)))
    theta = states[:, 2]
    return {
        "t": time,
        "u": states[:, 0],
        "w": states[:, 1],
        "theta": theta,
        "q": states[:, 3],
        "theta0": controls[:, 0],
        "theta1s": controls[:, 1],
        "x": states[:, 4],
        "altitude": states[:, 5],
        "ground_speed": states[:, 0] * np.cos(theta) + states[:, 1] * np.sin(theta),
        "u_ref": u_ref,
        "x_ref": x_ref,
        "altitude_ref": h_ref,
        "thrust": out["thrust"],
        "drag": out["drag"],
        "specific_force_x": out["specific_force_x"],
        "specific_force_z": out["specific_force_z"],
        "pitch_acceleration": out["pitch_acceleration"],
        "gust_u": gusts[:, 0],
        "gust_w": gusts[:, 1],
        "saturated": saturated,
    }


def _locate_failure(task, step, state, stages, gusts, trim_controls, time):
    """The chained flight failed: step again one sample at a time to name where (an error)."""
    for k in range(stages.shape[1]):
        try:
            following = np.asarray(step(state, stages[:, k], gusts[k], trim_controls)).ravel()
        except RuntimeError:
            raise RotorcueError(f"{task}: inflow did not converge at t = {time[k]:.2f} s, {_describe(state)}") from None
        if not np.all(np.isfinite(following)):
            raise RotorcueError(
                f"{task}: the simulation diverged at t = {time[k]:.2f} s, last finite {_describe(state)}"
            )
        state = following
    raise RotorcueError(f"{task}: the flight failed, but no single step does")  # not reached: the chain is the steps
