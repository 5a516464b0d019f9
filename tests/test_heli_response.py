"""Linear vs nonlinear response to a cyclic block from hover (reference Fig. 3-11)."""

import numpy as np

from rotorcue.heli.linearise import linearise
from rotorcue.heli.simulate import cyclic_block_response
from rotorcue.heli.trim import numeric_trim


def test_linear_tracks_nonlinear_then_parts(lynx):
    """Two methods: AD linearisation vs RK4 of the nonlinear model. They agree while the
    motion is small (first 12 s, within 3 % of the peak) and part once the pitch grows
    beyond ~20 deg, as the reference describes."""
    point = numeric_trim(lynx, 0.0)
    r = cyclic_block_response(lynx, point, linearise(lynx, point))
    t = r["time"]
    early = t <= 12.0
    for key in ("u", "theta"):
        peak = np.max(np.abs(r["nonlinear"][key][early]))
        assert np.max(np.abs(r["nonlinear"][key][early] - r["linear"][key][early])) < 0.03 * peak
    late = t >= 25.0
    assert np.max(np.abs(np.degrees(r["nonlinear"]["theta"][late]))) > 20
    assert np.max(np.abs(r["nonlinear"]["theta"][late] - r["linear"]["theta"][late])) > np.radians(3)
