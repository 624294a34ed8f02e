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
* :data:`PANEL`, :func:`load` and :func:`default_split`: the development panel
  (``benchmarks/_peer_data.py``, read through the package's own readers).
* :func:`registered`: a method of the package's registry, the one source of
  the paper's methods and of the recogniser.
* :class:`AeonInput`, :class:`AeonOnMotions`, :func:`has_aeon` and
  :func:`minirocket_ridge`: the peers from aeon (the ``peers`` extra), fed
  the same motions through one re-sampling rule.

Scripts are run from the repository (``python benchmarks/NAME.py``), so this
folder is on ``sys.path`` and ``import _harness`` finds this module.
"""

import os
import time
import warnings

import numpy as np
from _peer_data import DATA, PANEL, UEA, default_split, load
from sklearn.base import BaseEstimator, ClassifierMixin, TransformerMixin
from sklearn.linear_model import RidgeClassifierCV
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import StandardScaler
from threadpoolctl import threadpool_limits

from skcopula.preprocessing import resample

__all__ = [
    "AEON_MIN_LENGTH",
    "AEON_PEERS",
    "DATA",
    "PANEL",
    "UEA",
    "AeonInput",
    "AeonOnMotions",
    "best_time",
    "best_times",
    "default_split",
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


def best_time(func, repeats=3, clock="cpu", setup=None):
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
    setup : callable, optional
        Called without arguments before every call of ``func``, off the
        clock (to reset the state that ``func`` changes).

    Returns
    -------
    seconds : float
    result : object
        What the last call returned.
    """
    now = _clock(clock)
    best, result = np.inf, None
    for _ in range(repeats):
        if setup is not None:
            setup()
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


#: aeon's peers: name -> (module, class). MultiRocket-Hydra needs torch.
AEON_PEERS = {
    "minirocket": ("aeon.classification.convolution_based", "MiniRocketClassifier"),
    "multirocket-hydra": (
        "aeon.classification.convolution_based",
        "MultiRocketHydraClassifier",
    ),
    "quant": ("aeon.classification.interval_based", "QUANTClassifier"),
}
#: Shortest length a peer takes (shorter motions are linearly re-sampled up
#: to it): MiniRocket's dilations need 9 frames, MultiRocket's 9 first
#: differences 10 (at 9 frames aeon 1.6 raises a broadcasting error).
AEON_MIN_LENGTH = {"minirocket": 9, "multirocket-hydra": 10, "quant": 1}


class AeonInput(TransformerMixin, BaseEstimator):
    """Motions linearly re-sampled to one length, channel-major.

    ``length="median"`` is the median training length; an int is that
    length. Either is raised to ``min_length`` (9 frames by default,
    MiniRocket's shortest). aeon takes ``(n_motions, n_channels, n_frames)``
    arrays.
    """

    def __init__(self, length="median", min_length=9):
        self.length = length
        self.min_length = min_length

    def fit(self, X, y=None):
        length = self.length
        if length == "median":
            length = int(np.median([len(m) for m in X]))
        self.length_ = max(self.min_length, int(length))
        return self

    def transform(self, X):
        return np.transpose(resample(X, self.length_, method="linear"), (0, 2, 1))


class AeonOnMotions(ClassifierMixin, BaseEstimator):
    """An aeon classifier of :data:`AEON_PEERS` on motions through :class:`AeonInput`.

    ``length`` is :class:`AeonInput`'s, raised to the peer's shortest
    (:data:`AEON_MIN_LENGTH`: PenDigits' 8-point motions are re-sampled up to
    9 frames for MiniRocket, 10 for MultiRocket-Hydra). Every peer runs with
    ``n_jobs=1`` (and torch, for MultiRocket-Hydra, on one thread).
    """

    def __init__(self, peer="minirocket", length="median", random_state=0):
        self.peer = peer
        self.length = length
        self.random_state = random_state

    def fit(self, X, y):
        import importlib

        module, name = AEON_PEERS[self.peer]
        cls = getattr(importlib.import_module(module), name)
        self.input_ = AeonInput(self.length, AEON_MIN_LENGTH[self.peer]).fit(X)
        self.length_ = self.input_.length_
        params = {"random_state": self.random_state}
        if "n_jobs" in cls().get_params():
            params["n_jobs"] = 1
        self.model_ = cls(**params)
        if self.peer == "multirocket-hydra":
            import torch

            torch.set_num_threads(1)  # Hydra's convolutions: one thread, too
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            self.model_.fit(self.input_.transform(X), np.asarray(y))
        self.classes_ = self.model_.classes_
        return self

    def predict(self, X):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            return self.model_.predict(self.input_.transform(X))


def minirocket_ridge():
    """MiniRocket features, standardised, in a ridge classifier with decision scores."""
    from aeon.transformations.collection.convolution_based import MiniRocket

    return make_pipeline(
        AeonInput(),
        MiniRocket(random_state=0, n_jobs=1),
        StandardScaler(),
        RidgeClassifierCV(alphas=np.logspace(-3, 3, 10)),
    )
