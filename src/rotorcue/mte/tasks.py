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
import math

import casadi as ca
import numpy as np

from ..config import load_values
from ..errors import RotorcueError, out_of_range
from ..integrate import rk4_step
from .turbulence import FOOT, DrydenSettings, dryden_gusts

KNOT = 0.514444
LONGITUDINAL_TASKS = ("hover", "takeoff-abort")  # the reference's two, flown by the 3-DOF model


def load_mte_settings(path=None):
    """Controller gains, trajectories, limits and turbulence (``models/mte.toml``)."""
    return load_values(path, "mte.toml")


def _describe(state):
    """``u = ... m/s, w = ..., theta = ... deg, q = ... deg/s`` of a (u, w, theta, q, ...) state."""
    u, w, theta, q = state[:4]
    return (f"state u = {u:.3g} m/s, w = {w:.3g} m/s, theta = {np.degrees(theta):.3g} deg, "
            f"q = {np.degrees(q):.3g} deg/s (speed {np.hypot(u, w):.3g} m/s)")


def reference_trajectory(task, settings, time):
    """Reference ground speed u_ref (m/s), distance x_ref (m) and height h_ref (m).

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
    limited = ca.vertcat(ca.fmin(ca.fmax(theta0, limits["theta0"][0]), limits["theta0"][1]),
                         -ca.fmin(ca.fmax(theta1c, -limits["theta1c"]), limits["theta1c"]))
    return limited, ca.vertcat(theta0, -theta1c)


def _closed_loop(model, dt, gains, limits):
    """CasADi RK4 step of the closed loop and the controller, for one gain set.

    step(state, references at t, t + dt/2, t + dt (3 x 3), gust, trim) -> next state
    control(state, reference, trim) -> (controls, demanded controls)
    """
    s, refs, gust, trim = ca.MX.sym("s", 6), ca.MX.sym("refs", 3, 3), ca.MX.sym("gust", 2), ca.MX.sym("trim", 2)

    def f(state, reference):
        controls, _ = _controller(state, reference, trim, gains, limits)
        x_dot, _ = model.gusty_dynamics(state[:4], controls, gust)
        theta = state[2]
        ground = state[0] * ca.cos(theta) + state[1] * ca.sin(theta)
        climb = state[0] * ca.sin(theta) - state[1] * ca.cos(theta)
        return ca.vertcat(x_dot, ground, climb)

    step = ca.Function("mte_step", [s, refs, gust, trim], [rk4_step(lambda state, k: f(state, refs[:, k]), s, dt)])
    ref = ca.MX.sym("ref", 3)
    control = ca.Function("mte_controller", [s, ref, trim], list(_controller(s, ref, trim, gains, limits)))
    return step, control


def fly_task(model, task, seed=0, turbulence=None, settings=None):
    """Fly a mission task element with the cascaded controller.

    Parameters
    ----------
    model : HelicopterModel
    task : {"takeoff-abort", "hover"}
    seed : int
        Turbulence seed.
    turbulence : bool, optional
        Dryden gusts on u and w (default: on for hover, off for take-off & abort, as the reference).
    settings : dict, optional
        Loaded ``models/mte.toml``.

    Returns
    -------
    dict of ndarray
        ``t, u, w, theta, q, theta0, theta1s, x, altitude, ground_speed, u_ref, x_ref,
        altitude_ref, thrust, drag, specific_force_x, specific_force_z, pitch_acceleration,
        gust_u, gust_w`` and ``saturated`` (bool per sample: a control at its limit).
    """
    if task not in LONGITUDINAL_TASKS:
        raise out_of_range("task", task, " | ".join(LONGITUDINAL_TASKS))
    settings = settings or load_mte_settings()
    key = task.replace("-", "_")
    trajectory, gains, limits = settings[key]["trajectory"], settings[key]["controller"], settings["limits"]
    turbulence = (task == "hover") if turbulence is None else turbulence
    dt = settings["simulation"]["dt"]
    duration = (trajectory["duration_s"] if task == "takeoff-abort" else
                trajectory["start_s"] + trajectory["deceleration_s"] + trajectory["hold_s"] + trajectory["margin_s"])
    time = np.arange(0.0, duration + dt / 2, dt)
    u_ref, x_ref, h_ref = reference_trajectory(task, trajectory, time)
    gusts = dryden_gusts(time, DrydenSettings(**settings["turbulence"]), seed) if turbulence else np.zeros((len(time), 2))
    trim = model.trim(float(u_ref[0]))
    state = np.concatenate([trim.state, [0.0, h_ref[0]]])
    bounds = {"pitch": math.radians(limits["pitch_command_deg"]),
              "theta0": (math.radians(limits["theta0_min_deg"]), math.radians(limits["theta0_max_deg"])),
              "theta1c": math.radians(limits["theta1c_max_deg"])}
    step, control = _closed_loop(model, dt, gains, bounds)
    trim_controls = trim.controls
    half = reference_trajectory(task, trajectory, time + dt / 2)
    references = np.stack([u_ref, x_ref, h_ref])
    halfway = np.stack(half)
    states = np.empty((len(time), 6))
    for k in range(len(time)):
        states[k] = state
        if k + 1 == len(time):
            break
        stages = np.column_stack([references[:, k], halfway[:, k], references[:, k + 1]])
        try:
            state = np.asarray(step(state, stages, gusts[k], trim_controls)).ravel()
        except RuntimeError:
            raise RotorcueError(f"{task}: inflow did not converge at t = {time[k]:.2f} s, "
                                f"{_describe(states[k])}") from None
        if not np.all(np.isfinite(state)):
            raise RotorcueError(f"{task}: the simulation diverged at t = {time[k]:.2f} s, last finite "
                                f"{_describe(states[k])}")
    limited, demanded = control.map(len(time))(states.T, references, trim_controls)
    controls, demanded = np.asarray(limited).T, np.asarray(demanded).T
    saturated = np.any(np.abs(controls - demanded) > 0, axis=1)
    _, outputs = model.gusty_dynamics.map(len(time))(states[:, :4].T, controls.T, gusts.T)
    out = dict(zip(model.outputs, np.asarray(outputs)))
    theta = states[:, 2]
    return {"t": time, "u": states[:, 0], "w": states[:, 1], "theta": theta, "q": states[:, 3],
            "theta0": controls[:, 0], "theta1s": controls[:, 1], "x": states[:, 4], "altitude": states[:, 5],
            "ground_speed": states[:, 0] * np.cos(theta) + states[:, 1] * np.sin(theta),
            "u_ref": u_ref, "x_ref": x_ref, "altitude_ref": h_ref, "thrust": out["thrust"], "drag": out["drag"],
            "specific_force_x": out["specific_force_x"], "specific_force_z": out["specific_force_z"],
            "pitch_acceleration": out["pitch_acceleration"], "gust_u": gusts[:, 0], "gust_w": gusts[:, 1],
            "saturated": saturated}
