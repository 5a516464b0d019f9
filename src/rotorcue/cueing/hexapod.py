"""SIMONA hexapod: gimbal geometry, inverse and forward kinematics, stroke.

Frames: base frame origin at the centre of the lower gimbal circle, x forward,
y right, z down (so the upper frame sits at z = -neutral_height at neutral). A pose
is (x, y, z, roll, pitch, yaw) of the upper-frame centroid relative to neutral,
angles as in :mod:`.rotations`. Actuator i joins lower point b_i to upper point
p + L_IS(beta) u_i, where u_i is fixed in the upper frame.
"""

import math
from dataclasses import dataclass

import numpy as np

from ..config import load_values
from ..errors import RotorcueError, out_of_range
from ..vocabulary import POSE_AXES
from .rotations import body_from_inertial, rotate


@dataclass(frozen=True)
class HexapodGeometry:
    """Gimbal points and actuator limits (m).

    Attributes
    ----------
    upper_points : ndarray, shape (6, 3)
        Upper gimbal points in the upper frame (z = 0 plane).
    lower_points : ndarray, shape (6, 3)
        Lower gimbal points in the base frame (z = 0 plane).
    neutral_height : float
    min_length, max_length, min_operational_length, max_operational_length : float
    """

    upper_points: np.ndarray
    lower_points: np.ndarray
    neutral_height: float
    min_length: float
    max_length: float
    min_operational_length: float
    max_operational_length: float


def _pair_points(radius, spacing, centres_deg):
    """Two points per pair, ``spacing`` apart (chord) on the circle, around each centre azimuth."""
    half = math.asin(spacing / 2 / radius)
    angles = []
    for centre in np.radians(centres_deg):
        angles += [centre - half, centre + half]
    angles = np.array(angles)
    return np.column_stack([radius * np.cos(angles), radius * np.sin(angles), np.zeros(6)]), angles


def load_geometry(path=None):
    """Hexapod geometry from ``models/srs_geometry.toml`` (or a user file).

    Each upper point is joined to the nearest lower point of the neighbouring pair
    (the classic 6-6 arrangement with crossing-free legs).
    """
    source = "models/srs_geometry.toml" if path is None else path
    v = load_values(path, "srs_geometry.toml")
    for key in ("upper_radius", "lower_radius", "upper_pair_spacing", "lower_pair_spacing", "neutral_height"):
        if not v[key] > 0:
            raise out_of_range(key, v[key], "> 0")
    if not 0 < v["min_length"] <= v["min_operational_length"] < v["max_operational_length"] <= v["max_length"]:
        raise RotorcueError(
            f"{source}: need 0 < min_length <= min_operational_length < max_operational_length <= max_length"
        )
    upper, upper_angles = _pair_points(v["upper_radius"], v["upper_pair_spacing"], v["upper_pair_azimuth"])
    lower, lower_angles = _pair_points(v["lower_radius"], v["lower_pair_spacing"], v["lower_pair_azimuth"])
    # Pair each upper point with the angularly nearest lower point (one-to-one).
    order = []
    for angle in upper_angles:
        gap = np.abs(np.angle(np.exp(1j * (lower_angles - angle))))
        gap[order] = np.inf
        order.append(int(np.argmin(gap)))
    return HexapodGeometry(
        upper,
        lower[order],
        v["neutral_height"],
        v["min_length"],
        v["max_length"],
        v["min_operational_length"],
        v["max_operational_length"],
    )


def actuator_lengths(geometry, pose):
    """Inverse kinematics: six actuator lengths for pose(s).

    Parameters
    ----------
    geometry : HexapodGeometry
    pose : array_like, shape (..., 6)
        (x, y, z, roll, pitch, yaw) from neutral (m, rad).

    Returns
    -------
    ndarray, shape (..., 6)
    """
    pose = np.asarray(pose, dtype=float)
    centre = [pose[..., i] + offset for i, offset in enumerate((0.0, 0.0, -geometry.neutral_height))]
    rotation = body_from_inertial(pose[..., 3], pose[..., 4], pose[..., 5])
    lengths = []
    for upper, lower in zip(geometry.upper_points, geometry.lower_points):
        # Component by component (contiguous arrays, no (n, 3) stack), summed x, y, z in order:
        # the same arithmetic as the stacked form, at a third of its cost on long records.
        turned = rotate(rotation, tuple(upper), transpose=True)
        leg = [(c + t) - b for c, t, b in zip(centre, turned, lower)]
        lengths.append(np.sqrt(leg[0] ** 2 + leg[1] ** 2 + leg[2] ** 2))
    # Stacked on a first axis and viewed (..., 6): each actuator's record stays contiguous.
    return np.moveaxis(np.stack(np.broadcast_arrays(*lengths)), 0, -1)


def _rotation_derivatives(roll, pitch, yaw):
    """dL_SI/d(roll), d(pitch), d(yaw), entry-major as :func:`.rotations.body_from_inertial`
    returns L_SI (each entry differentiated by hand from its entries there; a test holds them to
    central differences)."""
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    zero = np.zeros(np.shape(roll))
    d_roll = (
        (zero, zero, zero),
        (cr * sp * cy + sr * sy, cr * sp * sy - sr * cy, cr * cp),
        (-sr * sp * cy + cr * sy, -sr * sp * sy - cr * cy, -sr * cp),
    )
    d_pitch = (
        (-sp * cy, -sp * sy, -cp),
        (sr * cp * cy, sr * cp * sy, -sr * sp),
        (cr * cp * cy, cr * cp * sy, -cr * sp),
    )
    d_yaw = (
        (-cp * sy, cp * cy, zero),
        (-sr * sp * sy - cr * cy, sr * sp * cy - cr * sy, zero),
        (-cr * sp * sy + sr * cy, cr * sp * cy + sr * sy, zero),
    )
    return d_roll, d_pitch, d_yaw


def lengths_and_jacobian(geometry, pose):
    """The six actuator lengths for pose(s) and their derivatives by the pose, in closed form.

    Leg i is ``d_i = p + L_IS(beta) u_i - b_i`` and ``l_i = |d_i|``, so ``dl_i/dp = d_i / l_i`` and
    ``dl_i/d(angle) = (d_i / l_i) . (dL_SI/d(angle))^T u_i``.

    Parameters
    ----------
    geometry : HexapodGeometry
    pose : ndarray, shape (n, 6)

    Returns
    -------
    lengths : ndarray, shape (n, 6)
    jacobian : ndarray, shape (n, 6, 6)
        ``jacobian[s, i, k]`` = d(length i)/d(pose k) at sample s.
    """
    pose = np.asarray(pose, dtype=float)
    roll, pitch, yaw = pose[:, 3], pose[:, 4], pose[:, 5]
    shape = roll.shape
    # L_SI and its three derivatives as one (4, n, 3, 3) stack; L^T u for every upper point u at
    # once: (4, n, 3, 6), component j of point k = sum_i L[i][j] u_k[i].
    matrices = np.empty((4, *shape, 3, 3))
    for m, matrix in enumerate((body_from_inertial(roll, pitch, yaw), *_rotation_derivatives(roll, pitch, yaw))):
        for i in range(3):
            for j in range(3):
                matrices[m, ..., j, i] = matrix[i][j]  # transposed: L^T
    turned = (matrices.reshape(-1, 3) @ geometry.upper_points.T).reshape(4, *shape, 3, 6)  # one product
    centre = pose[:, :3] - np.array([0.0, 0.0, geometry.neutral_height])
    legs = centre[:, :, None] + turned[0] - geometry.lower_points.T  # (n, 3, 6)
    # Sums over x, y, z written out, (x + y) + z: numpy's sum over that short middle axis adds in
    # the same order (the same bits), at a fraction of its cost.
    squares = legs**2
    lengths = np.sqrt(squares[:, 0] + squares[:, 1] + squares[:, 2])
    unit = legs / lengths[:, None, :]
    jacobian = np.empty(lengths.shape + (6,))
    jacobian[..., :3] = unit.transpose(0, 2, 1)
    products = unit[None] * turned[1:]  # (3 angles, n, 3, 6)
    jacobian[..., 3:] = (products[:, :, 0] + products[:, :, 1] + products[:, :, 2]).transpose(1, 2, 0)
    return lengths, jacobian


FORWARD_CHUNK = 16384  # samples per Newton solve: its arrays stay in the kept heap (rotorcue.memory)


def pose_from_lengths(geometry, lengths, guess=None, tolerance=1e-12, max_iterations=30):
    """Forward kinematics by Newton's method, vectorised over samples.

    One Newton iteration solves every sample's 6x6 system at once (``numpy.linalg.solve`` on
    a stack) with the Jacobian in closed form (:func:`lengths_and_jacobian`; one evaluation per
    iteration where central differences took thirteen); ``scipy.optimize.root`` solves one sample
    per call and is far slower (``benchmarks/bench_hexapod.py``), with the same poses to 2e-15
    m/rad; the tests use it as the second method. Samples are solved :data:`FORWARD_CHUNK` at a
    time, each chunk to the tolerance: a whole recording's Jacobians at once (430 MB for 1.5 M
    samples) were fetched from fresh pages on every step, twice as slow.

    Parameters
    ----------
    lengths : array_like, shape (..., 6)
    guess : array_like, shape (..., 6), optional
        Starting pose (default: neutral).

    Returns
    -------
    ndarray, shape (..., 6)

    Raises
    ------
    RotorcueError
        If the lengths admit no pose within ``max_iterations``.
    """
    lengths = np.asarray(lengths, dtype=float)
    shape = lengths.shape
    flat = lengths.reshape(-1, 6)
    start = np.zeros(flat.shape) if guess is None else np.array(guess, dtype=float, copy=True).reshape(-1, 6)
    pose = np.empty(flat.shape)
    for k in range(0, flat.shape[0], FORWARD_CHUNK):
        part = slice(k, k + FORWARD_CHUNK)
        pose[part] = _newton(geometry, flat[part], start[part], tolerance, max_iterations)
    return pose.reshape(shape)


def _newton(geometry, lengths, pose, tolerance, max_iterations):
    """:func:`pose_from_lengths` of samples ``lengths`` (n, 6) from ``pose`` (n, 6)."""
    for _ in range(max_iterations):
        current, jacobian = lengths_and_jacobian(geometry, pose)
        residual = current - lengths
        if np.max(np.abs(residual), initial=0.0) < tolerance:
            return pose
        pose = pose - np.linalg.solve(jacobian, residual[..., None])[..., 0]
    raise RotorcueError(
        f"forward kinematics did not converge (largest length residual "
        f"{np.max(np.abs(residual)):.3g} m); the lengths may admit no pose"
    )


def stroke_report(geometry, lengths):
    """Per-actuator extremes against the operational range.

    Parameters
    ----------
    lengths : ndarray, shape (n, 6)

    Returns
    -------
    dict
        ``min_m``, ``max_m`` (lists of 6), ``actuator_min_m``, ``actuator_max_m`` (overall),
        ``in_stroke`` (bool), ``operational_range_m``.
    """
    low, high = np.min(lengths, axis=0), np.max(lengths, axis=0)
    return {
        "min_m": low.tolist(),
        "max_m": high.tolist(),
        "actuator_min_m": float(low.min()),
        "actuator_max_m": float(high.max()),
        "in_stroke": bool(
            low.min() >= geometry.min_operational_length and high.max() <= geometry.max_operational_length
        ),
        "operational_range_m": [geometry.min_operational_length, geometry.max_operational_length],
    }


def stroke_limited_pose(geometry, pose):
    """Clip actuator lengths to the operational range and return the pose they reach.

    Parameters
    ----------
    pose : ndarray, shape (n, 6)
        Commanded poses.

    Returns
    -------
    reached : ndarray, shape (n, 6)
        Equal to ``pose`` where no actuator left the range.
    clipped : ndarray of bool, shape (n,)
    """
    lengths = actuator_lengths(geometry, pose)
    limited = np.clip(lengths, geometry.min_operational_length, geometry.max_operational_length)
    clipped = np.any(limited != lengths, axis=-1)
    reached = np.array(pose, dtype=float, copy=True)
    if np.any(clipped):
        reached[clipped] = pose_from_lengths(geometry, limited[clipped], guess=pose[clipped])
    return reached, clipped


def single_axis_limits(geometry, axis):
    """The largest excursions along one pose axis, the others at neutral, that keep every
    actuator within its operational length (the reference's single-axis limits, Fig. 4-6).

    Parameters
    ----------
    axis : str
        One of :data:`POSE_AXES` (m for x, y, z; rad for the angles).

    Returns
    -------
    (low, high) : tuple of float
        The negative and positive limits (m or rad), each where the first actuator reaches
        the end of its operational stroke (bisected to 1e-12).
    """
    from scipy.optimize import brentq

    if axis not in POSE_AXES:
        raise out_of_range("axis", axis, " | ".join(POSE_AXES))
    index = POSE_AXES.index(axis)

    def margin(value):
        pose = np.zeros(6)
        pose[index] = value
        lengths = actuator_lengths(geometry, pose)
        return min(lengths.min() - geometry.min_operational_length, geometry.max_operational_length - lengths.max())

    reach = 3.0 if index < 3 else math.pi / 2  # beyond any hexapod's stroke (m, rad)
    limits = []
    for sign in (-1.0, 1.0):
        if margin(sign * reach) > 0:
            raise RotorcueError(f"the {axis} stroke reaches beyond {reach:g}: check the geometry")
        limits.append(brentq(lambda a, s=sign: margin(s * a), 0.0, reach, xtol=1e-12) * sign)
    return limits[0], limits[1]
