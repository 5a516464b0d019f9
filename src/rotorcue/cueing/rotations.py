"""Frame rotations for the washout, vectorised over samples.

Euler angles (roll phi, pitch theta, yaw psi), 3-2-1 sequence, inertial z down.
L_SI(beta) = R_x(phi) R_y(theta) R_z(psi) takes inertial components to simulator
(body) components; L_IS is its transpose. Sign check: pitch nose-up theta turns the
rest specific force (0, 0, -g) into body (g sin theta, 0, -g cos theta), i.e. a
forward push, which is why tilt coordination pitches nose-up for forward acceleration.
"""
import numpy as np


def body_from_inertial(roll, pitch, yaw):
    """L_SI for arrays of angles; shape (..., 3, 3)."""
    cr, sr = np.cos(roll), np.sin(roll)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cy, sy = np.cos(yaw), np.sin(yaw)
    m = np.empty(np.shape(roll) + (3, 3))
    m[..., 0, 0] = cp * cy
    m[..., 0, 1] = cp * sy
    m[..., 0, 2] = -sp
    m[..., 1, 0] = sr * sp * cy - cr * sy
    m[..., 1, 1] = sr * sp * sy + cr * cy
    m[..., 1, 2] = sr * cp
    m[..., 2, 0] = cr * sp * cy + sr * sy
    m[..., 2, 1] = cr * sp * sy - sr * cy
    m[..., 2, 2] = cr * cp
    return m


def to_body(vector, roll, pitch, yaw):
    """L_SI v for vectors of shape (..., 3)."""
    return np.einsum("...ij,...j->...i", body_from_inertial(roll, pitch, yaw), vector)


def to_inertial(vector, roll, pitch, yaw):
    """L_IS v = L_SI^T v for vectors of shape (..., 3)."""
    return np.einsum("...ji,...j->...i", body_from_inertial(roll, pitch, yaw), vector)
