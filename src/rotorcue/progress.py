"""Progress bars on stderr (tqdm), for sweeps, reports and large trace files."""

import sys

from tqdm import tqdm


class ProgressBar:
    """``with ProgressBar(total, "sweep") as bar: bar.update()``.

    ``show``: True draws, False never, None (default) only when stderr is a terminal, so logs
    and captured output stay clean. ``unit="B"`` counts bytes (scaled to kB, MB).
    """

    def __init__(self, total, label="", show=None, unit="it"):
        enabled = sys.stderr.isatty() if show is None else bool(show)
        self._bar = tqdm(
            total=max(int(total), 1),
            desc=label,
            unit=unit,
            unit_scale=unit == "B",
            disable=not enabled,
            file=sys.stderr,
            leave=True,
        )

    def update(self, step=1):
        """Advance by ``step``."""
        self._bar.update(step)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self._bar.close()
