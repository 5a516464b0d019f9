"""The phase-branch rule and circular statistics (rotorcue.phase), on synthetic phases."""

import numpy as np
import pytest

from rotorcue.omct.tailored import statistics
from rotorcue.phase import branch_curve, circular_mean, circular_std, nearest_branch, wrap


def test_wrap_is_half_open_at_minus_180():
    assert wrap(-180.0) == 180.0 and wrap(540.0) == 180.0 and wrap(-190.0) == 170.0
    np.testing.assert_allclose(wrap([0.0, 360.0, -370.0]), [0.0, 0.0, -10.0])


def test_circular_mean_straddling_180():
    """175, -175, 178, -178 deg: unit vectors symmetric about 180 deg, so the mean is 180 exactly;
    the arithmetic mean (0) is the opposite direction."""
    phases = [175.0, -175.0, 178.0, -178.0]
    assert circular_mean(phases) == pytest.approx(180.0, abs=1e-9)
    assert np.mean(phases) == 0.0
    # Mean resultant length R = (cos 5 + cos 2) / 2; circular std = sqrt(-2 ln R) (rad).
    r = (np.cos(np.radians(5)) + np.cos(np.radians(2))) / 2
    assert circular_std(phases) == pytest.approx(np.degrees(np.sqrt(-2 * np.log(r))), rel=1e-9)
    assert circular_std(phases) == pytest.approx(np.std([5.0, -5.0, 2.0, -2.0]), rel=2e-3)  # small spread


def test_phases_on_different_branches_are_one_angle():
    assert circular_mean([10.0, 370.0, -350.0]) == pytest.approx(10.0, abs=1e-9)
    assert circular_std([10.0, 370.0, -350.0]) == pytest.approx(0.0, abs=1e-6)


def test_statistics_over_runs_are_circular_and_follow_the_branch_rule():
    """Two runs of one curve, the second given 360 deg away at 2 rad/s and straddling +/-180 at 3:
    the means are the circular ones, put on the branch rule's curve (continuous over frequency,
    phase at the largest gain in (-180, 180])."""
    run_a = [
        {"omega_rad_s": 1.0, "gain": 1.0, "phase_deg": -100.0},
        {"omega_rad_s": 2.0, "gain": 0.5, "phase_deg": -150.0},
        {"omega_rad_s": 3.0, "gain": 0.2, "phase_deg": -178.0},
    ]
    run_b = [
        {"omega_rad_s": 1.0, "gain": 1.0, "phase_deg": -104.0},
        {"omega_rad_s": 2.0, "gain": 0.5, "phase_deg": -154.0 + 360.0},
        {"omega_rad_s": 3.0, "gain": 0.2, "phase_deg": 178.0},
    ]
    mean, std = statistics([run_a, run_b], ["gain", "phase_deg"], ("omega_rad_s",), phases={"phase_deg": "gain"})
    np.testing.assert_allclose([m["phase_deg"] for m in mean], [-102.0, -152.0, -180.0], atol=1e-9)
    np.testing.assert_allclose(
        [s["phase_deg"] for s in std],
        [np.degrees(np.sqrt(-2 * np.log(np.cos(np.radians(2)))))] * 2
        + [np.degrees(np.sqrt(-2 * np.log(np.cos(np.radians(2)))))],
        rtol=1e-9,
    )


def test_branch_rule_unwraps_and_anchors_at_the_largest_gain():
    """A phase falling steadily from 170 to -370 deg, given wrapped: unwrapped it is continuous; the
    largest gain is at the third point, whose phase -10 deg is already in (-180, 180]."""
    truth = np.array([170.0, 80.0, -10.0, -100.0, -190.0, -280.0, -370.0])
    gain = np.array([0.1, 0.5, 2.0, 1.0, 0.5, 0.2, 0.1])
    np.testing.assert_allclose(branch_curve(wrap(truth), gain), truth, atol=1e-9)
    np.testing.assert_allclose(branch_curve(wrap(truth) + 720.0, gain), truth, atol=1e-9)
    assert nearest_branch(-190.0, 170.0) == 170.0 and nearest_branch(350.0, 0.0) == -10.0


def test_unwrap_is_numpys_to_the_last_bit():
    """phase.unwrap against numpy.unwrap, bit for bit and sign of zero: random curves with few and
    many wraps, a stack of curves, and the edges: steps of exactly +-pi (numpy's boundary rule
    makes a -pi step that came from a positive one +pi), a nan (everything after it nan), -0.0,
    one point and none."""
    import numpy as np

    from rotorcue.phase import unwrap

    rng = np.random.default_rng(1)
    cases = [rng.normal(size=shape) * scale for shape in ((256, 45), (3, 7, 253), (10,)) for scale in (0.3, 3, 10)]
    cases += [
        np.array([0.0, np.pi, 0.0, -np.pi, 0.0, np.pi / 2, -np.pi / 2 - np.pi, -0.0, np.nan, 1.0]),
        np.array([-0.0]),
        np.zeros(0),
        np.zeros((4, 0)),
    ]
    for p in cases:
        ours, theirs = unwrap(p), np.unwrap(p)
        assert np.array_equal(ours, theirs, equal_nan=True)
        assert np.array_equal(np.signbit(ours), np.signbit(theirs))
