"""The explorer's cost per slider move: Explorer.set and every analytic view (Bode of three
tests, Sinacori-Schroeder points, OMCT and task stroke, the task through the washout, the
tailored OMCT) for the hover task (issue goal: at most 100 ms). The baseline, in the same
process, is the same tests by the row-building run_omct path.
Run: python benchmarks/bench_explore.py
"""

import time

from rotorcue.cueing.parameters import load_washout
from rotorcue.explore.state import Explorer
from rotorcue.heli.helicopter import helicopter
from rotorcue.mte.tasks import fly_task
from rotorcue.omct.run import run_omct


def main():
    washout = load_washout("srs_reference")
    explorer = Explorer(washout, fly_task(helicopter("lynx"), "hover", seed=1), "hover", ".")
    explorer.views()
    values = [0.6 + 0.05 * k for k in range(20)]
    start = time.perf_counter()
    for value in values:
        explorer.set("surge.omega_lp", value)
        explorer.views()
    move = (time.perf_counter() - start) / len(values)
    start = time.perf_counter()
    for value in values:
        run_omct(washout.with_overrides({"surge.omega_lp": value}), tests=explorer.tests, method="analytic")
    rows = (time.perf_counter() - start) / len(values)
    print(
        f"slider move (set + all analytic views): {move * 1e3:.0f} ms (goal 100 ms); run_omct rows of the "
        f"same tests alone {rows * 1e3:.0f} ms (ratio {move / rows:.1f})"
    )


if __name__ == "__main__":
    main()
