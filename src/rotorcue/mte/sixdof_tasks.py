"""Tasks flown by the 6-DOF Lynx (``lynx-6dof``): the hover in Dryden turbulence on all three
axes, held by :mod:`.sixdof_control`.

The gusts are the longitudinal pair of :func:`.turbulence.dryden_gusts` (u, w) and the lateral
:func:`.turbulence.dryden_lateral_gusts` (v, its own seed stream), at the hover settings of
``models/mte.toml`` (a fictive airspeed for the time scales, as the 3-DOF hover), taken as
body-axis gusts that every aerodynamic part of the model sees (:mod:`rotorcue.heli.sixdof_equations`).

The trace carries the six washout inputs at the centre of gravity: specific forces (the
aerodynamic force over the mass, body axes) and the angular accelerations, so it feeds the
six-axis tailored OMCT (:mod:`rotorcue.omct.tailored_six`) and ``rotorcue spectrum``.
"""
import casadi as ca
import numpy as np

from ..heli.sixdof import OUTPUTS, trim_sixdof
from .scoring import score_hover_sixdof
from .sixdof_control import AUGMENTED, closed_loop_flight, controller, load_gains, trim_point
from .tasks import load_mte_settings
from .turbulence import FOOT, DrydenSettings, dryden_gusts, dryden_lateral_gusts

HOVER_DURATION = 60.0  # s
DT = 0.01  # s


def fly_hover_sixdof(model, seed=0, turbulence=True, duration=HOVER_DURATION, settings=None):
    """Hold a hover in Dryden turbulence with the 6-DOF model.

    Parameters
    ----------
    model : SixDofModel
    seed : int
        Turbulence seed (u, w and v streams).
    turbulence : bool
    duration : float
        s.
    settings : dict, optional
        ``models/mte.toml`` values (the hover's turbulence settings).

    Returns
    -------
    summary : dict
        ``task, model, duration_s, seed, turbulence``, ``ads33`` (the station-keeping hover's
        position, altitude and heading against ``models/ads33.toml``) and the controls' ranges.
    trace : dict of ndarray
        ``t``, the 12 augmented states (:data:`rotorcue.mte.sixdof_control.AUGMENTED`), controls,
        gusts, the six washout inputs.
    """
    settings = settings or load_mte_settings()
    point = trim_sixdof(model, 0.0)
    gains = load_gains()
    n = int(round(duration / DT))
    t = np.arange(n + 1) * DT
    if turbulence:
        dryden = DrydenSettings(**settings["turbulence"])
        longitudinal = dryden_gusts(t[:-1], dryden, seed)
        gusts = np.vstack([longitudinal[:, 0], dryden_lateral_gusts(t[:-1], dryden, seed), longitudinal[:, 1]])
    else:
        gusts = np.zeros((3, n))
    _, states, rotor = closed_loop_flight(model, point, gains, np.zeros(len(AUGMENTED)), duration, DT, gusts=gusts,
                                          return_rotor=True)
    trace = {"t": t, **{name: states[:, i] for i, name in enumerate(AUGMENTED)}}
    trace.update(_controls_and_cues(model, point, gains, states, rotor, np.hstack([gusts, gusts[:, -1:]])))
    x0, _ = trim_point(point)
    # Position errors in the hover heading's axes (psi* = 0: north is longitudinal, east lateral).
    deviations = {"longitudinal_position": float(np.max(np.abs(states[:, 9] - x0[9])) / FOOT),
                  "lateral_position": float(np.max(np.abs(states[:, 10] - x0[10])) / FOOT),
                  "altitude": float(np.max(np.abs(states[:, 11] - x0[11])) / FOOT),
                  "heading": float(np.degrees(np.max(np.abs(states[:, 8] - x0[8]))))}
    summary = {"task": "hover", "model": "lynx-6dof", "duration_s": float(duration), "turbulence": bool(turbulence),
               "seed": seed if turbulence else None, "ads33": score_hover_sixdof(deviations),
               "controls_range_deg": {c: [float(np.degrees(trace[c].min())), float(np.degrees(trace[c].max()))]
                                      for c in ("theta0", "theta1s", "theta1c", "theta0T")}}
    return summary, trace


def _controls_and_cues(model, point, gains, states, rotor, gusts):
    """Controls, gusts, specific forces and angular accelerations at every sample (CasADi map)."""
    x0, trim = trim_point(point)
    with_rotor, residual, outputs = model.rotor_parts
    solver = ca.rootfinder("rotor_trace", "newton", residual, {"abstol": 1e-12, "max_iter": 50, "error_on_fail": True})
    xs, gust, guess = ca.MX.sym("x", len(AUGMENTED)), ca.MX.sym("gust", 3), ca.MX.sym("guess", rotor.shape[1])
    reference = ca.vertcat(x0[9], x0[10], x0[11], x0[8], 0, 0, 0, 0)
    controls = controller(xs, reference, trim, gains)
    z = solver(guess, ca.vertcat(xs[:8], controls, gust))  # warm: the flight's rotor state nearby
    derivative = with_rotor(xs[:8], controls, z, gust)
    out = outputs(xs[:8], controls, z, gust)
    names = list(OUTPUTS)
    sample = ca.Function("trace_sample", [xs, gust, guess], [controls, derivative, out[names.index("specific_force_x")],
                                                      out[names.index("specific_force_y")],
                                                      out[names.index("specific_force_z")]])
    c, d, fx, fy, fz = (np.asarray(v) for v in sample.map(states.shape[0])(states.T, gusts, rotor.T))
    return {"theta0": c[0], "theta1s": c[1], "theta1c": c[2], "theta0T": c[3],
            "gust_u": gusts[0], "gust_v": gusts[1], "gust_w": gusts[2],
            "specific_force_x": fx.ravel(), "specific_force_y": fy.ravel(), "specific_force_z": fz.ravel(),
            "roll_acceleration": d[5], "pitch_acceleration": d[2], "yaw_acceleration": d[7]}
