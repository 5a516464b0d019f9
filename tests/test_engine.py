"""The fast engine against python-control's input_output_response and the analytic response."""

import control as ct
import numpy as np
import pytest

from rotorcue.cueing.engine import WashoutEngine
from rotorcue.cueing.parameters import load_washout
from rotorcue.cueing.rate_limiter import rate_limit
from rotorcue.cueing.washout import INPUTS, OUTPUTS, build_washout, linear_frequency_response
from rotorcue.errors import RotorcueError
from rotorcue.signals import record_length, single_bin_dft

OMEGA = [0.1, 0.158, 0.251, 0.398, 0.631, 1.0, 1.585, 2.512, 3.981, 6.31, 10.0, 15.849]


@pytest.fixture(scope="module")
def paper():
    return load_washout()


@pytest.mark.slow  # python-control's input_output_response as the reference: about 6 s each
@pytest.mark.parametrize("structure", ["reid-nahon", "uncompensated"])
def test_engine_matches_input_output_response_with_rate_limiter_active(paper, structure):
    """10 s, all six inputs, tilt demand ~1.4x the rate limit: every output within 1e-3 of its amplitude,
    for both washout structures (each implementation's one switch held together).

    Reference: the continuous interconnection integrated by solve_ivp (BDF, rtol 1e-7, atol 1e-9).
    Its limiter tracks with tau = 1 ms, the engine's is per sample; the measured gap (8.2e-4 of the
    amplitude at most over 10 s, 7.2e-4 over 20 s, independent of dt) is that tau. The 1 ms limiter
    makes the reference stiff, hence the implicit BDF: explicit RK45 gives the same outputs to
    1.5e-5 of the amplitude in 5x the time (31 s against 5.7 s here), LSODA takes 68 s. 10 s is as
    long as the assertion needs (the limiter is active, every output past its first extremum).
    """
    paper = paper.with_overrides({"structure": structure})
    dt = 0.01
    t = np.arange(0, 10 + dt / 2, dt)
    ramp = np.minimum(t / 2, 1.0) ** 2  # start from rest, as both assume
    inputs = {
        "specific_force_x": 2.0 * np.sin(0.5 * t) * ramp,
        "specific_force_y": 1.0 * np.sin(0.7 * t) * ramp,
        "specific_force_z": -paper.gravity + np.sin(2 * t) * ramp,
        "roll_acceleration": 0.1 * np.sin(1.3 * t) * ramp,
        "pitch_acceleration": 0.1 * np.sin(1.7 * t) * ramp,
        "yaw_acceleration": 0.05 * np.sin(t) * ramp,
    }
    fast = WashoutEngine(paper, dt).run(inputs)
    assert bool(fast["rate_limited"])
    reference = ct.input_output_response(
        build_washout(paper),
        t,
        np.array([inputs[n] for n in INPUTS]),
        solve_ivp_method="BDF",
        solve_ivp_kwargs={"rtol": 1e-7, "atol": 1e-9},
    )
    for i, name in enumerate(OUTPUTS):
        ref = reference.outputs[i]
        amplitude = np.max(np.abs(ref - ref[0]))
        assert np.max(np.abs(fast[name] - ref)) < 1e-3 * amplitude, name


@pytest.mark.parametrize(
    "test, input_, output",
    [
        ("surge", "specific_force_x", "simulator_specific_force_x"),
        ("pitch", "pitch_acceleration", "simulator_pitch"),
        ("heave", "specific_force_z", "simulator_specific_force_z"),
    ],
)
def test_engine_single_frequency_equals_analytic(paper, test, input_, output):
    """Rate limiter bypassed: gain within 0.2 % and phase within 0.2 deg at all 12 OMCT frequencies
    (200 Hz, single DFT bin of output over input).

    Reference record lengths (eq. 4-1/4-2). The translational amplitude is 0.1 m/s^2: the
    analytic model is small-angle on purpose, and at 1 m/s^2 the cubic terms of asin and
    the frame rotations move test 6's dip by 0.3 % (the OMCT compares at full amplitude)."""
    dt = 0.005
    engine = WashoutEngine(paper, dt, rate_limiter=False)
    analytic = linear_frequency_response(paper, output, input_, OMEGA)
    for k, omega in enumerate(OMEGA):
        duration, discard = record_length(omega)
        t = np.arange(0, duration, dt)
        amplitude = 0.1 if test != "pitch" else np.radians(min(omega, 10.0))
        u = amplitude * np.sin(omega * t)
        signal = {input_: u + (-paper.gravity if input_ == "specific_force_z" else 0.0)}
        y = engine.run(signal)[output]
        measured = single_bin_dft(t, y, omega, discard) / single_bin_dft(t, u, omega, discard)
        assert abs(measured) == pytest.approx(abs(analytic[k]), rel=2e-3), omega
        assert abs(np.degrees(np.angle(measured / analytic[k]))) < 0.2, omega


def test_batch_equals_single_runs(paper):
    dt = 0.01
    t = np.arange(0, 30, dt)
    batch = np.stack([3.0 * np.sin(0.4 * t), 0.5 * np.sin(2.0 * t)])
    together = WashoutEngine(paper, dt).run({"specific_force_x": batch})
    for row in range(2):
        alone = WashoutEngine(paper, dt).run({"specific_force_x": batch[row]})
        np.testing.assert_array_equal(together["simulator_specific_force_x"][row], alone["simulator_specific_force_x"])
    assert together["rate_limited"].tolist() == [True, False]


def test_parameter_sets_change_only_their_channel(paper):
    """Two surge break frequencies: surge output differs, the pitch-only response does not."""
    from rotorcue.cueing.engine import run_parameter_sets

    t = np.arange(0, 20, 0.01)
    inputs = {"specific_force_x": 0.5 * np.sin(0.7 * t), "pitch_acceleration": 0.05 * np.sin(2 * t)}
    low, high = run_parameter_sets([paper.with_overrides({"surge.omega_n": w}) for w in (0.5, 2.0)], 0.01, inputs)
    assert np.max(np.abs(low["simulator_x"] - high["simulator_x"])) > 0.05
    np.testing.assert_array_equal(low["tilt_pitch"], high["tilt_pitch"])


def test_pilot_offset_by_hand(paper):
    """Pilot 1 m above the centroid, r = (0, 0, -1): a nose-up pitch acceleration alpha moves the
    head aft, alpha x r = (-alpha, 0, 0); the pitch rate adds the centripetal
    omega x (omega x r) = (0, 0, q^2), towards the axis (down)."""
    dt = 0.005
    t = np.arange(0, 30, dt)
    omega, amplitude = 1.5, np.radians(5.0)
    inputs = {"pitch_acceleration": amplitude * np.sin(omega * t)}
    centre = WashoutEngine(paper, dt).run(inputs)
    eye = WashoutEngine(paper, dt, pilot_offset=(0.0, 0.0, -1.0)).run(inputs)
    # Steady state from the analytic pitch response: theta = Im(H A e^{jwt}), q = theta', alpha = -w^2 theta.
    h = linear_frequency_response(paper, "simulator_pitch", "pitch_acceleration", [omega])[0]
    phasor = h * amplitude * np.exp(1j * omega * t)
    q, alpha = np.imag(1j * omega * phasor), np.imag(-(omega**2) * phasor)
    steady = (t > 15) & (t < 29.9)
    scale = np.max(np.abs(alpha))
    np.testing.assert_allclose(
        (eye["simulator_specific_force_x"] - centre["simulator_specific_force_x"])[steady],
        -alpha[steady],
        atol=1e-3 * scale,
    )
    np.testing.assert_allclose(
        (eye["simulator_specific_force_z"] - centre["simulator_specific_force_z"])[steady],
        q[steady] ** 2,
        atol=1e-3 * np.max(q**2),
    )


def test_rate_limiter_by_hand():
    """Step of 1 with 0.25 per sample: 0.25, 0.5, 0.75, 1, then follows; a reversal ramps back."""
    y, active = rate_limit(np.array([0, 1, 1, 1, 1, 1, 0.9, -1, -1]), 0.25, initial=0.0)
    np.testing.assert_allclose(y, [0, 0.25, 0.5, 0.75, 1, 1, 0.9, 0.65, 0.4])
    assert active
    smooth = np.sin(np.linspace(0, 1, 50))
    assert rate_limit(smooth, 1.0)[0].tolist() == smooth.tolist()


def test_engine_rejects_slow_sampling_and_huge_tilt(paper):
    with pytest.raises(RotorcueError, match="dt = 0.02"):
        WashoutEngine(paper, 0.02)
    with pytest.raises(RotorcueError, match="below 1 g"):
        WashoutEngine(paper, 0.01).run({"specific_force_x": np.full(3000, 20.0)})


def test_a_trace_that_starts_in_trim_starts_without_a_transient():
    """The 6-DOF hover in still air, cued as ``fly`` cues it (the default start): its trim has
    f_x = 0.72 and f_y = 0.52 m/s^2 (4.2 deg nose up, 3 deg roll), cued as 0.51 and 0.31. Settled for the first
    sample, the simulator's specific forces over the first 2 s stay within 0.05 m/s^2 (here 1e-6)
    of the washout's steady output for the first sample's inputs, found by a second method: 300 s
    of those inputs held, from rest; and that steady output is the closed form of held forces
    through the uncompensated tilt: the high-passes pass nothing, so the cab feels the rest force
    (0, 0, -g) rotated by the tilts theta_0 = asin(K_x f_x0 / g), phi_0 = -asin(K_y f_y0 / g)
    (3-2-1 Euler): f_x = g sin(theta_0) = K_x f_x0 and f_y = -g cos(theta_0) sin(phi_0)
    = K_y f_y0 cos(theta_0). Started at rest (``initial="rest"``), the old transient shows (more
    than 0.1 m/s^2)."""
    import rotorcue as rc
    from rotorcue.cueing.hexapod import load_geometry
    from rotorcue.cueing.motion import simulate_motion

    trace = rc.fly("hover", model=rc.helicopter("lynx-6dof"), turbulence=False)
    inputs = {k: trace[k] for k in INPUTS}
    time, washout, geometry = trace["t"], load_washout(), load_geometry()
    first = time <= 2.0
    held = np.arange(0.0, 300.0, 0.01)
    settled, _ = simulate_motion(
        washout, geometry, held, {k: np.full(held.shape, v[0]) for k, v in inputs.items()}, initial="rest"
    )
    at_rest, _ = simulate_motion(washout, geometry, time, inputs, initial="rest")
    gain = {
        c: washout.axes[axis]["gain"] * inputs[f"specific_force_{c}"][0] for c, axis in zip("xy", ("surge", "sway"))
    }
    closed = {"x": gain["x"], "y": gain["y"] * np.sqrt(1 - (gain["x"] / washout.gravity) ** 2)}
    for c in "xy":
        name = f"simulator_specific_force_{c}"
        target = settled[name][-1]
        assert abs(target) > 0.25
        assert target == pytest.approx(closed[c], rel=1e-6)
        assert np.max(np.abs(trace[name][first] - target)) < 0.05
        assert np.max(np.abs(at_rest[name][first] - target)) > 0.1
    assert washout.structure == "uncompensated"
    assert np.max(np.abs(trace["simulator_x"][first])) < 1e-3  # the platform starts at neutral


def test_the_settled_start_is_the_interconnections_settled_state():
    """python-control's nonlinear interconnection started from its own settled state for the first
    input (300 s of its specific forces held, :func:`settled_state`) against the engine's settled
    start: a held f_x = 1 and f_y = -0.5 m/s^2 with a small surge sine on top, and a pitch
    acceleration 0.05 cos(0.7 t) whose first sample a settled start does not hold (a trim has no
    angular acceleration), 8 s (most of the sine's period);
    the specific forces, the attitude and the positions agree to 2e-3 (the interconnection's 1 ms
    limiter tracking; measured 8.5e-4, by BDF as by LSODA)."""
    import control as ct

    from rotorcue.cueing.engine import WashoutEngine
    from rotorcue.cueing.washout import build_washout, settled_state

    washout = load_washout()
    time = np.arange(0.0, 8.0, 0.01)
    inputs = {
        "specific_force_x": 1.0 + 0.05 * np.sin(0.7 * time),
        "specific_force_y": np.full(time.shape, -0.5),
        "specific_force_z": np.full(time.shape, -washout.gravity),
        "pitch_acceleration": 0.05 * np.cos(0.7 * time),
    }
    engine = WashoutEngine(washout, 0.01, initial="steady").run(inputs)
    system = build_washout(washout)
    u = np.array([inputs.get(n, np.zeros(time.shape)) for n in INPUTS])
    x0 = settled_state(system, u[:, 0])
    reference = ct.input_output_response(
        system, time, u, X0=x0, solve_ivp_method="BDF", solve_ivp_kwargs={"rtol": 1e-6, "atol": 1e-8}
    )
    out = dict(zip(system.output_labels, reference.outputs))
    for name in OUTPUTS:
        np.testing.assert_allclose(engine[name], out[name], atol=2e-3, err_msg=name)


def test_outputs_equal_the_engine_before_its_speed_work():
    """Issue #26's rule, outputs unchanged: the engine, the stroke-limited motion and the
    time-domain OMCT of both structures against what main produced at 08fd06c (before the engine's
    passes were cut: optional angular accelerations, sums without unit factors, cached filter
    polynomials, one DFT window per frequency, inputs at rest held as floats). With the numpy and
    scipy that made the file (2.4.6, 1.17.1) every value is equal to the last bit; with others the
    round-off differs, so the bounds are what round-off can reach: the engine's outputs (every 50th
    sample) within 1e-12; the stroke-limited motion within 1e-9 (its clipping correction is a second
    difference of positions, 1/dt^2 = 1e4 times their round-off; measured 8.6e-11 with numpy 2.5.5);
    the OMCT's responses H = gain exp(j phase) within 1e-9 of |H| plus 1e-10 (with numpy 2.5.5:
    4.6e-11 of |H| on test 2's largest gain, and the heave test's smallest, 3.6e-4 at 0.1 rad/s,
    the fundamental of a signal 3e4 times larger, -g, moved 6.6e-6 deg in phase, |dH| = 4e-11).
    Without the angular accelerations the other outputs are the same arrays."""
    import json
    from pathlib import Path

    from rotorcue.cueing.hexapod import load_geometry
    from rotorcue.cueing.motion import simulate_motion
    from rotorcue.cueing.parameters import STRUCTURES
    from rotorcue.omct.run import run_omct

    reference = json.loads((Path(__file__).parent / "data" / "engine_outputs_08fd06c.json").read_text())
    t = np.arange(2000) * 0.01
    inputs = {
        "specific_force_x": 3 * np.sin(0.7 * t),
        "specific_force_y": 2 * np.sin(0.23 * t) ** 3,
        "specific_force_z": -9.81 + np.sin(2 * t),
        "roll_acceleration": 0.3 * np.sin(1.3 * t),
        "pitch_acceleration": 0.2 * np.cos(3.1 * t),
        "yaw_acceleration": 0.1 * np.cos(0.4 * t),
    }
    for structure in STRUCTURES:
        expected = reference["structures"][structure]
        washout = load_washout("srs_reference", structure=structure)
        engine = WashoutEngine(washout, 0.01, pilot_offset=(0.3, -0.2, 1.0))
        out = engine.run(inputs)
        assert bool(out["rate_limited"]) == expected["engine_rate_limited"]
        assert set(out) - {"rate_limited"} == set(expected["engine_every_50th"])
        for name, values in expected["engine_every_50th"].items():
            np.testing.assert_allclose(out[name][::50], values, rtol=1e-12, atol=1e-12, err_msg=name)
        lean = engine.run(inputs, angular_accelerations=False)
        assert not any(name.endswith("_acceleration") and name.startswith("simulator_") for name in lean)
        for name, values in lean.items():
            np.testing.assert_array_equal(values, out[name], err_msg=name)
        motion, _ = simulate_motion(washout, load_geometry(), t, inputs, stroke_limit=True)
        for name, values in expected["stroke_limited_every_50th"].items():
            np.testing.assert_allclose(np.asarray(motion[name], float)[::50], values, rtol=0, atol=1e-9, err_msg=name)
        rows = run_omct(washout, method="time")
        reference_rows = np.array(expected["omct_time"])
        assert [(r["test"], r["omega_rad_s"]) for r in rows] == [tuple(row[:2]) for row in reference_rows]
        response = np.array([r["gain"] * np.exp(1j * np.radians(r["phase_deg"])) for r in rows])
        np.testing.assert_allclose(
            response, reference_rows[:, 2] * np.exp(1j * np.radians(reference_rows[:, 3])), rtol=1e-9, atol=1e-10
        )
        # The branch of every phase as well (the responses above do not see a 360 deg shift).
        np.testing.assert_allclose([r["phase_deg"] for r in rows], reference_rows[:, 3], rtol=0, atol=1e-4)
        stroke = [[r["actuator_min_m"], r["actuator_max_m"]] for r in rows]
        np.testing.assert_allclose(stroke, reference_rows[:, 4:], rtol=0, atol=1e-12)


def test_an_input_left_out_is_an_input_at_rest(paper):
    """An input left out is carried through the flow as a held float (a channel at rest stays at
    rest, computed once); given as explicit zero records it goes the array way. Both give the same
    outputs to the last bit, with and without the rate limiter acting (a pitch drive alone, then
    surge and yaw)."""
    t = np.arange(3000) * 0.01
    for drive in (
        {"pitch_acceleration": 0.4 * np.sin(1.1 * t)},
        {"specific_force_x": 3.0 * np.sin(0.6 * t), "yaw_acceleration": 0.2 * np.cos(0.9 * t)},
    ):
        engine = WashoutEngine(paper, 0.01)
        left_out = engine.run(drive)
        zeros = {name: np.zeros_like(t) for name in INPUTS if name not in drive}
        zeros["specific_force_z"] = np.full_like(t, -paper.gravity)
        given = engine.run({**zeros, **drive})
        assert set(left_out) == set(given)
        for name in given:
            np.testing.assert_array_equal(left_out[name], given[name], err_msg=name)
            assert np.shape(left_out[name]) == np.shape(given[name]), name


def test_the_speed_options_refuse_what_they_cannot_use(paper):
    """``angular_accelerations`` is a bool (1, "no", None refused, naming it); a DFT window made
    for another frequency, start or record length is refused, naming ``window``; the window of
    the same record gives the amplitude computed without it, A exp(j (phi - pi/2)) for
    A sin(omega t + phi) over whole periods (here A = 2, phi = 0.3)."""
    from rotorcue.signals import analysis_window

    t = np.arange(2000) * 0.01
    for bad in (1, "no", None):
        with pytest.raises(ValueError, match="angular_accelerations"):
            WashoutEngine(paper, 0.01).run({"pitch_acceleration": np.sin(t)}, angular_accelerations=bad)
    x = 2.0 * np.sin(np.pi * t + 0.3)
    window = analysis_window(t, np.pi, 2.0)
    expected = 2.0 * np.exp(1j * (0.3 - np.pi / 2))
    assert abs(single_bin_dft(t, x, np.pi, 2.0, window) - expected) < 1e-9
    assert single_bin_dft(t, x, np.pi, 2.0, window) == single_bin_dft(t, x, np.pi, 2.0)
    for other in (analysis_window(t, 2.0, 2.0), analysis_window(t, np.pi, 1.0), analysis_window(t[:1500], np.pi, 2.0)):
        with pytest.raises(ValueError, match="window"):
            single_bin_dft(t, x, np.pi, 2.0, other)
