"""The command line's start against two floors, each the best of five fresh processes run here:
``python -c 'import numpy'`` (nothing can start faster) and the import floor of the libraries the
package is built on (numpy, scipy's signal/optimize/linalg, python-control and CasADi), which
issue #26 asks the light paths to stay within half of. ``rotorcue --help`` and
``rotorcue omct --tests 6 --method analytic`` import none of those but numpy
(tests/test_start.py holds that). The ratios are printed. Run: python benchmarks/bench_cli.py
"""

import subprocess
import sys
import time

RUNS = 5
CLI = [sys.executable, "-c", "import sys; from rotorcue.cli import main; sys.exit(main())"]
NUMPY_FLOOR = "floor: python -c 'import numpy'"
LIBRARY_FLOOR = "floor: import numpy, scipy, control, casadi"
COMMANDS = {
    NUMPY_FLOOR: [sys.executable, "-c", "import numpy"],
    LIBRARY_FLOOR: [
        sys.executable,
        "-c",
        "import numpy, scipy.signal, scipy.optimize, scipy.linalg, control, casadi",
    ],
    "import rotorcue": [sys.executable, "-c", "import rotorcue"],
    "rotorcue --help": [*CLI, "--help"],
    "rotorcue omct --tests 6 --method analytic": [*CLI, "omct", "--tests", "6", "--method", "analytic"],
}


def best(argv):
    times = []
    for _ in range(RUNS):
        start = time.perf_counter()
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL)
        times.append(time.perf_counter() - start)
    return min(times)


def measure():
    """{name: best wall time, s} for every command."""
    return {name: best(argv) for name, argv in COMMANDS.items()}


def main():
    measured = measure()
    numpy_floor, library_floor = measured[NUMPY_FLOOR], measured[LIBRARY_FLOOR]
    for name, seconds in measured.items():
        print(
            f"{name:45s} {seconds:6.3f} s  ({seconds / numpy_floor:4.1f}x import numpy, "
            f"{seconds / library_floor:4.2f}x the library floor)"
        )


if __name__ == "__main__":
    main()
