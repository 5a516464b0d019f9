"""The linear (small-angle) washout's frequency response in closed form, from the block
transfer functions: microseconds per frequency instead of building and linearising the
python-control interconnection (:func:`rotorcue.cueing.washout.build_washout`, which stays the
reference this is tested against).

With s = j omega, per-axis gains K, high-passes HP (with the first-order term where omega_b > 0)
and tilt low-passes LP, inputs the specific-force deviations (df_x, df_y, df_z) and angular
accelerations (alpha_roll, alpha_pitch, alpha_yaw):

    rotational angles    phi_r = K_roll HP_roll alpha_roll / s^2   (likewise theta_r, psi_r)
    tilt                 theta_t = K_x LP_x df_x / g,   phi_t = -K_y LP_y df_y / g
    simulator attitude   phi = phi_r + phi_t,  theta = theta_r + theta_t,  psi = psi_r
    frame rotation       (phi_T, theta_T) = (phi, theta) (reid-nahon) or (phi_r, theta_r) (uncompensated)
    inertial accel.      a_I = (K_x df_x - g theta_T,  K_y df_y + g phi_T,  K_z df_z)
    simulator            a = HP a_I,  position = HP a_I / s^2,
                         f = (a_x + g theta,  a_y - g phi,  a_z)

The tilt switches ``pitch_tilt`` and ``roll_tilt`` give the variants the describing-function
split needs (one tilt angle set to zero).
"""
import numpy as np

from .filters import frequency_response, highpass, lowpass
from .parameters import ROTATIONAL_AXES, TRANSLATIONAL_AXES
from .washout import INPUTS, OUTPUTS


def linear_responses(params, omega, pitch_tilt=True, roll_tilt=True):
    """Complex responses ``[output, input, frequency]`` (:data:`OUTPUTS` x :data:`INPUTS`).

    Parameters
    ----------
    params : WashoutParameters
    omega : array_like
        Frequencies (rad/s), all > 0.
    pitch_tilt, roll_tilt : bool
        Keep the pitch (roll) tilt-coordination angle; False sets it to zero.

    Returns
    -------
    ndarray of complex, shape (9, 6, n)
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    s = 1j * omega
    g, axes = params.gravity, params.axes
    hp = {a: frequency_response(*highpass(axes[a]), omega) for a in ROTATIONAL_AXES + TRANSLATIONAL_AXES}
    gain = {a: axes[a]["gain"] for a in axes}
    n = omega.size
    zero = np.zeros(n, dtype=complex)
    # Each signal as a row vector over the six inputs: signal[input] (shape (6, n)).
    def unit(name, value):
        row = np.zeros((len(INPUTS), n), dtype=complex)
        row[INPUTS.index(name)] = value
        return row
    rotation = {a: unit(f"{a}_acceleration", gain[a] * hp[a] / s**2) for a in ROTATIONAL_AXES}
    tilt_pitch = unit("specific_force_x", gain["surge"] * frequency_response(*lowpass(axes["surge"]), omega) / g)
    tilt_roll = unit("specific_force_y", -gain["sway"] * frequency_response(*lowpass(axes["sway"]), omega) / g)
    roll = rotation["roll"] + (tilt_roll if roll_tilt else zero)
    pitch = rotation["pitch"] + (tilt_pitch if pitch_tilt else zero)
    yaw = rotation["yaw"]
    roll_t, pitch_t = (roll, pitch) if params.structure == "reid-nahon" else (rotation["roll"], rotation["pitch"])
    inertial = [unit("specific_force_x", gain["surge"]) - g * pitch_t,
                unit("specific_force_y", gain["sway"]) + g * roll_t,
                unit("specific_force_z", gain["heave"])]
    acceleration = [hp[a] * i for a, i in zip(TRANSLATIONAL_AXES, inertial)]
    position = [a / s**2 for a in acceleration]
    force = [acceleration[0] + g * pitch, acceleration[1] - g * roll, acceleration[2]]
    signals = dict(zip(OUTPUTS, force + [roll, pitch, yaw] + position))
    return np.stack([signals[name] for name in OUTPUTS])
