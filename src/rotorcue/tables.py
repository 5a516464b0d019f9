"""Plain-text tables for the command line (the JSON output carries the same numbers)."""

import math


def format_table(rows, columns, float_format="{:.4g}"):
    """Render ``rows`` (list of dicts) as an aligned text table over ``columns``."""
    cells = [[c for c in columns]]
    for row in rows:
        cells.append(
            [
                float_format.format(row[c])
                if isinstance(row.get(c), float)
                else ("" if row.get(c) is None and c not in row else str(row.get(c)))
                for c in columns
            ]
        )
    widths = [max(len(r[i]) for r in cells) for i in range(len(columns))]
    lines = ["  ".join(cell.rjust(w) for cell, w in zip(r, widths)) for r in cells]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def columns_of(rows, omit=()):
    """The columns of ``rows`` in first-seen order, ``run`` first (a table built from the result's
    own fields)."""
    columns = [c for c in dict.fromkeys(k for r in rows for k in r) if c not in omit]
    return sorted(columns, key=lambda c: c != "run")


def format_tailored(result):
    """Readable text for a tailored OMCT result (three- or six-axis): its inputs, FRF rows and,
    with several runs, the mean and spread over runs, each table over the rows' own fields; then
    the notes."""
    frf = result["frf"]
    title = (
        "tailored FRF (test empty: the simultaneous excitation of every axis):"
        if any("test" in r for r in frf)
        else "tailored FRF:"
    )
    parts = [
        "inputs:\n" + format_table(result["inputs"], columns_of(result["inputs"])),
        title
        + "\n"
        + format_table(
            frf,
            columns_of(frf, omit=("rate_limited", "actuator_min_m", "actuator_max_m", "methods_disagree", "gain_unit")),
        ),
    ]
    if "mean" in result:
        labels = [k for k in ("axis", "test", "method", "omega_rad_s") if k in result["mean"]["frf"][0]]
        std = {tuple(r[k] for k in labels): r for r in result["std"]["frf"]}
        rows = [
            {
                **m,
                "gain_std": std[tuple(m[k] for k in labels)]["gain"],
                "phase_std_deg": std[tuple(m[k] for k in labels)]["phase_deg"],
            }
            for m in result["mean"]["frf"]
        ]
        runs = len({r["run"] for r in frf})
        parts.append(
            f"statistics over {runs} runs (phases circular):\n"
            + format_table(rows, labels + ["count", "gain", "gain_std", "phase_deg", "phase_std_deg"])
        )
    return "\n\n".join(parts + [f"note: {n}" for n in result["notes"]])


def format_derivative_report(report):
    """Readable text for one :func:`rotorcue.heli.analysis.derivative_report` result."""
    trim = report["trim"]
    lines = [
        f"speed {report['speed_m_s']:g} m/s  (mu {trim['mu']:.3f}, {trim['method']} trim, "
        f"hub stiffness {'on' if report['hub_stiffness'] else 'off'})",
        f"  theta0 {trim['theta0_rad']:.5f} rad, theta1s {trim['theta1s_rad']:.5f} rad, "
        f"pitch {trim['pitch_rad']:.5f} rad, residual {trim['residual']:.2g}",
    ]
    padfield = report.get("padfield")
    variants = report.get("variants", {"rotorcue": report})
    header = "  derivative    " + "".join(f"{name:>18}" for name in variants)
    lines.append(header + (f"   Padfield {padfield['speed_kt']} kt" if padfield else ""))
    for group in ("stability", "control"):
        for name in report[group]:
            ours = "".join(f"{v[group][name]:18.4g}" for v in variants.values())
            other = f"   {padfield[group][name]:12.4g}" if padfield else ""
            lines.append(f"  {name:<14}{ours}{other}")
    for mode in report["modes"]:
        re, im = mode["eigenvalue"]
        extra = f"period {mode['period_s']:.3g} s, " if "period_s" in mode else ""
        timing = (
            f"t_half {mode['time_to_half_s']:.3g} s"
            if "time_to_half_s" in mode
            else f"t_double {mode.get('time_to_double_s', float('inf')):.3g} s"
        )
        lines.append(
            f"  {mode['mode']:<17} {re:+.4f} {'+/-' if im else '   '} {abs(im):.4f}j  "
            f"omega_n {mode['frequency_rad_s']:.3g} rad/s, zeta {mode['damping']:.3g}, {extra}{timing}"
        )
    for note in report.get("notes", []):
        lines.append(f"  note: {note}")
    return "\n".join(lines)


def format_mte_summary(summary):
    """Readable text for a flown task's summary (:data:`rotorcue.mte.flight.SUMMARY_KEYS`, any
    model), with ``simulator`` once cued."""
    lines = [
        f"{summary['task']} ({summary['model']}): {summary['duration_s']:.1f} s, max ground speed "
        f"{summary['max_speed_m_s']:.2f} m/s, "
        f"turbulence {'on (seed %s)' % summary['seed'] if summary['turbulence'] else 'off'}",
        "controls: "
        + ", ".join(f"{c} {low:.2f} to {high:.2f} deg" for c, (low, high) in summary["controls_range_deg"].items()),
        f"ADS-33 ({summary['ads33']['column']}): {summary['ads33']['level']}",
    ]
    for name, c in summary["ads33"].items():
        if isinstance(c, dict):
            lines.append(
                f"  {name:<22} {c['value']:8.2f} {c['unit']:<3} (desired {c['desired']:g}, "
                f"adequate {c['adequate']:g}): {c['level']}"
            )
    if not summary["ads33"].get("verified", True):
        lines.append(f"  note: the ADS-33 standards of {summary['task']} are not verified (see models/ads33.toml)")
    sim = summary["simulator"]
    lines.append(
        f"simulator: actuators {sim['actuator_min_m']:.3f}-{sim['actuator_max_m']:.3f} m, "
        f"{'in' if sim['in_stroke'] else 'OUT OF'} stroke {sim['operational_range_m']}"
    )
    return "\n".join(lines)


def format_amplitude_report(rows, matches, reference):
    """Readable text for the test-6 amplitude dependence per washout structure and the matching
    rate limit of each."""
    lines = [
        format_table(rows, ["structure", "amplitude_m_s2", "method", "gain", "phase_deg", "rate_limited"]),
        "",
        f"reference reads test 6 at 1 rad/s from {reference['gains'][0]} to {reference['gains'][1]} over "
        f"{reference['amplitudes_m_s2'][0]}-{reference['amplitudes_m_s2'][1]} m/s^2:",
    ]
    for structure, match in matches.items():
        limits = match.get("crossings_deg_s") or [match["rate_limit_deg_s"]]
        verdict = (
            "a tilt-rate limit of " + " or ".join(f"{v:.2f}" for v in limits) + " deg/s reproduces it"
            if match["reachable"]
            else f"no tilt-rate limit reaches it: the closest, {match['gain']:.3f}, needs "
            f"{match['rate_limit_deg_s']:.2f} deg/s"
        )
        lines.append(f"  {structure}: {verdict}")
    return "\n".join(lines)


def format_sixdof_report(report):
    """Readable text for one :func:`rotorcue.heli.sixdof_analysis.sixdof_report` result: the trim,
    the principal derivatives (beside Padfield's, with the percentage difference) and the modes."""
    trim = report["trim"]
    lines = [
        f"speed {report['speed_m_s']:g} m/s ({report['model']}"
        + (f", Padfield {report['speed_kt']} kt)" if "speed_kt" in report else ")"),
        "  trim: "
        + ", ".join(f"{k[:-4]} {math.degrees(v):.3f} deg" for k, v in trim.items() if k.endswith("_rad"))
        + f", residual {trim['residual']:.2g}",
    ]
    rows = []
    for name, value in report["principal"].items():
        row = {"derivative": name, "rotorcue": value}
        if "padfield_principal" in report:
            theirs = report["padfield_principal"][name]
            row.update(Padfield=theirs, difference_pct=100 * (value - theirs) / abs(theirs) if theirs else None)
        rows.append(row)
    lines.append(format_table(rows, list(rows[0])))
    for key, label in (("modes", "rotorcue"), ("padfield_modes", "Padfield")):
        for mode in report.get(key, []):
            re, im = mode["eigenvalue"]
            lines.append(f"  {label:<9} {mode['mode']:<17} {re:+.4f} {'+/-' if im else '   '} {abs(im):.4f}j")
    return "\n".join(lines)
