"""Whole-or-absent outputs: every file is written under a temporary name in its own folder and
renamed onto its target when complete; a command that fails removes what it wrote.

    with atomic_path("trace.csv") as tmp:   # tmp: ".trace.csv.<random>.part.csv" beside it
        write(tmp)                          # an exception (or Ctrl-C) removes tmp
                                            # success: os.replace(tmp, "trace.csv")

    with command_outputs():                 # the command line wraps each command in this
        ...                                 # on an exception every file renamed into place
                                            # inside the block is removed again
"""

import os
import shutil
import tempfile
from contextlib import contextmanager
from pathlib import Path

from .errors import RotorcueError

_sessions = []  # stack of lists of paths written by the running command(s)


def figure_formats():
    """File extensions matplotlib can write (without the dot)."""
    from matplotlib.figure import Figure

    return sorted(Figure().canvas.get_supported_filetypes())


def check_output_path(path, option, extensions=None):
    """Refuse, before any work, an output whose folder is missing or whose extension is not writable.

    Parameters
    ----------
    option : str
        The option or argument named in the message (``--plot``).
    extensions : list of str, optional
        Valid extensions without the dot (default: any).
    """
    path = Path(path)
    if not path.name or path.is_dir():
        raise RotorcueError(f"{option} = {str(path)!r} is a folder; valid: a file name")
    if extensions is not None:
        suffix = path.suffix.lower().lstrip(".")
        if suffix not in extensions:
            raise RotorcueError(
                f"{option} = {str(path)!r} has extension {suffix or '(none)'!r}; "
                f"valid: {', '.join('.' + e for e in extensions)}"
            )
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise RotorcueError(f"{option} = {str(path)!r}: folder {str(folder)!r} does not exist")
    if not os.access(folder, os.W_OK):
        raise RotorcueError(f"{option} = {str(path)!r}: folder {str(folder)!r} is not writable")
    return path


@contextmanager
def atomic_path(path):
    """Yield a temporary file path beside ``path``; rename it onto ``path`` if the block succeeds,
    remove it otherwise. The temporary name keeps the extension (matplotlib infers the format)."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    handle, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=f".part{path.suffix}", dir=folder)
    os.close(handle)
    try:
        yield Path(temporary)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
    _record(path)


@contextmanager
def atomic_folder(path):
    """Yield a temporary folder beside ``path``; swap it in for ``path`` if the block succeeds
    (the old folder is removed only after the new one is in place), remove it otherwise."""
    path = Path(path)
    parent = path.parent if str(path.parent) else Path(".")
    temporary = Path(tempfile.mkdtemp(prefix=f".{path.name}.", suffix=".part", dir=parent))
    try:
        yield temporary
        old = None
        if path.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{path.name}.", suffix=".old", dir=parent))
            os.replace(path, old / path.name)
        os.replace(temporary, path)
        if old is not None:
            shutil.rmtree(old)
    except BaseException:
        shutil.rmtree(temporary, ignore_errors=True)
        raise
    _record(path)


def _record(path):
    for session in _sessions:
        session.append(Path(path))


@contextmanager
def command_outputs():
    """Collect what the block writes through :func:`atomic_path`; remove it if the block fails."""
    written = []
    _sessions.append(written)
    try:
        yield written
    except BaseException:
        for path in reversed(written):
            if path.is_dir():
                shutil.rmtree(path, ignore_errors=True)
            else:
                path.unlink(missing_ok=True)
        raise
    finally:
        _sessions.remove(written)
