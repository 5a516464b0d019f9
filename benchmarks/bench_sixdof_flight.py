"""The 6-DOF closed loop in flight: 60 s of hover from an offset, the RK4 step of the closed loop
(controller at every stage, rotor solved by Newton warm-started from the previous step) chained
by CasADi's mapaccum, against the 3-DOF take-off & abort (45 s, a Python loop over CasADi steps)
in the same process (issue goal: a 60 s 6-DOF task in at most 1 s). Run:
python benchmarks/bench_sixdof_flight.py
"""
import time

import numpy as np

from rotorcue.heli.analysis import build_model
from rotorcue.heli.sixdof import build_sixdof, trim_sixdof
from rotorcue.mte.sixdof_control import closed_loop_flight, load_gains
from rotorcue.mte.tasks import fly_task


def main():
    model, gains = build_sixdof(), load_gains()
    point = trim_sixdof(model, 0.0)
    offset = np.zeros(12)
    offset[10] = 1.0
    start = time.perf_counter()
    closed_loop_flight(model, point, gains, offset, 60.0)
    sixdof = time.perf_counter() - start
    lynx = build_model("lynx")
    fly_task(lynx, "takeoff-abort")
    start = time.perf_counter()
    fly_task(lynx, "takeoff-abort")
    threedof = time.perf_counter() - start
    print(f"6-DOF closed loop, 60 s at 100 Hz: {sixdof:.2f} s (goal 1 s); 3-DOF take-off & abort (45 s): "
          f"{threedof:.2f} s; ratio {sixdof / threedof:.1f}")


if __name__ == "__main__":
    main()
