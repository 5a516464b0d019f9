"""The two mission task elements flown by the cascaded controller.

Integration: fixed-step RK4 at the model file's dt (100 Hz) with the controller
sampled every step and held over it (a discrete controller, as a simulator runs), and
gusts held likewise. Fixed steps give evenly sampled traces for the motion system and
the FFT; the model is smooth and its fastest closed-loop mode (~5 rad/s) is far inside
RK4's stability range at this step.

State (u, w, theta, q, x, h): body velocities (m/s), pitch (rad), pitch rate (rad/s),
ground distance x (m, forward) and height h (m, up):
x_dot = u cos(theta) + w sin(theta), h_dot = u sin(theta) - w cos(theta).
"""
import math
from functools import lru_cache

import casadi as ca
import numpy as np

from ..config import default_path, load_toml, table_values
from ..errors import RotorcueError, out_of_range
from ..heli.equations import OUTPUTS
from ..heli.trim import numeric_trim
from .turbulence import FOOT, DrydenSettings, dryden_gusts

KNOT = 0.514444
TASKS = ("takeoff-abort", "hover")


def load_mte_settings(path=None):
    """Controller gains, trajectories, limits and turbulence (``models/mte.toml``)."""
    source = default_path("mte.toml") if path is None else path
    return table_values(load_toml(source), str(source))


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


@lru_cache(maxsize=8)
def _step_function(model, dt):
    """RK4 step of the 6-state system (controls and gust held), one CasADi call per step."""
    s, u, gust = ca.MX.sym("s", 6), ca.MX.sym("controls", 2), ca.MX.sym("gust", 2)

    def f(state):
        x_dot, _ = model.gusty_dynamics(state[:4], u, gust)
        theta = state[2]
        ground = state[0] * ca.cos(theta) + state[1] * ca.sin(theta)
        climb = state[0] * ca.sin(theta) - state[1] * ca.cos(theta)
        return ca.vertcat(x_dot, ground, climb)

    k1 = f(s)
    k2 = f(s + dt / 2 * k1)
    k3 = f(s + dt / 2 * k2)
    k4 = f(s + dt * k3)
    return ca.Function("mte_step", [s, u, gust], [s + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)])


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
        ``t, u, w, theta, q, theta0, theta1c, x, altitude, ground_speed, u_ref, x_ref,
        altitude_ref, thrust, drag, specific_force_x, specific_force_z, pitch_acceleration,
        gust_u, gust_w`` and ``saturated`` (bool per sample: a control at its limit).
    """
    if task not in TASKS:
        raise out_of_range("task", task, " | ".join(TASKS))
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
    trim = numeric_trim(model, float(u_ref[0]))
    state = np.concatenate([trim.state, [0.0, h_ref[0]]])
    step = _step_function(model, dt)
    pitch_limit = math.radians(limits["pitch_command_deg"])
    theta0_range = (math.radians(limits["theta0_min_deg"]), math.radians(limits["theta0_max_deg"]))
    theta1c_limit = math.radians(limits["theta1c_max_deg"])
    states = np.empty((len(time), 6))
    controls = np.empty((len(time), 2))
    saturated = np.zeros(len(time), dtype=bool)
    for k in range(len(time)):
        states[k] = state
        u, w, theta, q, x, h = state
        ground = u * math.cos(theta) + w * math.sin(theta)
        climb = u * math.sin(theta) - w * math.cos(theta)
        theta0 = trim.theta0_rad + gains["altitude_gain"] * (h_ref[k] - h) + gains["climb_rate_gain"] * (0.0 - climb)
        command = gains["speed_gain"] * (u_ref[k] - ground) + gains["position_gain"] * (x_ref[k] - x)
        command = min(max(command, -pitch_limit), pitch_limit)
        theta1c = trim.theta1c_rad + gains["pitch_gain"] * (command - theta) + gains["pitch_rate_gain"] * (0.0 - q)
        limited = (min(max(theta0, theta0_range[0]), theta0_range[1]), min(max(theta1c, -theta1c_limit), theta1c_limit))
        saturated[k] = limited != (theta0, theta1c)
        controls[k] = limited
        if k + 1 < len(time):
            try:
                state = np.asarray(step(state, controls[k], gusts[k])).ravel()
            except RuntimeError:
                raise RotorcueError(f"{task}: inflow did not converge at t = {time[k]:.2f} s") from None
            if not np.all(np.isfinite(state)):
                raise RotorcueError(f"{task}: the simulation diverged at t = {time[k]:.2f} s")
    _, outputs = model.gusty_dynamics.map(len(time))(states[:, :4].T, controls.T, gusts.T)
    out = dict(zip(OUTPUTS, np.asarray(outputs)))
    theta = states[:, 2]
    return {"t": time, "u": states[:, 0], "w": states[:, 1], "theta": theta, "q": states[:, 3],
            "theta0": controls[:, 0], "theta1c": controls[:, 1], "x": states[:, 4], "altitude": states[:, 5],
            "ground_speed": states[:, 0] * np.cos(theta) + states[:, 1] * np.sin(theta),
            "u_ref": u_ref, "x_ref": x_ref, "altitude_ref": h_ref, "thrust": out["thrust"], "drag": out["drag"],
            "specific_force_x": out["specific_force_x"], "specific_force_z": out["specific_force_z"],
            "pitch_acceleration": out["pitch_acceleration"], "gust_u": gusts[:, 0], "gust_w": gusts[:, 1],
            "saturated": saturated}
