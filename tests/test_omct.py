"""OMCT against closed forms, variants, describing function vs time domain, sweeps, criteria."""

import json
import math
from dataclasses import replace

import numpy as np
import pytest

from rotorcue.cli import main
from rotorcue.cueing.hexapod import actuator_lengths, load_geometry
from rotorcue.cueing.motion import simulate_motion
from rotorcue.cueing.parameters import load_washout
from rotorcue.cueing.rate_limiter import rate_limit
from rotorcue.errors import RotorcueError
from rotorcue.omct.analytic import analytic_curve, axis_excitation
from rotorcue.omct.core import analytic, predicted_stroke
from rotorcue.omct.definitions import load_signal_table, record, time_inputs
from rotorcue.omct.describing import FULLY_LIMITED_RHO, rate_limiter_df
from rotorcue.omct.run import run_omct
from rotorcue.omct.sweep import run_sweep

G = 9.81


@pytest.fixture(scope="module")
def paper():
    return load_washout()


@pytest.fixture(scope="module")
def table():
    return load_signal_table()


def test_the_default_signal_table_is_read_once_and_read_only(tmp_path):
    """Every ``table=None`` shares one default table (the file read once), whose arrays refuse
    writes; a file named is read anew, its arrays the caller's. The 12 ICAO frequencies, five a
    decade: 10^(k/5 - 1) rad/s to the table's three decimals, 0.1 to 15.849."""
    from rotorcue.config import default_path

    shared = load_signal_table()
    assert load_signal_table() is shared
    assert shared.frequencies.size == 12
    np.testing.assert_allclose(shared.frequencies, 10.0 ** (np.arange(12) / 5 - 1), rtol=0, atol=5e-4)
    with pytest.raises(ValueError, match="read-only"):
        shared.frequencies[0] = 1.0
    path = tmp_path / "omct.toml"
    path.write_text(default_path("omct_icao.toml").read_text())
    own = load_signal_table(path)
    assert own is not shared and np.array_equal(own.frequencies, shared.frequencies)
    own.rotational_amplitude[0] = 0.0  # the caller's own arrays
    assert shared.rotational_amplitude[0] > 0


def hp2(s, wn, z):
    return s**2 / (s**2 + 2 * z * wn * s + wn**2)


def lp2(s, w, z):
    return w**2 / (s**2 + 2 * z * w * s + w**2)


def closed_form(test, omega, structure="reid-nahon"):
    """The paper washout (Table 2: pitch K 0.7, wn 0.8; surge K 0.7, wn 1, wLP 2; heave K 0.5,
    wn 2.5, wb 0.2; all zeta 1), small angles, rate limiter inactive, s = j omega.

    Test 1, f_x = g sin(theta_ac) ~ g theta_ac: the pitch channel gives K_q HP_q theta_ac, the
      tilt gives asin(LP K_x g theta_ac / g) ~ K_x LP theta_ac, so theta_sim / theta_ac =
      K_q HP_q + K_x LP (and the acceleration ratio equals the angle ratio). Both structures.
    Test 2, a_x = f_sim,x - g theta_sim = a_sim,x (linear), theta_ac = q_dot / s^2:
      reid-nahon: a_I,x = K_x f_x - g theta_sim = g theta_ac [K_x (1 - LP) - K_q HP_q];
      uncompensated: a_I,x = K_x f_x - g theta_rot = g theta_ac (K_x - K_q HP_q);
      a_x / q_dot = HP_x a_I,x / (theta_ac s^2).
    Test 6: tilt theta = K_x LP f / g; the pilot feels a_sim + g theta:
      reid-nahon: the translational channel sees K_x f - g theta = K_x f (1 - LP) and
      high-passes it, K_x [HP_x (1 - LP) + LP]; uncompensated: it sees K_x f, K_x (HP_x + LP).
    Test 7: simulator pitch angle per unit f_x: K_x LP / g. Both structures.
    Test 10: K_z HP_z s / (s + w_b). Both structures.
    """
    s = 1j * np.asarray(omega)
    hp_x, lp, hp_q = hp2(s, 1.0, 1.0), lp2(s, 2.0, 1.0), hp2(s, 0.8, 1.0)
    tilt_seen = (1 - lp) if structure == "reid-nahon" else 1.0  # what is left of K_x f after -g theta_T
    if test == 1:
        return 0.7 * hp_q + 0.7 * lp
    if test == 2:
        return G * hp_x * (0.7 * tilt_seen - 0.7 * hp_q) / s**2
    if test == 6:
        return 0.7 * (hp_x * tilt_seen + lp)
    if test == 7:
        return 0.7 * lp / G
    return 0.5 * hp2(s, 2.5, 1.0) * s / (s + 0.2)


def _rows(rows, test, method):
    return [r for r in rows if r["test"] == test and r["method"] == method]


@pytest.mark.parametrize("structure", ["reid-nahon", "uncompensated"])
@pytest.mark.parametrize("test", [1, 2, 6, 7, 10])
def test_closed_forms_analytic_and_time(paper, table, test, structure):
    """Analytic to 1e-9, time domain to 0.5 % / 0.5 deg. Test 2 nearly cancels at high frequency
    (|H2| ~ 0.003 at 15.8 rad/s), so its time run settles 30 s and samples at 400 Hz: with the
    table's 10 s / 100 Hz the start transient and the sampling part it by 0.9 % / 2.7 deg. Its
    amplitude is a tenth of the table's: at 0.1 rad/s the table's 0.1 deg/s^2 is a 10 deg pitch
    attitude, whose sin(theta) - theta terms move the uncompensated test 2 by 1 %."""
    unlimited = paper.with_overrides({"tilt.rate_limit": 1e4, "structure": structure})
    options = {"table": table}
    if test == 2:
        options = {"settle_time": 30.0, "table": replace(table, sample_rate=400.0), "amplitude_scale": 0.1}
    rows = run_omct(unlimited, tests=[test], method="both", **options)
    expected = closed_form(test, table.frequencies, structure)
    analytic, time = _rows(rows, test, "analytic"), _rows(rows, test, "time")
    for r, h in zip(analytic, expected):
        assert r["gain"] == pytest.approx(abs(h), rel=1e-9)
        assert math.cos(math.radians(r["phase_deg"]) - np.angle(h)) == pytest.approx(1.0, abs=1e-12)
        assert not r["rate_limited"]
    for r, h in zip(time, expected):
        assert r["gain"] == pytest.approx(abs(h), rel=5e-3), r["omega_rad_s"]
        error = (r["phase_deg"] - np.degrees(np.angle(h)) + 180) % 360 - 180
        assert abs(error) < 0.5, r["omega_rad_s"]


def test_test1_surge_variants(paper, table):
    test1 = table.tests[1]
    gravity = analytic_curve(paper, test1, [1e-3, 0.1])
    zero = analytic_curve(paper, test1, table.frequencies, variant="zero")
    inverted = analytic_curve(paper, test1, [0.1], variant="inverted")
    assert abs(gravity[0]) == pytest.approx(paper.axes["surge"]["gain"], rel=1e-3)  # tends to K_x
    np.testing.assert_allclose(zero, 0.7 * hp2(1j * table.frequencies, 0.8, 1.0), rtol=1e-9)
    turn = np.degrees(np.angle(inverted[0] / gravity[1]))
    assert abs(abs(turn) - 180) < 15


def test_describing_function_regimes_against_sampled_limiter():
    """N from the exact piecewise waveform vs the fundamental of a finely sampled limiter,
    both regimes; and the fully limited closed form |N| = 4 rho / pi."""
    dt = 1e-4
    t = np.arange(0, 40 * np.pi, dt)
    settled = t > 20 * np.pi
    for rho in (0.95, 0.7, FULLY_LIMITED_RHO + 1e-3, 0.3):
        y, _ = rate_limit(np.sin(t), rho * dt)
        fundamental = 2 * np.mean(y[settled] * np.exp(-1j * t[settled])) * 1j
        assert rate_limiter_df(1.0, 1.0, rho) == pytest.approx(fundamental, abs=2e-5)
    assert abs(rate_limiter_df(2.0, 1.5, 0.3 * 3.0)) == pytest.approx(4 * 0.3 / math.pi, rel=1e-12)
    assert rate_limiter_df(1.0, 1.0, 1.0) == 1.0


def _partly_limited_reference(rho):
    """N by brentq for the rejoin and quad for the first Fourier coefficient (unit amplitude)."""
    from scipy.integrate import quad
    from scipy.optimize import brentq

    depart = -math.acos(rho)
    rejoin = brentq(lambda p: math.sin(p) - math.sin(depart) - rho * (p - depart), 0.0, math.pi + depart, xtol=1e-15)

    def y(p):  # one period from phi_d, output in units of a
        p = (p - depart) % (2 * math.pi) + depart
        if p < rejoin:
            return math.sin(depart) + rho * (p - depart)
        if p < math.pi + depart:
            return math.sin(p)
        if p < math.pi + rejoin:
            return -math.sin(depart) - rho * (p - math.pi - depart)
        return math.sin(p)

    points = [rejoin, math.pi + depart, math.pi + rejoin]
    b1 = quad(lambda p: y(p) * math.sin(p), depart, depart + 2 * math.pi, points=points, epsabs=1e-13)[0]
    a1 = quad(lambda p: y(p) * math.cos(p), depart, depart + 2 * math.pi, points=points, epsabs=1e-13)[0]
    return complex(b1, a1) / math.pi


def test_describing_function_vectorised_against_a_root_finder():
    """The vectorised bisection for the rejoin angle against scipy's brentq on the same
    equation, sin phi_m = sin phi_d + rho (phi_m - phi_d), phi_d = -acos(rho), with the first
    Fourier coefficient integrated numerically (quad); and continuity where the two regimes
    meet (rho = 2 / sqrt(4 + pi^2), the rejoin at the half-period)."""
    rhos = np.linspace(FULLY_LIMITED_RHO + 1e-6, 1 - 1e-6, 40)
    vector = rate_limiter_df(1.0 / rhos, 1.0, 1.0)  # a = 1 / rho, omega = R = 1
    for rho, n in zip(rhos, vector):
        assert n == pytest.approx(_partly_limited_reference(rho), abs=1e-10)
        assert rate_limiter_df(1.0 / rho, 1.0, 1.0) == n
    edge = [rate_limiter_df(1.0, 1.0, FULLY_LIMITED_RHO * (1 + e)) for e in (-1e-9, 1e-9)]
    assert edge[0] == pytest.approx(edge[1], abs=1e-6)


def test_newtons_rejoin_gives_the_bisections_describing_function():
    """The batch's rejoin by Newton's method against the one-call path's bisection: over 20,000
    values of rho across the partly limited range, and within 1e-15 of both its ends (near rho = 1
    the rejoin is a near-double root, the slowest case), the describing functions agree to 2e-15
    relative (N does not move to first order with the rejoin: the ramp meets the sine there), and
    both meet brentq's and quad's reference. By hand at the fully limited edge, rho = 2 /
    sqrt(4 + pi^2): the rejoin is the half-period, pi + phi_d. A bad method is refused by name."""
    from rotorcue.errors import RotorcueError
    from rotorcue.omct.describing import _rejoin, _rejoin_newton

    rng = np.random.default_rng(4)
    rhos = np.concatenate(
        [
            rng.uniform(FULLY_LIMITED_RHO, 1.0, 20_000),
            1.0 - np.logspace(-15, -2, 60),
            FULLY_LIMITED_RHO * (1.0 + np.logspace(-15, -2, 60)),
        ]
    )
    amplitude = 1.0 / rhos  # omega = R = 1
    newton = rate_limiter_df(amplitude, 1.0, 1.0, rejoin="newton")
    bisection = rate_limiter_df(amplitude, 1.0, 1.0)
    assert np.max(np.abs(newton - bisection) / np.abs(bisection)) < 2e-15
    for rho, n in zip(rhos[:5], newton[:5]):
        assert n == pytest.approx(_partly_limited_reference(rho), abs=1e-10)
    edge = np.array([FULLY_LIMITED_RHO])
    depart = -np.arccos(edge)
    assert _rejoin_newton(edge, depart)[0] == pytest.approx(math.pi + depart[0], abs=1e-12)
    # Outside the partly limited range (rho = 0.3: f(pi + phi_d) > 0, so Newton's first step leaves
    # the bracket) the element goes to the bisection: its answer to the bit.
    off = np.array([0.3, 0.9])
    np.testing.assert_array_equal(_rejoin_newton(off, -np.arccos(off))[:1], _rejoin(off[:1], -np.arccos(off[:1])))
    # The doubles just below 1: finite, and N within 1e-15 of 1.
    top = 1.0 - np.arange(1, 6) * 2.0**-53
    assert np.all(np.abs(rate_limiter_df(1.0 / top, 1.0, 1.0, rejoin="newton") - 1.0) < 1e-15)
    for bad in ("brent", None, 1):
        with pytest.raises(RotorcueError, match="rejoin"):
            rate_limiter_df(2.0, 1.0, 1.0, rejoin=bad)


@pytest.mark.parametrize("structure", ["reid-nahon", "uncompensated"])
@pytest.mark.parametrize("amplitude", [0.5, 1.0, 1.5, 2.0])
def test_describing_function_predicts_test6_with_limiter(paper, table, amplitude, structure):
    rows = run_omct(
        paper.with_overrides({"structure": structure}), tests=[6], method="both", amplitude_scale=amplitude, table=table
    )
    a = [r for r in _rows(rows, 6, "analytic") if r["omega_rad_s"] == 1.0][0]
    t = [r for r in _rows(rows, 6, "time") if r["omega_rad_s"] == 1.0][0]
    assert t["gain"] == pytest.approx(a["gain"], rel=0.02)
    assert abs(t["phase_deg"] - a["phase_deg"]) < 2.0
    assert a["rate_limited"] == t["rate_limited"] == (amplitude >= 1.0)


def test_constant_spectrum_sweep_by_hand(paper, table):
    """Reference App. H drives each test at one constant amplitude at every frequency. Test 10
    (heave: no tilt, no limiter) is the closed form at any amplitude, and test 1 is too while the
    limiter is idle (0.1 deg/s^2). The largest pitch amplitude: test 1 tilts the cab by
    K_x |LP| g theta / g with theta = A / omega^2 (small angles), |LP| = omega_lp^2 /
    (omega^2 + omega_lp^2) for zeta 1, so A_max = min_k omega_k^2 (omega_k^2 + omega_lp^2) /
    (K_x omega_lp^2): 0.01432 rad/s^2 = 0.8206 deg/s^2 at 0.1 rad/s; a surge drive's is
    g / (K_x max |LP|) = 14.05 m/s^2."""
    from rotorcue.omct.amplitude import constant_spectrum_sweep

    w = table.frequencies
    rows, limit = constant_spectrum_sweep(paper, [10, 7], (0.1, 2.0), method="analytic", table=table)
    for amplitude in (0.1, 2.0):
        gains = [r["gain"] for r in rows if r["test"] == 10 and r["value"] == amplitude]
        np.testing.assert_allclose(gains, np.abs(closed_form(10, w)), rtol=1e-9)
    assert limit == pytest.approx(G / (0.7 * np.max(4 / (w**2 + 4))), rel=1e-9)
    rows, limit = constant_spectrum_sweep(paper, [1], (0.1,), method="analytic", table=table)
    np.testing.assert_allclose([r["gain"] for r in rows], np.abs(closed_form(1, w)), rtol=1e-9)
    assert math.radians(limit) == pytest.approx(np.min(w**2 * (w**2 + 4) / (0.7 * 4)), rel=1e-9)
    for tests, amplitudes, named in (
        ([], (1.0,), "tests"),
        ([11], (1.0,), "tests"),
        ([True], (1.0,), "tests"),
        ([1, 7], (1.0,), "tests"),
        ([1], (True,), "amplitudes"),
        ([1], (0.83,), "amplitudes"),
    ):
        with pytest.raises(ValueError, match=named):
            constant_spectrum_sweep(paper, tests, amplitudes, method="analytic", table=table)


def test_signal_table_is_the_references_table_4_1(table):
    """models/omct_icao.toml against the reference's Table 4-1 as printed (reports.omct): rows 3-12
    to the printed three decimals; rows 1 and 2 are its misprints (0.060, 0.150 for 0.1, 0.158)."""
    from rotorcue.reports.omct import TABLE_4_1_OMEGA, TABLE_4_1_ROTATIONAL

    np.testing.assert_allclose(table.frequencies[2:], TABLE_4_1_OMEGA[2:], atol=5e-4)
    np.testing.assert_allclose(np.degrees(table.rotational_amplitude[2:]), TABLE_4_1_ROTATIONAL[2:], atol=5e-4)
    np.testing.assert_allclose(table.frequencies[:2], 10 ** (np.arange(2) / 5) / 10, atol=5e-4)
    assert np.all(table.translational_amplitude == 1.0)


def test_test1_parts_are_the_two_channels(paper, table):
    """Reference App. D-1: test 1's pitch input alone is the pitch channel, K_q HP_q; its surge
    input alone (f_x = g theta_ac) the tilt, K_x LP; the coupled test their sum (closed_form)."""
    from rotorcue.omct.structures import test1_parts

    parts = test1_parts(paper, table)
    w = table.frequencies

    def as_complex(rows):
        return np.array([r["gain"] * np.exp(1j * np.radians(r["phase_deg"])) for r in rows])

    s = 1j * w
    np.testing.assert_allclose(as_complex(parts["pitch input only"]), 0.7 * hp2(s, 0.8, 1.0), rtol=1e-6)
    np.testing.assert_allclose(as_complex(parts["surge input only"]), 0.7 * lp2(s, 2.0, 1.0), rtol=1e-5, atol=1e-9)
    np.testing.assert_allclose(as_complex(parts["coupled (test 1)"]), closed_form(1, w), rtol=1e-6)


def test_test4_as_specific_force_is_the_acceleration_less_the_roll(paper, table):
    """Reference eq. D-8 measures test 4 as the specific force f_y; rotorcue's test 4 (as test 2)
    takes the acceleration without gravity, a_y = f_y + g sin(phi_sim) (small angles). The roll
    input's base signal is p_dot_ac, phi_ac = -p_dot_ac / omega^2, and test 3 is phi_sim / phi_ac,
    so f_y / p_dot_ac = a_y / p_dot_ac + g H_3 / omega^2, as complex numbers at every frequency."""

    def complex_rows(tab, test):
        rows = run_omct(paper, tests=[test], method="analytic", table=tab)
        return np.array([r["gain"] * np.exp(1j * np.radians(r["phase_deg"])) for r in rows])

    w = table.frequencies
    force = complex_rows(table.with_output(4, "specific_force_y", "(m/s^2)/(rad/s^2)"), 4)
    expected = complex_rows(table, 4) + G * complex_rows(table, 3) / w**2
    np.testing.assert_allclose(force, expected, rtol=1e-9)
    with pytest.raises(ValueError, match="output"):
        table.with_output(4, "sway", "-")
    for number in (11, True):
        with pytest.raises(ValueError, match="number"):
            table.with_output(number, "specific_force_y", "-")


def test_limiter_moves_test6_dip_left(paper, table):
    """Reference Fig. 7: with more amplitude the dip moves to lower frequency."""
    omega = np.logspace(-0.3, 0.5, 161)
    test6 = table.tests[6]
    dips = [omega[np.argmin(np.abs(analytic_curve(paper, test6, omega, amplitude=a)))] for a in (0.5, 1.5, 3.0)]
    assert dips[0] > dips[1] > dips[2]


def test_predicted_stroke_matches_time_domain_steady_state(paper, table):
    """Linear pose amplitudes through the inverse kinematics vs the steady-state actuator range:
    the excursions from neutral agree within 2 % (the nonlinear run adds second-order terms,
    e.g. the g (1 - cos theta) heave of the tilt)."""
    geometry = load_geometry()
    k = 3  # 0.398 rad/s, where surge asks most stroke
    omega = table.frequencies[k]
    unlimited = paper.with_overrides({"tilt.rate_limit": 1e4})
    excitation = axis_excitation("surge", [omega], [1.0], [], G)
    low, high = predicted_stroke(geometry, analytic([unlimited], excitation).pose[0, :, 0])
    time, discard = record(omega, table)
    inputs, _ = time_inputs("surge", 1.0, omega, time, G)
    out, _ = simulate_motion(unlimited, geometry, time, inputs)
    legs = np.column_stack([out[f"actuator_{i}"] for i in range(1, 7)])[time >= discard]
    neutral = actuator_lengths(geometry, np.zeros(6))[0]
    assert legs.min() - neutral == pytest.approx(low - neutral, rel=0.02)
    assert legs.max() - neutral == pytest.approx(high - neutral, rel=0.02)


def test_result_format_and_disagreement_flag(paper, table):
    rows = run_omct(paper, tests=[2, 7], method="both", table=table)
    keys = {
        "test",
        "method",
        "omega_rad_s",
        "gain",
        "phase_deg",
        "gain_unit",
        "rate_limited",
        "actuator_min_m",
        "actuator_max_m",
        "in_stroke",
        "methods_disagree",
    }
    assert all(keys <= set(r) for r in rows)
    assert {r["gain_unit"] for r in rows if r["test"] == 7} == {"rad/(m/s^2)"}
    # Test 2 at 15.8 rad/s is a 0.003 gain where the g sin(theta) terms matter: flagged, both rows.
    flagged = [r for r in rows if r["methods_disagree"]]
    assert {(r["test"], r["omega_rad_s"]) for r in flagged} >= {(2, 15.849)}
    assert {r["method"] for r in flagged} == {"analytic", "time"}


def test_a_batch_names_the_first_setting_whose_tilt_exceeds_one_g(paper, table):
    """The small-angle tilt command K LP f / g is linear in the surge gain K: at 0.9 of the
    largest amplitude scale the reference setting tilts at most 0.9 g, and the same setting
    with K doubled 1.8 g, beyond asin's range; the batch names that setting (index 1, of the
    first drive that needs it: pitch, whose f_x = g theta tilts most) and its tilt."""
    from rotorcue.omct.run import analytic_batch, max_amplitude_scale

    scale = 0.9 * max_amplitude_scale(paper, table, ["pitch", "surge", "roll", "sway"])
    doubled = paper.with_overrides({"surge.gain": 2 * paper.axes["surge"]["gain"]})
    assert analytic_batch([paper], table=table, amplitude_scale=scale).gain.shape == (1, 10, 12)
    with pytest.raises(RotorcueError, match=r"settings\[1\] = 'tilt of 1.8 g on the pitch drive'"):
        analytic_batch([paper, doubled, doubled], table=table, amplitude_scale=scale)


def test_a_batchs_chunk_is_checked_and_its_default_follows_the_geometry(paper):
    """A chunk is an integer >= 1 (the batch and the sweep alike, before any work: -1 once returned
    arrays never written); None is 1,024 settings, 128 with the stroke's geometry (about 36 MB of
    working memory either way); and any chunk gives the same values to rounding (1e-12)."""
    from rotorcue.cueing.hexapod import load_geometry
    from rotorcue.omct.run import CHUNK, STROKE_CHUNK, analytic_batch, batch_chunk
    from rotorcue.omct.sweep import analytic_sweep

    assert (batch_chunk(None), batch_chunk(None, load_geometry()), batch_chunk(7)) == (CHUNK, STROKE_CHUNK, 7)
    assert (CHUNK, STROKE_CHUNK) == (1024, 128)
    for bad in (0, -1, True, 2.5, "8"):
        with pytest.raises(RotorcueError, match="chunk"):
            analytic_batch([paper], chunk=bad)
        with pytest.raises(RotorcueError, match="chunk"):
            analytic_sweep([paper], chunk=bad, progress=False)
    many = [paper.with_overrides({"surge.omega_lp": x}) for x in np.linspace(0.5, 4.0, 70)]
    whole, parts = analytic_batch(many, tests=[2, 6]), analytic_batch(many, tests=[2, 6], chunk=33)
    np.testing.assert_allclose(parts.gain, whole.gain, rtol=1e-12)
    np.testing.assert_allclose(parts.phase_deg, whole.phase_deg, rtol=0, atol=1e-12)


def test_bad_arguments(paper):
    with pytest.raises(RotorcueError, match="tests = 11"):
        run_omct(paper, tests=[11])
    with pytest.raises(RotorcueError, match="amplitude_scale = -1"):
        run_omct(paper, amplitude_scale=-1)
    with pytest.raises(RotorcueError, match="test1_surge = 'sideways'"):
        run_omct(paper, test1_surge="sideways")
    with pytest.raises(RotorcueError, match="unknown sweep parameter 'surge.nope'"):
        run_sweep(paper, "surge.nope", [1.0])
    with pytest.raises(RotorcueError, match="surge.omega_n = -1.0"):
        run_sweep(paper, "surge.omega_n", [1.0, -1.0])


def test_lower_surge_break_frequency_moves_and_fills_the_dip(paper, table):
    """Reference Fig. 4-5: decreasing omega_nx moves test 6's dip left and smooths it out, in Reid
    and Nahon's wiring (the one figure the packaged uncompensated wiring does not reproduce)."""
    omega = np.logspace(-1, 1.2, 400)
    dips = []
    for wn in (1.0, 0.5, 0.1):
        setting = paper.with_overrides({"structure": "reid-nahon", "surge.omega_n": wn})
        gain = np.abs(analytic_curve(setting, table.tests[6], omega))
        dips.append((omega[np.argmin(gain)], gain.min()))
    assert dips[0][0] > dips[1][0] > dips[2][0]
    assert dips[0][1] < dips[1][1] < dips[2][1]


def test_sweep_rows_carry_each_value(paper, table):
    rows = run_sweep(paper, "surge.omega_n", [0.5, 2.0], tests=[6], method="analytic", workers=1)
    for value in (0.5, 2.0):
        direct = run_omct(paper.with_overrides({"surge.omega_n": value}), tests=[6], method="analytic", table=table)
        swept = [{k: v for k, v in r.items() if k != "value"} for r in rows if r["value"] == value]
        assert swept == direct


def test_dask_local_cluster_sweep_equals_local(paper):
    distributed = pytest.importorskip("dask.distributed")
    local = run_sweep(paper, "amplitude", [0.5, 2.0], tests=[6, 7], method="both", workers=2)
    with (
        distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False) as cluster,
        distributed.Client(cluster) as client,
    ):
        remote = run_sweep(paper, "amplitude", [0.5, 2.0], tests=[6, 7], method="both", dask=client)
    assert remote == local


def test_cli_omct_json_and_plot(tmp_path, capsys):
    plot = tmp_path / "omct.png"
    assert main(["omct", "--tests", "1", "6", "--method", "analytic", "--json", "--plot", str(plot)]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert len(rows) == 24 and plot.read_bytes()[:4] == b"\x89PNG"


def test_cli_sweep_json_has_value(capsys):
    assert (
        main(
            [
                "sweep",
                "--param",
                "pitch.omega_n",
                "--values",
                "0.5",
                "1.5",
                "--tests",
                "1",
                "--method",
                "analytic",
                "--workers",
                "1",
                "--json",
            ]
        )
        == 0
    )
    rows = json.loads(capsys.readouterr().out)
    assert sorted({r["value"] for r in rows}) == [0.5, 1.5]


def test_cli_bad_test_exits_2(capsys):
    assert main(["omct", "--tests", "12"]) == 2
    assert "tests = 12" in capsys.readouterr().err


def test_criteria_by_hand(paper, capsys):
    """Test 5 (yaw, K 0.6, wn 1, zeta 1) at 1 rad/s: HP = -1 / (2j) -> gain 0.3, phase +90 deg: low."""
    from rotorcue.omct.criteria import criteria

    points = {p["test"]: p for p in criteria(paper)}
    assert points[5]["gain"] == pytest.approx(0.3, rel=1e-9)
    assert points[5]["phase_deg"] == pytest.approx(90.0, abs=1e-9)
    assert points[5]["fidelity"] == "low"
    assert main(["criteria", "--json"]) == 0
    assert all(p["approximate"] for p in json.loads(capsys.readouterr().out))


def test_settle_time_removes_the_test2_start_transient(table):
    """Test 2 at 10 rad/s, SRS settings in Reid and Nahon's wiring: the table's 10 s settle leaves
    the start transient on nearly cancelling terms (0.6 % apart); 30 s brings the time domain to
    the analytic gain within 0.05 %. A negative settle time is refused by name."""
    washout = load_washout("srs_reference", structure="reid-nahon")

    def gap(settle):
        rows = run_omct(washout, tests=[2], method="both", settle_time=settle, table=table)
        a, t = (next(r for r in rows if r["method"] == m and r["omega_rad_s"] == 10.0) for m in ("analytic", "time"))
        return abs(t["gain"] / a["gain"] - 1)

    assert gap(None) > 3e-3
    assert gap(30.0) < 5e-4
    with pytest.raises(RotorcueError, match="settle_time = -1.0"):
        run_omct(washout, tests=[2], settle_time=-1.0)


def test_cli_settle_time_and_structure(capsys):
    assert (
        main(
            [
                "omct",
                "--tests",
                "6",
                "--method",
                "time",
                "--settle-time",
                "20",
                "--structure",
                "uncompensated",
                "--amplitude-scale",
                "0.1",
                "--json",
            ]
        )
        == 0
    )
    rows = json.loads(capsys.readouterr().out)
    at_one = next(r for r in rows if r["omega_rad_s"] == 1.0)
    assert at_one["gain"] == pytest.approx(abs(closed_form(6, 1.0, "uncompensated")), rel=5e-3)  # 0.350
