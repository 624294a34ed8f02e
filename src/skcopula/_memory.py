"""How much memory is left, and a clear refusal of what cannot fit (private).

A reader or a computation whose result would not fit in the memory left
raises a ``ValueError`` that says what was asked, how large it is and what
to do, before it allocates anything, instead of a bare ``MemoryError`` after
gigabytes of allocation (or the system's out-of-memory killer).
"""

import os

__all__ = ["SMALL_REQUEST", "available_memory", "check_fits_in_memory"]

#: Bytes below which :func:`check_fits_in_memory` asks the system nothing (when
#: not given ``available``): reading ``/proc/meminfo`` costs about 35 us, a
#: noticeable share of predicting one motion (about 0.5 ms), and an
#: allocation this small is not where a clear refusal is needed.
SMALL_REQUEST = 64 * 2**20


def available_memory():
    """Bytes of memory available to a new allocation, or None where unknown.

    Linux's ``MemAvailable`` (free memory plus what the page cache can give
    back), else the free physical pages.

    Examples
    --------
    >>> from skcopula._memory import available_memory
    >>> memory = available_memory()
    >>> memory is None or memory > 0
    True
    """
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None


def check_fits_in_memory(n_bytes, what, advice, available=None):
    """Raise a ValueError when ``n_bytes`` exceed the memory available.

    Parameters
    ----------
    n_bytes : int
        Size of what is about to be allocated.
    what : str
        What it is, for the message ("the 10000 x 10000 dependence
        matrices of 40 motions").
    advice : str
        What to do instead.
    available : int, default=None
        The memory available; None asks :func:`available_memory`, except for
        requests below :data:`SMALL_REQUEST`, which then always pass.

    Examples
    --------
    >>> from skcopula._memory import check_fits_in_memory
    >>> check_fits_in_memory(8, "one float", "", available=100)
    >>> check_fits_in_memory(800, "100 floats", "Use fewer.", available=100)
    Traceback (most recent call last):
    ...
    ValueError: 100 floats need about 0.0 GiB (800 bytes), more than the 0.0 GiB of memory available. Use fewer.
    """
    if available is None:
        if n_bytes < SMALL_REQUEST:
            return
        available = available_memory()
    if available is not None and n_bytes > available:
        raise ValueError(
            f"{what} need about {n_bytes / 2**30:.1f} GiB ({n_bytes} bytes), more "
            f"than the {available / 2**30:.1f} GiB of memory available. {advice}"
        )
