"""Ledoit-Wolf weight of the unknown score: scikit-learn's against the Gram form.

Run: ``python benchmarks/bench_shrinkage.py [--sizes 100x1000,100x10000,...]
[--repeats 3]``

:class:`~skcopula.CopulaRecognizer` with ``reject_rate`` shrinks the
covariance of its feature table's within-class residuals by the Ledoit-Wolf
weight. :func:`sklearn.covariance.ledoit_wolf_shrinkage` forms ``p x p``
products of the residuals (``n p^2`` operations); the project's
``skcopula.rejection._ledoit_wolf_shrinkage`` takes the same two sums from
the smaller of ``R^T R`` and ``R R^T`` (``n^2 p`` for ``n < p``). For every
size ``n x p`` (motions x features; the recogniser has about 4,000 features
at 24 channels and 50,000 at 100) it prints both process CPU times (best of
``--repeats``), their ratio and the relative difference of the two weights.
One BLAS thread unless ``OPENBLAS_NUM_THREADS`` / ``OMP_NUM_THREADS`` are set.
"""

import argparse
import os
import sys
import time

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import numpy as np  # noqa: E402
from sklearn.covariance import ledoit_wolf_shrinkage  # noqa: E402

from skcopula.rejection import _ledoit_wolf_shrinkage  # noqa: E402


def _best(func, R, repeats):
    """Least process CPU seconds of ``func(R)`` over ``repeats`` calls, and its value."""
    best = np.inf
    for _ in range(repeats):
        start = time.process_time()
        value = func(R)
        best = min(best, time.process_time() - start)
    return best, float(value)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="100x1000,100x4000,100x16000,400x16000")
    parser.add_argument("--repeats", type=int, default=3)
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
        slow, expected = _best(
            lambda A: ledoit_wolf_shrinkage(A, assume_centered=True), R, args.repeats
        )
        fast, value = _best(_ledoit_wolf_shrinkage, R, args.repeats)
        diff = abs(value - expected) / max(abs(expected), 1e-300)
        print(
            f"{size:>12} {slow:10.3f} {fast:8.4f} {slow / max(fast, 1e-9):7.1f} "
            f"{value:8.4f} {diff:9.1e}",
            flush=True,
        )


if __name__ == "__main__":
    sys.exit(main())
