"""The closed-form linear washout equals python-control's interconnection, for random settings
of both structures (the interconnection is the reference)."""
import numpy as np
import pytest

from rotorcue.cueing.linear import linear_responses
from rotorcue.cueing.parameters import STRUCTURES, load_washout
from rotorcue.omct.analytic import interconnection_responses

OMEGA = np.logspace(-1, np.log10(15.849), 25)


def _random_setting(rng, structure):
    base = load_washout("srs_reference", structure=structure)
    overrides = {}
    for axis in ("roll", "pitch", "yaw", "surge", "sway", "heave"):
        overrides[f"{axis}.gain"] = rng.uniform(0.1, 1.0)
        overrides[f"{axis}.omega_n"] = rng.uniform(0.1, 4.0)
        overrides[f"{axis}.zeta"] = rng.uniform(0.3, 1.5)
        overrides[f"{axis}.omega_b"] = rng.choice([0.0, rng.uniform(0.05, 1.0)])
    for axis in ("surge", "sway"):
        overrides[f"{axis}.omega_lp"] = rng.uniform(0.3, 5.0)
        overrides[f"{axis}.zeta_lp"] = rng.uniform(0.5, 1.5)
    return base.with_overrides(overrides)


@pytest.mark.parametrize("structure", STRUCTURES)
def test_closed_form_equals_the_interconnection(structure):
    """A hundred random settings per structure (two hundred in all), the three variants the
    describing function uses:
    every response within 1e-9 of the largest response of its output."""
    rng = np.random.default_rng(7 if structure == "reid-nahon" else 8)
    for _ in range(100):
        setting = _random_setting(rng, structure)
        reference = interconnection_responses(setting, OMEGA)
        for variant, options in (("full", {}), ("no_pitch_tilt", {"pitch_tilt": False}),
                                 ("no_roll_tilt", {"roll_tilt": False})):
            fast = linear_responses(setting, OMEGA, **options)
            scale = np.max(np.abs(reference[variant]), axis=(1, 2), keepdims=True)
            assert np.max(np.abs(fast - reference[variant]) / scale) < 1e-9, variant
