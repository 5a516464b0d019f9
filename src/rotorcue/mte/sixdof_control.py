"""A pilot-like controller for the 6-DOF Lynx and its loop margins (issue: six-axis tasks).

Cascade, Padfield's controls (signs from the hover control derivatives: M_theta1s > 0,
L_theta1c < 0, N_theta0T < 0, Z_theta0 < 0)::

    position (heading axes)  e_f = cos(psi) e_N + sin(psi) e_E,  e_l = -sin(psi) e_N + cos(psi) e_E
    anticipation             theta_ff = -atan(a_f / g),  phi_ff = atan(a_l / g)  (the reference's
                             acceleration a_N, a_E in heading axes: the tilt that makes it)
    attitude commands        theta_c = theta* + theta_ff + clip(-k_x e_f - k_u de_f),
                             phi_c = phi* + phi_ff + clip(k_y e_l + k_v de_l)
                             (forward error -> nose down; rightward error -> right roll)
    pitch                    theta1s = theta1s* + k_theta (theta_c - theta) - k_q q
    roll                     theta1c = theta1c* - k_phi (phi_c - phi) + k_p p
    yaw                      theta0T = theta0T* - k_psi (psi_ref - psi) + k_r (r - psi_ref')
    height                   theta0  = theta0* + k_h (h_ref - h) + k_hd (hdot_ref - hdot)

e = reference - aircraft, de its rate, in the earth frame (N, E, h up; psi positive nose right).
The reference (:data:`REFERENCE`) is a course's path with its rates and accelerations
(:mod:`.courses`); at a trim the feed-forward terms are constant, so the margins do not see
them. The controller is one CasADi function, so the same expression flies the nonlinear model
and, differentiated at a trim, gives the gain matrix of the exact linear closed loop whose
loop-at-a-time margins (:func:`loop_margins`) are the design's.
"""

import functools
import math
from dataclasses import dataclass, fields

import casadi as ca
import numpy as np

from ..config import load_values
from ..errors import out_of_range
from ..validation import ANY
from ..vocabulary import PADFIELD_CONTROLS as CONTROLS
from ..vocabulary import PADFIELD_STATES as STATES
from .courses import REFERENCE
from .engine import stage_references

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


def earth_velocity(x):
    """(north, east, height) rates (m/s, h up) of an augmented state (:data:`AUGMENTED`), CasADi.

    Parameters
    ----------
    x : casadi MX/SX or DM, shape (12,)

    Returns
    -------
    casadi, shape (3,)
    """
    u, w, v, phi, theta, psi = x[0], x[1], x[4], x[6], x[3], x[8]
    cf, sf, ct_, st, cp, sp = ca.cos(phi), ca.sin(phi), ca.cos(theta), ca.sin(theta), ca.cos(psi), ca.sin(psi)
    north = ct_ * cp * u + (sf * st * cp - cf * sp) * v + (cf * st * cp + sf * sp) * w
    east = ct_ * sp * u + (sf * st * sp + cf * cp) * v + (cf * st * sp - sf * cp) * w
    down = -st * u + sf * ct_ * v + cf * ct_ * w
    return ca.vertcat(north, east, -down)


def _heading_axes(psi, north, east):
    """(forward, rightward) components of an earth-frame (north, east) vector at heading psi."""
    return ca.cos(psi) * north + ca.sin(psi) * east, -ca.sin(psi) * north + ca.cos(psi) * east


def _position_loops(x, reference, gains):
    """The position loops' (theta, phi) commands before their limit: -k_x e_f - k_u de_f, k_y e_l + k_v de_l."""
    g = gains
    rates = earth_velocity(x)
    e_f, e_l = _heading_axes(x[8], reference[0] - x[9], reference[1] - x[10])
    de_f, de_l = _heading_axes(x[8], reference[4] - rates[0], reference[5] - rates[1])
    return -g.k_x * e_f - g.k_u * de_f, g.k_y * e_l + g.k_v * de_l


def controller(x, reference, trim, gains, gravity, attitude_commands=None):
    """Controls (theta0, theta1s, theta1c, theta0T) for the augmented state ``x`` (12, :data:`AUGMENTED`).

    Parameters
    ----------
    x : casadi or array, shape (12,)
    reference : shape (10,)
        :data:`REFERENCE`: north, east, height (m), psi (rad), their rates and the north and
        east accelerations (m/s^2).
    trim : shape (6,)
        theta0*, theta1s*, theta1c*, theta0T*, theta*, phi*.
    gains : Gains
    gravity : float
        m/s^2, for the anticipation's tilt.
    attitude_commands : shape (2,), optional
        Added to (theta_c, phi_c): where the outer loops are broken for their margins.

    Returns
    -------
    casadi MX/SX, shape (4,)
    """
    g = gains
    rates = earth_velocity(x)
    psi = x[8]
    a_f, a_l = _heading_axes(psi, reference[8], reference[9])
    pitch_loop, roll_loop = _position_loops(x, reference, gains)
    extra = attitude_commands if attitude_commands is not None else ca.DM.zeros(2)
    theta_c = (
        trim[4] - ca.atan(a_f / gravity) + ca.fmin(ca.fmax(pitch_loop, -g.attitude_limit), g.attitude_limit) + extra[0]
    )
    phi_c = (
        trim[5] + ca.atan(a_l / gravity) + ca.fmin(ca.fmax(roll_loop, -g.attitude_limit), g.attitude_limit) + extra[1]
    )
    theta0 = trim[0] + g.k_h * (reference[2] - x[11]) + g.k_hd * (reference[6] - rates[2])
    theta1s = trim[1] + g.k_theta * (theta_c - x[3]) - g.k_q * x[2]
    theta1c = trim[2] - g.k_phi * (phi_c - x[6]) + g.k_p * x[5]
    theta0t = trim[3] - g.k_psi * (reference[3] - psi) + g.k_r * (x[7] - reference[7])
    return ca.vertcat(theta0, theta1s, theta1c, theta0t)


def augmented_dynamics(model):
    """CasADi (x12, controls) -> x12_dot: the 6-DOF model with heading and earth position."""
    x, u = ca.MX.sym("x", len(AUGMENTED)), ca.MX.sym("u", len(CONTROLS))
    derivative, _ = model.dynamics(x[:8], u)
    return ca.Function("augmented", [x, u], [ca.vertcat(derivative, earth_velocity(x))])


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
    law = controller(xs, _trim_reference(x0), trim, gains, model.params["gravity"], ds)
    jac = ca.Function(
        "loop_jacobians",
        [xs, us, ds],
        [ca.jacobian(f(xs, us), xs), ca.jacobian(f(xs, us), us), ca.jacobian(law, xs), ca.jacobian(law, ds)],
    )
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
    import control as ct  # python-control only for the margins, not for flight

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
        result[name] = {
            "phase_margin_deg": float(pm),
            "gain_margin_db": float(20 * np.log10(gm)) if np.isfinite(gm) else float("inf"),
            "crossover_rad_s": float(w_gain),
        }
    return result


def _trim_reference(x0):
    """The reference of a trim (:data:`REFERENCE`): its point, moving with its earth velocity."""
    speed = earth_velocity(ca.DM(x0))
    return ca.vertcat(x0[9], x0[10], x0[11], x0[8], speed, 0.0, 0.0, 0.0)


def _outer_rows(model, point, gains):
    """d(theta_c)/dx and d(phi_c)/dx of the outer loops at the trim (rows, shape (2, 12))."""
    x0, _ = trim_point(point)
    xs = ca.MX.sym("x", len(AUGMENTED))
    commands = ca.vertcat(*_position_loops(xs, _trim_reference(x0), gains))
    return np.asarray(ca.Function("outer", [xs], [ca.jacobian(commands, xs)])(x0))


def hold_trim(point):
    """A reference function (t -> (10, len(t))) that holds the trim point, moving with its speed."""
    x0, _ = trim_point(point)
    start = np.asarray(_trim_reference(x0)).ravel()

    def reference(t):
        t = np.atleast_1d(np.asarray(t, dtype=float))
        values = np.tile(start[:, None], (1, t.size))
        values[:3] += start[4:7, None] * t
        return values

    return reference


ROTOR_ITERATIONS = 3  # Newton iterations per RK4 stage, from the previous stage's rotor solution


def parameter_vector(trim, gains):
    """The step's parameter input: the trim vector (6) then the gains in :class:`Gains` order."""
    return np.concatenate([np.asarray(trim, float), [getattr(gains, f.name) for f in fields(Gains)]])


def rotor_newton(model, iterations, residual=None):
    """SX function (z, p) -> z after ``iterations`` Newton steps z <- z - (dR/dz)^-1 R(z) on the
    rotor residual R (default: the model's, inflow and flapping, with p = [x; controls; gust]; or
    another CasADi function (z, p) -> R, such as the flapping alone given the inflow)."""
    residual = residual or model.rotor_parts[1]
    z, p = ca.SX.sym("z", residual.size1_in(0)), ca.SX.sym("p", residual.size1_in(1))
    value, r = z, residual(z, p)
    step = ca.Function("newton_step", [z, p], [z - ca.solve(ca.jacobian(r, z), r)])
    for _ in range(iterations):
        value = step(value, p)
    return ca.Function("rotor_newton", [z, p], [value])


def closed_loop_step(model, dt, rotor_iterations=ROTOR_ITERATIONS, inflow_states=False):
    """The RK4 step of the closed loop: ([x; z] (12 + the model's rotor unknowns), refs (3 x 10:
    the reference at t, t + dt/2, t + dt), gust (3), :func:`parameter_vector`) -> [x; z] at t + dt.

    The controller is evaluated at every stage; the rotor's quasi-steady unknowns z (inflow,
    flapping) are solved at every stage starting from the previous stage's solution: by
    ``rotor_iterations`` Newton steps (an SX function, fit for :mod:`rotorcue.compiled`), or, with
    None, by CasADi's rootfinder to 1e-12 (the reference method). With ``inflow_states`` (a
    Pitt-Peters model) the inflow entries of z are states integrated with the rest
    (:attr:`~rotorcue.heli.sixdof.SixDofModel.inflow_parts`) and only the flapping and the
    tail-rotor inflow are solved.
    """
    from ..integrate import rk4_step

    size, count = len(REFERENCE), 6 + len(fields(Gains))
    sym = ca.SX if rotor_iterations else ca.MX
    xz, refs, gust, params = (
        sym.sym("xz", len(AUGMENTED) + len(model.rotor_unknowns)),
        sym.sym("refs", 3 * size),
        sym.sym("gust", 3),
        sym.sym("p", count),
    )
    trim, gains = params[:6], Gains(*ca.vertsplit(params[6:]))
    with_rotor, residual, _ = model.rotor_parts
    if inflow_states:
        held, free, residual, inflow_rates = model.inflow_parts
    if rotor_iterations:
        solve = rotor_newton(model, rotor_iterations, residual)
    else:
        solve = ca.rootfinder(
            "rotor_warm", "newton", residual, {"abstol": 1e-12, "max_iter": 50, "error_on_fail": True}
        )
    gravity = model.params["gravity"]
    z0 = xz[len(AUGMENTED) :]
    rotor = [z0[free] if inflow_states else z0]

    def rates(state, stage):
        controls = controller(state, refs[stage * size : (stage + 1) * size], trim, gains, gravity)
        if not inflow_states:
            rotor.append(solve(rotor[-1], ca.vertcat(state[:8], controls, gust)))
            return ca.vertcat(with_rotor(state[:8], controls, rotor[-1], gust), earth_velocity(state))
        inflow = state[len(AUGMENTED) :]
        rotor.append(solve(rotor[-1], ca.vertcat(state[:8], controls, inflow, gust)))
        derivative, inflow_dot = inflow_rates(state[:8], controls, model.assemble_rotor(inflow, rotor[-1]), gust)
        return ca.vertcat(derivative, earth_velocity(state), inflow_dot)

    if not inflow_states:
        next_state = rk4_step(rates, xz[: len(AUGMENTED)], dt)
        return ca.Function("closed_loop_step", [xz, refs, gust, params], [ca.vertcat(next_state, rotor[-1])])
    next_state = rk4_step(rates, ca.vertcat(xz[: len(AUGMENTED)], z0[held]), dt)
    z = model.assemble_rotor(next_state[len(AUGMENTED) :], rotor[-1])
    return ca.Function("closed_loop_step", [xz, refs, gust, params], [ca.vertcat(next_state[: len(AUGMENTED)], z)])


@functools.lru_cache(maxsize=16)
def _flight_function(model, dt, rotor_iterations, compile, n, inflow_states=False):
    """:func:`closed_loop_step` chained over n steps by the one engine (:func:`.engine.chained`:
    compiled for the SX Newton step, the VM for the rootfinder), once per model, step, method,
    length and inflow form in a process."""
    from .engine import chained

    return chained(closed_loop_step(model, dt, rotor_iterations, inflow_states), n, compile)


def closed_loop_flight(
    model,
    point,
    gains,
    initial_offset,
    duration,
    dt=0.01,
    reference=None,
    gusts=None,
    return_rotor=False,
    rotor_iterations=ROTOR_ITERATIONS,
    compile=True,
    inflow_states=None,
    inflow_offset=None,
):
    """Fly the nonlinear 6-DOF model under :func:`controller` from a trim plus an offset.

    The RK4 step of the closed loop (:func:`closed_loop_step`: controller at every stage, the
    reference sampled at t, t + dt/2 and t + dt as the 3-DOF tasks do) is chained over the whole
    record by CasADi's ``mapaccum``, so the flight is one call; compiled to C where a compiler
    is available (:mod:`rotorcue.compiled`).

    Parameters
    ----------
    model : SixDofModel
    point : SixDofTrim
    gains : Gains
    initial_offset : array_like, shape (12,)
        Added to the trim's augmented state (:data:`AUGMENTED`).
    duration, dt : float
        s.
    reference : callable, optional
        t (s, array) -> array (10, len(t)) of :data:`REFERENCE` (a course's
        :meth:`~rotorcue.mte.courses.Course.reference`; default :func:`hold_trim`).
    gusts : ndarray, shape (3, n), optional
        Body-axis gust velocities (m/s) held over each step (default: still air).
    return_rotor : bool
        Also return the rotor unknowns at each step's end (shape (n + 1, len(model.rotor_unknowns))).
    rotor_iterations : int or None
        Newton steps per stage (None: CasADi's rootfinder to 1e-12, the reference method).
    compile : bool
        Compile the step to C (:func:`rotorcue.compiled.compiled`; the Newton step only).
    inflow_states : bool, optional
        Integrate the Pitt-Peters inflow as states (:func:`closed_loop_step`) or solve it
        quasi-steady (False); True only for a model whose ``inflow`` is "pitt-peters". Default:
        the model's own, states where it has them (``model.has_inflow_states``).
    inflow_offset : array_like, shape (3,), optional
        With ``inflow_states``: added to the start's (lambda_0, lambda_1c, lambda_1s), which are
        otherwise the quasi-steady solution at the start.

    Returns
    -------
    t : ndarray, shape (n + 1,)
    states : ndarray, shape (n + 1, 12)
    """
    if inflow_states is None:
        inflow_states = model.has_inflow_states
    elif not isinstance(inflow_states, (bool, np.bool_)):
        raise out_of_range("inflow_states", inflow_states, "True | False | None (None: the model's own)")
    x0, trim = trim_point(point)
    n = int(round(duration / dt))
    reference = reference or hold_trim(point)
    stages = stage_references(reference, n, dt)  # (3 * 10, n)
    flight = _flight_function(model, dt, rotor_iterations, bool(compile), n, bool(inflow_states))
    start = x0 + np.asarray(initial_offset, float)
    z0 = np.asarray(model.rotor_solver(model.rotor_guess, np.concatenate([start[:8], trim[:4]]))).ravel()
    if inflow_offset is not None:
        if not inflow_states:
            raise out_of_range("inflow_offset", inflow_offset, "None without inflow_states (the inflow is solved)")
        held = model.inflow_parts[0]
        offset = list(inflow_offset) if np.ndim(inflow_offset) == 1 else []
        if len(offset) != len(held) or not all(ANY.accepts(v) for v in offset):
            raise out_of_range("inflow_offset", inflow_offset, "three finite numbers (lambda_0, lambda_1c, lambda_1s)")
        z0[held] += np.asarray(offset, dtype=float)
    gusts = np.zeros((3, n)) if gusts is None else np.asarray(gusts, dtype=float)
    params = np.tile(parameter_vector(trim, gains)[:, None], (1, n))
    accumulated = np.asarray(flight(np.concatenate([start, z0]), stages, gusts, params)).T
    states = np.vstack([start, accumulated[:, : len(AUGMENTED)]])
    if return_rotor:
        return np.arange(n + 1) * dt, states, np.vstack([z0, accumulated[:, len(AUGMENTED) :]])
    return np.arange(n + 1) * dt, states
