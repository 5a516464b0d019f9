"""CasADi functions compiled to C, cached on disk, loaded back; the function itself where no C
compiler is available.

:func:`compiled` generates the function's C source (``casadi.CodeGenerator``), compiles it once
with the system C compiler into a shared library named by the SHA-256 of the source and the
flags, and loads it with ``casadi.external``. The library is kept in ``$ROTORCUE_CACHE`` (default
``$XDG_CACHE_HOME/rotorcue`` or ``~/.cache/rotorcue``), so a second run, or another process, loads
it without compiling. The compiled function evaluates the same expression graph as CasADi's
virtual machine (results agree to round-off, tested). ``ROTORCUE_COMPILE=0`` turns compiling
off; without a compiler (``cc``, ``gcc`` or ``clang`` on the PATH) or a writable cache the
function is returned as it is.
"""

import hashlib
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import casadi as ca

from .cache import cache_folder

FLAGS = ("-O0",)  # a 60 s 6-DOF flight step compiles in ~3 s and runs ~8x faster than the VM (-O1: ~14 s, ~16x)


def compiler():
    """The C compiler found on the PATH, or None (also when ``ROTORCUE_COMPILE=0``)."""
    if os.environ.get("ROTORCUE_COMPILE", "1") == "0":
        return None
    return next((found for name in ("cc", "gcc", "clang") if (found := shutil.which(name))), None)


def compiled(function, flags=FLAGS):
    """``function`` compiled to C and loaded back, or ``function`` itself (module docstring).

    Parameters
    ----------
    function : casadi.Function
    flags : tuple of str
        Compiler flags.

    Returns
    -------
    casadi.Function
        Same name, inputs and outputs.
    """
    cc = compiler()
    if cc is None:
        return function
    generator = ca.CodeGenerator(f"{function.name()}.c", {"with_header": False})
    generator.add(function)
    source = generator.dump()
    key = hashlib.sha256((source + " ".join(flags)).encode()).hexdigest()[:20]
    try:
        folder = cache_folder()
        folder.mkdir(parents=True, exist_ok=True)
        library = folder / f"{function.name()}_{key}.so"
        if not library.exists():
            _build(cc, source, library, flags)
        return ca.external(function.name(), str(library))
    except (OSError, RuntimeError, subprocess.CalledProcessError):
        return function  # no writable cache or a failed build: CasADi's virtual machine


def _build(cc, source, library, flags):
    """Compile to a temporary name in the cache folder, then rename (whole or absent)."""
    with tempfile.TemporaryDirectory(dir=library.parent) as work:
        c_file, out = Path(work) / "source.c", Path(work) / library.name
        c_file.write_text(source)
        subprocess.run(
            [cc, *flags, "-fPIC", "-shared", str(c_file), "-o", str(out), "-lm"],
            check=True,
            capture_output=True,
            timeout=600,
        )
        os.replace(out, library)
