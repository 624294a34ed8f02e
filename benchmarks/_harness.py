"""What every benchmark script shares: threads, clocks, the panel, the peers.

One place for the pieces that the scripts under ``benchmarks/`` would
otherwise each write again:

* :func:`pin_threads`: BLAS and OpenMP on a fixed number of threads (one by
  default), in this process and in the processes it starts. On a shared
  machine a threaded BLAS call can be slower by an order of magnitude than a
  serial one, so timings compare methods each on one thread.
* :func:`best_time`, :func:`best_times` and :func:`timed`: the clocks. Process
  CPU seconds (``"cpu"``, :func:`time.process_time`: every thread of this
  process) move less with the other jobs of a shared machine than the wall
  clock (``"wall"``, :func:`time.perf_counter`); every script says which it
  prints.
* :data:`PANEL` and :func:`load`: the development panel
  (``benchmarks/_peer_data.py``, read through the package's own readers).
* :func:`registered`: a method of the package's registry, the one source of
  the paper's methods and of the recogniser.
* :class:`AeonInput`, :func:`has_aeon` and :func:`minirocket_ridge`: the
  peer from aeon (the ``peers`` extra), fed the same motions.

Scripts are run from the repository (``python benchmarks/NAME.py``), so this
folder is on ``sys.path`` and ``import _harness`` finds this module.
"""

import os
import time

import numpy as np
from _peer_data import DATA, PANEL, UEA, load
from sklearn.base import BaseEstimator, TransformerMixin
from sklearn.linear_model import RidgeClassifierCV
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import StandardScaler
from threadpoolctl import threadpool_limits

from skcopula.preprocessing import resample

__all__ = [
    "DATA",
    "PANEL",
    "UEA",
    "AeonInput",
    "best_time",
    "best_times",
    "has_aeon",
    "load",
    "minirocket_ridge",
    "pin_threads",
    "registered",
    "timed",
]

#: Name -> clock of :func:`best_time` and :func:`best_times`.
CLOCKS = {"cpu": time.process_time, "wall": time.perf_counter}

_THREAD_VARIABLES = (
    "OMP_NUM_THREADS",
    "OPENBLAS_NUM_THREADS",
    "MKL_NUM_THREADS",
    "NUMBA_NUM_THREADS",
)


def pin_threads(n_threads=1):
    """Run BLAS and OpenMP on ``n_threads`` threads, here and in child processes.

    The environment variables are set only where the caller has not set them
    (so ``OMP_NUM_THREADS=2 python benchmarks/...`` still wins) and reach the
    processes this one starts; the thread pools already loaded in this
    process are limited through :mod:`threadpoolctl` to the same number.
    """
    for name in _THREAD_VARIABLES:
        os.environ.setdefault(name, str(n_threads))
    threadpool_limits(limits=int(os.environ["OPENBLAS_NUM_THREADS"]))


def _clock(clock):
    try:
        return CLOCKS[clock]
    except KeyError:
        raise ValueError(
            f"clock must be one of {sorted(CLOCKS)}; got {clock!r}."
        ) from None


def best_time(func, repeats=3, clock="cpu"):
    """Least seconds of ``repeats`` calls of ``func()``, and the last result.

    Parameters
    ----------
    func : callable
        Called without arguments.
    repeats : int, default=3
        Number of calls; the least time is the one least disturbed by the
        other jobs of the machine.
    clock : {"cpu", "wall"}, default="cpu"
        Process CPU seconds or wall-clock seconds.

    Returns
    -------
    seconds : float
    result : object
        What the last call returned.
    """
    now = _clock(clock)
    best, result = np.inf, None
    for _ in range(repeats):
        start = now()
        result = func()
        best = min(best, now() - start)
    return best, result


def best_times(funcs, repeats=3, clock="wall"):
    """Least seconds of each function of ``{name: func}``, timed in turns.

    Every round calls every function once, so that a busy spell of the
    machine falls on all of them instead of on whichever runs during it.
    """
    now = _clock(clock)
    best = dict.fromkeys(funcs, np.inf)
    for _ in range(repeats):
        for name, func in funcs.items():
            start = now()
            func()
            best[name] = min(best[name], now() - start)
    return best


def timed(func):
    """``(result, wall seconds, process CPU seconds)`` of one call of ``func()``."""
    wall, cpu = time.perf_counter(), time.process_time()
    result = func()
    return result, time.perf_counter() - wall, time.process_time() - cpu


def registered(name, **params):
    """The registry's method ``name`` (``random_state=0``), with ``params``."""
    from skcopula.experiments.registry import make_method

    return make_method(name, random_state=0, **params)


def has_aeon():
    """Whether aeon (the ``peers`` extra) is importable."""
    try:
        import aeon  # noqa: F401
    except ImportError:
        return False
    return True


class AeonInput(TransformerMixin, BaseEstimator):
    """Motions linearly re-sampled to the median training length, channel-major.

    The length is at least 9 frames, MiniRocket's shortest; aeon takes
    ``(n_motions, n_channels, n_frames)`` arrays.
    """

    def fit(self, X, y=None):
        self.length_ = max(9, int(np.median([len(m) for m in X])))
        return self

    def transform(self, X):
        return np.transpose(resample(X, self.length_, method="linear"), (0, 2, 1))


def minirocket_ridge():
    """MiniRocket features, standardised, in a ridge classifier with decision scores."""
    from aeon.transformations.collection.convolution_based import MiniRocket

    return make_pipeline(
        AeonInput(),
        MiniRocket(random_state=0, n_jobs=1),
        StandardScaler(),
        RidgeClassifierCV(alphas=np.logspace(-3, 3, 10)),
    )
