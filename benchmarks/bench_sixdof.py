"""6-DOF Lynx: trim plus exact linearisation at Padfield's eight speeds (0-140 kt).

The baseline, in the same process, is the 3-DOF model's trim plus linearisation at the same
speeds (0-120 kt; 140 kt is beyond its mu = 0.3). The one-time cost of generating the CasADi
functions from the sympy equations is printed apart. Run: python benchmarks/bench_sixdof.py
"""

import time

from rotorcue.heli.helicopter import helicopter
from rotorcue.heli.linearise import linearise
from rotorcue.heli.padfield import KNOT
from rotorcue.heli.sixdof import build_sixdof, linearise_sixdof, trim_sixdof
from rotorcue.heli.trim import numeric_trim

SPEEDS_KT = (0, 20, 40, 60, 80, 100, 120, 140)


def main():
    start = time.perf_counter()
    six = build_sixdof()
    six.dynamics  # noqa: B018 (builds the CasADi functions)
    build = time.perf_counter() - start
    trim_sixdof(six, 0.0)  # first call compiles the Jacobian function
    start = time.perf_counter()
    for kt in SPEEDS_KT:
        linearise_sixdof(six, trim_sixdof(six, kt * KNOT))
    six_s = time.perf_counter() - start
    three = helicopter()
    numeric_trim(three, 0.0)
    start = time.perf_counter()
    for kt in SPEEDS_KT[:-1]:
        linearise(three, numeric_trim(three, kt * KNOT))
    three_s = (time.perf_counter() - start) * len(SPEEDS_KT) / (len(SPEEDS_KT) - 1)
    print(
        f"6-DOF: sympy -> CasADi once {build:.1f} s; trim + linearisation at {len(SPEEDS_KT)} speeds "
        f"{six_s:.2f} s ({six_s / len(SPEEDS_KT) * 1e3:.0f} ms a speed)"
    )
    print(f"3-DOF baseline, same speeds: {three_s:.2f} s; ratio 6-DOF / 3-DOF {six_s / three_s:.1f}")


if __name__ == "__main__":
    main()
