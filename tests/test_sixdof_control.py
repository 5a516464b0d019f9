"""The 6-DOF Lynx controller (rotorcue.mte.sixdof_control): margins from the linearised closed
loop, and the nonlinear flight against the linear closed loop."""
import numpy as np
import pytest
from scipy.linalg import expm

from rotorcue.heli.sixdof import build_sixdof, trim_sixdof
from rotorcue.mte.sixdof_control import LOOPS, closed_loop_flight, linear_loops, load_gains, loop_margins

KT = 0.514444


@pytest.fixture(scope="module")
def model():
    return build_sixdof()


@pytest.mark.parametrize("speed_kt", [0.0, 40.0])
def test_every_loop_has_45_deg_phase_margin(model, speed_kt):
    """Loop-at-a-time margins (each actuator and each outer attitude command broken, the rest
    closed) from the exact linearisation: at least 45 deg on all six loops; the closed loop is
    stable; the cascade separates (attitude loops cross over at least 5x faster than position)."""
    point = trim_sixdof(model, speed_kt * KT)
    gains = load_gains()
    a, b, k, _ = linear_loops(model, point, gains)
    assert np.max(np.linalg.eigvals(a - b @ k).real) < 0
    margins = loop_margins(model, point, gains)
    assert set(margins) == set(LOOPS)
    for name, m in margins.items():
        assert m["phase_margin_deg"] >= 45.0, (speed_kt, name, m)
    inner = min(margins[n]["crossover_rad_s"] for n in ("theta1s", "theta1c"))
    outer = max(margins[n]["crossover_rad_s"] for n in ("theta_command", "phi_command"))
    assert inner > 5 * outer


def test_nonlinear_flight_follows_the_linear_closed_loop(model):
    """From hover with a small offset (0.3 m aft, 0.5 m right, 0.2 m up, 1 deg heading), the
    nonlinear 6-DOF flight (RK4, controller at every stage, mapaccum) against exp((A - BK) t)
    of the exact linear closed loop: within 2 % of the offset over 20 s, and back within 5 %."""
    point = trim_sixdof(model, 0.0)
    gains = load_gains()
    offset = np.zeros(12)
    offset[9], offset[10], offset[11], offset[8] = -0.3, 0.5, 0.2, np.radians(1.0)
    t, states = closed_loop_flight(model, point, gains, offset, 20.0)
    a, b, k, _ = linear_loops(model, point, gains)
    start = states[0] - offset
    for index in (200, 500, 1000, 2000):
        linear = expm((a - b @ k) * t[index]) @ offset
        np.testing.assert_allclose(states[index, 9:] - start[9:], linear[9:], atol=0.02 * 0.5)
    assert np.max(np.abs(states[-1, 9:12] - start[9:12])) < 0.05 * 0.5
