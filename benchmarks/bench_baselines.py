"""Speed and recognition of the baselines next to the empirical-copula method.

Run from the repository root::

    python benchmarks/bench_baselines.py                       # speed + synthetic
    python benchmarks/bench_baselines.py --vmg30 DIR --natops DIR
    python benchmarks/bench_baselines.py --sweep --vmg30 DIR --natops DIR

Every method is a registered one (:func:`~skcopula.experiments.registry.make_method`)
and every rate comes from :func:`~skcopula.experiments.run_benchmark`, so
the numbers are those of ``skcopula benchmark`` on the same data.

Part 1 times ``fit`` and ``predict`` of the paper's methods (and
``HMM-paper``) on paper-sized synthetic data (23 classes x 10 motions of
about 300 frames x 21 channels, ``make_hand_motions("both", n_subjects=1,
random_state=0)``): (a) every frame (``n_points=None``), all 230 motions
train and all are predicted; (b) one fold of the paper's protocol (one
motion per class trains, nine test) at k = 15 and 30, best of three.

Part 2: recognition rates under the ``tenth`` protocol (ten parts per class,
one trains, each in turn; parts shuffled with seed 0) at k = 15 and 30, on
the first subject of the built-in ``both`` data (23 classes) and on the recordings given: ``--vmg30`` the VMG30 glove
grasps (``datasets/dataset/`` of the GitHub repository LucaPalumbo/dataglove,
per-trial ``.txt`` files, two leading columns dropped), ``--natops`` a
folder with UEA NATOPS' ``NATOPS_TRAIN.ts`` and ``NATOPS_TEST.ts`` (for
example ``skcopula.datasets.fetch_uea("NATOPS")``'s folder), pooled.

``--sweep``: other configurations of the baselines, registered here as
methods, at k = 20 on the same protocol.
"""

import argparse
import warnings

from _harness import best_time
from sklearn.base import clone
from sklearn.pipeline import make_pipeline

from skcopula import LowPassResampler
from skcopula.baselines import (
    GMMSequenceClassifier,
    HMMSequenceClassifier,
    TimeClusteringClassifier,
)
from skcopula.datasets import load_dataset, make_hand_motions
from skcopula.exceptions import SkcopulaWarning
from skcopula.experiments import register_method, run_benchmark
from skcopula.experiments.registry import make_method
from skcopula.model_selection import InvertedStratifiedKFold

METHODS = ["EC", "TC", "GMM", "HMM", "HMM-paper"]


def _best_of(func, repeats):
    """Least wall seconds of ``repeats`` calls of ``func``."""
    return best_time(func, repeats, clock="wall")[0]


def bench_speed():
    X, y = make_hand_motions("both", n_subjects=1, random_state=0, return_X_y=True)
    lengths = [len(m) for m in X]
    print(
        f"synthetic paper-sized data: {len(X)} motions, {len(set(y))} classes, "
        f"{min(lengths)}-{max(lengths)} frames, {X[0].shape[1]} channels"
    )
    train, test = next(InvertedStratifiedKFold(n_splits=10).split(X, y))
    Xtr, Xte = [X[i] for i in train], [X[i] for i in test]
    print("| method | fit all | predict all | fit k=15 | predict k=15 "
          "| fit k=30 | predict k=30 | (fit+predict) / EC at k=30 |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|")
    ec = None
    for name in METHODS:
        est = make_method(name, random_state=0)
        cells = [_best_of(lambda e=est: e.fit(X, y), 1)]
        cells.append(_best_of(lambda e=est: e.predict(X), 1))
        for k in (15, 30):
            est = make_method(name, n_points=k, random_state=0)
            cells.append(_best_of(lambda e=est: e.fit(Xtr, y[train]), 3))
            cells.append(_best_of(lambda e=est: e.predict(Xte), 3))
        ec = ec or cells[4] + cells[5]
        ratio = (cells[4] + cells[5]) / ec
        print(f"| {name} | " + " | ".join(f"{c:.3f} s" for c in cells)
              + f" | {ratio:.1f}x |")  # fmt: skip


def _table(X, y, methods, n_points, n_jobs):
    """Rate mean ± std (ddof=1) over the folds and fit + predict s per k."""
    res = run_benchmark(X, y, methods=methods, n_points=n_points, n_jobs=n_jobs)
    print("| method | " + " | ".join(f"k={k}" for k in n_points) + " |")
    print("|---|" + "---|" * len(n_points))
    df = res.results.assign(seconds=res.results.fit_s + res.results.predict_s)
    for method, rows in df.groupby("method", sort=False):
        stats = rows.groupby("k").agg(
            mean=("rate", "mean"),
            std=("rate", lambda s: s.std(ddof=1)),
            seconds=("seconds", "mean"),
        )
        cells = [
            f"{100 * s.mean:.1f} ± {100 * s.std:.1f} ({s.seconds:.2f} s)"
            for s in stats.itertuples()
        ]
        print(f"| {method} | " + " | ".join(cells) + " |")
    return res


def _datasets(args):
    yield (
        "synthetic, built-in both (skcopula benchmark --dataset both), subject 0",
        load_dataset("both", subject="first"),
    )
    if args.vmg30:
        yield "VMG30", load_dataset(args.vmg30, pattern="*.txt", drop_columns=2)
    if args.natops:
        yield "NATOPS", load_dataset(args.natops)


def bench_recognition(args):
    for name, data in _datasets(args):
        print(
            f"\n{name}: {len(data.data)} motions, {len(set(data.target))} classes, "
            f"{data.data[0].shape[1]} channels; tenth protocol, 10 folds; rate "
            "mean ± std over the folds (%) and fit + predict seconds per fold"
        )
        _table(data.data, data.target, METHODS, [15, 30], args.n_jobs)


def _register(name, estimator):
    def factory(n_points=None, random_state=None):
        est = clone(estimator)
        if "random_state" in est.get_params():
            est.set_params(random_state=random_state)
        return make_pipeline(LowPassResampler(n_points=n_points), est)

    register_method(name, factory, replace=True)
    return name


#: The configurations of the sweep: method name -> estimator.
SWEEP = {
    "TC-default": TimeClusteringClassifier(),
    "TC-gk": TimeClusteringClassifier(clustering="gk"),
    "TC-3-clusters": TimeClusteringClassifier(3),
    "TC-8-clusters": TimeClusteringClassifier(8),
    "TC-time-weight-0.1": TimeClusteringClassifier(time_weight=0.1),
    "GMM-default": GMMSequenceClassifier(),
    "GMM-init-kmeans": GMMSequenceClassifier(init_params="kmeans"),
    "GMM-diag": GMMSequenceClassifier(covariance_type="diag"),
    "GMM-1-component": GMMSequenceClassifier(1),
    "GMM-bic": GMMSequenceClassifier("bic"),
    "GMM-reg-covar-0.01": GMMSequenceClassifier(reg_covar=0.01),
    "GMM-reg-covar-0.1": GMMSequenceClassifier(reg_covar=0.1),
    "HMM-default": HMMSequenceClassifier(),
    "HMM-covars-prior-0.01": HMMSequenceClassifier(covars_prior=0.01),
    "HMM-covars-prior-0.1": HMMSequenceClassifier(covars_prior=0.1),
    "HMM-covars-prior-3": HMMSequenceClassifier(covars_prior=3.0),
    "HMM-2-states": HMMSequenceClassifier(2),
    "HMM-8-states": HMMSequenceClassifier(8),
    "HMM-ergodic": HMMSequenceClassifier(topology="ergodic"),
}


def sweep_configurations(args):
    methods = [_register(name, est) for name, est in SWEEP.items()]
    for name, data in _datasets(args):
        print(f"\nconfigurations, {name}: tenth protocol, k=20")
        _table(data.data, data.target, methods, [20], args.n_jobs)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vmg30", help="folder of the VMG30 grasp recordings")
    parser.add_argument("--natops", help="folder of NATOPS_TRAIN.ts, NATOPS_TEST.ts")
    parser.add_argument("--no-speed", action="store_true", help="skip part 1")
    parser.add_argument("--sweep", action="store_true", help="only the sweep")
    parser.add_argument("--n-jobs", type=int, default=2)
    args = parser.parse_args()
    with warnings.catch_warnings():
        # degenerate class models (one training motion) are expected here
        warnings.simplefilter("ignore", SkcopulaWarning)
        if args.sweep:
            sweep_configurations(args)
            return
        if not args.no_speed:
            bench_speed()
        bench_recognition(args)


if __name__ == "__main__":
    main()
