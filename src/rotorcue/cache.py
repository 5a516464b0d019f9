"""What rotorcue keeps between runs: one folder of files named by their content's key.

The folder is ``$ROTORCUE_CACHE``, else ``$XDG_CACHE_HOME/rotorcue`` or ``~/.cache/rotorcue``. It
holds CasADi functions compiled to C (:mod:`rotorcue.compiled`) and results that are slow to
derive and the same every time for the same code (:func:`pickled`: the 6-DOF equations in
sympy, 3.2 s to derive, 0.3 s to load). Each file is named by a SHA-256 of everything its
content depends on, so a changed source file or library version makes a new file rather than
reading a stale one; files are written whole or not at all (a temporary name, then a rename).
A folder that cannot be written, or a damaged file, costs only the time to derive the result
again: the cache never changes a result.
"""

import contextlib
import hashlib
import os
import pickle
import sys
import tempfile
from pathlib import Path

from .interrupts import signals_deferred


def cache_folder():
    """Where rotorcue keeps its cache (module docstring)."""
    if os.environ.get("ROTORCUE_CACHE"):
        return Path(os.environ["ROTORCUE_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "rotorcue"


def source_key(*modules):
    """The part of a cached result's key that its code makes: the Python version and each of
    ``modules``' source files (the caller adds the arguments and the libraries' versions)."""
    return "\n".join([sys.version, *(Path(module.__file__).read_text() for module in modules)])


def pickled(name, key, build):
    """``build()``, or the pickle of an earlier call with the same ``name`` and ``key`` (text).

    Parameters
    ----------
    name : str
        The file's stem (a readable prefix; the key's digest follows it).
    key : str
        Everything the result depends on (e.g. :func:`source_key`, the arguments, the versions of
        the libraries that derive it).
    build : callable
        Derives the result (picklable).
    """
    digest = hashlib.sha256(key.encode()).hexdigest()[:20]
    folder = cache_folder()
    path = folder / f"{name}_{digest}.pickle"
    try:
        with open(path, "rb") as handle:
            return pickle.load(handle)
    except Exception:  # noqa: BLE001 (none yet, or a damaged or foreign file: derived, and written)
        pass
    value = build()
    temporary = None
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with signals_deferred():  # made and named together: an interrupt cannot leave it behind
            descriptor, temporary = tempfile.mkstemp(dir=folder, prefix=f".{name}_")
        with os.fdopen(descriptor, "wb") as handle:
            pickle.dump(value, handle, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(temporary, path)
    except BaseException as failure:  # no writable cache, a full disk, an interrupt: no partial file
        if temporary is not None:
            with contextlib.suppress(OSError):
                os.unlink(temporary)
        if not isinstance(failure, (OSError, pickle.PicklingError)):
            raise  # (an unwritable cache or a full disk: the result all the same)
    return value
