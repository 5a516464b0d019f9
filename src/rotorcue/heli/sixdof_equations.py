"""The six-degree-of-freedom Lynx, written once in sympy (Padfield ch. 3-4, Helisim level).

Axes and signs
--------------
* Body axes at the c.g.: x forward, y right, z down; Euler angles phi (roll, right wing down
  positive), theta (pitch, nose up positive), psi (yaw, nose right positive); body rates p, q, r.
* Controls in Padfield's convention: ``theta0`` collective, ``theta1s`` longitudinal cyclic
  (positive aft stick: the disc tilts back, nose-up moment), ``theta1c`` lateral cyclic
  (positive: the disc tilts left, roll-left moment), ``theta0T`` tail-rotor collective
  (positive: more thrust to the right, nose-left moment). The 3-DOF model's forward-positive
  ``theta1c`` is Padfield's ``-theta1s``.
* Main rotor anticlockwise seen from above (``rotation`` = 1; a clockwise rotor, -1, is the
  mirror image, see :func:`sixdof_equations`); blade azimuth psi_b from the tail, in the direction
  of rotation (the advancing blade is on the right for an anticlockwise rotor). Shaft axes: the
  body axes turned nose-down by the forward shaft tilt gamma_s, hub at (x_h, 0, -h_R) from the c.g.
* Blade pitch theta0 + theta_tw r/R + theta1s sin psi_b + theta1c cos psi_b; flapping
  beta0 + beta1c cos psi_b + beta1s sin psi_b, so beta1c > 0 tilts the disc forward and
  beta1s > 0 tilts it left (Padfield).

Physics
-------
* Blade element at each radius and azimuth: U_T, U_P from the hub velocity, the body rates
  and the flapping; lift (a/2) (U_T^2 theta - U_P U_T), in-plane force
  (a/2) (U_P U_T theta - U_P^2) + (delta/2) U_T^2 (per 1/2 rho c (Omega R)^2), lift along the
  blade normal. The azimuth and span integrals are evaluated exactly by quadrature (a
  12-point trapezoid is exact for trigonometric polynomials of degree < 12, 3-point
  Gauss-Legendre for polynomials of degree <= 5): no symbolic integration, no truncation.
* Flapping, quasi-steady with the centre spring: beta'' + lambda_beta^2 beta =
  2 (pbar cos psi_b - qbar sin psi_b) + (gamma/2) int r (U_T^2 theta - U_P U_T) dr, its three
  harmonics as residuals (the rate terms derived by Lagrange's equations for a rigid blade).
* Inflow (``inflow``, a key of the model file):

  - ``"uniform"``: Glauert, C_T = 2 lambda_0 sqrt(mu_x^2 + mu_y^2 + (lambda_0 - mu_z)^2).
  - ``"pitt-peters"``: Pitt and Peters' first-harmonic inflow lambda_0 + x (lambda_1c cos psi_b +
    lambda_1s sin psi_b), psi_b from the tail as above, positive down like lambda_0. Its loads are
    the work conjugates (C_T, C_1c, C_1s), C_1c and C_1s the lift's first-harmonic moments
    (a s / 2) <int x l cos psi_b dx>, <... sin psi_b> (positive where a blade's lift is larger at
    psi_b = 0, at 90 deg; see :func:`pitt_peters_gain`). Quasi-steady lambda = L~ C as rotor
    unknowns; :func:`pitt_peters_gain` also gives the dynamic form M lambda' + L~^-1 lambda = C
    (' = d/d psi) for flight.
* Hub: the blade forces (thrust, H and Y forces), the spring moments -(N_b/2) K_beta beta1s and
  -(N_b/2) K_beta beta1c, the torque reaction, all moved to the c.g.
* Tail rotor: collective only, uniform inflow with its own Glauert relation, at
  (-l_T, 0, -h_T); thrust along +y, reduced by Helisim's fin blockage factor
  1 - 3 S_fn / (4 pi R_T^2) (Padfield ch. 3), with delta-3 acting through the quasi-steady
  coning (its Lock number fitted, see the model file).
* Tailplane and fin: lift slope times the local flow angle (smooth small-angle form, zero in
  hover), the tailplane in K lambda_0 Omega R of rotor downwash; fuselage drag
  -(1/2) rho f V (u, v, w), side force -(1/2) rho S_y V v and pitching moment (1/2) rho K_M u w.
* Rigid body: Euler's equations with I_xz; Euler-angle kinematics.

The rotor's internal unknowns (lambda_0, beta0, beta1c, beta1s, lambda_0T) are the roots of
:data:`ROTOR_RESIDUALS` and are solved by CasADi's Newton rootfinder (rotorcue.heli.sixdof).
"""

from functools import lru_cache

import numpy as np
import sympy as sp

from ..vocabulary import PADFIELD_CONTROLS, PADFIELD_STATES

STATES = PADFIELD_STATES  # Padfield's order
CONTROLS = PADFIELD_CONTROLS
ROTOR_UNKNOWNS = ("lambda0", "beta0", "beta1c", "beta1s", "lambda0T")
# The inflow models (a model file's ``inflow``) and the rotor unknowns each adds to ROTOR_UNKNOWNS.
INFLOW_MODELS = {"uniform": (), "pitt-peters": ("lambda1c", "lambda1s")}
# Pitt-Peters' apparent-mass matrix, diagonal (lambda_0, lambda_1c, lambda_1s), in the conjugate
# loads' signs (Peters and HaQuang's negative entries pair with moments of the opposite sign).
PITT_PETERS_MASS = (8 / (3 * np.pi), 16 / (45 * np.pi), 16 / (45 * np.pi))


def rotor_unknowns(inflow="uniform"):
    """The rotor's internal unknowns for an inflow model (:data:`INFLOW_MODELS`)."""
    return ROTOR_UNKNOWNS + INFLOW_MODELS[inflow]


GUSTS = ("gust_u", "gust_v", "gust_w")  # body-axis gust velocities (m/s); the air moves at (u, v, w) - gust
PARAMETERS = (
    "mass",
    "roll_inertia",
    "pitch_inertia",
    "yaw_inertia",
    "product_of_inertia",
    "rotor_radius",
    "rotor_speed",
    "blade_chord",
    "blade_count",
    "lift_curve_slope",
    "blade_twist",
    "lock_number",
    "flap_frequency_ratio_squared",
    "hub_stiffness",
    "shaft_forward_tilt",
    "hub_height",
    "hub_forward_offset",
    "profile_drag_delta0",
    "profile_drag_delta2",
    "tail_rotor_radius",
    "tail_rotor_solidity",
    "tail_rotor_gearing",
    "tail_rotor_lift_curve_slope",
    "tail_rotor_delta0",
    "tail_rotor_delta3",
    "tail_rotor_lock_number",
    "tail_rotor_arm",
    "tail_rotor_height",
    "tailplane_area",
    "tailplane_arm",
    "tailplane_incidence",
    "tailplane_lift_curve_slope",
    "tailplane_wash_factor",
    "fin_area",
    "fin_arm",
    "fin_incidence",
    "fin_lift_curve_slope",
    "fin_height",
    "fuselage_drag_area",
    "fuselage_side_area",
    "fuselage_pitch_volume",
    "fuselage_yaw_volume",
    "air_density",
    "gravity",
    "rotation",
    "fin_blockage",
    "tail_on",
    "spring_on",
)
OUTPUTS = (
    "thrust",
    "tail_rotor_thrust",
    "rotor_torque",
    "ct",
    "mu",
    "lambda0",
    "beta0",
    "beta1c",
    "beta1s",
    "lambda0T",
    "specific_force_x",
    "specific_force_y",
    "specific_force_z",
)

AZIMUTHS = 12  # trapezoid points: exact for the degree <= 5 trigonometric integrands
_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(3)
RADII = tuple((_GAUSS_X + 1) / 2)  # on [0, 1]
RADIAL_WEIGHTS = tuple(_GAUSS_W / 2)


def _cross(a, b):
    return sp.Matrix([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def _shaft(vector, tilt):
    """Body components -> shaft components (shaft tilted forward by ``tilt``)."""
    c, s = sp.cos(tilt), sp.sin(tilt)
    return sp.Matrix([c * vector[0] + s * vector[2], vector[1], -s * vector[0] + c * vector[2]])


def _body(vector, tilt):
    """Shaft components -> body components."""
    c, s = sp.cos(tilt), sp.sin(tilt)
    return sp.Matrix([c * vector[0] - s * vector[2], vector[1], s * vector[0] + c * vector[2]])


def pitt_peters_gain(mu, lam0, lambda_total):
    """Pitt and Peters' static gain L~ (lambda = L~ C) in shaft axes, as a 3 x 3 sympy matrix.

    Rows (lambda_0, lambda_1c, lambda_1s), columns (C_T, C_1c, C_1s) (the conjugate loads, see the
    module's docstring). In wind axes (azimuth from downwind) it is Peters and HaQuang's
    L V^-1: the mean row 1 / (2 V_T), the wake-skew couplings (15 pi / 64) tan(chi / 2) (into
    lambda_1c from C_T, over V_T; the opposite sign into lambda_0 from C_1c, over V), the harmonics
    4 / (V (1 + cos chi)) across the wind and 4 cos chi / (V (1 + cos chi)) along it, with
    V_T = sqrt(mu^2 + lambda^2), V = (mu^2 + lambda (lambda + lambda_0)) / V_T (the mass flow),
    tan chi = mu / lambda. Turned into shaft axes by the wind's direction (mu_x, mu_y) / mu, using
    tan(chi / 2) / mu = 1 / (V_T + lambda) and cos chi = lambda / V_T, so that it is smooth through
    hover (mu = 0: diag(1 / (2 lambda_0), 1 / lambda_0, 1 / lambda_0), local momentum theory).

    Parameters
    ----------
    mu : sequence of 3
        The hub's velocity through the air over Omega R, shaft axes.
    lam0 : sympy expression
        The mean induced inflow.
    lambda_total : sympy expression
        lambda_0 - mu_z: the whole flow down through the disc.
    """
    mx, my = mu[0], mu[1]
    v_t = sp.sqrt(mx**2 + my**2 + lambda_total**2)
    mass_flow = (mx**2 + my**2 + lambda_total * (lambda_total + lam0)) / v_t
    skew = 15 * sp.pi / 64 / (v_t + lambda_total)  # (15 pi / 64) tan(chi / 2) / mu
    across = 4 * v_t / (mass_flow * (v_t + lambda_total))
    along = -4 / (mass_flow * (v_t + lambda_total) ** 2)  # (along - across) n n^T / mu^2
    # The downwind gradient (lambda_1c, lambda_1s) = k (mu_x, -mu_y) / mu: psi_b = 0 is aft.
    return sp.Matrix(
        [
            [1 / (2 * v_t), -skew * mx / mass_flow, skew * my / mass_flow],
            [skew * mx / v_t, across + along * mx**2, -along * mx * my],
            [-skew * my / v_t, -along * mx * my, across + along * my**2],
        ]
    )


def _main_rotor(p, velocity, rates, controls, unknowns, harmonics=None):
    """Hub forces and moments (body axes, at the hub), flap and inflow residuals; ``harmonics``
    (lambda_1c, lambda_1s) for the Pitt-Peters inflow, None for the uniform one."""
    theta0, theta1s, theta1c = controls
    lam0, b0, b1c, b1s = unknowns
    l1c, l1s = harmonics if harmonics is not None else (0, 0)
    omega, radius = p["rotor_speed"], p["rotor_radius"]
    tip = omega * radius
    tilt = p["shaft_forward_tilt"]
    hub = sp.Matrix([p["hub_forward_offset"], 0, -p["hub_height"]])
    mu = _shaft(velocity + _cross(rates, hub), tilt) / tip
    # The blades see the body's pitch and roll rates, not its yaw rate (Helisim): a yaw rate would
    # change the rotor's speed through the air (Padfield's X, Z, M derivatives in r are zero) and,
    # resolved through the shaft tilt, add r sin(gamma_s) of roll rate (Padfield's L_r is -0.02,
    # not L_p sin(gamma_s) = -0.7).
    wbar = _shaft(sp.Matrix([rates[0], rates[1], 0]), tilt) / omega
    wbar = sp.Matrix([wbar[0], wbar[1], 0])
    up = sp.Matrix([0, 0, -1])
    solidity = p["blade_count"] * p["blade_chord"] / (sp.pi * radius)
    a = p["lift_curve_slope"]
    force, flap = sp.zeros(3, 1), [0, 0, 0]
    lift_mean = 0
    torque = 0
    loads = [0, 0]  # the lift's first-harmonic moments, per 1/2 rho a c (Omega R)^2 R
    for k in range(AZIMUTHS):
        psi = 2 * sp.pi * k / AZIMUTHS
        c, s = sp.cos(psi), sp.sin(psi)
        e_r, e_t = sp.Matrix([-c, s, 0]), sp.Matrix([s, c, 0])
        beta = b0 + b1c * c + b1s * s
        dbeta = -b1c * s + b1s * c
        normal = up - beta * e_r
        lift_sum, moment_sum, inplane_sum, torque_sum = 0, 0, 0, 0
        for x, weight in zip(RADII, RADIAL_WEIGHTS):
            element = mu + x * e_t + x * dbeta * up + _cross(wbar, x * (e_r + beta * up))
            u_t = element.dot(e_t)
            u_p = lam0 + x * (l1c * c + l1s * s) + element.dot(normal)
            pitch = theta0 + p["blade_twist"] * x + theta1s * s + theta1c * c
            lift = u_t**2 * pitch - u_p * u_t  # lift per 1/2 rho a c (Omega R)^2
            inplane = u_p * u_t * pitch - u_p**2  # lift tilted back by the inflow angle, same units
            lift_sum += weight * lift
            moment_sum += weight * x * lift
            inplane_sum += weight * inplane
            torque_sum += weight * x * inplane
        flap_residual = (
            (-b1c * c - b1s * s)
            + p["flap_frequency_ratio_squared"] * beta
            - 2 * (wbar[0] * c - wbar[1] * s)
            - p["lock_number"] / 2 * moment_sum
        )
        for i, weight_fn in enumerate((1, c, s)):
            flap[i] += weight_fn * flap_residual / AZIMUTHS
        lift_mean += lift_sum / AZIMUTHS
        loads[0] += moment_sum * c / AZIMUTHS
        loads[1] += moment_sum * s / AZIMUTHS
        force += (lift_sum * normal - inplane_sum * e_t) / AZIMUTHS
        torque += torque_sum / AZIMUTHS
    ct = a * solidity / 2 * lift_mean
    delta = p["profile_drag_delta0"] + p["profile_drag_delta2"] * ct**2
    # Profile drag: (delta/a) U_T^2 along -e_t; its azimuth means: force -(delta/a) <U_T^2 e_t>,
    # torque (delta/a) <int x U_T^2>.
    drag_force, drag_torque = sp.zeros(3, 1), 0
    for k in range(AZIMUTHS):
        psi = 2 * sp.pi * k / AZIMUTHS
        c, s = sp.cos(psi), sp.sin(psi)
        e_t = sp.Matrix([s, c, 0])
        for x, weight in zip(RADII, RADIAL_WEIGHTS):
            u_t = (mu + x * e_t + _cross(wbar, x * sp.Matrix([-c, s, 0]))).dot(e_t)
            drag_force += -weight * u_t**2 * e_t / AZIMUTHS
            drag_torque += weight * x * u_t**2 / AZIMUTHS
    scale = p["air_density"] * tip**2 * sp.pi * radius**2 * a * solidity / 2  # C_T-like -> newtons
    shaft_force = scale * (force + delta / a * drag_force)  # thrust acts along -z_s (lift along the normal)
    torque_nm = scale * radius * (torque + delta / a * drag_torque)
    spring = p["spring_on"] * p["blade_count"] / 2 * p["hub_stiffness"]
    shaft_moment = sp.Matrix([-spring * b1s, -spring * b1c, torque_nm])
    body_force = _body(shaft_force, tilt)
    body_moment = _body(shaft_moment, tilt) + _cross(hub, body_force)
    thrust = -shaft_force[2]
    if harmonics is None:
        glauert = 2 * lam0 * sp.sqrt(mu[0] ** 2 + mu[1] ** 2 + (lam0 - mu[2]) ** 2)
        inflow, gain, static = (ct - glauert,), None, None
    else:
        gain = pitt_peters_gain(mu, lam0, lam0 - mu[2])
        static = gain * sp.Matrix([ct, a * solidity / 2 * loads[0], a * solidity / 2 * loads[1]])
        # The mean row times 2 V_T: Glauert's C_T - 2 lambda_0 V_T plus the skew coupling, which
        # Newton solves from any positive start (lambda_0 = C_T / (2 V_T) overshoots below zero).
        inflow = ((static[0] - lam0) / gain[0, 0], static[1] - l1c, static[2] - l1s)
    return {
        "force": body_force,
        "moment": body_moment,
        "flap": flap,
        "inflow": inflow,
        "inflow_gain": gain,
        "inflow_static": static,
        "ct": ct,
        "thrust": thrust,
        "torque": torque_nm,
        "mu": sp.sqrt(mu[0] ** 2 + mu[1] ** 2),
    }


def _mirror(vector, d):
    """A body vector seen in the frame mirrored in the x-z plane when ``d`` = -1 (y -> -y); a
    pseudovector (a rate or a moment) takes :func:`_mirror_rates` instead."""
    return sp.Matrix([vector[0], d * vector[1], vector[2]])


def _mirror_rates(vector, d):
    return sp.Matrix([d * vector[0], vector[1], d * vector[2]])


def _tail_rotor(p, velocity, rates, theta0t, lam0t):
    """Tail-rotor force and moment (body axes, about the c.g.) and its inflow residual."""
    omega_t = p["tail_rotor_gearing"] * p["rotor_speed"]
    tip = omega_t * p["tail_rotor_radius"]
    where = sp.Matrix([-p["tail_rotor_arm"], 0, -p["tail_rotor_height"]])
    local = (velocity + _cross(rates, where)) / tip
    # The tail rotor pushes the tail against the main rotor's torque: +y for an anticlockwise
    # main rotor (rotation d = +1), -y for a clockwise one; its wake goes the other way, and
    # mu_z is the flow along the wake.
    d = p["rotation"]
    mu_z = -d * local[1]
    mu2 = local[0] ** 2 + local[2] ** 2
    a, s = p["tail_rotor_lift_curve_slope"], p["tail_rotor_solidity"]
    # Delta-3: the blades' pitch falls by -tan(delta_3) per radian of coning, theta* = theta0T +
    # tan(delta_3) beta0T, with the hinged tail rotor's quasi-steady coning
    # beta0T = (gamma_T / 8)(theta* (1 + mu^2) + (4/3)(mu_z - lambda_0T)), solved in closed form.
    k3, lock = sp.tan(p["tail_rotor_delta3"]), p["tail_rotor_lock_number"]
    forcing = lock / 8 * (theta0t * (1 + mu2) + sp.Rational(4, 3) * (mu_z - lam0t))
    coning = forcing / (1 - lock / 8 * k3 * (1 + mu2))
    pitch = theta0t + k3 * coning
    ct = a * s / 2 * (pitch * (sp.Rational(1, 3) + mu2 / 2) + (mu_z - lam0t) / 2)
    glauert = 2 * lam0t * sp.sqrt(mu2 + (lam0t - mu_z) ** 2)
    thrust = p["tail_on"] * ct * p["air_density"] * tip**2 * sp.pi * p["tail_rotor_radius"] ** 2
    # Helisim's fin blockage: the fin in the tail rotor's wake takes 3 S_fn / (4 pi R_T^2) of its
    # force, times the model file's fin_blockage (1: Helisim's factor, 0: none).
    blockage = 1 - p["fin_blockage"] * 3 * p["fin_area"] / (4 * sp.pi * p["tail_rotor_radius"] ** 2)
    force = sp.Matrix([0, d * blockage * thrust, 0])
    return {"force": force, "moment": _cross(where, force), "inflow": ct - glauert, "thrust": thrust}


def _surfaces(p, velocity, rates, lam0):
    """Tailplane, fin and fuselage forces and moments (body axes, about the c.g.)."""
    half_rho = p["air_density"] / 2
    tp = sp.Matrix([-p["tailplane_arm"], 0, 0])
    v_tp = velocity + _cross(rates, tp)
    wash = p["tailplane_wash_factor"] * lam0 * p["rotor_speed"] * p["rotor_radius"]
    # Lift up (-z) grows with the flow angle from below: air relative to the surface has
    # vertical component wash - w_tp (down), so the angle is (w_tp - wash) / u_tp.
    z_tp = (
        -p["tail_on"]
        * half_rho
        * p["tailplane_area"]
        * p["tailplane_lift_curve_slope"]
        * (p["tailplane_incidence"] * v_tp[0] ** 2 + v_tp[0] * (v_tp[2] - wash))
    )
    f_tp = sp.Matrix([0, 0, z_tp])
    fn = sp.Matrix([-p["fin_arm"], 0, -p["fin_height"]])
    v_fn = velocity + _cross(rates, fn)
    y_fn = (
        -p["tail_on"]
        * half_rho
        * p["fin_area"]
        * p["fin_lift_curve_slope"]
        * (p["fin_incidence"] * v_fn[0] ** 2 + v_fn[0] * v_fn[1])
    )
    f_fn = sp.Matrix([0, y_fn, 0])
    speed = sp.sqrt(velocity.dot(velocity) + sp.Float(1e-18))
    f_fus = -half_rho * p["fuselage_drag_area"] * speed * velocity
    f_fus[1] += -half_rho * p["fuselage_side_area"] * speed * velocity[1]
    # Fuselage pitching moment: the simplest unstable (Munk-like) form, 1/2 rho K_M u w (K_M a
    # volume, m^3): nose-up with the angle of attack, zero in hover.
    # Its yaw moment likewise, -1/2 rho K_N u v (K_N > 0 the unstable sense: nose away from the
    # sideslip, N_v < 0; positive v is air from the right, against which a fin yaws the nose right).
    m_fus = sp.Matrix(
        [
            0,
            half_rho * p["fuselage_pitch_volume"] * velocity[0] * velocity[2],
            -half_rho * p["fuselage_yaw_volume"] * velocity[0] * velocity[1],
        ]
    )
    force = f_tp + f_fn + f_fus
    moment = _cross(tp, f_tp) + _cross(fn, f_fn) + m_fus
    return force, moment


@lru_cache(maxsize=len(INFLOW_MODELS))
def sixdof_equations(inflow="uniform"):
    """Symbolic model with an inflow model of :data:`INFLOW_MODELS`.

    Returns
    -------
    dict
        ``symbols`` (states, controls, rotor unknowns (:func:`rotor_unknowns`), parameters),
        ``rotor_residuals`` (3 flap harmonics, main inflow, tail inflow, then the first-harmonic
        inflow's two), ``state_derivative`` (in :data:`STATES` order, plus psi_dot) and
        ``outputs`` (:data:`OUTPUTS`), all given the rotor unknowns; for the Pitt-Peters inflow
        also ``inflow_gain`` (its L~, 3 x 3) and ``inflow_static`` (L~ C) of the mirrored rotor.
    """
    import sys

    from .. import cache, vocabulary

    key = f"{cache.source_key(sys.modules[__name__], vocabulary)}\nsympy {sp.__version__}\ninflow {inflow}"
    return cache.pickled(f"sixdof_equations_{inflow}", key, lambda: _derived_equations(inflow))


def _derived_equations(inflow):
    """:func:`sixdof_equations` derived in sympy (3.2 s; the cache's file loads in 0.3 s)."""
    unknowns = rotor_unknowns(inflow)
    x = dict(zip(STATES, sp.symbols(STATES, real=True)))
    u = dict(zip(CONTROLS, sp.symbols(CONTROLS, real=True)))
    z = dict(zip(unknowns, sp.symbols(unknowns, real=True)))
    p = dict(zip(PARAMETERS, sp.symbols(PARAMETERS, real=True)))
    gust = sp.Matrix(sp.symbols(GUSTS, real=True))
    velocity = sp.Matrix([x["u"], x["v"], x["w"]])
    rates = sp.Matrix([x["p"], x["q"], x["r"]])
    # Every aerodynamic part sees the air-relative velocity (body axes): the aircraft's minus the
    # gust's; the inertial and kinematic terms keep the aircraft's own.
    air = velocity - gust
    # The main rotor is written for anticlockwise rotation (seen from above). A clockwise rotor
    # (rotation d = -1) is that rotor in the frame mirrored in the x-z plane: the air velocity and
    # rates mirrored in, lateral cyclic mirrored (it keeps its meaning, positive tilts the disc
    # left), forces and moments mirrored out. Exact, so the mirrored aircraft has the mirrored
    # derivatives (tests/test_sixdof.py). The flapping unknowns are the mirrored rotor's.
    d = p["rotation"]
    main = _main_rotor(
        p,
        _mirror(air, d),
        _mirror_rates(rates, d),
        (u["theta0"], u["theta1s"], d * u["theta1c"]),
        (z["lambda0"], z["beta0"], z["beta1c"], z["beta1s"]),
        (z["lambda1c"], z["lambda1s"]) if INFLOW_MODELS[inflow] else None,
    )
    main["force"], main["moment"] = _mirror(main["force"], d), _mirror_rates(main["moment"], d)
    tail = _tail_rotor(p, air, rates, u["theta0T"], z["lambda0T"])
    f_surf, m_surf = _surfaces(p, air, rates, z["lambda0"])
    force = main["force"] + tail["force"] + f_surf
    moment = main["moment"] + tail["moment"] + m_surf
    m, g = p["mass"], p["gravity"]
    phi, theta = x["phi"], x["theta"]
    gravity = sp.Matrix([-g * sp.sin(theta), g * sp.cos(theta) * sp.sin(phi), g * sp.cos(theta) * sp.cos(phi)])
    accel = force / m - _cross(rates, velocity) + gravity
    ixx, iyy, izz, ixz = p["roll_inertia"], p["pitch_inertia"], p["yaw_inertia"], p["product_of_inertia"]
    pp, qq, rr = x["p"], x["q"], x["r"]
    rhs_l = moment[0] + (iyy - izz) * qq * rr + ixz * pp * qq
    rhs_n = moment[2] + (ixx - iyy) * pp * qq - ixz * qq * rr
    det = ixx * izz - ixz**2
    p_dot = (izz * rhs_l + ixz * rhs_n) / det
    r_dot = (ixz * rhs_l + ixx * rhs_n) / det
    q_dot = (moment[1] + (izz - ixx) * rr * pp + ixz * (rr**2 - pp**2)) / iyy
    phi_dot = pp + (qq * sp.sin(phi) + rr * sp.cos(phi)) * sp.tan(theta)
    theta_dot = qq * sp.cos(phi) - rr * sp.sin(phi)
    psi_dot = (qq * sp.sin(phi) + rr * sp.cos(phi)) / sp.cos(theta)
    derivative = {
        "u": accel[0],
        "w": accel[2],
        "q": q_dot,
        "theta": theta_dot,
        "v": accel[1],
        "p": p_dot,
        "phi": phi_dot,
        "r": r_dot,
    }
    specific = force / m
    outputs = (
        main["thrust"],
        tail["thrust"],
        main["torque"],
        main["ct"],
        main["mu"],
        z["lambda0"],
        z["beta0"],
        z["beta1c"],
        d * z["beta1s"],  # the real disc's lateral tilt (positive left)
        z["lambda0T"],
        specific[0],
        specific[1],
        specific[2],
    )
    return {
        "symbols": {
            "states": tuple(x.values()),
            "controls": tuple(u.values()),
            "unknowns": tuple(z.values()),
            "parameters": tuple(p.values()),
            "gusts": tuple(gust),
        },
        "rotor_residuals": (*main["flap"], main["inflow"][0], tail["inflow"], *main["inflow"][1:]),
        "state_derivative": tuple(derivative[name] for name in STATES) + (psi_dot,),
        "outputs": outputs,
        "inflow_gain": main["inflow_gain"],
        "inflow_static": main["inflow_static"],
    }
