"""A pilot-like controller for the 6-DOF Lynx and its loop margins (issue: six-axis tasks).

Cascade, Padfield's controls (signs from the hover control derivatives: M_theta1s > 0,
L_theta1c < 0, N_theta0T < 0, Z_theta0 < 0):

    position (heading axes)  e_f = cos(psi) e_N + sin(psi) e_E,  e_l = -sin(psi) e_N + cos(psi) e_E
    attitude commands        theta_c = theta* - k_x e_f - k_u de_f,   phi_c = phi* + k_y e_l + k_v de_l
                             (forward error -> nose down; rightward error -> right roll), each limited
    pitch                    theta1s = theta1s* + k_theta (theta_c - theta) - k_q q
    roll                     theta1c = theta1c* - k_phi (phi_c - phi) + k_p p
    yaw                      theta0T = theta0T* - k_psi (psi_ref - psi) + k_r r
    height                   theta0  = theta0* + k_h (h_ref - h) + k_hd (hdot_ref - hdot)

e = reference - aircraft, de its rate, in the earth frame (N, E, h up). The controller is one
CasADi function, so the same expression flies the nonlinear model and, differentiated at a trim,
gives the gain matrix of the exact linear closed loop whose loop-at-a-time margins
(:func:`loop_margins`) are the design's.
"""
import math
from dataclasses import dataclass

import casadi as ca
import control as ct
import numpy as np

from ..config import load_values
from ..heli.sixdof import CONTROLS, STATES

AUGMENTED = STATES + ("psi", "north", "east", "height")
LOOPS = ("theta0", "theta1s", "theta1c", "theta0T", "theta_command", "phi_command")


@dataclass(frozen=True)
class Gains:
    """Controller gains (SI: rad per rad, rad per rad/s, rad per m, rad per m/s; limit rad);
    :func:`load_gains` reads them from ``models/mte_6dof.toml``."""

    k_theta: float
    k_q: float
    k_phi: float
    k_p: float
    k_psi: float
    k_r: float
    k_h: float
    k_hd: float
    k_x: float
    k_u: float
    k_y: float
    k_v: float
    attitude_limit: float


def load_gains(path=None):
    """The controller gains of ``models/mte_6dof.toml`` (the file's attitude limit in deg, here rad).

    Parameters
    ----------
    path : str or path-like, optional
        A gains file with the packaged file's keys and units.

    Returns
    -------
    Gains
    """
    values = dict(load_values(path, "mte_6dof.toml")["gains"])
    values["attitude_limit"] = math.radians(values["attitude_limit"])
    return Gains(**values)


def _earth_velocity(x):
    """(north, east, height) rates from body velocities and Euler angles (h up)."""
    u, w, v, phi, theta, psi = x[0], x[1], x[4], x[6], x[3], x[8]
    cf, sf, ct_, st, cp, sp = ca.cos(phi), ca.sin(phi), ca.cos(theta), ca.sin(theta), ca.cos(psi), ca.sin(psi)
    north = ct_ * cp * u + (sf * st * cp - cf * sp) * v + (cf * st * cp + sf * sp) * w
    east = ct_ * sp * u + (sf * st * sp + cf * cp) * v + (cf * st * sp - sf * cp) * w
    down = -st * u + sf * ct_ * v + cf * ct_ * w
    return ca.vertcat(north, east, -down)


def controller(x, reference, trim, gains, attitude_commands=None):
    """Controls (theta0, theta1s, theta1c, theta0T) for the augmented state ``x`` (12, :data:`AUGMENTED`).

    Parameters
    ----------
    x : casadi or array, shape (12,)
    reference : shape (8,)
        north, east, height, psi and their rates (the psi rate unused).
    trim : shape (6,)
        theta0*, theta1s*, theta1c*, theta0T*, theta*, phi*.
    gains : Gains
    attitude_commands : shape (2,), optional
        Added to (theta_c, phi_c): where the outer loops are broken for their margins.

    Returns
    -------
    casadi MX/SX, shape (4,)
    """
    g = gains
    rates = _earth_velocity(x)
    psi = x[8]
    e_n, e_e = reference[0] - x[9], reference[1] - x[10]
    de_n, de_e = reference[4] - rates[0], reference[5] - rates[1]
    e_f, e_l = ca.cos(psi) * e_n + ca.sin(psi) * e_e, -ca.sin(psi) * e_n + ca.cos(psi) * e_e
    de_f, de_l = ca.cos(psi) * de_n + ca.sin(psi) * de_e, -ca.sin(psi) * de_n + ca.cos(psi) * de_e
    extra = attitude_commands if attitude_commands is not None else ca.DM.zeros(2)
    theta_c = trim[4] + ca.fmin(ca.fmax(-g.k_x * e_f - g.k_u * de_f, -g.attitude_limit), g.attitude_limit) + extra[0]
    phi_c = trim[5] + ca.fmin(ca.fmax(g.k_y * e_l + g.k_v * de_l, -g.attitude_limit), g.attitude_limit) + extra[1]
    theta0 = trim[0] + g.k_h * (reference[2] - x[11]) + g.k_hd * (reference[6] - rates[2])
    theta1s = trim[1] + g.k_theta * (theta_c - x[3]) - g.k_q * x[2]
    theta1c = trim[2] - g.k_phi * (phi_c - x[6]) + g.k_p * x[5]
    theta0t = trim[3] - g.k_psi * (reference[3] - psi) + g.k_r * x[7]
    return ca.vertcat(theta0, theta1s, theta1c, theta0t)


def augmented_dynamics(model):
    """CasADi (x12, controls) -> x12_dot: the 6-DOF model with heading and earth position."""
    x, u = ca.MX.sym("x", len(AUGMENTED)), ca.MX.sym("u", len(CONTROLS))
    derivative, _ = model.dynamics(x[:8], u)
    return ca.Function("augmented", [x, u], [ca.vertcat(derivative, _earth_velocity(x))])


def trim_point(point):
    """(augmented state at the trim, trim vector for :func:`controller`)."""
    x = np.concatenate([np.asarray(point.state, float), [0.0, 0.0, 0.0, 0.0]])
    c = np.asarray(point.controls, float)
    return x, np.concatenate([c, [float(point.theta), float(point.phi)]])


def linear_loops(model, point, gains):
    """The exact linear plant and controller at a trim: (A, B, K, Kc) with u = -K dx + Kc d,
    d the attitude-command injections (theta_c, phi_c)."""
    x0, trim = trim_point(point)
    f = augmented_dynamics(model)
    xs, us, ds = ca.MX.sym("x", len(AUGMENTED)), ca.MX.sym("u", len(CONTROLS)), ca.MX.sym("d", 2)
    speed = _earth_velocity(ca.DM(x0))
    reference = ca.vertcat(x0[9], x0[10], x0[11], x0[8], speed)
    law = controller(xs, reference, trim, gains, ds)
    jac = ca.Function("loop_jacobians", [xs, us, ds], [ca.jacobian(f(xs, us), xs), ca.jacobian(f(xs, us), us),
                                             ca.jacobian(law, xs), ca.jacobian(law, ds)])
    a, b, k, kc = (np.asarray(m) for m in jac(x0, trim[:4], np.zeros(2)))
    # The reference moves with the trim speed: position errors are about the moving point, so
    # the north/east rows of A carry no drift for the perturbation (dx = x - x_ref).
    return a, b, -k, kc


def loop_margins(model, point, gains):
    """Loop-at-a-time margins of the linear closed loop at a trim.

    Each loop is broken at one point (an actuator, or an outer-loop attitude command) with every
    other loop closed; L(s) is the return ratio there.

    Returns
    -------
    dict
        ``{loop: {"phase_margin_deg", "gain_margin_db", "crossover_rad_s"}}`` for :data:`LOOPS`.
    """
    a, b, k, kc = linear_loops(model, point, gains)
    closed = a - b @ k
    result = {}
    for i, name in enumerate(LOOPS):
        if i < 4:
            # Actuator i: u_i = -K_i x closes it; broken, L = K_i (sI - A_i)^-1 B_i with the
            # other three closed, so the loop is 1 + L (negative feedback).
            others = a - b @ np.delete(np.eye(4), i, axis=0).T @ np.delete(k, i, axis=0)
            loop = ct.ss(others, b[:, [i]], k[[i], :], 0)
        else:
            # Outer loop j: the command theta_c (phi_c) = o_j x + d; broken at d with o_j x
            # removed from the law, L = -o_j (sI - A_j)^-1 B Kc_j.
            j = i - 4
            o = _outer_rows(model, point, gains)[j][None, :]
            others = closed - b @ kc[:, [j]] @ o
            loop = ct.ss(others, b @ kc[:, [j]], -o, 0)
        gm, pm, _, _, w_gain, _ = ct.stability_margins(loop)
        result[name] = {"phase_margin_deg": float(pm), "gain_margin_db": float(20 * np.log10(gm)) if np.isfinite(gm)
                        else float("inf"), "crossover_rad_s": float(w_gain)}
    return result


def _outer_rows(model, point, gains):
    """d(theta_c)/dx and d(phi_c)/dx of the outer loops at the trim (rows, shape (2, 12))."""
    x0, trim = trim_point(point)
    xs = ca.MX.sym("x", len(AUGMENTED))
    g = gains
    rates = _earth_velocity(xs)
    speed = _earth_velocity(ca.DM(x0))
    psi = xs[8]
    e_n, e_e = x0[9] - xs[9], x0[10] - xs[10]
    de_n, de_e = speed[0] - rates[0], speed[1] - rates[1]
    e_f, e_l = ca.cos(psi) * e_n + ca.sin(psi) * e_e, -ca.sin(psi) * e_n + ca.cos(psi) * e_e
    de_f, de_l = ca.cos(psi) * de_n + ca.sin(psi) * de_e, -ca.sin(psi) * de_n + ca.cos(psi) * de_e
    commands = ca.vertcat(-g.k_x * e_f - g.k_u * de_f, g.k_y * e_l + g.k_v * de_l)
    return np.asarray(ca.Function("outer", [xs], [ca.jacobian(commands, xs)])(x0))


def closed_loop_flight(model, point, gains, initial_offset, duration, dt=0.01, references=None, gusts=None,
                       return_rotor=False):
    """Fly the nonlinear 6-DOF model under :func:`controller` from a trim plus an offset.

    The RK4 step of the closed loop (controller evaluated at every stage) is one CasADi
    function; ``mapaccum`` chains it over the whole record, so the flight is one call.

    Parameters
    ----------
    model : SixDofModel
    point : SixDofTrim
    gains : Gains
    initial_offset : array_like, shape (12,)
        Added to the trim's augmented state (:data:`AUGMENTED`).
    duration, dt : float
        s.
    references : ndarray, shape (8, n), optional
        The reference at each step (default: hold the trim point, moving with the trim speed).
    gusts : ndarray, shape (3, n), optional
        Body-axis gust velocities (m/s) held over each step (default: still air).
    return_rotor : bool
        Also return the rotor unknowns at each step's end (shape (n + 1, 5)).

    Returns
    -------
    t : ndarray, shape (n + 1,)
    states : ndarray, shape (n + 1, 12)
    """
    from ..heli.integrate import rk4_step
    x0, trim = trim_point(point)
    n = int(round(duration / dt))
    speed = np.asarray(_earth_velocity(ca.DM(x0))).ravel()
    if references is None:
        t = np.arange(n) * dt
        references = np.vstack([x0[9] + speed[0] * t, x0[10] + speed[1] * t, x0[11] + speed[2] * t,
                                np.full(n, x0[8]), np.tile(speed[:, None], (1, n)), np.zeros((1, n))])
    # The rotor's quasi-steady unknowns (inflow, flapping) are solved at every stage by Newton
    # from the previous step's solution (carried along the accumulation), not from a fixed guess.
    with_rotor, residual, _ = model.rotor_parts
    solver = ca.rootfinder("rotor_warm", "newton", residual, {"abstol": 1e-12, "max_iter": 50, "error_on_fail": True})
    xs, ref, gust = ca.MX.sym("x", len(AUGMENTED)), ca.MX.sym("ref", 8), ca.MX.sym("gust", 3)
    zs = ca.MX.sym("z", residual.size1_in(0))
    solved = []

    def rates(state, _stage):
        controls = controller(state, ref, trim, gains)
        z = solver(zs, ca.vertcat(state[:8], controls, gust))
        solved.append(z)
        return ca.vertcat(with_rotor(state[:8], controls, z, gust), _earth_velocity(state))

    next_state = rk4_step(rates, xs, dt)
    step = ca.Function("closed_loop_step", [ca.vertcat(xs, zs), ref, gust], [ca.vertcat(next_state, solved[-1])])
    flight = step.mapaccum("closed_loop_flight", n)
    start = x0 + np.asarray(initial_offset, float)
    z0 = np.asarray(model.rotor_solver(model.rotor_guess, np.concatenate([start[:8], trim[:4]]))).ravel()
    gusts = np.zeros((3, n)) if gusts is None else np.asarray(gusts, dtype=float)
    accumulated = np.asarray(flight(np.concatenate([start, z0]), references, gusts)).T
    states = np.vstack([start, accumulated[:, :len(AUGMENTED)]])
    if return_rotor:
        return np.arange(n + 1) * dt, states, np.vstack([z0, accumulated[:, len(AUGMENTED):]])
    return np.arange(n + 1) * dt, states
