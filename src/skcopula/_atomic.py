"""Atomic writes: a unique temporary file beside the destination, then a rename.

Every file skcopula writes for the user (a saved model, ``skcopula
predict --out``, the files of ``skcopula benchmark --out``, a download)
goes through :func:`write_all`: each file is first written to a temporary
file of a unique name (:func:`tempfile.mkstemp`) in the destination's own
folder, so that two overlapping runs never write into one temporary file;
:func:`os.replace` then puts it in place in one step (on one file system),
so a reader sees the old file or the new one, never a part. On any failure
the temporary files are removed and the destinations are left as they were.
"""

import os
import tempfile
from pathlib import Path

__all__ = ["temporary_path", "write_all", "write_atomic"]


def _umask():
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def temporary_path(folder, name):
    """A new empty file of a unique hidden name in ``folder``, for ``name``.

    Its permissions are those of a file created by ``open`` (``0o666`` less
    the umask), not :func:`tempfile.mkstemp`'s ``0o600``, so that the file
    it becomes is readable as any other.

    Examples
    --------
    >>> import tempfile
    >>> from skcopula._atomic import temporary_path
    >>> tmp = temporary_path(tempfile.mkdtemp(), "model.skops")
    >>> tmp.name.startswith(".model.skops.") and tmp.name.endswith(".part")
    True
    """
    fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=".part", dir=folder)
    try:
        os.fchmod(fd, 0o666 & ~_umask())
    except (AttributeError, OSError):  # pragma: no cover - not on every system
        pass
    finally:
        os.close(fd)
    return Path(tmp)


def write_all(files):
    """Write several files atomically: all to temporaries first, then renamed.

    Parameters
    ----------
    files : dict
        ``{destination path: write}`` where ``write(tmp)`` writes the content
        to the path ``tmp``.

    Returns
    -------
    paths : list of Path
        The destinations, in the order given.

    Examples
    --------
    >>> import tempfile
    >>> from pathlib import Path
    >>> from skcopula._atomic import write_all
    >>> folder = Path(tempfile.mkdtemp())
    >>> paths = write_all({folder / "a.txt": lambda p: Path(p).write_text("a")})
    >>> paths[0].read_text(), [p.name for p in folder.iterdir()]
    ('a', ['a.txt'])
    """
    done = []
    try:
        for path, write in files.items():
            path = Path(path)
            tmp = temporary_path(path.parent, path.name)
            done.append((tmp, path))
            write(tmp)
        for tmp, path in done:
            os.replace(tmp, path)
    finally:
        for tmp, _ in done:
            tmp.unlink(missing_ok=True)
    return [path for _, path in done]


def write_atomic(path, write):
    """Write one file atomically with ``write(tmp)``; return its path."""
    return write_all({path: write})[0]
