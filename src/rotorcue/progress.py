"""A minimal progress bar on stderr (no dependency), for sweeps and reports."""
import sys
import time


class ProgressBar:
    """Text progress bar: ``with ProgressBar(total, "sweep") as bar: bar.update()``.

    ``show``: True draws, False never, None (default) only when the stream is a terminal,
    so logs and captured output stay clean.
    """

    def __init__(self, total, label="", show=None, width=30, stream=None):
        self.total, self.label, self.width = max(int(total), 1), label, width
        self.stream = stream or sys.stderr
        self.enabled = getattr(self.stream, "isatty", lambda: False)() if show is None else bool(show)
        self.done, self.start = 0, time.perf_counter()

    def update(self, step=1):
        """Advance by ``step`` and redraw."""
        self.done = min(self.total, self.done + step)
        if self.enabled:
            filled = int(self.width * self.done / self.total)
            elapsed = time.perf_counter() - self.start
            self.stream.write(f"\r{self.label} [{'#' * filled}{'.' * (self.width - filled)}] "
                              f"{self.done}/{self.total} {elapsed:5.1f} s")
            self.stream.flush()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()
