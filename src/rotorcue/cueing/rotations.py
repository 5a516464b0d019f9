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


def _trig(angle):
    """cos and sin of an angle record; an angle at exactly zero throughout gives the floats 1 and 0
    (single-axis records hold most angles at zero: their trig and products are skipped)."""
    if isinstance(angle, float) and angle == 0.0:  # a float zero (an angle at rest): no samples
        return 1.0, 0.0
    return (np.cos(angle), np.sin(angle)) if np.any(angle) else (1.0, 0.0)


def _mul(a, b):
    """a b where either may be the float 0 or 1 (kept a float, or the other factor itself)."""
    for x, y in ((a, b), (b, a)):
        if isinstance(x, float):
            if x == 0.0:
                return 0.0
            if x == 1.0:
                return y
    return a * b


def _add(a, b, sign=1.0):
    """a + sign b where either may be the float 0."""
    if isinstance(b, float) and b == 0.0:
        return a
    if isinstance(a, float) and a == 0.0:
        return b if sign > 0 else -b
    return a + b if sign > 0 else a - b


def body_from_inertial(roll, pitch, yaw):
    """L_SI for arrays of angles: its nine entries as rows of arrays over samples, ``m[i][j]``
    (entry-major, no (3, 3, n) copy). An entry an angle at zero makes exactly 0 or 1 is that
    float (the same values: the skipped products were by 0 or 1)."""
    angles = [a if isinstance(a, float) and a == 0.0 else np.asarray(a, dtype=float) for a in (roll, pitch, yaw)]
    arrays = [k for k, a in enumerate(angles) if not isinstance(a, float)]  # a float zero needs no samples
    for k, angle in zip(arrays, np.broadcast_arrays(*(angles[k] for k in arrays))):
        angles[k] = angle
    (cr, sr), (cp, sp), (cy, sy) = (_trig(a) for a in angles)
    srsp, crsp = _mul(sr, sp), _mul(cr, sp)
    return (
        (_mul(cp, cy), _mul(cp, sy), -sp),
        (_add(_mul(srsp, cy), _mul(cr, sy), -1.0), _add(_mul(srsp, sy), _mul(cr, cy)), _mul(sr, cp)),
        (_add(_mul(crsp, cy), _mul(sr, sy)), _add(_mul(crsp, sy), _mul(sr, cy), -1.0), _mul(cr, cp)),
    )


def rotate(matrix, components, transpose=False):
    """A matrix from :func:`body_from_inertial` (or its transpose) applied to a vector given as its
    three component arrays; the three components of the result (no stacking). Entries that are
    the float 0 or 1 cost nothing (x + 0 and 1 x are exact)."""
    m = matrix if not transpose else tuple(zip(*matrix))
    result = []
    for row in m:
        total = 0.0
        for entry, component in zip(row, components):
            total = _add(total, _mul(entry, component))
        result.append(total)
    return result


def _apply(matrix, vector, transpose):
    vector = np.asarray(vector, dtype=float)
    components = rotate(matrix, (vector[..., 0], vector[..., 1], vector[..., 2]), transpose)
    return np.stack(np.broadcast_arrays(*components), axis=-1)  # an entry of 0 or 1 may leave a scalar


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
