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
        ``mode`` (phugoid, pitch subsidence, heave subsidence, oscillatory, aperiodic): the
        stable real root the heave velocity dominates most is the heave subsidence, the other stable
        real root with the largest pitch share the pitch subsidence,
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
    # The 3-DOF model has two real roots beside the phugoid pair: the other stable one is the pitch
    # subsidence at every speed, however mixed (a threshold on its share named it "aperiodic" at
    # 15 and 60 m/s between speeds where it was the pitch subsidence).
    pitch = [k for k in stable if k not in names]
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
        modes.append(characteristics(name, lam))
    return modes


def characteristics(name, lam):
    """``mode, eigenvalue [re, im], frequency_rad_s, damping`` and period / time to half or double."""
    magnitude = abs(lam)
    entry = {
        "mode": name,
        "eigenvalue": [float(lam.real), float(abs(lam.imag))],
        "frequency_rad_s": float(magnitude),
        "damping": float(-lam.real / magnitude) if magnitude > 0 else math.nan,
    }
    if abs(lam.imag) > 1e-12:
        entry["period_s"] = float(2 * math.pi / abs(lam.imag))
    if lam.real < 0:
        entry["time_to_half_s"] = float(math.log(2) / -lam.real)
    elif lam.real > 0:
        entry["time_to_double_s"] = float(math.log(2) / lam.real)
    return entry


SIXDOF_STATES = ("u", "w", "q", "theta", "v", "p", "phi", "r")


def name_modes_6dof(a):
    """The eight roots of a 6-DOF state matrix (Padfield's state order), named by participation.

    Oscillatory roots: ``Dutch roll`` where the lateral states (v, p, phi, r) take most of the
    participation, ``phugoid`` where u and theta do, else ``oscillatory``. Real roots: each of
    ``roll subsidence`` (p), ``pitch subsidence`` (q, theta), ``heave subsidence`` (w),
    ``spiral`` (phi, r; the slowest) goes to the one root its states dominate most; the rest
    are ``aperiodic``.

    Returns
    -------
    list of dict
        As :func:`name_modes`, conjugate pairs once.
    """
    eigenvalues, participation = _participation(a)
    share = participation / participation.sum(axis=0)
    index = {name: i for i, name in enumerate(SIXDOF_STATES)}

    def part(k, *states):
        return float(sum(share[index[s], k] for s in states))

    real = [k for k, lam in enumerate(eigenvalues) if abs(lam.imag) <= 1e-12]
    names = {}
    for mode, states in (
        ("roll subsidence", ("p",)),
        ("heave subsidence", ("w",)),
        ("pitch subsidence", ("q", "theta")),
        ("spiral", ("phi", "r")),
    ):
        candidates = [k for k in real if k not in names and part(k, *states) > 0.3]
        if mode == "spiral":
            candidates = sorted(candidates, key=lambda k: abs(eigenvalues[k]))[:1]
        if candidates:
            names[max(candidates, key=lambda k: part(k, *states))] = mode
    modes = []
    for k, lam in enumerate(eigenvalues):
        if lam.imag < -1e-12:
            continue
        if abs(lam.imag) > 1e-12:
            lateral, longitudinal = part(k, "v", "p", "phi", "r"), part(k, "u", "theta")
            name = "Dutch roll" if lateral > 0.5 else ("phugoid" if longitudinal > 0.3 else "oscillatory")
        else:
            name = names.get(k, "aperiodic")
        modes.append(characteristics(name, lam))
    return sorted(modes, key=lambda m: m["eigenvalue"][0])
