"""Outputs that are whole or absent and never destroy what was there.

Every file or folder is written under a hidden temporary name beside its target and *staged*;
the transaction the command runs in puts everything in place at its end, or nothing:

    with transaction():                     # the command line wraps each command in one
        with atomic_path("trace.csv") as tmp:   # tmp: ".trace.csv.<random>.part.csv" beside it
            write(tmp)                          # an exception (or Ctrl-C) removes tmp
        with atomic_folder("reports/mte") as tmp:
            build(tmp)
    # success: every target that existed is set aside, every staged output renamed onto its
    # target, then the set-aside copies removed. Any failure on the way (a rename refused, a
    # signal) puts the old ones back: what existed before the command is unchanged.

Outside a transaction (a library call) each output is put in place when its block ends.

The rules the command line checks before any work (:func:`check_replaceable`):

- an output honours the umask (temporary files are made private by ``mkstemp``; they are given
  the mode an ordinary ``open`` would have before they are renamed into place);
- a command never writes onto one of its inputs, onto a folder, a device or a broken link, nor
  onto a file rotorcue did not make, unless ``--force``. rotorcue recognises what it made by a
  stamp each format carries: figures have ``rotorcue`` in their metadata (PNG, SVG, PDF, PS,
  EPS), washout files in their first comment line, report folders hold ``build.json``, and a
  trace CSV is a header row starting with ``t`` (the one kind of CSV rotorcue writes). A link
  to a regular file is written through: the file it names is replaced, the link is kept.
"""

import os
import re
import shutil
import tempfile
import threading
from contextlib import contextmanager
from pathlib import Path

from .errors import RotorcueError
from .interrupts import signals_deferred

STAMP = "rotorcue"  # in the metadata of every figure and the first line of every washout file
FIGURE_METADATA = {  # the metadata key matplotlib writes for each format that has one
    "png": "Software",
    "svg": "Creator",
    "pdf": "Creator",
    "ps": "Creator",
    "eps": "Creator",
}
_TRACE_HEADER = re.compile(rb"^(\xef\xbb\xbf)?t(,[A-Za-z_][A-Za-z0-9_.]*)*\r?$")


def figure_formats():
    """File extensions matplotlib can write (without the dot)."""
    from matplotlib.figure import Figure

    return sorted(Figure().canvas.get_supported_filetypes())


def figure_metadata(path):
    """The metadata :func:`rotorcue.plots.save` gives ``savefig`` for ``path``: rotorcue's stamp
    where the format has a field for it (PNG, SVG, PDF, PS, EPS), else none."""
    from . import __version__

    key = FIGURE_METADATA.get(Path(path).suffix.lower().lstrip("."))
    return {key: f"{STAMP} {__version__} (matplotlib)"} if key else None


def umask():
    """The process's umask, read without changing it (Linux's /proc; elsewhere set and reset)."""
    try:
        with open("/proc/self/status") as handle:
            for line in handle:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except OSError:
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _ordinary_mode(path, folder=False):
    """Give ``path`` the mode ``open``/``mkdir`` would have given it under the umask."""
    os.chmod(path, (0o777 if folder else 0o666) & ~umask())


def made_by_rotorcue(path):
    """Whether the existing file or folder ``path`` carries rotorcue's stamp (module docstring)."""
    path = Path(path)
    if path.is_dir():
        return (path / "build.json").is_file()
    suffix = path.suffix.lower()
    try:
        with open(path, "rb") as handle:
            head = handle.read(65536)
            if suffix == ".csv":
                return bool(_TRACE_HEADER.match(head.split(b"\n", 1)[0]))
            if suffix in (".toml", ".md"):
                return STAMP.encode() in head.split(b"\n", 1)[0]
            handle.seek(max(0, os.fstat(handle.fileno()).st_size - 65536))
            return STAMP.encode() in head or STAMP.encode() in handle.read()
    except OSError:
        return False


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
    folder = _folder_of(path)
    if not folder.is_dir():
        raise RotorcueError(f"{option} = {str(path)!r}: folder {str(folder)!r} does not exist")
    if not os.access(folder, os.W_OK):
        raise RotorcueError(f"{option} = {str(path)!r}: folder {str(folder)!r} is not writable")
    return path


def check_replaceable(path, option, force=False, inputs=()):
    """Refuse an output that would destroy something: one of ``inputs``, a folder, a device, a
    broken link, or (without ``force``) a file rotorcue did not make. Returns the path written
    (a link's target)."""
    path = Path(path)
    shown = f"{option} = {str(path)!r}"
    for source in inputs:
        if _same(path, source):
            raise RotorcueError(f"{shown} is an input of this command; valid: another file name")
    if path.is_symlink():
        target = Path(os.path.realpath(path))
        if not target.exists():
            raise RotorcueError(f"{shown} is a broken link (to {str(target)!r}); valid: a file name")
        if not target.is_file():
            raise RotorcueError(f"{shown} is a link to {str(target)!r}, not a regular file; valid: a file name")
        return check_replaceable(target, option, force, inputs)
    if not os.path.lexists(path):
        return path
    if path.is_dir():
        raise RotorcueError(f"{shown} is a folder; valid: a file name")
    if not path.is_file():
        raise RotorcueError(f"{shown} is not a regular file (a device or pipe); valid: a file name")
    if not force and not made_by_rotorcue(path):
        raise RotorcueError(
            f"{shown} exists and was not written by rotorcue; valid: another file name, or --force to replace it"
        )
    return path


def check_folder_replaceable(path, option, force=False):
    """Refuse to replace a folder rotorcue did not make (no ``build.json``) or a file where the
    folder goes, unless ``force``; and, either way, one whose contents cannot all be removed."""
    path = Path(path)
    shown = f"{option} = {str(path)!r}"
    if not os.path.lexists(path):
        return path
    if not path.is_dir() or path.is_symlink():
        if not force:
            raise RotorcueError(
                f"{shown} is in the way: a file, not a report folder; valid: another --out folder, "
                "or --force to replace it"
            )
        return path
    if not force and not made_by_rotorcue(path):
        raise RotorcueError(
            f"{shown} is a folder rotorcue did not make (no build.json); valid: another --out folder, or --force"
        )
    for folder, _, _ in os.walk(path):
        if not os.access(folder, os.W_OK | os.X_OK):
            raise RotorcueError(
                f"{shown}: {folder!r} is not writable, so the old report could not be removed; "
                "valid: a writable folder (chmod u+w), or another --out folder"
            )
    return path


def _same(a, b):
    try:
        return os.path.samefile(a, b)
    except OSError:
        return os.path.realpath(a) == os.path.realpath(b)


def _folder_of(path):
    path = Path(path)
    return path.parent if str(path.parent) else Path(".")


def _written_path(path):
    """Where writing ``path`` lands: a link to a regular file is written through."""
    path = Path(path)
    return Path(os.path.realpath(path)) if path.is_symlink() and Path(os.path.realpath(path)).is_file() else path


class Transaction:
    """The outputs of one command: staged (temporary, target) pairs, put in place together by
    :meth:`commit` or removed by :meth:`rollback`; folders made for them are removed again on
    rollback when empty."""

    def __init__(self):
        self.staged = []
        self.made = []
        self.placed = []  # the targets put in place (what the command wrote), after commit

    def stage(self, temporary, target):
        target = Path(target)
        if any(_same_target(target, t) for _, t in self.staged):
            Path(temporary).unlink(missing_ok=True) if Path(temporary).is_file() else shutil.rmtree(temporary, True)
            raise RotorcueError(f"{str(target)!r} is written twice by this command; valid: distinct output names")
        self.staged.append((Path(temporary), target))

    def make_folder(self, path):
        """``mkdir -p path``, remembering what it made (removed on rollback if left empty)."""
        path = Path(path)
        missing = []
        while not path.exists():
            missing.append(path)
            path = path.parent
        for folder in reversed(missing):
            self.made.append(folder)  # first: a signal right after mkdir still finds it to remove
            folder.mkdir()

    def commit(self):
        """Put every staged output in place, or (on any failure) none and the old ones back."""
        with signals_deferred():
            aside, placed = [], []
            try:
                for temporary, target in self.staged:
                    if os.path.lexists(target):
                        holder = Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".old", dir=target.parent))
                        aside.append((holder, target))
                        _set_aside(target, holder / target.name, link=temporary.is_file())
                for temporary, target in self.staged:
                    os.replace(temporary, target)
                    placed.append(target)
            except BaseException:
                for target in reversed(placed):
                    _remove(target)
                for holder, target in reversed(aside):
                    if os.path.lexists(holder / target.name):
                        if os.path.lexists(target):
                            _remove(target)
                        os.replace(holder / target.name, target)
                    _remove(holder)
                self._discard()
                raise
            for holder, _ in aside:
                _remove(holder)
            self.placed, self.staged = placed, []

    def rollback(self):
        """Remove every staged output and every folder made for them (if empty)."""
        with signals_deferred():
            self._discard()

    def _discard(self):
        for temporary, _ in self.staged:
            _remove(temporary)
        self.staged = []
        for folder in reversed(self.made):
            try:
                folder.rmdir()
            except OSError:
                pass
        self.made = []


def _same_target(a, b):
    return os.path.abspath(a) == os.path.abspath(b)


def _set_aside(target, holder, link=True):
    """Move ``target`` into its holder folder; a file replaced by a file is hard-linked there, so
    the target never disappears before its replacement is renamed onto it."""
    if link and target.is_file() and not target.is_symlink():
        try:
            os.link(target, holder)
            return
        except OSError:
            pass
    os.replace(target, holder)


def _remove(path):
    path = Path(path)
    if path.is_dir() and not path.is_symlink():
        shutil.rmtree(path, ignore_errors=True)
    elif os.path.lexists(path):
        try:
            path.unlink()
        except OSError:
            pass


class _Running(threading.local):
    def __init__(self):
        self.stack = []  # this thread's running transactions, innermost last


_running = _Running()


@contextmanager
def transaction(join=True):
    """Collect what the block writes (:func:`atomic_path`, :func:`atomic_folder`); put it all in
    place when the block succeeds, nothing when it fails. Inside another transaction of the
    thread it joins that one (the outermost decides), unless ``join`` is False: an output of its
    own, such as a server's save while the command that started the server runs."""
    if join and _running.stack and _running.stack[-1] is not None:
        yield _running.stack[-1]
        return
    current = Transaction()
    _running.stack.append(current)
    try:
        yield current
    except BaseException:
        current.rollback()
        raise
    else:
        current.commit()
    finally:
        _running.stack.remove(current)


def _stage(temporary, target):
    if _running.stack:
        _running.stack[-1].stage(temporary, target)
        return
    single = Transaction()
    single.stage(temporary, target)
    single.commit()


@contextmanager
def atomic_path(path):
    """Yield a temporary file path beside ``path`` (with the umask's mode); stage it for
    ``path`` if the block succeeds, remove it otherwise. The temporary name keeps the extension
    (matplotlib infers the format)."""
    path = _written_path(path)
    temporary = None
    try:
        with signals_deferred():  # a signal cannot fall between making the file and naming it here
            handle, temporary = tempfile.mkstemp(
                prefix=f".{path.name}.", suffix=f".part{path.suffix}", dir=_folder_of(path)
            )
            os.close(handle)
        _ordinary_mode(temporary)
        yield Path(temporary)
        _stage(temporary, path)
    except BaseException:
        if temporary is not None:
            Path(temporary).unlink(missing_ok=True)
        raise


@contextmanager
def atomic_folder(path):
    """Yield a temporary folder beside ``path`` (with the umask's mode); stage it for ``path``
    if the block succeeds (the old folder is removed only once the new one is in place),
    remove it otherwise."""
    path = Path(path)
    temporary = None
    try:
        with signals_deferred():  # a signal cannot fall between making the folder and naming it here
            temporary = Path(tempfile.mkdtemp(prefix=f".{path.name}.", suffix=".part", dir=_folder_of(path)))
        _ordinary_mode(temporary, folder=True)
        yield temporary
        _stage(temporary, path)
    except BaseException:
        if temporary is not None:
            shutil.rmtree(temporary, ignore_errors=True)
        raise


def command_outputs():
    """The command line's transaction (:func:`transaction`)."""
    return transaction()
