"""Speed of the dependence engine against the ways it could be computed.

One batch shaped like the paper's data without re-sampling (230 motions of
300 frames and 21 joint angles, 8-bit quantised like glove data, with joints
that do not move in some motions) is timed with:

* ``spearman_matrix`` (the engine);
* a loop of ``pandas.DataFrame.corr(method="spearman")`` over the motions;
* a loop of ``scipy.stats.spearmanr`` over the motions (on the moving joints
  only: scipy returns NaN for the whole matrix when one column is constant);
* the literal eq. 5-8 (``spearman_from_copula``) on a few channel pairs,
  scaled up to every pair of every motion;
* the lower bound: one batched ``np.argsort`` along the frame axis plus one
  batched matrix product of the data.

It also times the other measures, and the latency of predicting one motion
against 23 templates with ``CopulaTemplateClassifier``, and the classifier's
fit + transform of ``--jobs-motions`` motions with ``n_jobs`` None (the
default, serial), 1 and 2 (threads over chunks; the default must never be
slower than serial, and 2 workers should not be slower either). Every time
is the best
of several repeats (the machine is shared); the latency is the median of many
calls. Run::

    python benchmarks/bench_dependence.py
"""

import argparse
import platform
import time

import numpy as np
import pandas as pd
from _harness import best_time, best_times
from scipy.stats import kendalltau, spearmanr

from skcopula.dependence import (
    blomqvist_matrix,
    gini_matrix,
    kendall_matrix,
    spearman_from_copula,
    spearman_matrix,
)


def glove_like(n_motions, n_frames, n_channels, seed=0):
    """Smooth joint angles from a few synergies, quantised to 8 bits."""
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 1.0, n_frames)
    n_syn = 4
    mixing = rng.normal(size=(n_motions, n_syn, n_channels))
    phase = rng.uniform(0.0, 1.0, size=(n_motions, n_syn, 1))
    speed = rng.uniform(0.5, 2.0, size=(n_motions, n_syn, 1))
    synergies = np.tanh(6.0 * (speed * t - phase))  # (n, n_syn, T)
    angles = np.einsum("nsf,nsc->nfc", synergies, mixing)
    angles += 0.05 * rng.normal(size=angles.shape)
    lo, hi = angles.min(axis=1, keepdims=True), angles.max(axis=1, keepdims=True)
    angles = np.round(255.0 * (angles - lo) / (hi - lo) * rng.uniform(0.2, 1.0))
    still = rng.random((n_motions, n_channels)) < 0.1  # joints that do not move
    angles[np.broadcast_to(still[:, None, :], angles.shape)] = 128.0
    return angles


def scipy_spearman_loop(X):
    """Loop of scipy.stats.spearmanr, constant joints left out and filled."""
    out = np.empty((X.shape[0], X.shape[2], X.shape[2]))
    for k, motion in enumerate(X):
        keep = np.flatnonzero(np.ptp(motion, axis=0) > 0)
        rho = np.zeros((X.shape[2], X.shape[2]))
        rho[np.ix_(keep, keep)] = spearmanr(motion[:, keep]).statistic
        np.fill_diagonal(rho, 1.0)
        out[k] = rho
    return out


def pandas_spearman_loop(X):
    """Loop of DataFrame.corr(method="spearman") over the motions."""
    return [pd.DataFrame(motion).corr(method="spearman") for motion in X]


def lower_bound(X):
    """One batched argsort along the frames and one batched matrix product."""
    np.argsort(X, axis=1)
    return np.matmul(X.transpose(0, 2, 1), X)


def literal_time(X, n_pairs, rng):
    """Time of eq. 5-8 per channel pair, scaled to every pair of every motion."""
    n, _, m = X.shape
    pairs = [
        (rng.integers(n), *rng.choice(m, size=2, replace=False)) for _ in range(n_pairs)
    ]
    start = time.perf_counter()
    for k, i, j in pairs:
        spearman_from_copula(X[k, :, i], X[k, :, j])
    per_pair = (time.perf_counter() - start) / n_pairs
    return per_pair * n * m * (m - 1) / 2


def predict_latency(X, n_classes, n_calls):
    """Median latency of predicting one motion against n_classes templates."""
    from skcopula import CopulaTemplateClassifier

    y = np.arange(X.shape[0]) % n_classes
    clf = CopulaTemplateClassifier().fit(X, y)
    one = X[:1]
    clf.predict(one)
    times = []
    for _ in range(n_calls):
        start = time.perf_counter()
        clf.predict(one)
        times.append(time.perf_counter() - start)
    return float(np.median(times))


def n_jobs_times(X, n_classes, repeat):
    """Fit + transform seconds of the classifier for n_jobs None, 1, 2."""
    from skcopula import CopulaTemplateClassifier

    y = np.arange(X.shape[0]) % n_classes
    return best_times(
        {
            f"n_jobs={jobs}": lambda jobs=jobs: (
                CopulaTemplateClassifier(n_jobs=jobs).fit(X, y).transform(X)
            )
            for jobs in (None, 1, 2)
        },
        repeat,
    )


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--motions", type=int, default=230)
    parser.add_argument("--frames", type=int, default=300)
    parser.add_argument("--channels", type=int, default=21)
    parser.add_argument("--repeat", type=int, default=7, help="repeats per timing")
    parser.add_argument("--literal-pairs", type=int, default=20)
    parser.add_argument("--classes", type=int, default=23)
    parser.add_argument("--calls", type=int, default=300, help="predict calls")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--jobs-motions", type=int, default=10000)
    args = parser.parse_args(argv)

    X = glove_like(args.motions, args.frames, args.channels, seed=args.seed)
    rng = np.random.default_rng(args.seed)
    n, T, m = X.shape
    n_still = int((np.ptp(X, axis=1) == 0).sum())
    print(f"data: {n} motions x {T} frames x {m} channels, 8-bit quantised,")
    print(f"      {n_still} constant (motion, channel) columns")
    print(f"numpy {np.__version__}, python {platform.python_version()}")
    print(f"best of {args.repeat} interleaved repeats\n")

    # Same answer first, then the times.
    ours = spearman_matrix(X)
    np.testing.assert_allclose(ours, scipy_spearman_loop(X), atol=1e-12)

    rows = best_times(
        {
            "spearman_matrix (engine)": lambda: spearman_matrix(X),
            "lower bound (argsort + matmul)": lambda: lower_bound(X),
            "pandas corr loop": lambda: pandas_spearman_loop(X),
            "scipy spearmanr loop": lambda: scipy_spearman_loop(X),
        },
        args.repeat,
    )
    rows["literal eq. 5-8 (scaled)"] = literal_time(X, args.literal_pairs, rng)
    engine = rows["spearman_matrix (engine)"]
    print(f"{'Spearman, whole batch':34s} {'seconds':>10s} {'x engine':>10s}")
    for name, seconds in rows.items():
        print(f"{name:34s} {seconds:10.4f} {seconds / engine:10.2f}")

    print("\nratios (targets):")
    print(
        f"  pandas loop / engine   = {rows['pandas corr loop'] / engine:7.2f}  (>= 3)"
    )
    print(
        f"  scipy loop / engine    = "
        f"{rows['scipy spearmanr loop'] / engine:7.2f}  (>= 5)"
    )
    print(
        f"  engine / lower bound   = "
        f"{engine / rows['lower bound (argsort + matmul)']:7.2f}  (<= 2.5)"
    )
    print(
        f"  literal / engine       = {rows['literal eq. 5-8 (scaled)'] / engine:7.0f}"
    )

    print(f"\n{'other measures, whole batch':34s} {'seconds':>10s} {'x spearman':>10s}")
    seconds = {}
    for name, func, rep in (
        ("kendall_matrix (tau-b)", kendall_matrix, 2),
        ("gini_matrix", gini_matrix, args.repeat),
        ("blomqvist_matrix", blomqvist_matrix, args.repeat),
    ):
        seconds[name] = best_time(lambda f=func: f(X), rep, clock="wall")[0]
        print(f"{name:34s} {seconds[name]:10.4f} {seconds[name] / engine:10.2f}")
    n_loop = min(n, 5)
    start = time.perf_counter()
    for k in range(n_loop):
        for i in range(m):
            for j in range(i + 1, m):
                kendalltau(X[k, :, i], X[k, :, j])
    scipy_tau = (time.perf_counter() - start) * n / n_loop
    print(f"{'scipy kendalltau loop (scaled)':34s} {scipy_tau:10.4f}")
    tau_ratio = scipy_tau / seconds["kendall_matrix (tau-b)"]
    print(f"  scipy kendalltau loop / kendall_matrix = {tau_ratio:.1f}")

    print(f"\npredict one {T} x {m} motion against {args.classes} templates:")
    try:
        latency = predict_latency(X, args.classes, args.calls)
    except ImportError as exc:  # pragma: no cover - depends on the checkout
        print(f"  CopulaTemplateClassifier not available: {exc}")
    else:
        print(
            f"  median of {args.calls} calls: {latency * 1e3:.3f} ms  (target < 1 ms)"
        )

    if args.jobs_motions:
        big = glove_like(args.jobs_motions, T, m, seed=args.seed + 1)
        times = n_jobs_times(big, args.classes, max(1, args.repeat // 3))
        print(
            f"\nfit + transform of {args.jobs_motions} motions, CopulaTemplateClassifier:"
        )
        for name, sec in times.items():
            print(
                f"  {name:12s} {sec:8.3f} s  {sec / times['n_jobs=1']:5.2f} x n_jobs=1"
            )


if __name__ == "__main__":
    main()
