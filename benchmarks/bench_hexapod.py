"""Forward kinematics: the vectorised Newton of rotorcue.cueing.hexapod.pose_from_lengths against
scipy.optimize.root (hybr, one call per sample, the well-kept library's way), on the same
2,000 poses in this process; the ratio is printed. Run: python benchmarks/bench_hexapod.py
"""

import time

import numpy as np
from scipy.optimize import root

from rotorcue.cueing.hexapod import actuator_lengths, load_geometry, pose_from_lengths


def main():
    geometry = load_geometry()
    rng = np.random.default_rng(0)
    poses = rng.uniform(-1, 1, (2000, 6)) * np.array([0.3, 0.3, 0.2, 0.1, 0.1, 0.1])
    lengths = actuator_lengths(geometry, poses)
    start = time.perf_counter()
    newton = pose_from_lengths(geometry, lengths)
    vectorised = time.perf_counter() - start
    start = time.perf_counter()
    scipy_poses = np.array(
        [
            root(
                lambda p, target=target: actuator_lengths(geometry, p) - target, np.zeros(6), method="hybr", tol=1e-13
            ).x
            for target in lengths
        ]
    )
    per_sample = time.perf_counter() - start
    print(
        f"2,000 poses: vectorised Newton {vectorised * 1e3:.1f} ms, scipy.optimize.root per sample "
        f"{per_sample * 1e3:.0f} ms (ratio {per_sample / vectorised:.0f}); largest difference "
        f"{np.max(np.abs(newton - scipy_poses)):.1e}"
    )


if __name__ == "__main__":
    main()
