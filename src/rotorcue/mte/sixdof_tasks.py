"""Tasks flown by the 6-DOF Lynx (``lynx-6dof``): the hover, the take-off & abort, the lateral
reposition and the pirouette (:data:`~rotorcue.mte.TASKS`), each the controller of
:mod:`.sixdof_control` following its course (:mod:`.courses`) from a trimmed hover.

Turbulence (the hover's default; the others fly in still air unless asked, as the 3-DOF
take-off & abort): the longitudinal pair of :func:`.turbulence.dryden_gusts` (u, w) and the
lateral :func:`.turbulence.dryden_lateral_gusts` (v, its own seed stream), at the settings of
``models/mte.toml`` (a fictive airspeed for the time scales, as the 3-DOF hover), taken as
body-axis gusts that every aerodynamic part of the model sees (:mod:`rotorcue.heli.sixdof_equations`).

The trace carries the states (``u, w, q, theta, v, p, phi, r, psi``), the position ``x`` (north),
``y`` (east), ``altitude`` and their references, the four controls, the gusts and the six
washout inputs at the centre of gravity: specific forces (the aerodynamic force over the mass,
body axes) and the angular accelerations, so it feeds the six-axis tailored OMCT
(:mod:`rotorcue.omct.tailored_six`) and ``rotorcue spectrum``.
"""

import functools
from dataclasses import fields

import casadi as ca
import numpy as np

from ..compiled import compiled
from ..errors import RotorcueError
from .courses import load_course
from .scoring import score_sixdof
from .sixdof_control import (
    AUGMENTED,
    REFERENCE,
    ROTOR_ITERATIONS,
    Gains,
    closed_loop_flight,
    controller,
    earth_velocity,
    load_gains,
    parameter_vector,
    rotor_newton,
    trim_point,
)
from .tasks import load_mte_settings
from .turbulence import DrydenSettings, dryden_gusts, dryden_lateral_gusts

DT = 0.01  # s, as the 3-DOF tasks (models/mte.toml [simulation])
ROTOR_RESIDUAL = 1e-9  # largest rotor residual accepted at a trace sample (converged Newton: ~1e-15)
TRACE_NAMES = {"north": "x", "east": "y", "height": "altitude"}  # augmented state -> trace column


def fly_sixdof(model, task, seed=0, turbulence=None, duration=None, settings=None, course=None):
    """Fly a task with the 6-DOF model.

    Parameters
    ----------
    model : SixDofModel
    task : str
        One of :data:`~rotorcue.mte.TASKS`.
    seed : int
        Turbulence seed (u, w and v streams).
    turbulence : bool, optional
        Default: on for the hover, off for the others.
    duration : float, optional
        s (default: the course's).
    settings : dict, optional
        ``models/mte.toml`` values (the turbulence's settings).
    course : Course, optional
        Default :func:`~rotorcue.mte.courses.load_course` of the task.

    Returns
    -------
    summary : dict
        ``task, model, duration_s, seed, turbulence``, ``ads33`` (scored against
        ``models/ads33.toml``, :func:`~rotorcue.mte.scoring.score_sixdof`) and the controls' ranges.
    trace : dict of ndarray
        Module docstring.
    """
    settings = settings or load_mte_settings()
    course = course or load_course(task)
    turbulence = (task == "hover") if turbulence is None else bool(turbulence)
    duration = course.duration if duration is None else duration
    point = model.trim(0.0)
    gains = load_gains()
    n = int(round(duration / DT))
    t = np.arange(n + 1) * DT
    if turbulence:
        dryden = DrydenSettings(**settings["turbulence"])
        longitudinal = dryden_gusts(t[:-1], dryden, seed)
        gusts = np.vstack([longitudinal[:, 0], dryden_lateral_gusts(t[:-1], dryden, seed), longitudinal[:, 1]])
    else:
        gusts = np.zeros((3, n))
    offset = np.zeros(len(AUGMENTED))
    offset[9:12] = course.reference(0.0)[:3, 0]  # over the start point (the trim's is the origin)
    _, states, rotor = closed_loop_flight(
        model, point, gains, offset, duration, DT, reference=course.reference, gusts=gusts, return_rotor=True
    )
    trace = {"t": t, **{TRACE_NAMES.get(name, name): states[:, i] for i, name in enumerate(AUGMENTED)}}
    reference = course.reference(t)
    trace.update(
        {
            "x_ref": reference[0],
            "y_ref": reference[1],
            "altitude_ref": reference[2],
            "psi_ref": reference[3],
            "ground_speed": np.hypot(*_earth_rates(states)[:2]),
        }
    )
    trace.update(_controls_and_cues(model, point, gains, states, rotor, np.hstack([gusts, gusts[:, -1:]]), reference))
    summary = {
        "task": task,
        "model": model.name,
        "duration_s": float(duration),
        "turbulence": turbulence,
        "seed": seed if turbulence else None,
        "ads33": score_sixdof(task, trace, course),
        "max_speed_m_s": float(np.max(trace["ground_speed"])),
        "controls_range_deg": {
            c: [float(np.degrees(trace[c].min())), float(np.degrees(trace[c].max()))]
            for c in ("theta0", "theta1s", "theta1c", "theta0T")
        },
    }
    return summary, trace


def _earth_rates(states):
    """(north, east, height) rates of each sample (the kinematics of the controller)."""
    xs = ca.MX.sym("x", len(AUGMENTED))
    rates = ca.Function("earth_rates", [xs], [earth_velocity(xs)]).map(states.shape[0])
    return np.asarray(rates(states.T))


def _controls_and_cues(model, point, gains, states, rotor, gusts, reference):
    """Controls, gusts, specific forces and angular accelerations at every sample (CasADi map);
    the rotor by Newton from the flight's last stage solution, nearby."""
    _, trim = trim_point(point)
    count = states.shape[0]
    c, d, fx, fy, fz, residual = (
        np.asarray(v)
        for v in _trace_sampler(model).map(count)(
            states.T, gusts, rotor.T, reference, np.tile(parameter_vector(trim, gains)[:, None], (1, count))
        )
    )
    bad = np.flatnonzero(~np.all(np.isfinite(states), axis=1) | ~(residual.ravel() <= ROTOR_RESIDUAL))
    if bad.size:  # the fixed Newton steps lost the rotor, or the flight diverged
        raise RotorcueError(
            f"6-DOF flight: the rotor (inflow and flapping) did not converge at t = "
            f"{bad[0] * DT:.2f} s (residual {residual.ravel()[bad[0]]:.3g}); the task asks more "
            "than the model and controller can fly"
        )
    return {
        "theta0": c[0],
        "theta1s": c[1],
        "theta1c": c[2],
        "theta0T": c[3],
        "gust_u": gusts[0],
        "gust_v": gusts[1],
        "gust_w": gusts[2],
        "specific_force_x": fx.ravel(),
        "specific_force_y": fy.ravel(),
        "specific_force_z": fz.ravel(),
        "roll_acceleration": d[5],
        "pitch_acceleration": d[2],
        "yaw_acceleration": d[7],
    }


@functools.lru_cache(maxsize=4)
def _trace_sampler(model):
    """(x, gust, rotor guess, reference, parameters) -> controls, x_dot, f_x, f_y, f_z, the rotor
    residual; compiled where a C compiler is found (:mod:`rotorcue.compiled`). Where the flight
    integrated the inflow (``model.has_inflow_states``, :func:`closed_loop_flight`'s default) the
    guess's inflow is the flight's own and only the flapping is solved."""
    with_rotor, residual, outputs = model.rotor_parts
    xs, gust, guess = (
        ca.SX.sym("x", len(AUGMENTED)),
        ca.SX.sym("gust", 3),
        ca.SX.sym("guess", len(model.rotor_unknowns)),
    )
    ref, params = ca.SX.sym("ref", len(REFERENCE)), ca.SX.sym("p", 6 + len(fields(Gains)))
    controls = controller(xs, ref, params[:6], Gains(*ca.vertsplit(params[6:])), model.params["gravity"])
    if model.has_inflow_states:
        held, free, flap, _ = model.inflow_parts
        given = ca.vertcat(xs[:8], controls, guess[held], gust)
        rest = rotor_newton(model, ROTOR_ITERATIONS, flap)(guess[free], given)
        z, error = model.assemble_rotor(guess[held], rest), ca.norm_inf(flap(rest, given))
    else:
        z = rotor_newton(model, ROTOR_ITERATIONS)(guess, ca.vertcat(xs[:8], controls, gust))
        error = ca.norm_inf(residual(z, ca.vertcat(xs[:8], controls, gust)))
    derivative = with_rotor(xs[:8], controls, z, gust)
    out = outputs(xs[:8], controls, z, gust)
    names = list(model.outputs)
    return compiled(
        ca.Function(
            "trace_sample",
            [xs, gust, guess, ref, params],
            [
                controls,
                derivative,
                out[names.index("specific_force_x")],
                out[names.index("specific_force_y")],
                out[names.index("specific_force_z")],
                error,
            ],
        )
    )
