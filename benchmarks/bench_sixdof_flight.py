"""The 6-DOF closed loop in flight (issue goal: a 60 s 6-DOF task in at most 1 s, ten seeds in
at most 10 s on two cores, the same trace to 1e-9 as the exact-rotor loop). In one process:

* the reference method: CasADi's rootfinder to 1e-12 at every RK4 stage, mapaccum (MX);
* the fast step: three warm-started Newton steps per stage in one SX function, in CasADi's
  virtual machine and compiled to C (rotorcue.compiled, cached on disk: the first run compiles);
* the 3-DOF take-off & abort (45 s, its closed-loop step chained by the one engine, mte.engine,
  on the virtual machine: it holds the inflow rootfinder), the baseline of the ratios;
* ten turbulent 6-DOF hovers (fly_sixdof: flight, trace sampling, scoring) on two processes.

Run: python benchmarks/bench_sixdof_flight.py
"""

import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from rotorcue.compiled import compiler
from rotorcue.heli.helicopter import helicopter
from rotorcue.heli.sixdof import build_sixdof, trim_sixdof
from rotorcue.mte.sixdof_control import closed_loop_flight, load_gains
from rotorcue.mte.sixdof_tasks import fly_sixdof
from rotorcue.mte.tasks import fly_task


def _timed(call):
    start = time.perf_counter()
    result = call()
    return time.perf_counter() - start, result


def _hover(seed):
    return fly_sixdof(build_sixdof(), "hover", seed=seed)[0]["ads33"]["level"]


def main():
    model, gains = build_sixdof(), load_gains()
    point = trim_sixdof(model, 0.0)
    offset = np.zeros(12)
    offset[10] = 1.0
    lynx = helicopter("lynx")
    fly_task(lynx, "takeoff-abort")
    baseline, _ = _timed(lambda: fly_task(lynx, "takeoff-abort"))
    exact, (_, reference) = _timed(lambda: closed_loop_flight(model, point, gains, offset, 60.0, rotor_iterations=None))
    vm, (_, fast) = _timed(lambda: closed_loop_flight(model, point, gains, offset, 60.0, compile=False))
    first, _ = _timed(lambda: closed_loop_flight(model, point, gains, offset, 60.0))
    cached, (_, native) = _timed(lambda: closed_loop_flight(model, point, gains, offset, 60.0))
    task, _ = _timed(lambda: fly_sixdof(model, "pirouette"))
    with ProcessPoolExecutor(2) as pool:
        list(pool.map(_hover, [0, 0]))  # warm both workers (model build, the compiled library)
        ten, levels = _timed(lambda: list(pool.map(_hover, range(1, 11))))
    print(f"C compiler: {compiler() or 'none (the virtual machine is used)'}")
    print(f"3-DOF take-off & abort, 45 s (baseline): {baseline:.2f} s")
    for label, seconds in (
        ("exact rotor (rootfinder)", exact),
        ("fast step, virtual machine", vm),
        ("fast step, compiled (first run, may compile)", first),
        ("fast step, compiled", cached),
    ):
        print(f"6-DOF closed loop, 60 s at 100 Hz, {label}: {seconds:.2f} s, {seconds / baseline:.2f} x baseline")
    print(
        f"fast against exact: largest state difference {np.max(np.abs(fast - reference)):.2e}; "
        f"compiled against virtual machine {np.max(np.abs(native - fast)):.2e}"
    )
    print(
        f"pirouette (55 s, flight + trace + score): {task:.2f} s; ten turbulent hovers on 2 processes: "
        f"{ten:.2f} s ({', '.join(sorted(set(levels)))}) (goals: 1 s and 10 s)"
    )


if __name__ == "__main__":
    main()
