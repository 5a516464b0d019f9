"""Washout tuning on the take-off & abort: four settings searched by differential evolution on
the analytic prediction, then the time-domain check (issue goal: under 60 s on two cores, the
optimum's objective at least 30 % better than the reference settings' and in the stroke).

Also the vectorised population evaluation against evaluating the same settings one at a
time, in this process (the ratio is printed). Run: python benchmarks/bench_optimise.py
"""

import time

from rotorcue.cueing.hexapod import load_geometry
from rotorcue.cueing.parameters import load_washout
from rotorcue.heli.helicopter import helicopter
from rotorcue.mte.tasks import fly_task
from rotorcue.omct.optimise import optimise, parse_bounds, predict, task_spectrum

SEARCHES = {
    "issue's four": ["surge.omega_n=0.1:3", "surge.omega_lp=0.5:5", "pitch.omega_n=0.1:3", "heave.omega_n=0.1:3"],
    "with gains": [
        "surge.omega_n=0.1:3",
        "surge.omega_lp=0.5:5",
        "surge.gain=0.2:1",
        "heave.gain=0.1:1",
        "pitch.omega_n=0.1:3",
        "heave.omega_n=0.1:3",
    ],
}


def main():
    washout = load_washout("srs_reference")
    trace = fly_task(helicopter("lynx"), "takeoff-abort")
    geometry = load_geometry()
    spectrum = task_spectrum(trace, washout.gravity)
    population = [washout.with_overrides({"surge.omega_n": 0.2 + 0.05 * k}) for k in range(48)]
    start = time.perf_counter()
    predict(population, spectrum, geometry)
    together = time.perf_counter() - start
    start = time.perf_counter()
    for setting in population:
        predict([setting], spectrum, geometry)
    alone = time.perf_counter() - start
    print(
        f"48 settings: vectorised {together * 1e3:.0f} ms, one at a time {alone * 1e3:.0f} ms "
        f"(ratio {alone / together:.1f})"
    )
    for name, specs in SEARCHES.items():
        result = optimise(washout, trace, parse_bounds(washout, specs))
        gain = 1 - result.best["objective"] / result.baseline["objective"]
        print(
            f"{name} ({len(specs)} settings): {result.seconds:.1f} s, {result.evaluations} evaluations; objective "
            f"{result.baseline['objective']:.4f} -> {result.best['objective']:.4f} ({100 * gain:.0f} % better), "
            f"stroke used {result.best['stroke_used']:.3f} (time domain), in stroke {result.best['in_stroke']}"
        )


if __name__ == "__main__":
    main()
