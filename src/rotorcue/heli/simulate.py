"""Time simulation of the nonlinear model and its linearisation.

Fixed-step RK4 with zero-order-hold controls, one CasADi call per step: the
model is smooth and its fastest mode is ~0.5 s, so dt = 0.01 s is far inside
RK4's stability and accuracy range, and a fixed step gives evenly sampled traces
for the motion system and the FFTs downstream.
"""

from functools import lru_cache

import casadi as ca
import control as ct
import numpy as np

from ..errors import RotorcueError
from ..integrate import rk4_step
from ..signals import sample_interval
from .equations import OUTPUTS


@lru_cache(maxsize=16)
def _rk4_step(model, dt):
    x, u = ca.MX.sym("x", 4), ca.MX.sym("controls", 2)
    return ca.Function("rk4_step", [x, u], [rk4_step(lambda state, _: model.dynamics(state, u)[0], x, dt)])


def simulate(model, x0, time, controls):
    """Integrate the nonlinear model.

    Parameters
    ----------
    model : HelicopterModel
    x0 : array_like, shape (4,)
        Initial state (u, w, theta, q).
    time : array_like, shape (n,)
        Evenly spaced sample times (s).
    controls : array_like, shape (n, 2)
        (theta0, theta1s) at each sample, held over the following step (rad).

    Returns
    -------
    states : ndarray, shape (n, 4)
    outputs : dict of ndarray
        Named model outputs at each sample.
    """
    time = np.asarray(time, dtype=float)
    controls = np.asarray(controls, dtype=float)
    step = _rk4_step(model, sample_interval(time, name="time", min_samples=2))
    states = np.empty((len(time), 4))
    states[0] = x0
    try:
        for k in range(len(time) - 1):
            states[k + 1] = np.asarray(step(states[k], controls[k])).ravel()
        all_outputs = model.dynamics.map(len(time))(states.T, controls.T)[1]
    except RuntimeError as exc:
        raise RotorcueError(f"simulation failed near t = {time[k]:.3f} s: inflow did not converge") from exc
    return states, dict(zip(OUTPUTS, np.asarray(all_outputs)))


BLOCK_AMPLITUDE = np.radians(0.5)  # rad: small enough to stay linear for ~15 s from hover


def cyclic_block_response(
    model, trim_point, linear_system, amplitude_rad=BLOCK_AMPLITUDE, start_s=1.0, width_s=1.0, duration_s=30.0, dt=0.01
):
    """Linear and nonlinear response to a block input on the reference's theta1c (forward
    cyclic, = -theta1s; reference Fig. 3-11).

    Returns
    -------
    dict
        ``time``, ``theta1c`` (the reference's, absolute, rad), and for ``nonlinear`` and ``linear``
        the absolute ``u`` (m/s) and ``theta`` (rad).
    """
    time = np.arange(0.0, duration_s + dt / 2, dt)
    block = np.where((time >= start_s) & (time < start_s + width_s), amplitude_rad, 0.0)
    controls = np.column_stack([np.full_like(time, trim_point.theta0_rad), trim_point.theta1s_rad - block])
    states, _ = simulate(model, trim_point.state, time, controls)
    # The nonlinear run holds each sample's control over the next step; so does the
    # discrete linear simulation below, which keeps the comparison like for like.
    discrete = ct.c2d(linear_system, dt, method="zoh")
    perturbation = ct.forced_response(discrete, T=time, U=np.vstack([np.zeros_like(time), -block]))
    y = dict(zip(linear_system.output_labels, perturbation.outputs))
    return {
        "time": time,
        "theta1c": -controls[:, 1],
        "nonlinear": {"u": states[:, 0], "theta": states[:, 2]},
        "linear": {"u": trim_point.state[0] + y["u"], "theta": trim_point.state[2] + y["theta"]},
    }
