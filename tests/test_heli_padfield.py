"""Comparison with Padfield's Helisim Lynx (the independent source here)."""

import numpy as np
import pytest

from rotorcue.heli.linearise import derivative_table
from rotorcue.heli.padfield import KNOT, load_padfield, padfield_derivatives
from rotorcue.heli.trim import numeric_trim


def test_cyclic_sign_mapping_hover(lynx):
    """Both in Padfield's theta1s (aft cyclic): our X_theta1s against his, read from the raw B
    matrix (both negative: aft cyclic tilts the thrust back)."""
    raw = load_padfield()
    x_theta1s = raw["B"]["0"][0][raw["control_order"].index("theta1s")]
    _, control = derivative_table(lynx, numeric_trim(lynx, 0.0))
    assert x_theta1s < 0 and control["X_theta1s"] == pytest.approx(x_theta1s, rel=0.10)
    assert padfield_derivatives(0.0)["control"]["X_theta1s"] == x_theta1s


@pytest.mark.parametrize("speed_kt", [0, 40, 80])
def test_heave_derivatives_within_ten_percent(lynx, speed_kt):
    stability, control = derivative_table(lynx, numeric_trim(lynx, speed_kt * KNOT))
    ref = padfield_derivatives(speed_kt * KNOT)
    assert ref["speed_kt"] == speed_kt
    assert stability["Zw"] == pytest.approx(ref["stability"]["Zw"], rel=0.10)
    assert control["Z_theta0"] == pytest.approx(ref["control"]["Z_theta0"], rel=0.10)


def test_hub_stiffness_moves_pitch_derivatives_toward_padfield(lynx, lynx_hub):
    ref = padfield_derivatives(0.0)
    plain = {**dict(zip(("s", "c"), derivative_table(lynx, numeric_trim(lynx, 0.0))))}
    hub = {**dict(zip(("s", "c"), derivative_table(lynx_hub, numeric_trim(lynx_hub, 0.0))))}
    for group, name in (("s", "Mq"), ("c", "M_theta1s")):
        target = ref["stability" if group == "s" else "control"][name]
        assert abs(hub[group][name] - target) < 0.3 * abs(plain[group][name] - target)


def test_kinematic_terms_removed_from_q_column():
    """At 80 kt Padfield's Z-row q entry is Zq + Ue ~ 41 m/s; the mapped Zq is small."""
    raw = np.array(load_padfield()["A"]["80"])
    ref = padfield_derivatives(80 * KNOT)
    assert raw[1][2] > 35
    assert abs(ref["stability"]["Zq"]) < 1.0


def test_padfield_hover_heave_root_is_its_zw():
    """Padfield's hover heave nearly decouples too: its longitudinal heave root is close to its Zw."""
    from rotorcue.heli.padfield import padfield_longitudinal_eigenvalues

    roots = padfield_longitudinal_eigenvalues(0)
    zw = padfield_derivatives(0.0)["stability"]["Zw"]
    heave = min(roots, key=lambda z: abs(z - zw))
    assert abs(heave.imag) < 1e-9 and heave.real == pytest.approx(zw, rel=0.02)
