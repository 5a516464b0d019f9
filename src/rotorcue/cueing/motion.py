"""Recorded aircraft motion through the washout and the hexapod (one call)."""

import numpy as np

from ..errors import RotorcueError, out_of_range
from ..signals import sample_interval
from ..validation import Rule
from ..vocabulary import ACTUATOR_LENGTHS, IMU_COLUMNS, SIMULATOR_POSE
from .engine import DEFAULT_INITIAL, MIN_SAMPLE_RATE, WashoutEngine
from .hexapod import actuator_lengths, stroke_limited_pose, stroke_report
from .rotations import to_body, to_inertial

# The pilot's eye sits in the cab, within a few metres of the upper-gimbal centroid.
PILOT_OFFSET = Rule(-10.0, 10.0, unit="m")


def simulate_motion(
    washout,
    geometry,
    time,
    inputs,
    stroke_limit=False,
    rate_limiter=True,
    stroke_check_interval=None,
    pilot_offset=(0.0, 0.0, 0.0),
    evenly_sampled=False,
    initial=DEFAULT_INITIAL,
    angular_accelerations=True,
):
    """Aircraft motion -> simulator motion and actuator lengths.

    Parameters
    ----------
    washout : WashoutParameters
    geometry : HexapodGeometry
    time : ndarray, shape (n,)
    inputs : dict of ndarray
        Any of :data:`rotorcue.vocabulary.WASHOUT_INPUTS` (see :meth:`WashoutEngine.run`).
    stroke_limit : bool
        Clip actuator lengths to the operational range and report the motion of the
        pose they reach (what the pilot would feel) instead of the commanded one.
    stroke_check_interval : float, optional
        Check the stroke on samples this far apart (s) instead of every sample, and
        leave the actuator lengths out of the outputs; for callers that need only the
        extremes of a smooth pose (the OMCT). Ignored with ``stroke_limit``.
    pilot_offset : array_like, shape (3,)
        Pilot eye from the upper-gimbal centroid (m, body axes); see :class:`WashoutEngine`.
    evenly_sampled : bool
        ``time`` was built evenly (e.g. ``numpy.arange``): its evenness check is skipped.
    initial : {"steady", "rest"}
        The washout settled for the first sample's inputs (the default), or at rest
        (:class:`WashoutEngine`).
    angular_accelerations : bool
        Also return the simulator's angular accelerations (:meth:`WashoutEngine.run`).

    Returns
    -------
    outputs : dict of ndarray
        The engine's outputs, ``actuator_1..6`` (m) and ``stroke_clipped`` (per sample).
    stroke : dict
        :func:`rotorcue.cueing.hexapod.stroke_report` of the commanded lengths.
    """
    offset = np.asarray(pilot_offset, dtype=float) if np.shape(pilot_offset) == (3,) else None
    if (
        offset is None
        or not all(PILOT_OFFSET.accepts(float(v)) for v in offset)
        or any(isinstance(v, bool) for v in pilot_offset)
    ):
        raise out_of_range("pilot_offset", pilot_offset, f"three numbers (x, y, z), each {PILOT_OFFSET.describe()}")
    if evenly_sampled:  # the caller built the times (np.arange): the interval sample_interval would give
        dt = float(np.diff(time).mean())
    else:
        dt = sample_interval(time, max_interval=1 / MIN_SAMPLE_RATE)
    inputs = inputs or {"pitch_acceleration": np.zeros(np.shape(time))}  # no signal column: all at rest
    for name, values in inputs.items():
        if np.shape(values) != np.shape(time):
            raise RotorcueError(f"input {name} has {np.size(values)} samples, t has {len(time)}")
    engine = WashoutEngine(washout, dt, rate_limiter=rate_limiter, pilot_offset=pilot_offset, initial=initial)
    out = engine.run(inputs, angular_accelerations=angular_accelerations)
    stride = 1 if stroke_limit or not stroke_check_interval else max(1, int(stroke_check_interval / dt))
    # Stacked along a first axis and viewed (samples, 6): each coordinate stays contiguous.
    pose = np.stack([out[k][::stride] for k in SIMULATOR_POSE]).T
    lengths = actuator_lengths(geometry, pose)
    stroke = stroke_report(geometry, lengths)
    clipped = np.zeros(len(time), dtype=bool)
    if stroke_limit and not stroke["in_stroke"]:
        reached, clipped = stroke_limited_pose(geometry, pose)
        # Outputs follow the reached pose: the commanded inertial acceleration plus the second
        # derivative of the position the clipping removed, seen in the reached attitude
        # (identical to the commanded outputs wherever nothing was clipped).
        change = reached - pose
        d2 = np.gradient(np.gradient(change, dt, axis=0), dt, axis=0)
        gravity = np.array([0.0, 0.0, washout.gravity])
        force = np.stack([out[f"simulator_specific_force_{c}"] for c in "xyz"], axis=-1)
        commanded_acceleration = to_inertial(force, pose[:, 3], pose[:, 4], pose[:, 5]) + gravity
        reached_force = to_body(
            commanded_acceleration + d2[:, :3] - gravity, reached[:, 3], reached[:, 4], reached[:, 5]
        )
        for i, key in enumerate(SIMULATOR_POSE):
            out[key] = reached[:, i]
        for i, c in enumerate("xyz"):
            out[f"simulator_specific_force_{c}"] = reached_force[:, i]
        for i, axis in enumerate(("roll", "pitch", "yaw")):
            if angular_accelerations:
                out[f"simulator_{axis}_acceleration"] = out[f"simulator_{axis}_acceleration"] + d2[:, 3 + i]
        lengths = actuator_lengths(geometry, reached)
    if stride == 1:
        for i in range(6):
            out[ACTUATOR_LENGTHS[i]] = lengths[:, i]
    out["stroke_clipped"] = clipped
    return out, stroke


def imu_record(outputs, dt, location, noise=None, seed=0):
    """What an IMU on the platform records: ``imu_specific_force_x/y/z`` (m/s^2) and
    ``imu_roll/pitch/yaw_rate`` (rad/s), body axes, at ``location`` (m from the pilot reference
    point, body axes, z down).

    The rates are the body rates of the simulator attitude (five-point derivatives of the Euler
    angles, :func:`rotorcue.cueing.rotations.body_rates`); the specific force is the pilot's plus
    alpha x r + omega x (omega x r). ``noise`` (``{"rate": rad/s, "acceleration": m/s^2}``, white,
    standard deviations per sample; e.g. :func:`rotorcue.omct.tailored.imu_noise`) is added from
    ``numpy.random.default_rng(seed)``. The two samples at each end, where the derivatives are
    not defined, repeat their neighbours'.
    """
    from ..signals import five_point_derivative
    from .rotations import body_rates

    angles = np.stack([outputs[f"simulator_{a}"] for a in ("roll", "pitch", "yaw")])
    rates = body_rates(angles[0], angles[1], *five_point_derivative(angles, dt))
    rates = _fill_ends(rates)
    alpha = _fill_ends(five_point_derivative(rates, dt))
    r = np.broadcast_to(np.asarray(location, dtype=float)[:, None], rates.shape)
    force = np.stack([outputs[f"simulator_specific_force_{c}"] for c in "xyz"])
    force = force + np.cross(alpha, r, axis=0) + np.cross(rates, np.cross(rates, r, axis=0), axis=0)
    if noise:
        rng = np.random.default_rng(seed)
        force = force + rng.normal(0.0, noise["acceleration"], force.shape)
        rates = rates + rng.normal(0.0, noise["rate"], rates.shape)
    return dict(zip(IMU_COLUMNS, [*force, *rates]))


def _fill_ends(values):
    values = values.copy()
    values[..., :2] = values[..., 2:3]
    values[..., -2:] = values[..., -3:-2]
    return values


def delayed(columns, dt, delay):
    """Every column delayed by ``delay`` s, rounded to whole samples (the first value held before).

    Returns
    -------
    columns : dict
    samples : int
        The delay in samples.
    """
    samples = int(round(delay / dt))
    if samples == 0:
        return dict(columns), 0
    shifted = {}
    for name, values in columns.items():
        values = np.asarray(values)
        shifted[name] = np.concatenate([np.repeat(values[:1], samples), values[:-samples]]) if values.ndim else values
    return shifted, samples
