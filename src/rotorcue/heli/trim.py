"""Level-flight trim: the reference's analytic trim and an exact numerical trim.

Level flight at airspeed V: earth velocity (V, 0), so body velocities
u = V cos(theta), w = V sin(theta), and q = 0.
"""

import math
from dataclasses import asdict, dataclass

import casadi as ca
import numpy as np
from scipy.optimize import brentq

from ..errors import RotorcueError, out_of_range
from .helicopter import Trim

MAX_ADVANCE_RATIO = 0.3  # the reference trims up to mu = 0.3 (section 3-2)
RESIDUAL_LIMIT = 1e-9
METHODS = ("analytic", "numeric")


@dataclass(frozen=True)
class TrimPoint(Trim):
    """A level-flight trim (SI units, angles in rad)."""

    speed_m_s: float
    mu: float
    theta0_rad: float
    theta1s_rad: float
    pitch_rad: float
    lambda_i: float
    a1_rad: float
    thrust_n: float
    residual: float
    method: str

    @property
    def state(self):
        """Trim state (u, w, theta, q)."""
        v, theta = self.speed_m_s, self.pitch_rad
        return np.array([v * math.cos(theta), v * math.sin(theta), theta, 0.0])

    @property
    def controls(self):
        """Trim controls (theta0, theta1s), the model's :data:`~rotorcue.heli.model.CONTROLS`."""
        return np.array([self.theta0_rad, self.theta1s_rad])

    @property
    def theta1c_rad(self):
        """The reference's longitudinal cyclic, positive forward: -theta1s (for its figures)."""
        return -self.theta1s_rad

    def as_dict(self):
        """Plain-float dict for JSON (a negative zero, as -theta1c of a hover's 0, reads 0)."""
        return {k: (float(v) + 0.0 if not isinstance(v, str) else v) for k, v in asdict(self).items()}


def _check_speed(model, speed):
    if isinstance(speed, bool) or not isinstance(speed, (int, float)) or not math.isfinite(speed):
        raise out_of_range("speed", speed, "a finite number in m/s")
    limit = MAX_ADVANCE_RATIO * model.params.tip_speed
    if speed < 0 or speed > limit:
        # The printed limit is rounded down, so a value typed from the message is accepted.
        raise out_of_range(
            "speed", speed, f"0 <= speed <= {math.floor(limit * 1e4) / 1e4:.4f} m/s (0 <= mu <= {MAX_ADVANCE_RATIO})"
        )


def _residual(model, x, controls):
    x_dot, outputs = model.evaluate(x, controls)
    return float(np.max(np.abs(x_dot[[0, 1, 3]]))), outputs


def analytic_trim(model, speed):
    """The reference's small-angle trim (eq. 3-11 ... 3-17).

    Thrust along body z, disc angle = -pitch = atan(D/W), lambda_i from Glauert,
    then the 2x2 linear system of eq. 3-17 for (theta1c, theta0); a1 = theta1c.
    Accurate for mu <= 0.1; departs from the exact trim beyond mu = 0.2.

    Parameters
    ----------
    model : HelicopterModel
    speed : float
        Airspeed (m/s), 0 <= mu <= 0.3.

    Returns
    -------
    TrimPoint
        ``residual`` is max |du, dw, dq| of the nonlinear model at this trim.
    """
    _check_speed(model, speed)
    p = model.params
    drag = p.drag_coefficient * 0.5 * p.air_density * speed**2 * p.drag_area
    weight = p.mass * p.gravity
    pitch = -math.atan(drag / weight)  # eq. 3-11c
    thrust = weight * math.cos(pitch) - drag * math.sin(pitch)  # eq. 3-11d
    ct = thrust / (p.air_density * p.tip_speed**2 * p.disk_area)  # eq. 3-12a
    mu = speed / p.tip_speed  # eq. 3-12c
    disc = math.atan(drag / weight)

    def glauert(lam):
        return 2 * lam * math.hypot(mu * math.cos(disc), mu * math.sin(disc) + lam) - ct

    lambda_i = brentq(glauert, 1e-9, 1.0, xtol=1e-15)  # eq. 3-12b
    d_w = drag / weight
    matrix = np.array([[1 + 1.5 * mu**2, -8 / 3 * mu], [-mu, 2 / 3 + mu**2]])
    rhs = np.array(
        [-2 * mu**2 * d_w - 2 * mu * lambda_i, 4 / p.solidity * ct / p.lift_curve_slope + mu * d_w + lambda_i]
    )
    theta1c, theta0 = np.linalg.solve(matrix, rhs)  # eq. 3-17
    point = TrimPoint(speed, mu, theta0, -theta1c, pitch, lambda_i, theta1c, thrust, math.nan, "analytic")
    residual, _ = _residual(model, point.state, point.controls)
    return TrimPoint(**{**asdict(point), "residual": residual})


def numeric_trim(model, speed, initial=None):
    """Exact level trim of the nonlinear model (Newton on du = dw = dq = 0).

    Parameters
    ----------
    model : HelicopterModel
    speed : float
        Airspeed (m/s), 0 <= mu <= 0.3.
    initial : TrimPoint, optional
        Starting point (default: the analytic trim).

    Returns
    -------
    TrimPoint

    Raises
    ------
    RotorcueError
        If Newton does not reach a residual below 1e-9.
    """
    _check_speed(model, speed)
    start = initial or analytic_trim(model, speed)
    z = ca.MX.sym("z", 3)  # theta0, theta1s, pitch
    x = ca.vertcat(speed * ca.cos(z[2]), speed * ca.sin(z[2]), z[2], 0)
    x_dot, _ = model.dynamics(x, z[:2])
    equations = ca.Function("trim_equations", [z], [x_dot[[0, 1, 3]]])
    solver = ca.rootfinder("trim", "newton", equations, {"abstol": 1e-12, "max_iter": 50, "error_on_fail": False})
    z_sol = np.asarray(solver([start.theta0_rad, start.theta1s_rad, start.pitch_rad])).ravel()
    point = TrimPoint(
        speed,
        speed / model.params.tip_speed,
        z_sol[0],
        z_sol[1],
        z_sol[2],
        math.nan,
        math.nan,
        math.nan,
        math.nan,
        "numeric",
    )
    residual, outputs = _residual(model, point.state, point.controls)
    if not residual < RESIDUAL_LIMIT:
        raise RotorcueError(f"numeric trim at speed = {speed} m/s did not converge (residual {residual:.3g})")
    return TrimPoint(
        **{
            **asdict(point),
            "lambda_i": outputs["lambda_i"],
            "a1_rad": outputs["a1"],
            "thrust_n": outputs["thrust"],
            "residual": residual,
        }
    )


def trim(model, speed, method="numeric"):
    """Trim by ``method`` (``"analytic"`` or ``"numeric"``)."""
    if method not in METHODS:
        raise out_of_range("method", method, " or ".join(METHODS))
    return analytic_trim(model, speed) if method == "analytic" else numeric_trim(model, speed)
