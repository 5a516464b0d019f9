"""Hexapod kinematics and stroke; vestibular models."""

import math

import numpy as np
import pytest

from rotorcue.cueing.hexapod import (
    actuator_lengths,
    lengths_and_jacobian,
    load_geometry,
    pose_from_lengths,
    single_axis_limits,
    stroke_limited_pose,
    stroke_report,
)
from rotorcue.cueing.vestibular import exceeds_threshold, otolith, semicircular_canal


@pytest.fixture(scope="module")
def srs():
    return load_geometry()


def test_neutral_pose_lengths_by_hand(srs):
    """Neutral: every leg spans the same horizontal chord and the 2.446 m height.

    Upper point at azimuth 60 - asin(0.1/1.6) deg, radius 1.6; its lower partner at
    azimuth 0 + asin(0.3/1.65) deg, radius 1.65: chord^2 = 1.6^2 + 1.65^2 - 2 1.6 1.65 cos(delta).
    """
    delta = math.radians(60) - math.asin(0.1 / 1.6) - math.asin(0.3 / 1.65)
    chord2 = 1.6**2 + 1.65**2 - 2 * 1.6 * 1.65 * math.cos(delta)
    expected = math.sqrt(chord2 + 2.446**2)
    lengths = actuator_lengths(srs, np.zeros(6))
    np.testing.assert_allclose(lengths, expected, rtol=1e-12)
    assert srs.min_operational_length < expected < srs.max_operational_length


def test_pure_heave_changes_all_lengths_equally(srs):
    """+0.1 m heave (z down) lowers the platform: each leg shortens to sqrt(chord^2 + 2.346^2)."""
    neutral = actuator_lengths(srs, np.zeros(6))
    lowered = actuator_lengths(srs, [0, 0, 0.1, 0, 0, 0])
    assert np.ptp(lowered - neutral) < 1e-12
    chord2 = neutral[0] ** 2 - 2.446**2
    assert lowered[0] == pytest.approx(math.sqrt(chord2 + 2.346**2), rel=1e-12)


def test_single_axis_heave_limits_by_hand(srs):
    """Pure heave keeps every leg at sqrt(chord^2 + (H - z)^2) (the chord by hand, as above, H =
    2.446 m), so the platform stops where the legs reach the operational lengths: down (z > 0) at
    z = H - sqrt(L_min,o^2 - chord^2), up at z = H - sqrt(L_max,o^2 - chord^2). Yaw turns the
    upper points on their circle: symmetric limits, as are roll and sway (the x-z mirror)."""
    delta = math.radians(60) - math.asin(0.1 / 1.6) - math.asin(0.3 / 1.65)
    chord2 = 1.6**2 + 1.65**2 - 2 * 1.6 * 1.65 * math.cos(delta)
    up, down = single_axis_limits(srs, "z")
    assert down == pytest.approx(2.446 - math.sqrt(srs.min_operational_length**2 - chord2), abs=1e-9)
    assert up == pytest.approx(2.446 - math.sqrt(srs.max_operational_length**2 - chord2), abs=1e-9)
    for axis in ("y", "roll", "yaw"):
        low, high = single_axis_limits(srs, axis)
        assert low == pytest.approx(-high, rel=1e-9)
    with pytest.raises(ValueError, match="axis"):
        single_axis_limits(srs, "surge")


def test_closed_form_jacobian_against_central_differences_and_by_hand(srs):
    """The forward kinematics' Jacobian: at random poses (every angle non-zero) equal to central
    differences of the inverse kinematics to 1e-8 (their truncation error); by hand at neutral,
    heave +dz lengthens leg i by -(dz) x its height over its length, 2.446 / l (z down, upper
    points above), and the lengths are :func:`actuator_lengths`' exactly."""
    rng = np.random.default_rng(3)
    poses = rng.uniform(-1, 1, (40, 6)) * np.array([0.3, 0.3, 0.2, 0.2, 0.2, 0.4])
    lengths, jacobian = lengths_and_jacobian(srs, poses)
    np.testing.assert_allclose(lengths, actuator_lengths(srs, poses), rtol=1e-15)
    step = 1e-6
    for k in range(6):
        d = np.zeros(6)
        d[k] = step
        central = (actuator_lengths(srs, poses + d) - actuator_lengths(srs, poses - d)) / (2 * step)
        np.testing.assert_allclose(jacobian[..., k], central, atol=1e-8, err_msg=f"pose component {k}")
    neutral_lengths, neutral = lengths_and_jacobian(srs, np.zeros((1, 6)))
    np.testing.assert_allclose(neutral[0, :, 2], -2.446 / neutral_lengths[0], rtol=1e-12)


@pytest.mark.parametrize(
    "pose", [[0.3, -0.2, 0.1, 0.05, -0.1, 0.2], [-0.5, 0.0, -0.3, 0.0, 0.15, 0.0], [0, 0, 0, 0.2, 0.2, -0.3]]
)
def test_forward_inverts_inverse_kinematics(srs, pose):
    lengths = actuator_lengths(srs, pose)
    recovered = pose_from_lengths(srs, lengths)
    np.testing.assert_allclose(actuator_lengths(srs, recovered), lengths, atol=1e-9)
    np.testing.assert_allclose(recovered, pose, atol=1e-9)
    # Second method: scipy.optimize.root (hybr) on the same equations.
    from scipy.optimize import root

    solution = root(lambda p: actuator_lengths(srs, p) - lengths, np.zeros(6), method="hybr", tol=1e-13)
    assert solution.success
    np.testing.assert_allclose(recovered, solution.x, atol=1e-10)


def test_stroke_limit_clips_and_reaches_a_real_pose(srs):
    surge = np.linspace(0, 2.0, 41)  # 2 m forward is beyond the operational stroke
    poses = np.zeros((41, 6))
    poses[:, 0] = surge
    report = stroke_report(srs, actuator_lengths(srs, poses))
    assert not report["in_stroke"] and report["actuator_max_m"] > srs.max_operational_length
    reached, clipped = stroke_limited_pose(srs, poses)
    lengths = actuator_lengths(srs, reached)
    assert lengths.max() <= srs.max_operational_length + 1e-9 and lengths.min() >= srs.min_operational_length - 1e-9
    np.testing.assert_array_equal(reached[~clipped], poses[~clipped])
    assert clipped[-1] and reached[-1, 0] < 2.0


def test_otolith_closed_form():
    """|H_OTO(j)| = |1 + j| / (|1 + 0.5j| |1 + 0.016j|); unit DC gain."""
    h = otolith()
    assert abs(h(1j)) == pytest.approx(math.sqrt(2) / (math.hypot(1, 0.5) * math.hypot(1, 0.016)), rel=1e-12)
    assert abs(h(0)) == pytest.approx(1.0)


def test_canal_is_a_unit_rate_sensor_mid_band():
    """5.9 H_SCC at 2 rad/s: 5.9 * 2j (1 + 0.22j) / ((1 + 11.8j)(1 + 0.01j))."""
    expected = 5.9 * 2j * (1 + 0.22j) / ((1 + 11.8j) * (1 + 0.01j))
    assert semicircular_canal()(2j) == pytest.approx(expected, rel=1e-12)
    assert abs(expected) == pytest.approx(1.0, abs=0.03)


def test_a_sustained_angular_acceleration_is_felt_as_a_rate():
    """The canal model driven by a constant angular acceleration alpha (rate alpha t) settles to a
    perceived rate 5.9 alpha: the acceleration thresholds are the rate thresholds over 5.9 s."""
    import control as ct

    from rotorcue.cueing.vestibular import ANGULAR_ACCELERATION_THRESHOLD, ANGULAR_RATE_THRESHOLD

    alpha = 0.01
    t = np.linspace(0.0, 80.0, 16001)
    response = ct.forced_response(semicircular_canal(), t, alpha * t)
    assert response.outputs[-1] == pytest.approx(5.9 * alpha, rel=1e-4)
    for rate, acceleration in zip(ANGULAR_RATE_THRESHOLD, ANGULAR_ACCELERATION_THRESHOLD):
        assert acceleration == pytest.approx(rate / 5.9, rel=1e-12)
    assert math.degrees(ANGULAR_ACCELERATION_THRESHOLD[0]) == pytest.approx(0.01695, abs=1e-5)


def test_threshold_helper():
    t = np.arange(0, 20, 0.01)
    assert exceeds_threshold(t, np.where(t > 1, 0.1, 0.0), "otolith")[0]
    assert not exceeds_threshold(t, np.where(t > 1, 0.01, 0.0), "otolith")[0]
    fast_turn = np.radians(1.0) * np.sin(2 * t)
    assert exceeds_threshold(t, fast_turn, "semicircular_canal")[0]
