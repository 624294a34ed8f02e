"""Ledoit-Wolf weight of the unknown score: scikit-learn's against the Gram form.

Run: ``python benchmarks/bench_shrinkage.py [--sizes 100x1000,100x10000,...]
[--repeats 3] [--datasets all|none|vmg30,natops,...]``

:class:`~skcopula.CopulaRecognizer` with ``reject_rate`` shrinks the
covariance of its feature table's within-class residuals by the Ledoit-Wolf
weight. :func:`sklearn.covariance.ledoit_wolf_shrinkage` forms ``p x p``
products of the residuals (``n p^2`` operations); the project's
``skcopula._covariance.ledoit_wolf_shrinkage`` takes the same two sums from
the smaller of ``R^T R`` and ``R R^T`` (``n^2 p`` for ``n < p``). For every
size ``n x p`` (motions x features; the recogniser has about 4,000 features
at 24 channels and 50,000 at 100) it prints both process CPU times (best of
``--repeats``), their ratio and the relative difference of the two weights.

Then, on every development-panel set of ``../shared/data`` (skipped when
absent; ``benchmarks/_peer_data.py``), the fit of ``CopulaRecognizer`` on
every fourth motion: closed set, and with ``reject_rate=0.05`` once with
each of the two weights (process CPU seconds, best of ``--repeats``), and
the open-set fit over the closed-set one for both. One BLAS thread unless
``OPENBLAS_NUM_THREADS`` / ``OMP_NUM_THREADS`` are set.
"""

import argparse
import sys
import warnings

import numpy as np
from _harness import PANEL, best_time, load, pin_threads
from sklearn.covariance import ledoit_wolf_shrinkage

from skcopula import _covariance
from skcopula.recognizer import CopulaRecognizer

pin_threads()


def _sklearn_weight(R, gram=None):
    """scikit-learn's weight, in place of the Gram form (``gram`` unused)."""
    return float(ledoit_wolf_shrinkage(R, assume_centered=True))


def _fit_seconds(X, y, reject_rate, repeats):
    """Least process CPU seconds of ``CopulaRecognizer(reject_rate).fit``."""

    def fit():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            CopulaRecognizer(reject_rate=reject_rate).fit(X, y)

    return best_time(fit, repeats)[0]


def fit_table(names, repeats):
    """The recogniser's closed- and open-set fit with either weight, per set."""
    print(
        f"\n{'dataset':<13} {'motions':>7} {'closed s':>9} {'open s (sklearn)':>17} "
        f"{'open s (Gram)':>14} {'x closed (sklearn)':>19} {'x closed (Gram)':>16}"
    )
    for name in names:
        data = load(name)
        if data is None:
            print(f"{name:<13} (absent)")
            continue
        X, y = data[0], np.asarray(data[1])
        keep = np.arange(0, len(y), 4)  # one motion in four, every class
        X, y = [X[i] for i in keep], y[keep]
        closed = _fit_seconds(X, y, None, repeats)
        gram_weight = _covariance.ledoit_wolf_shrinkage
        _covariance.ledoit_wolf_shrinkage = _sklearn_weight
        try:
            slow = _fit_seconds(X, y, 0.05, repeats)
        finally:
            _covariance.ledoit_wolf_shrinkage = gram_weight
        fast = _fit_seconds(X, y, 0.05, repeats)
        print(
            f"{name:<13} {len(y):7d} {closed:9.3f} {slow:17.3f} {fast:14.3f} "
            f"{slow / closed:19.1f} {fast / closed:16.1f}",
            flush=True,
        )


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="100x1000,100x4000,100x16000,400x16000")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--datasets", default="all", help="all, none or a comma list")
    args = parser.parse_args(argv)
    print(
        f"{'n x p':>12} {'sklearn s':>10} {'Gram s':>8} {'ratio':>7} "
        f"{'weight':>8} {'rel diff':>9}"
    )
    rng = np.random.default_rng(0)
    for size in args.sizes.split(","):
        n, p = (int(v) for v in size.lower().split("x"))
        R = rng.normal(size=(n, p)) * rng.uniform(0.5, 2.0, p)
        R -= R.mean(axis=0)
        slow, expected = best_time(
            lambda R=R: float(ledoit_wolf_shrinkage(R, assume_centered=True)),
            args.repeats,
        )
        fast, value = best_time(
            lambda R=R: float(_covariance.ledoit_wolf_shrinkage(R)), args.repeats
        )
        diff = abs(value - expected) / max(abs(expected), 1e-300)
        print(
            f"{size:>12} {slow:10.3f} {fast:8.4f} {slow / max(fast, 1e-9):7.1f} "
            f"{value:8.4f} {diff:9.1e}",
            flush=True,
        )
    if args.datasets != "none":
        names = PANEL if args.datasets == "all" else args.datasets.split(",")
        fit_table(names, args.repeats)


if __name__ == "__main__":
    sys.exit(main())
