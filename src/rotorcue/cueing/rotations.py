"""Frame rotations for the washout, vectorised over samples.

Euler angles (roll phi, pitch theta, yaw psi), 3-2-1 sequence, inertial z down.
L_SI(beta) = R_x(phi) R_y(theta) R_z(psi) takes inertial components to simulator
(body) components; L_IS is its transpose. Sign check: pitch nose-up theta turns the
rest specific force (0, 0, -g) into body (g sin theta, 0, -g cos theta), i.e. a
forward push, which is why tilt coordination pitches nose-up for forward acceleration.

Matrices are held entry-major, ``m[i][j]`` an array over samples, so each entry is contiguous
(three times faster to apply than (..., 3, 3) on long records) and nothing is copied into a
(3, 3, n) array.
"""

import numpy as np


def body_from_inertial(roll, pitch, yaw):
    """L_SI for arrays of angles: its nine entries as rows of arrays over samples, ``m[i][j]``
    (entry-major, no (3, 3, n) copy)."""
    roll, pitch, yaw = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (roll, pitch, yaw)))
    cp, sp = np.cos(pitch), np.sin(pitch)
    # Many records hold roll or yaw at exactly zero (single-axis tests): skip their trig.
    cr, sr = (np.cos(roll), np.sin(roll)) if np.any(roll) else (1.0, 0.0)
    cy, sy = (np.cos(yaw), np.sin(yaw)) if np.any(yaw) else (1.0, 0.0)
    srsp, crsp = sr * sp, cr * sp
    return (
        (cp * cy, cp * sy, -sp),
        (srsp * cy - cr * sy, srsp * sy + cr * cy, sr * cp),
        (crsp * cy + sr * sy, crsp * sy - sr * cy, cr * cp),
    )


def rotate(matrix, components, transpose=False):
    """A matrix from :func:`body_from_inertial` (or its transpose) applied to a vector given as its
    three component arrays; the three components of the result (no stacking)."""
    m = matrix if not transpose else tuple(zip(*matrix))
    x, y, z = components
    return [m[i][0] * x + m[i][1] * y + m[i][2] * z for i in range(3)]


def _apply(matrix, vector, transpose):
    vector = np.asarray(vector, dtype=float)
    return np.stack(rotate(matrix, (vector[..., 0], vector[..., 1], vector[..., 2]), transpose), axis=-1)


def to_body(vector, roll=None, pitch=None, yaw=None, matrix=None):
    """L_SI v for vectors of shape (..., 3); pass ``matrix`` (from :func:`body_from_inertial`) to reuse it."""
    return _apply(body_from_inertial(roll, pitch, yaw) if matrix is None else matrix, vector, transpose=False)


def to_inertial(vector, roll=None, pitch=None, yaw=None, matrix=None):
    """L_IS v = L_SI^T v for vectors of shape (..., 3); ``matrix`` as in :func:`to_body`."""
    return _apply(body_from_inertial(roll, pitch, yaw) if matrix is None else matrix, vector, transpose=True)


def body_rates(roll, pitch, roll_rate, pitch_rate, yaw_rate):
    """Body rates (p, q, r) from the Euler angles and their rates (3-2-1), stacked on a new first axis:
    p = phi' - psi' sin(theta), q = theta' cos(phi) + psi' sin(phi) cos(theta),
    r = -theta' sin(phi) + psi' cos(phi) cos(theta). A pure pitch rate theta' at phi = 0 is q."""
    sr, cr, sp, cp = np.sin(roll), np.cos(roll), np.sin(pitch), np.cos(pitch)
    return np.stack(
        [
            roll_rate - yaw_rate * sp,
            pitch_rate * cr + yaw_rate * sr * cp,
            -pitch_rate * sr + yaw_rate * cr * cp,
        ]
    )


def euler_rates(roll, pitch, p, q, r):
    """The inverse of :func:`body_rates`: (phi', theta', psi') from body rates, stacked on a new first axis."""
    sr, cr, tp = np.sin(roll), np.cos(roll), np.tan(pitch)
    return np.stack([p + (q * sr + r * cr) * tp, q * cr - r * sr, (q * sr + r * cr) / np.cos(pitch)])
