"""The command line's start: ``rotorcue omct --tests 6 --method analytic`` (the analytic OMCT of
one test, printed) against its floor, a Python that imports numpy and does nothing, and against
importing the library (``import rotorcue``), each the best of five fresh processes run here. The
ratios are printed. Run: python benchmarks/bench_cli.py
"""

import subprocess
import sys
import time

RUNS = 5
COMMANDS = {
    "floor: python -c 'import numpy'": [sys.executable, "-c", "import numpy"],
    "import rotorcue": [sys.executable, "-c", "import rotorcue"],
    "rotorcue omct --tests 6 --method analytic": [
        sys.executable,
        "-c",
        "import sys; from rotorcue.cli import main; sys.exit(main())",
        "omct",
        "--tests",
        "6",
        "--method",
        "analytic",
    ],
}


def best(argv):
    times = []
    for _ in range(RUNS):
        start = time.perf_counter()
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL)
        times.append(time.perf_counter() - start)
    return min(times)


def main():
    measured = {name: best(argv) for name, argv in COMMANDS.items()}
    floor = measured["floor: python -c 'import numpy'"]
    for name, seconds in measured.items():
        print(f"{name:45s} {seconds:6.3f} s  ({seconds / floor:4.1f}x the floor)")


if __name__ == "__main__":
    main()
