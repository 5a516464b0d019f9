"""Exact linearisation at a trim by automatic differentiation (CasADi).

Derivatives are quoted as Padfield does (docs/design.md §3): aerodynamic force per
unit mass and moment per unit inertia, without gravity and without the kinematic
-qw, +qu terms. With eq. 3-19 that is simply X_* = d f_x / d*, Z_* = d f_z / d*,
M_* = d qdot / d*.
"""

from functools import lru_cache

import casadi as ca
import control as ct
import numpy as np

from .equations import OUTPUTS, STATES
from .model import CONTROLS

LINEAR_OUTPUTS = STATES + ("specific_force_x", "specific_force_z", "pitch_acceleration")
STABILITY_NAMES = ("Xu", "Xw", "Xq", "Zu", "Zw", "Zq", "Mu", "Mw", "Mq")
CONTROL_NAMES = ("X_theta0", "X_theta1s", "Z_theta0", "Z_theta1s", "M_theta0", "M_theta1s")
_FORCE_ROWS = {
    "X": OUTPUTS.index("specific_force_x"),
    "Z": OUTPUTS.index("specific_force_z"),
    "M": OUTPUTS.index("pitch_acceleration"),
}


@lru_cache(maxsize=16)
def _jacobians(model):
    x, u = ca.MX.sym("x", 4), ca.MX.sym("controls", 2)
    x_dot, outputs = model.dynamics(x, u)
    return ca.Function(
        "jacobians",
        [x, u],
        [ca.jacobian(x_dot, x), ca.jacobian(x_dot, u), ca.jacobian(outputs, x), ca.jacobian(outputs, u)],
    )


def jacobians(model, x, controls):
    """Exact Jacobians (A, B, dy/dx, dy/du) of the model at (x, controls)."""
    return [np.asarray(m) for m in _jacobians(model)(x, controls)]


def linearise(model, trim_point):
    """Linear model at a trim as a python-control ``StateSpace``.

    Parameters
    ----------
    model : HelicopterModel
    trim_point : TrimPoint

    Returns
    -------
    control.StateSpace
        States ``u, w, theta, q``; inputs ``theta0, theta1s``; outputs the states
        plus ``specific_force_x, specific_force_z, pitch_acceleration``
        (perturbations from trim, SI units, rad).
    """
    a, b, dy_dx, dy_du = jacobians(model, trim_point.state, trim_point.controls)
    rows = [_FORCE_ROWS["X"], _FORCE_ROWS["Z"], _FORCE_ROWS["M"]]
    c = np.vstack([np.eye(4), dy_dx[rows]])
    d = np.vstack([np.zeros((4, 2)), dy_du[rows]])
    return ct.ss(
        a, b, c, d, states=list(STATES), inputs=list(CONTROLS), outputs=list(LINEAR_OUTPUTS), name="lynx_linear"
    )


def derivative_table(model, trim_point):
    """Stability and control derivatives in Padfield's normalisation.

    Returns
    -------
    stability, control : dict
        ``{"Xu": ..., "Mq": ...}`` (1/s, m/s/rad ...) and ``{"X_theta0": ..., "M_theta1s": ...}``
        (per rad of control, Padfield's theta1s: positive aft, so M_theta1s > 0).
    """
    _, _, dy_dx, dy_du = jacobians(model, trim_point.state, trim_point.controls)
    column = {"u": 0, "w": 1, "q": 3}
    stability = {
        f"{axis}{var}": float(dy_dx[row, column[var]]) for axis, row in _FORCE_ROWS.items() for var in ("u", "w", "q")
    }
    controls = {
        f"{axis}_{name}": float(dy_du[row, j]) for axis, row in _FORCE_ROWS.items() for j, name in enumerate(CONTROLS)
    }
    return ({k: stability[k] for k in STABILITY_NAMES}, {k: controls[k] for k in CONTROL_NAMES})
