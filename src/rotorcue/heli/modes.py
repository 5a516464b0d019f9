"""Eigenvalues of the linear model, each named by modal participation.

Participation factors p_ki = |v_ki w_ik| (right and left eigenvectors) are
independent of state scaling, so m/s and rad states compare fairly.
"""
import math

import numpy as np


def _participation(a):
    eigenvalues, right = np.linalg.eig(a)
    left = np.linalg.inv(right)  # rows are left eigenvectors, normalised w_i v_i = 1
    return eigenvalues, np.abs(right * left.T)


def name_modes(a):
    """Eigenvalues with mode names and characteristics.

    Parameters
    ----------
    a : ndarray, shape (4, 4)
        State matrix, states (u, w, theta, q).

    Returns
    -------
    list of dict
        One per eigenvalue (conjugate pairs listed once, positive imaginary part):
        ``mode`` (phugoid, pitch subsidence, heave subsidence, oscillatory, aperiodic),
        ``eigenvalue`` [re, im], ``frequency_rad_s`` (undamped), ``damping``,
        ``period_s`` (oscillatory only), ``time_to_half_s`` or ``time_to_double_s``.
    """
    eigenvalues, participation = _participation(a)
    share = participation / participation.sum(axis=0)
    i_u, i_w, i_theta, i_q = range(4)
    names = {}
    real = [k for k, lam in enumerate(eigenvalues) if abs(lam.imag) <= 1e-12]
    # Each subsidence name goes to at most one stable real root: the one its state dominates most.
    stable = [k for k in real if eigenvalues[k].real < 0]
    heave = [k for k in stable if share[i_w, k] == share[:, k].max()]
    if heave:
        names[max(heave, key=lambda k: share[i_w, k])] = "heave subsidence"
    pitch = [k for k in stable if k not in names and share[i_theta, k] + share[i_q, k] > share[i_w, k]]
    if pitch:
        names[max(pitch, key=lambda k: share[i_theta, k] + share[i_q, k])] = "pitch subsidence"
    modes = []
    for k, lam in enumerate(eigenvalues):
        if lam.imag < -1e-12:
            continue
        if abs(lam.imag) > 1e-12:
            name = "phugoid" if share[i_u, k] + share[i_theta, k] > 0.5 else "oscillatory"
        else:
            name = names.get(k, "aperiodic")
        magnitude = abs(lam)
        entry = {"mode": name, "eigenvalue": [float(lam.real), float(abs(lam.imag))],
                 "frequency_rad_s": float(magnitude),
                 "damping": float(-lam.real / magnitude) if magnitude > 0 else math.nan}
        if abs(lam.imag) > 1e-12:
            entry["period_s"] = float(2 * math.pi / abs(lam.imag))
        if lam.real < 0:
            entry["time_to_half_s"] = float(math.log(2) / -lam.real)
        elif lam.real > 0:
            entry["time_to_double_s"] = float(math.log(2) / lam.real)
        modes.append(entry)
    return modes
