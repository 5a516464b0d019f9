"""The closed-form linear washout equals python-control's interconnection, for random settings
of both structures (the interconnection is the reference)."""

import numpy as np
import pytest

from rotorcue.cueing.linear import linear_responses
from rotorcue.cueing.parameters import STRUCTURES, TILT_AXES, load_washout
from rotorcue.omct.analytic import interconnection_responses
from rotorcue.vocabulary import AXES, TRANSLATIONAL_AXES

OMEGA = np.logspace(-1, np.log10(15.849), 25)


def _random_setting(rng, structure, omega_n=(0.1, 4.0), zeta=(0.3, 1.5), omega_lp=(0.3, 5.0), zeta_lp=(0.5, 1.5)):
    """A setting with every axis drawn (a first-order break on about half), in the ranges given."""
    base = load_washout("srs_reference", structure=structure)
    overrides = {}
    for axis in AXES:
        overrides[f"{axis}.gain"] = rng.uniform(0.1, 1.0)
        overrides[f"{axis}.omega_n"] = rng.uniform(*omega_n)
        overrides[f"{axis}.zeta"] = rng.uniform(*zeta)
        overrides[f"{axis}.omega_b"] = rng.choice([0.0, rng.uniform(0.05, 1.0)])
    for axis in TILT_AXES:
        overrides[f"{axis}.omega_lp"] = rng.uniform(*omega_lp)
        overrides[f"{axis}.zeta_lp"] = rng.uniform(*zeta_lp)
    return base.with_overrides(overrides)


@pytest.mark.slow  # 180 python-control interconnections (their numerical linearisation): about 7 s each
@pytest.mark.parametrize("structure", STRUCTURES)
def test_closed_form_equals_the_interconnection(structure):
    """Thirty random settings per structure (sixty in all; a wiring error shows in any one, and
    thirty draws cover each setting's range), the three variants the describing function uses:
    every response within 1e-9 of the largest response of its output."""
    rng = np.random.default_rng(7 if structure == "reid-nahon" else 8)
    for _ in range(30):
        setting = _random_setting(rng, structure)
        reference = interconnection_responses(setting, OMEGA)
        for variant, options in (
            ("full", {}),
            ("no_pitch_tilt", {"pitch_tilt": False}),
            ("no_roll_tilt", {"roll_tilt": False}),
        ):
            fast = linear_responses(setting, OMEGA, **options)
            scale = np.max(np.abs(reference[variant]), axis=(1, 2), keepdims=True)
            assert np.max(np.abs(fast - reference[variant]) / scale) < 1e-9, variant


def test_a_batch_of_settings_equals_each_setting_alone():
    """Vectorised over settings (both structures mixed in one batch): each slice equals the
    single-setting evaluation, which the test above holds to the interconnection."""
    rng = np.random.default_rng(11)
    settings = [_random_setting(rng, STRUCTURES[k % 2]) for k in range(20)]
    batch = linear_responses(settings, OMEGA, roll_tilt=False)
    assert batch.shape == (9, 6, 20, OMEGA.size)
    for k, setting in enumerate(settings):
        np.testing.assert_array_equal(batch[:, :, k], linear_responses(setting, OMEGA, roll_tilt=False))


def test_vectorised_omct_equals_the_rows_and_the_interconnection():
    """analytic_batch (settings vectorised, the millisecond path) against run_omct's rows of
    each setting (gain, branch-ruled phase, rate-limit flag, predicted stroke), and its linear
    gains (no limiting: rate limit 1e4 deg/s) against the python-control interconnection's
    frequency response of each test to 1e-9."""
    from rotorcue.cueing.hexapod import load_geometry
    from rotorcue.cueing.washout import INPUTS, OUTPUTS
    from rotorcue.omct.definitions import linear_input_coefficients, load_signal_table
    from rotorcue.omct.outputs import linear_combination
    from rotorcue.omct.run import analytic_batch, run_omct

    rng = np.random.default_rng(12)
    table = load_signal_table()
    settings = [_random_setting(rng, STRUCTURES[k % 2]) for k in range(6)]
    batch = analytic_batch(settings, geometry=load_geometry(), chunk=4)
    for k, setting in enumerate(settings):
        rows = run_omct(setting, method="analytic")
        for key in ("gain", "phase_deg", "actuator_min_m", "actuator_max_m"):
            np.testing.assert_allclose(
                np.reshape([r[key] for r in rows], (10, 12)), getattr(batch, key)[k], rtol=1e-12, atol=1e-12
            )
        np.testing.assert_array_equal(np.reshape([r["rate_limited"] for r in rows], (10, 12)), batch.rate_limited[k])
    unlimited = [s.with_overrides({"tilt.rate_limit": 1e4}) for s in settings]
    linear = analytic_batch(unlimited, tests=[1, 3, 6, 8, 10])
    w = table.frequencies
    for k, setting in enumerate(unlimited):
        h = interconnection_responses(setting, w, describing_function=False)["full"]
        for j, number in enumerate(linear.tests):
            test = table.tests[number]
            drive = sum(
                np.asarray(c) * h[:, INPUTS.index(name)]
                for name, c in linear_input_coefficients(test.input, w, setting.gravity).items()
            )
            expected = sum(
                np.asarray(c) * drive[OUTPUTS.index(name)]
                for name, c in linear_combination(test.output, w, setting.gravity).items()
            )
            np.testing.assert_allclose(linear.gain[k, j], np.abs(expected), rtol=1e-9)


def test_the_coarse_phase_guide_gives_the_dense_guides_branches(monkeypatch):
    """The branch rule read on the dense 241-point curve (what a batch of fewer than COARSE_FROM
    settings does) and on the coarse curve refined where it steps fast or where the anchor is in
    doubt (a larger batch): the same phases, for 600 random settings of both structures in one
    batch (every setting of all six axes drawn, the filters' damping down to 0.3, notches of test 6
    and 8 anywhere) and the packaged ones."""
    from rotorcue.omct import core
    from rotorcue.omct.run import analytic_batch

    rng = np.random.default_rng(5)
    settings = [load_washout(n, structure=s) for n in ("paper", "srs_reference") for s in STRUCTURES]
    settings += [_random_setting(rng, STRUCTURES[k % 2]) for k in range(600)]
    settings += [s.with_overrides({"tilt.rate_limit": rng.uniform(1.0, 10.0)}) for s in settings[4:104]]
    coarse = analytic_batch(settings)
    monkeypatch.setattr(core, "COARSE_FROM", len(settings) + 1)
    dense = analytic_batch(settings)
    # The gains to rounding only: the many-settings path scales the tilts in one pass and finds the
    # rate limiter's rejoin by Newton's method (tests below), the few-settings one splits and bisects.
    np.testing.assert_allclose(coarse.gain, dense.gain, rtol=1e-12, atol=0)
    np.testing.assert_allclose(coarse.phase_deg, dense.phase_deg, rtol=0, atol=1e-9)


def test_the_coarse_guide_refines_each_setting_alone_even_lightly_damped(monkeypatch):
    """Each setting refined on its own intervals (a grid per setting) against the dense guide, for
    400 settings whose filters are damped down to 0.05 (resonances and notches that step the coarse
    curve anywhere), natural frequencies up to 6 rad/s, both wirings, a third rate limited: the
    same branches everywhere (the phases to 1e-9 deg)."""
    from rotorcue.omct import core
    from rotorcue.omct.run import analytic_batch

    rng = np.random.default_rng(36)
    light = {"omega_n": (0.1, 6.0), "zeta": (0.05, 0.3), "omega_lp": (0.3, 6.0), "zeta_lp": (0.1, 0.5)}
    settings = [_random_setting(rng, STRUCTURES[k % 2], **light) for k in range(400)]
    settings = [
        s.with_overrides({"tilt.rate_limit": rng.uniform(1.0, 10.0)}) if k % 3 == 0 else s
        for k, s in enumerate(settings)
    ]
    coarse = analytic_batch(settings)
    monkeypatch.setattr(core, "COARSE_FROM", len(settings) + 1)
    dense = analytic_batch(settings, chunk=100)
    np.testing.assert_allclose(coarse.phase_deg, dense.phase_deg, rtol=0, atol=1e-9)
    np.testing.assert_allclose(coarse.gain, dense.gain, rtol=1e-12, atol=0)


def test_the_tilts_scaled_in_one_pass_equal_the_describing_functions_split():
    """limited_responses scales each tilt angle by a complex gain in one pass; by linearity (each
    tilt enters only downstream of its own low-pass) that is the split the few-settings path
    forms from three passes, H(1, 1) + (N_p - 1) (H(1, 1) - H(0, 1)) + (N_r - 1) (H(1, 1) - H(1, 0)),
    to rounding, for random settings of both structures and random complex gains on the pitch
    drive (gravity's surge reaches the pitch tilt), the sway drive (the roll tilt) and both at
    once, as a tailored OMCT's many-axis drive does. By hand:
    gains of 1 leave the full response to the bit (x 1 is exact), and gains of 0 remove both tilts
    as the zeroed signals do."""
    from rotorcue.cueing.linear import limited_responses, tilt_variants
    from rotorcue.omct.analytic import unit_drive
    from rotorcue.omct.definitions import load_signal_table

    rng = np.random.default_rng(31)
    settings = [_random_setting(rng, STRUCTURES[k % 2]) for k in range(12)]
    omega = load_signal_table().frequencies
    shape = (len(settings), omega.size)
    g = settings[0].gravity
    for axis in ("pitch", "sway", "surge", "roll", "pitch and sway"):  # the last tilts both ways at once
        drive = sum(unit_drive(a, omega, g) for a in axis.split(" and "))
        full, no_pitch, no_roll = tilt_variants(settings, omega, drive)
        n_pitch, n_roll = (rng.uniform(0.2, 1.0, shape) * np.exp(-1j * rng.uniform(0, 1.2, shape)) for _ in range(2))
        split = full + (n_pitch - 1) * (full - no_pitch) + (n_roll - 1) * (full - no_roll)
        scaled = limited_responses(settings, omega, drive, n_pitch, n_roll)
        scale = np.max(np.abs(split), axis=(1, 2), keepdims=True) + 1e-300
        assert np.max(np.abs(scaled - split) / scale) < 1e-13, axis
        np.testing.assert_array_equal(limited_responses(settings, omega, drive, np.ones(shape), np.ones(shape)), full)
        neither = linear_responses(settings, omega, pitch_tilt=False, roll_tilt=False, drive=drive)
        np.testing.assert_array_equal(
            limited_responses(settings, omega, drive, np.zeros(shape), np.zeros(shape)), neither
        )


def test_a_few_outputs_are_those_rows_of_all_of_them():
    """linear_responses with ``outputs`` evaluates only the blocks those outputs depend on: the same
    bits as the same rows of the whole evaluation, in the order asked for, both structures; none,
    one twice or one the flow lacks is refused by name (it would read as a signal at rest). By hand,
    what is skipped: for the yaw angle the translational channel after the attitude (the attitude
    sum is one block, so it keeps the tilts it also sums); for a specific force the three position
    integrals alone (it reads the accelerations before them)."""
    from rotorcue.cueing.linear import _needed
    from rotorcue.cueing.signal_flow import OUTPUTS, signal_flow
    from rotorcue.omct.analytic import unit_drive

    rng = np.random.default_rng(32)
    settings = [_random_setting(rng, STRUCTURES[k % 2]) for k in range(6)]
    for axis in ("pitch", "surge", "yaw"):
        drive = unit_drive(axis, OMEGA, settings[0].gravity)
        every = linear_responses(settings, OMEGA, drive=drive)
        for names in (("simulator_pitch", "simulator_specific_force_x"), ("simulator_z",), ("simulator_yaw",)):
            few = linear_responses(settings, OMEGA, drive=drive, outputs=names)
            np.testing.assert_array_equal(few, every[[OUTPUTS.index(n) for n in names]])
    from rotorcue.errors import RotorcueError

    drive = unit_drive("pitch", OMEGA, settings[0].gravity)
    for bad in ((), ("simulator_pitch", "simulator_pitch"), ("pitch",), "nope"):
        with pytest.raises(RotorcueError, match="outputs"):
            linear_responses(settings, OMEGA, drive=drive, outputs=bad)
    translational = [f"{kind}_{axis}" for axis in TRANSLATIONAL_AXES for kind in ("highpass", "integrate")]
    for structure in STRUCTURES:
        flow = signal_flow(structure)
        for names, skipped in (
            (("simulator_yaw",), ["to_inertial", *translational, "to_simulator"]),
            (("simulator_specific_force_x",), [name for name in translational if name.startswith("integrate")]),
        ):
            needed = _needed(structure, names)
            assert [b.name for b in flow if b not in needed] == skipped, names


def test_many_settings_equal_their_rows_to_1e_12():
    """The many-settings path (40 settings, above COARSE_FROM: tilts scaled in one pass, Newton's
    rejoin, the coarse phase guide) against run_omct's rows of each of eight of them, rate limited
    and not, both structures: gain and phase to 1e-12, the rate-limit flags equal."""
    from rotorcue.omct import core
    from rotorcue.omct.run import analytic_batch, run_omct

    rng = np.random.default_rng(33)
    settings = [_random_setting(rng, STRUCTURES[k % 2]) for k in range(20)]
    settings += [s.with_overrides({"tilt.rate_limit": rng.uniform(1.0, 6.0)}) for s in settings]
    assert len(settings) >= core.COARSE_FROM
    batch = analytic_batch(settings)
    assert batch.rate_limited[20:].any()
    for k in (0, 1, 7, 20, 21, 30, 38, 39):
        rows = run_omct(settings[k], method="analytic")
        for key in ("gain", "phase_deg"):
            np.testing.assert_allclose(
                np.reshape([r[key] for r in rows], (10, 12)), getattr(batch, key)[k], rtol=1e-12, atol=1e-12
            )
        np.testing.assert_array_equal(np.reshape([r["rate_limited"] for r in rows], (10, 12)), batch.rate_limited[k])


def test_drives_stacked_in_one_pass_equal_each_drive_alone():
    """The excitations of one OMCT in one pass over the flow (stacked_responses, with and without
    the tilt variants) against one pass per drive (linear_responses, tilt_variants): equal to the
    last bit wherever the response is not exactly zero (the stacked pass carries an input one
    drive leaves at rest as zeros, which can only change the sign of a zero). Then the analytic
    values and branch-ruled phases of all excitations at once against one excitation at a time,
    for one setting (the dense guide) and 40 (the coarse one), rate limiting on and off."""
    from rotorcue.cueing.linear import stacked_responses, tilt_variants
    from rotorcue.omct.core import analytic, analytic_many, analytic_phases, analytic_phases_many
    from rotorcue.omct.definitions import load_signal_table
    from rotorcue.omct.run import omct_excitations

    rng = np.random.default_rng(21)
    settings = [_random_setting(rng, STRUCTURES[k % 2]) for k in range(8)]
    table = load_signal_table()
    excitations = omct_excitations(settings[0], table, sorted(table.tests))
    drives = [e.drive for e in excitations]
    stacked = stacked_responses(settings, table.frequencies, drives)
    variants = stacked_responses(settings, table.frequencies, drives, tilt_variants=True)
    assert stacked.shape == (len(drives), 9, 8, 12) and variants.shape == (len(drives), 3, 9, 8, 12)
    for k, drive in enumerate(drives):
        for together, alone in (
            (stacked[k], linear_responses(settings, table.frequencies, drive=drive)),
            (variants[k], tilt_variants(settings, table.frequencies, drive)),
        ):
            nonzero = alone != 0
            assert np.all(together[~nonzero] == 0)
            np.testing.assert_array_equal(together[nonzero], alone[nonzero])
    many = [settings[:1], [s.with_overrides({"tilt.rate_limit": 2.0}) for s in settings] * 5]
    for batch in many:
        results = analytic_many(batch, excitations)
        phases = analytic_phases_many(batch, excitations, [r.values for r in results])
        for excitation, result, phase in zip(excitations, results, phases):
            alone = analytic(batch, excitation)
            np.testing.assert_array_equal(result.rate_limited, alone.rate_limited)
            np.testing.assert_array_equal(result.pose, alone.pose)
            assert result.values.keys() == alone.values.keys() == phase.keys()
            for label in alone.values:
                np.testing.assert_array_equal(result.values[label], alone.values[label])
                np.testing.assert_array_equal(phase[label], analytic_phases(batch, excitation, alone.values)[label])
    assert np.any([r.rate_limited for r in analytic_many(many[1], excitations)])


@pytest.mark.parametrize("structure", STRUCTURES)
def test_the_settled_outputs_by_hand(structure):
    """Held inputs settle the linear washout as its blocks at zero frequency do (small angles): a
    held surge f_0 and sway f_1 pass the high-passes as nothing and the tilt low-passes whole, so
    the cab tilts to theta = K_x f_0 / g and phi = -K_y f_1 / g and feels f_x = K_x f_0,
    f_y = K_y f_1 (g theta, -g phi); the heave's held f_z and every held angular acceleration pass
    the high-passes as nothing; positions and the rotational channels' angles sit at neutral. In
    both wirings: with the tilt, a_I = K f - g theta = 0 reaches the translational high-pass."""
    from rotorcue.cueing.linear import settled_outputs
    from rotorcue.cueing.signal_flow import OUTPUTS

    rng = np.random.default_rng(3)
    setting = _random_setting(rng, structure)
    g, k = setting.gravity, {a: setting.axes[a]["gain"] for a in ("surge", "sway")}
    held = np.array([0.6, -0.4, 0.3, 0.2, -0.1, 0.05])
    out = dict(zip(OUTPUTS, settled_outputs(setting, held)))
    expected = dict.fromkeys(OUTPUTS, 0.0)
    expected.update(
        simulator_pitch=k["surge"] * 0.6 / g,
        simulator_roll=-k["sway"] * -0.4 / g,
        simulator_specific_force_x=k["surge"] * 0.6,
        simulator_specific_force_y=k["sway"] * -0.4,
    )
    for name in OUTPUTS:
        assert out[name] == pytest.approx(expected[name], abs=1e-15), name
    batch = settled_outputs([setting, setting], held)
    assert batch.shape == (len(OUTPUTS), 2)
    np.testing.assert_array_equal(batch[:, 1], settled_outputs(setting, held))


def test_local_maxima_of_the_coarse_guide():
    """Points not below either neighbour, an end compared with its one neighbour only: by hand,
    [1, 3, 2, 2, 5] has them at 3 and 5, a plateau [4, 4] at both, [5, 1] at its first point."""
    from rotorcue.omct.core import _local_maxima

    assert _local_maxima(np.array([[1.0, 3, 2, 2, 5]])).tolist() == [[False, True, False, False, True]]
    assert _local_maxima(np.array([[4.0, 4.0], [5.0, 1.0]])).tolist() == [[True, True], [True, False]]
    assert _local_maxima(np.array([[7.0]])).tolist() == [[True]]


def test_what_each_drive_depends_on_by_hand_and_by_perturbation():
    """drive_dependence walks the flow's zero signals without numbers. By hand, both wirings: the
    yaw drive's yaw angle uses the yaw channel alone; the heave drive the heave channel; the surge
    and sway drives their own channel and its tilt; the pitch drive (an angle and gravity's surge,
    f_x = g theta) the pitch and surge channels and the pitch tilt; the roll drive the roll
    channel and, through the gravity its angle tilts into f_y, the sway channel, with no tilt.
    Then against the evaluator itself: every parameter of every other axis changed leaves each
    drive's analytic values (its probes and its pose) the same bits; the gain of one of its own
    changes every probe."""
    from rotorcue.cueing.linear import drive_dependence
    from rotorcue.cueing.signal_flow import INPUTS, OUTPUTS
    from rotorcue.omct.core import POSE, _probe_outputs, analytic_many
    from rotorcue.omct.definitions import load_signal_table
    from rotorcue.omct.run import omct_excitations

    expected = {
        "yaw": ({"yaw"}, False),
        "heave": ({"heave"}, False),
        "surge": ({"surge"}, True),
        "sway": ({"sway"}, True),
        "pitch": ({"pitch", "surge"}, True),
        "roll": ({"roll", "sway"}, False),
    }
    table = load_signal_table()
    rng = np.random.default_rng(34)
    for structure in STRUCTURES:
        root = _random_setting(rng, structure)
        base = root.with_overrides({"tilt.rate_limit": 3.0})  # each changed setting below from root too:
        # with_overrides carries the rate limit through deg/s, which may move its last bit once.
        excitations = omct_excitations(base, table, sorted(table.tests))
        for excitation in excitations:
            driven = tuple(n for n, row in zip(INPUTS, np.asarray(excitation.drive)) if row.any())
            read = set(_probe_outputs(excitation.probes)) | set(POSE)
            axes, tilted = drive_dependence(structure, driven, tuple(n for n in OUTPUTS if n in read))
            assert (set(axes), tilted) == expected[excitation.name], (structure, excitation.name)
            others = {f"{a}.{k}": v * 1.37 + 0.01 for a in base.axes if a not in axes for k, v in base.axes[a].items()}
            own = sorted(axes)[0]
            changed = [root.with_overrides({"tilt.rate_limit": 3.0, **others})]
            changed.append(root.with_overrides({"tilt.rate_limit": 3.0, f"{own}.gain": 0.37}))
            reference, moved, kept = (analytic_many([s], [excitation])[0] for s in [base, *changed[::-1]])
            for label in reference.values:
                np.testing.assert_array_equal(kept.values[label], reference.values[label])
                assert np.any(moved.values[label] != reference.values[label])
            np.testing.assert_array_equal(kept.pose, reference.pose)


def test_settings_alike_in_what_a_drive_reads_are_evaluated_once_to_the_bit(monkeypatch):
    """A batch whose settings repeat each drive's axes (a sweep over the surge channel and the rate
    limit, both wirings, a few rate limited, one sway gain -0.0 beside 0.0) gives the same bits,
    gain, phase, flags and predicted stroke, with the distinct settings evaluated once each and
    with every setting evaluated (the cut turned off); the yaw drive is evaluated for two settings
    (one per wiring), and the -0.0 gain is not taken for the 0.0 one."""
    from rotorcue.cueing.hexapod import load_geometry
    from rotorcue.cueing.linear import WashoutBatch
    from rotorcue.omct import core
    from rotorcue.omct.definitions import load_signal_table
    from rotorcue.omct.run import analytic_batch, omct_excitations

    rng = np.random.default_rng(35)
    bases = [_random_setting(rng, structure) for structure in STRUCTURES]
    settings = [
        bases[k % 2].with_overrides(
            {"surge.omega_n": rng.choice([0.4, 0.9, 1.6]), "surge.gain": rng.uniform(0.3, 1.0), "tilt.rate_limit": r}
        )
        for k, r in enumerate(rng.choice([2.0, 50.0], size=120))
    ]
    settings += [bases[0].with_overrides({"sway.gain": g}) for g in (0.0, -0.0, 0.0)]
    geometry = load_geometry()
    cut = analytic_batch(settings, geometry=geometry, chunk=len(settings))
    batch = WashoutBatch(settings)
    yaw = next(e for e in omct_excitations(settings[0], load_signal_table(), [5]) if e.name == "yaw")
    part, first, _ = core._distinct(batch, yaw)
    assert len(part) == 2
    sway = next(e for e in omct_excitations(settings[0], load_signal_table(), [8]) if e.name == "sway")
    _, first, inverse = core._distinct(batch, sway)
    assert inverse[-3] == inverse[-1] != inverse[-2]
    monkeypatch.setattr(core, "_distinct", lambda settings, excitation: (settings, None, None))
    every = analytic_batch(settings, geometry=geometry, chunk=len(settings))
    assert cut.rate_limited.any() and not cut.rate_limited.all()
    for key in ("gain", "phase_deg", "rate_limited", "actuator_min_m", "actuator_max_m"):
        np.testing.assert_array_equal(getattr(cut, key), getattr(every, key))
