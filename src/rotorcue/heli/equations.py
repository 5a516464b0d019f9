"""The 3-DOF longitudinal helicopter equations, written once in sympy.

Reference: thesis Part I App. A eq. 5a-5d, 6, 7, 8 and ch. 3 eq. 3-5, 3-19, with the
corrections of docs/design.md §11. Everything else (CasADi functions, trim,
linearisation, simulation) is generated from :func:`longitudinal_equations`.

Conventions (docs/design.md §3):

* body axes x forward, z down; pitch ``theta`` positive nose-up; ``q`` its rate.
* ``theta1c`` longitudinal cyclic, positive forward: it tilts the control plane
  forward, so a positive step gives a nose-down moment. This is the reference's symbol, kept in
  the equations that transcribe it; the model's control outside them is Padfield's
  ``theta1s = -theta1c`` (:mod:`rotorcue.heli.model`), so M_theta1s > 0.
* ``a1`` longitudinal flapping relative to the control plane, positive backward;
  the disc (and the thrust) is tilted forward from the shaft by ``theta1c - a1``.
* ``lambda_i`` induced inflow, positive down through the disc; ``lambda_c`` the
  inflow due to flight, positive down (climb gives lambda_c > 0).
* Specific force f = a - g_vec in body axes: at rest f = (0, -g).
* Gusts ``gust_u``, ``gust_w``: wind velocity components along body x and z (m/s). The
  rotor and drag see the air-relative velocity (u - gust_u, w - gust_w); the drag opposes
  it (-D u_air / V, -D w_air / V; not the reference's -D cos theta, docs/design.md §11); the kinematic
  terms (-qw, +qu, gravity) use the inertial u, w. Zero in trim and linearisation.
"""

from functools import lru_cache

import sympy as sp

STATES = ("u", "w", "theta", "q")
CONTROLS = ("theta0", "theta1c")
GUSTS = ("gust_u", "gust_w")
PARAMETERS = (
    "mass",
    "pitch_inertia",
    "rotor_radius",
    "rotor_speed",
    "solidity",
    "lift_curve_slope",
    "lock_number",
    "hub_height",
    "hub_stiffness",
    "blade_count",
    "drag_coefficient",
    "drag_area",
    "air_density",
    "gravity",
    "hub_stiffness_on",
)
# m/s: regularises the airspeed in the drag, sqrt(u^2 + w^2 + floor^2), so its AD derivative is
# finite at V = 0; it changes the drag by floor^2 / (2 V^2) relative (1e-21 at 20 m/s) and the hover
# drag derivatives by -(1/2) C_D rho S floor / m (1.5e-12 1/s).
AIRSPEED_FLOOR = 1e-9
# Outputs besides the state derivative, in this order.
OUTPUTS = (
    "thrust",
    "a1",
    "lambda_i",
    "mu",
    "lambda_c",
    "drag",
    "specific_force_x",
    "specific_force_z",
    "pitch_acceleration",
)


@lru_cache(maxsize=1)
def longitudinal_equations():
    """Symbolic model.

    Returns
    -------
    dict
        ``symbols`` (states, controls, lambda_i, parameters as sympy symbols),
        ``inflow_residual`` C_T(blade element) - C_T(Glauert) as a function of
        lambda_i, ``state_derivative`` (du, dw, dtheta, dq) and ``outputs``
        (named as :data:`OUTPUTS`), all given lambda_i.
    """
    u, w, theta, q = sp.symbols(STATES, real=True)
    theta0, theta1c = sp.symbols(CONTROLS, real=True)
    lambda_i = sp.Symbol("lambda_i", real=True)
    gust_u, gust_w = sp.symbols(GUSTS, real=True)
    u_air, w_air = u - gust_u, w - gust_w
    p = dict(zip(PARAMETERS, sp.symbols(PARAMETERS, positive=True)))

    tip_speed = p["rotor_speed"] * p["rotor_radius"]
    # Smooth form of eq. 8c/8d: mu*Omega*R = V cos(alpha_c), lambda_c*Omega*R = V sin(alpha_c)
    # with alpha_c = theta1c - atan(w/u), expanded so hover (u = w = 0) is regular.
    mu = (u_air * sp.cos(theta1c) + w_air * sp.sin(theta1c)) / tip_speed
    lambda_c = (u_air * sp.sin(theta1c) - w_air * sp.cos(theta1c)) / tip_speed
    inflow = lambda_c + lambda_i

    # eq. 7 / 3-4: quasi-steady longitudinal flapping (positive back), with pitch-rate lag.
    a1 = (sp.Rational(8, 3) * mu * theta0 - 2 * mu * inflow - 16 / p["lock_number"] * q / p["rotor_speed"]) / (
        1 - mu**2 / 2
    )
    # eq. 6a: blade-element thrust coefficient (lift slope, not the coning angle a_0).
    ct_blade = (
        p["lift_curve_slope"]
        * p["solidity"]
        / 4
        * (sp.Rational(2, 3) * theta0 * (1 + sp.Rational(3, 2) * mu**2) - inflow)
    )
    # eq. 6b: Glauert, with the flow resolved in the tip-path plane (angle alpha_c - a1):
    # V cos(alpha_c - a1) = mu cos a1 + lambda_c sin a1, V sin(alpha_c - a1) = lambda_c cos a1 - mu sin a1.
    mu_disc = mu * sp.cos(a1) + lambda_c * sp.sin(a1)
    lambda_disc = lambda_c * sp.cos(a1) - mu * sp.sin(a1)
    ct_glauert = 2 * lambda_i * sp.sqrt(mu_disc**2 + (lambda_disc + lambda_i) ** 2)

    # eq. 3-12a (docs/design.md §11: not C_T 1/2 rho V^2 S).
    thrust = ct_blade * p["air_density"] * tip_speed**2 * sp.pi * p["rotor_radius"] ** 2
    # eq. 3-2b. The drag opposes the air-relative velocity: (-D u_air / V, -D w_air / V), written
    # as -(1/2) C_D rho S V (u_air, w_air), smooth at V = 0. The reference's eq. 5a/5b
    # (-D cos theta, -D sin theta) equals it only for forward airflow along the earth horizontal
    # (u_air, w_air) = V (cos theta, sin theta), i.e. in level trim; docs/design.md §11.
    # V is regularised by AIRSPEED_FLOOR so that AD stays finite in hover (d sqrt / dx at 0).
    airspeed = sp.sqrt(u_air**2 + w_air**2 + AIRSPEED_FLOOR**2)
    drag_factor = p["drag_coefficient"] * p["air_density"] * p["drag_area"] / 2
    drag = drag_factor * airspeed**2
    disc_tilt = theta1c - a1  # forward tilt of thrust from the shaft (= body z axis)

    specific_force_x = (thrust * sp.sin(disc_tilt) - drag_factor * airspeed * u_air) / p["mass"]
    specific_force_z = (-thrust * sp.cos(disc_tilt) - drag_factor * airspeed * w_air) / p["mass"]
    # eq. 5c (h_R restored, docs/design.md §11); optional hingeless-hub moment.
    pitch_moment = (
        -thrust * p["hub_height"] * sp.sin(disc_tilt)
        - p["hub_stiffness_on"] * p["blade_count"] / 2 * p["hub_stiffness"] * disc_tilt
    )
    pitch_acceleration = pitch_moment / p["pitch_inertia"]

    # eq. 5a, 5b, 5d written through eq. 3-19: du = f_x - g sin(theta) - q w, dw = f_z + g cos(theta) + q u.
    state_derivative = (
        specific_force_x - p["gravity"] * sp.sin(theta) - q * w,
        specific_force_z + p["gravity"] * sp.cos(theta) + q * u,
        q,
        pitch_acceleration,
    )
    outputs = (thrust, a1, lambda_i, mu, lambda_c, drag, specific_force_x, specific_force_z, pitch_acceleration)
    return {
        "symbols": {
            "states": (u, w, theta, q),
            "controls": (theta0, theta1c),
            "lambda_i": lambda_i,
            "parameters": tuple(p.values()),
            "gusts": (gust_u, gust_w),
        },
        "inflow_residual": ct_blade - ct_glauert,
        "state_derivative": state_derivative,
        "outputs": outputs,
    }
