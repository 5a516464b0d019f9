"""Which washout structure do the reference's figures describe?

Each claim the reference's text makes about a figure (its figures are not in the text) is
measured on both structures (``reid-nahon``, ``uncompensated``; see
:mod:`rotorcue.cueing.washout`) with the paper's settings, and judged reproduced or not.
Tests 1, 7 and 10 do not depend on the structure at all (the structure changes only how the
scaled specific force is rotated, which no angle and no heave output sees), so only tests 2
and 6 can tell the two apart.
"""

import numpy as np

from ..cueing.parameters import STRUCTURES
from .analytic import analytic_curve
from .definitions import load_signal_table

_GRID = np.logspace(-1, np.log10(15.849), 400)


EQUAL_DIPS = 0.05  # local minima within this fraction of the deepest are named with it


def _dip(washout, test, amplitude=None):
    """(frequency, gain) of the deepest point of a test's gain curve on 0.1-15.8 rad/s."""
    return dips(washout, test, amplitude)[0]


def dips(washout, test, amplitude=None):
    """The deepest point of a test's gain curve on 0.1-15.8 rad/s, then every other local
    minimum within :data:`EQUAL_DIPS` of it (by frequency): a curve with two dips of nearly
    the same depth has no single "the dip"."""
    amplitudes = None if amplitude is None else np.full_like(_GRID, amplitude)
    gain = np.abs(analytic_curve(washout, test, _GRID, amplitudes))
    k = int(np.argmin(gain))
    interior = np.flatnonzero((gain[1:-1] < gain[:-2]) & (gain[1:-1] <= gain[2:])) + 1
    others = [int(j) for j in interior if j != k and gain[j] <= gain[k] * (1 + EQUAL_DIPS)]
    return [(float(_GRID[j]), float(gain[j])) for j in [k] + sorted(others)]


def _dips_text(dips):
    if len(dips) == 1:
        return f"{dips[0][0]:.2f}"
    return "(" + " and ".join(f"{w:.2f}" for w, _ in sorted(dips)) + ", equal within 5 %)"


def _at(washout, test, omega, amplitude=None):
    return float(abs(analytic_curve(washout, test, [omega], None if amplitude is None else [amplitude])[0]))


def _amplitude_claim(washout, table):
    """Fig. 4-8 / paper Fig. 7: test 6 at 1 rad/s from about 0.3 to 0.05 as the amplitude goes
    0.1 -> 2 m/s^2; after 1 m/s^2 the dip moves left and deepens."""
    test = table.tests[6]
    low, high = _at(washout, test, 1.0, 0.1), _at(washout, test, 1.0, 2.0)
    (w1, d1), (w2, d2) = _dip(washout, test, 1.0), _dip(washout, test, 2.0)
    holds = abs(low - 0.3) < 0.075 and abs(high - 0.05) < 0.025 and w2 < w1 and d2 < d1
    return holds, (
        f"test 6 at 1 rad/s {low:.3f} -> {high:.3f}; dip {w1:.2f} -> {w2:.2f} rad/s, "
        f"{d1:.3f} -> {d2:.3f} (1 -> 2 m/s^2)"
    )


def _surge_break_claim(washout, table):
    """Fig. 4-5: lowering the surge high-pass break frequency shifts the dip near 1 rad/s to the
    left and smooths it out."""
    test = table.tests[6]
    every = [dips(washout.with_overrides({"surge.omega_n": v}), test) for v in (1.0, 0.5, 0.1)]
    deepest = [d[0] for d in every]
    holds = (
        all(len(d) == 1 for d in every)
        and deepest[0][0] > deepest[1][0] > deepest[2][0]
        and deepest[0][1] < deepest[1][1] < deepest[2][1]
    )
    return holds, "omega_nx 1 -> 0.5 -> 0.1: dip at " + " -> ".join(
        _dips_text(d) for d in every
    ) + " rad/s, gain " + " -> ".join(f"{d:.3f}" for _, d in deepest)


def _test2_lowpass_claim(washout, table):
    """App. D-1, Fig. D-3: test 2 'resembles a low pass filter': flat at low frequency (the gain at
    0.1 rad/s within 10 % of its largest), falling at high frequency."""
    test = table.tests[2]
    gain = np.abs(analytic_curve(washout, test, _GRID))
    holds = gain[0] >= 0.9 * gain.max() and gain[-1] < 0.1 * gain.max()
    return holds, (
        f"|H2| {gain[0]:.3f} at 0.1 rad/s, largest {gain.max():.3f} at "
        f"{_GRID[int(np.argmax(gain))]:.2f} rad/s, {gain[-1]:.4f} at 15.8 rad/s"
    )


def _plain_sum_claim(washout, table):
    """App. D-4, Fig. D-8: test 6 broken down into "the translational channel which is a high
    pass filter and the tilt coordination which is a low pass filter", and their total: test 6
    (linear, a small input) is K_x (HP(s) + LP(s)) within 1e-6 of its largest gain."""
    from ..cueing.filters import frequency_response, highpass, lowpass

    surge = washout.axes["surge"]
    channels = [frequency_response(*polynomials(surge), _GRID) for polynomials in (highpass, lowpass)]
    total = surge["gain"] * (channels[0] + channels[1])
    test6 = analytic_curve(washout, table.tests[6], _GRID, np.full_like(_GRID, 1e-3))
    gap = float(np.max(np.abs(test6 - total)) / np.max(np.abs(test6)))
    return gap < 1e-6, f"largest |test 6 - K_x (HP + LP)| {gap:.1e} of the largest gain (linear, 0.001 m/s^2)"


def _test1_on_the_srs_claim(washout, table):
    """App. D-1, Fig. D-2: test 1 run on the SRS itself (parameter set "p5", not given), its curve
    overlapping the offline one at low frequencies: so the drive stayed inside the stroke there.
    Measured: test 1 in the time domain inside the SRS's stroke at every frequency (these
    settings; the reference's p5 may differ)."""
    from .run import run_omct

    rows = run_omct(washout, tests=[1], method="time", table=table)
    out = [r["omega_rad_s"] for r in rows if not r["in_stroke"]]
    return not out, (
        "inside the stroke at every frequency"
        if not out
        else "out of the stroke at " + ", ".join(f"{w:g}" for w in out) + " rad/s"
    )


def _pitch_break_claim(washout, table):
    """Paper Fig. 6 / App. E-1: a higher pitch high-pass break frequency gives more pitch-to-surge
    cross-talk (test 2 at 1 rad/s grows from omega_n 0.4 to 1.6)."""
    gains = [_at(washout.with_overrides({"pitch.omega_n": v}), table.tests[2], 1.0) for v in (0.4, 0.8, 1.2, 1.6)]
    return bool(np.all(np.diff(gains) > 0)), "test 2 at 1 rad/s: " + ", ".join(f"{g:.3f}" for g in gains)


def _independent_claim(washout, table):
    """Tests 1, 7 and 10 are the same in both structures (reference Fig. 4, 5, App. E-2, E-3, H)."""
    other = washout.with_overrides(
        {"structure": "uncompensated" if washout.structure == "reid-nahon" else "reid-nahon"}
    )
    worst = max(
        float(
            np.max(
                np.abs(
                    analytic_curve(washout, table.tests[n], _GRID) / analytic_curve(other, table.tests[n], _GRID) - 1
                )
            )
        )
        for n in (1, 7, 10)
    )
    return worst < 1e-12, f"largest relative difference of tests 1, 7, 10 between structures {worst:.1e}"


CLAIMS = (
    (
        "Fig. 4-8 / paper Fig. 7",
        "test 6 at 1 rad/s falls from about 0.3 to 0.05 with amplitude; the dip moves left and deepens",
        _amplitude_claim,
    ),
    ("Fig. 4-5", "lower surge break frequency: the dip moves left and smooths out", _surge_break_claim),
    ("App. D-1, Fig. D-3", "test 2 resembles a low-pass filter", _test2_lowpass_claim),
    ("App. D-1, Fig. D-2", "test 1 ran on the SRS, matching offline at low frequency", _test1_on_the_srs_claim),
    (
        "App. D-4, Fig. D-8",
        "test 6 is the translational high-pass plus the tilt low-pass",
        _plain_sum_claim,
    ),
    ("paper Fig. 6, App. E-1", "higher pitch break frequency: more pitch-to-surge cross-talk", _pitch_break_claim),
    ("Fig. 4, 5, App. E-2, E-3, H", "tests 1, 7 and 10 (identical in both structures)", _independent_claim),
)


def test6_channels(washout, table=None):
    """Reference App. D-4 / Fig. D-8: test 6 broken down into its two channels, at the OMCT
    frequencies, linear (a small input): the translational channel K_x HP(s), the tilt channel
    K_x LP(s), and test 6 in both wirings (their plain sum in ``uncompensated``).

    Returns
    -------
    dict
        ``{label: rows}``, rows with ``omega_rad_s``, ``gain``, ``phase_deg`` (one branch rule,
        :func:`rotorcue.phase.branch_curve`), ``gain_unit``.
    """
    from ..cueing.filters import frequency_response, highpass, lowpass
    from ..phase import branch_curve
    from .run import run_omct

    table = table or load_signal_table()
    surge, omega = washout.axes["surge"], np.asarray(table.frequencies, dtype=float)

    def rows_of(response):
        gains = np.abs(response)
        phases = branch_curve(np.degrees(np.angle(response)), gains)
        return [
            {"omega_rad_s": float(w), "gain": float(g), "phase_deg": float(p), "gain_unit": "-"}
            for w, g, p in zip(omega, gains, phases)
        ]

    curves = {
        "translational channel K_x HP": rows_of(surge["gain"] * frequency_response(*highpass(surge), omega)),
        "tilt channel K_x LP": rows_of(surge["gain"] * frequency_response(*lowpass(surge), omega)),
    }
    for structure, label in (("uncompensated", "test 6, uncompensated"), ("reid-nahon", "test 6, reid-nahon")):
        setting = washout.with_overrides({"structure": structure})
        curves[label] = run_omct(setting, tests=[6], method="analytic", amplitude_scale=1e-3, table=table)
    return curves


def test1_parts(washout, table=None):
    """Reference App. D-1 / Fig. D-1: test 1 run three ways, linear (a small input, the rate
    limiter idle): the pitch input alone (f_x = 0, the pitch channel's high-pass), its surge input
    alone (f_x = g sin(theta_ac), the tilt channel's low-pass: the coupled response less the
    pitch-only one, as complex numbers) and both together (the OMCT's test 1).

    Returns
    -------
    dict
        ``{label: rows}`` as :func:`test6_channels`.
    """
    from ..phase import branch_curve
    from .run import run_omct

    table = table or load_signal_table()

    def response(variant):
        rows = run_omct(washout, tests=[1], method="analytic", amplitude_scale=1e-3, test1_surge=variant, table=table)
        return rows, np.array([r["gain"] * np.exp(1j * np.radians(r["phase_deg"])) for r in rows])

    coupled_rows, coupled = response("gravity")
    pitch_rows, pitch = response("zero")
    surge = coupled - pitch
    gains = np.abs(surge)
    phases = branch_curve(np.degrees(np.angle(surge)), gains)
    surge_rows = [
        {"omega_rad_s": r["omega_rad_s"], "gain": float(g), "phase_deg": float(p), "gain_unit": r["gain_unit"]}
        for r, g, p in zip(coupled_rows, gains, phases)
    ]
    return {"pitch input only": pitch_rows, "surge input only": surge_rows, "coupled (test 1)": coupled_rows}


def structure_evidence(washout, table=None):
    """Every claim of :data:`CLAIMS` measured on each structure.

    Parameters
    ----------
    washout : WashoutParameters
        The settings (the paper's, Table 2, as the reference); its structure is replaced.

    Returns
    -------
    list of dict
        ``source, claim, structure, reproduced, measured``.
    """
    table = table or load_signal_table()
    rows = []
    for source, claim, measure in CLAIMS:
        for structure in STRUCTURES:
            holds, measured = measure(washout.with_overrides({"structure": structure}), table)
            rows.append(
                {
                    "source": source,
                    "claim": claim,
                    "structure": structure,
                    "reproduced": bool(holds),
                    "measured": measured,
                }
            )
    return rows
