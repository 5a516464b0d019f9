"""The tailored OMCT: pitch, surge and heave driven together with the tailored amplitudes and
relative phases, one run per frequency; each axis' FRF is simulator output over aircraft input
on that axis (reference ch. 5, Part I Fig. 12).

Drive at frequency omega: q_dot = A_q sin(omega t), f_x = A_x sin(omega t + phi_x),
f_z = -g + A_z sin(omega t + phi_z), measured by the one OMCT core (:mod:`.core`) as the
original OMCT is. Analytic: the linear washout's MIMO response to the superposed inputs
(tilt describing function at the drive's tilt amplitude). Direct: the
trace's own simulator FFT over its aircraft FFT at the nearest bins (reference §5-1).
"""

import math

import numpy as np

from ..config import load_values
from ..errors import out_of_range
from ..phase import branch_curve, circular_mean, circular_std
from ..vocabulary import AXIS_INPUTS, DIRECT_TEST, LONGITUDINAL_AXES
from .definitions import load_signal_table
from .tailored_inputs import trace_fft

AXES = {axis: (AXIS_INPUTS[axis], AXIS_INPUTS[axis]) for axis in LONGITUDINAL_AXES}  # (input, output)
ORIGINAL_TEST = {axis: DIRECT_TEST[axis] for axis in LONGITUDINAL_AXES}


def direct_frf(trace, simulator, table=None, window=None):
    """Direct FRF (reference §5-1): simulator FFT over aircraft FFT per axis, at the bins
    nearest the OMCT frequencies the record resolves; and the full-resolution curves.

    Parameters
    ----------
    trace : dict
        Aircraft signals (``t``, ``specific_force_x/z``, ``pitch_acceleration``).
    simulator : dict
        The same names for the simulator's response.

    Returns
    -------
    rows : list of dict
        ``axis, method ("direct"), omega_rad_s, gain, phase_deg``.
    curves : dict
        ``{axis: (omega, complex FRF)}``.
    """
    table = table or load_signal_table()
    omega, aircraft = trace_fft(trace, window)
    _, cued = trace_fft({"t": trace["t"], **simulator}, window)
    duration = trace["t"][-1] - trace["t"][0] + (trace["t"][1] - trace["t"][0])
    rows, curves = [], {}
    for axis, (name, _) in AXES.items():
        with np.errstate(divide="ignore", invalid="ignore"):
            frf = cued[name] / aircraft[name]
        curves[axis] = (omega[1:], frf[1:])
        for w in table.frequencies:
            if w * duration < 2 * 2 * math.pi:
                continue
            k = int(np.argmin(np.abs(omega - w)))
            rows.append(
                {
                    "axis": axis,
                    "method": "direct",
                    "omega_rad_s": float(w),
                    "gain": float(abs(frf[k])),
                    "phase_deg": float(np.degrees(np.angle(frf[k]))),
                }
            )
    return rows, curves


def load_imu(path=None):
    """Reference IMU noise figures (``models/imu_xsens_mti10.toml``)."""
    return load_values(path, "imu_xsens_mti10.toml")


def imu_noise(imu=None, highest_frequency=None):
    """White-noise standard deviations of the IMU's sampled outputs.

    A sensor whose noise has the one-sided amplitude spectral density N0 (the datasheet's
    "noise density", units per sqrt(Hz)), sampled every dt behind an anti-alias filter at the
    Nyquist frequency 1/(2 dt) (or averaged over dt, whose equivalent noise bandwidth is the
    same 1/(2 dt)), has variance N0^2 * 1/(2 dt):

        sigma = N0 / sqrt(2 dt)

    (e.g. IEEE Std 952-1997 App. C, where the two-sided density N^2 = N0^2 / 2 gives the angle
    random walk sigma(tau) = N / sqrt(tau)). The reference's eq. 5-2, sigma = N0 / sqrt(dt),
    treats N0 as two-sided: it overstates sigma by sqrt(2).

    Parameters
    ----------
    imu : dict, optional
        :func:`load_imu` values.
    highest_frequency : float, optional
        rad/s; ``dt`` must resolve it (pi / dt >= it), else :class:`RotorcueError`.

    Returns
    -------
    dict
        ``rate`` (rad/s) and ``acceleration`` (m/s^2) standard deviations, ``dt`` (s).
    """
    imu = imu or load_imu()
    dt = imu["output_interval"]
    if not (isinstance(dt, (int, float)) and dt > 0):
        raise out_of_range("output_interval", dt, "> 0 s")
    if highest_frequency is not None and dt > math.pi / highest_frequency:
        raise out_of_range(
            "output_interval",
            dt,
            f"0 < dt <= pi / {highest_frequency:g} rad/s = "
            f"{math.pi / highest_frequency:.4f} s (Nyquist; a longer interval aliases the "
            "highest OMCT frequency)",
        )
    bandwidth = 1.0 / (2.0 * dt)
    return {
        "dt": dt,
        "rate": math.radians(imu["gyro_noise_density"]) * math.sqrt(bandwidth),
        "acceleration": imu["accelerometer_noise_density"] * 1e-6 * imu["standard_gravity"] * math.sqrt(bandwidth),
    }


def imu_limits(imu=None, highest_frequency=None):
    """``{axis: limit(omega)}`` for the six axes: ``noise_multiple`` times the noise, as input
    amplitudes. The gyros measure rate, so an angular acceleration A reads as a rate A / omega:
    its limit is k sigma_rate omega (roll, pitch, yaw); the accelerometers read the specific
    forces directly (surge, sway, heave: k sigma_acceleration)."""
    imu = imu or load_imu()
    sigma, k = imu_noise(imu, highest_frequency), imu["noise_multiple"]

    def rate(w):
        return k * sigma["rate"] * np.asarray(w, dtype=float)

    def acceleration(w):
        return np.full(np.shape(w), k * sigma["acceleration"])

    return {
        "roll": rate,
        "pitch": rate,
        "yaw": rate,
        "surge": acceleration,
        "sway": acceleration,
        "heave": acceleration,
    }


LONGITUDINAL_INPUT_KEYS = {
    "pitch": ("pitch_acceleration_amp", "rad/s^2"),
    "surge": ("surge_amp", "m/s^2"),
    "heave": ("heave_amp", "m/s^2"),
}  # the longitudinal inputs' amplitude columns


def imu_check(inputs, imu=None, table=None, keys=None):
    """Input amplitudes below ``noise_multiple`` times the IMU noise (reference §5-2-3, Fig. 5-8),
    with the noise of :func:`imu_noise`; the IMU interval must resolve the table's highest frequency.

    Parameters
    ----------
    inputs : list of dict
        Tailored input rows (``omega_rad_s``, ``missing_reason`` and the amplitude columns).
    imu : dict, optional
        :func:`load_imu` values.
    table : SignalTable, optional
    keys : dict, optional
        ``{axis: (amplitude column, unit)}`` (default :data:`LONGITUDINAL_INPUT_KEYS`; the
        six-axis inputs use ``{axis}_amp``).

    Returns
    -------
    list of dict
        ``omega_rad_s, axis, amplitude, limit, unit`` for each point below its limit.
    """
    table = table or load_signal_table()
    limits = imu_limits(imu, float(table.frequencies[-1]))
    flagged = []
    for row in inputs:
        if row["missing_reason"] is not None:
            continue
        w = row["omega_rad_s"]
        for axis, (key, unit) in (keys or LONGITUDINAL_INPUT_KEYS).items():
            limit = float(limits[axis](w))
            if row[key] < limit:
                flagged.append({"omega_rad_s": w, "axis": axis, "amplitude": row[key], "limit": limit, "unit": unit})
    return flagged


def statistics(tables, keys, group, phases=None):
    """Mean and standard deviation over runs of numeric ``keys``, grouped by ``group`` fields.

    Parameters
    ----------
    tables : list of list of dict
        One list of rows per run (missing values are None and are left out).
    keys : list of str
    group : tuple of str
        Fields identifying a row across runs (e.g. ``("omega_rad_s",)``); the last one is
        the frequency along which a phase curve runs.
    phases : dict, optional
        ``{phase key: gain key}``: these keys are angles (deg). Their mean and standard
        deviation are circular (scipy ``circmean``/``circstd``), and each curve of means
        (rows sharing every group field but the last) follows the branch rule of
        :mod:`rotorcue.phase`, anchored at the largest mean of its gain key.

    Returns
    -------
    mean, std : list of dict
        With ``count``, the number of runs contributing.
    """
    phases = phases or {}
    buckets = {}
    for rows in tables:
        for row in rows:
            buckets.setdefault(tuple(row[g] for g in group), []).append(row)
    mean, std = [], []
    for ident, rows in buckets.items():
        base = dict(zip(group, ident))
        m, s = dict(base), dict(base)
        for key in keys:
            values = np.array([r[key] for r in rows if r.get(key) is not None], dtype=float)
            if key in phases:
                m[key] = circular_mean(values) if values.size else None
                s[key] = circular_std(values) if values.size > 1 else None
            else:
                m[key] = float(values.mean()) if values.size else None
                s[key] = float(values.std(ddof=1)) if values.size > 1 else None
        m["count"] = s["count"] = len(rows)
        mean.append(m)
        std.append(s)
    for phase_key, gain_key in phases.items():
        curves = {}
        for m in mean:
            if m[phase_key] is not None:
                curves.setdefault(tuple(m[g] for g in group[:-1]), []).append(m)
        for rows in curves.values():
            rows.sort(key=lambda r: r[group[-1]])
            for r, p in zip(rows, branch_curve([r[phase_key] for r in rows], [r[gain_key] or 0.0 for r in rows])):
                r[phase_key] = float(p)
    return mean, std
