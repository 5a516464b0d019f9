"""Opening the text files users have: plain or gzipped, UTF-8 with or without a byte-order mark,
any line ends (LF, CRLF, CR). Anything else is refused in one line naming the file:

- UTF-16 or UTF-32 text (a byte-order mark of its own): convert it, e.g. ``iconv -t UTF-8``;
- binary data (NUL bytes in the first 64 kB, or bytes that are not UTF-8);
- a gzip file that is damaged.

Every reader of the package opens through :func:`open_text`, so all accept and refuse the same.
"""

import codecs
import gzip
import io
import zlib
from pathlib import Path

from .errors import RotorcueError

GZIP_MAGIC = b"\x1f\x8b"
_WIDE = {
    codecs.BOM_UTF32_LE: "UTF-32",
    codecs.BOM_UTF32_BE: "UTF-32",
    codecs.BOM_UTF16_LE: "UTF-16",
    codecs.BOM_UTF16_BE: "UTF-16",
}


class UnreadableFile(RotorcueError):
    """A file that is not UTF-8 text (or gzipped UTF-8 text)."""


def _check_head(head, path, what):
    for bom, name in _WIDE.items():  # UTF-32 LE starts with UTF-16 LE's mark: longest first
        if head.startswith(bom):
            raise UnreadableFile(
                f"{what} {str(path)!r} is {name} text; valid: UTF-8 (convert it, e.g. iconv -f {name} -t UTF-8)"
            )
    if b"\x00" in head:
        raise UnreadableFile(f"{what} {str(path)!r} is binary, not text; valid: a UTF-8 text file (or gzipped)")


def open_text(path, what="file"):
    """A text handle on ``path`` (UTF-8, BOM dropped, universal newlines; gunzipped if gzip).

    Decoding errors later in the file raise :class:`UnreadableFile` from the handle's reads
    when wrapped by :func:`reading`; the first 64 kB are checked here.
    """
    path = Path(path)
    try:
        raw = open(path, "rb")
    except FileNotFoundError:
        raise RotorcueError(f"{what} {str(path)!r} not found") from None
    except IsADirectoryError:
        raise RotorcueError(f"{what} {str(path)!r} is a folder; valid: a file") from None
    except PermissionError:
        raise RotorcueError(f"{what} {str(path)!r} cannot be read (permission denied)") from None
    try:
        zipped = raw.read(2) == GZIP_MAGIC
        raw.seek(0)
        if zipped:  # GzipFile(fileobj=...) would not close the file: let gzip own it
            raw.close()
            raw = gzip.open(path, "rb")
        buffered = io.BufferedReader(raw) if zipped else raw
        head = buffered.peek(65536)[:65536]
    except (OSError, EOFError, zlib.error) as exc:
        raw.close()
        raise UnreadableFile(f"{what} {str(path)!r} is a damaged gzip file: {exc}") from None
    _check_head(head, path, what)
    return io.TextIOWrapper(buffered, encoding="utf-8-sig", newline=None)


def read_text(path, what="file"):
    """The whole text of ``path`` (:func:`open_text`'s rules)."""
    with open_text(path, what) as handle, reading(path, what):
        return handle.read()


class reading:
    """Context manager turning a decoding or gzip error while reading into :class:`UnreadableFile`."""

    def __init__(self, path, what="file"):
        self.path, self.what = path, what

    def __enter__(self):
        return self

    def __exit__(self, kind, exc, tb):
        if kind is not None and issubclass(kind, UnicodeDecodeError):
            raise UnreadableFile(
                f"{self.what} {str(self.path)!r} is not UTF-8 text (byte {exc.start} of a block: "
                f"{exc.object[exc.start : exc.start + 1]!r}); valid: a UTF-8 text file"
            ) from None
        if kind is not None and issubclass(kind, (EOFError, zlib.error, gzip.BadGzipFile)):
            raise UnreadableFile(f"{self.what} {str(self.path)!r} is a damaged gzip file: {exc}") from None
        return False
