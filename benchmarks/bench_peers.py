"""Recognition rate and cost of skcopula's models beside their peers.

Run: ``python benchmarks/bench_peers.py [--datasets synthetic,vmg30,natops]
[--methods ...] [--folds 10]``

The paper's 1/10 protocol (:class:`skcopula.model_selection.InvertedStratifiedKFold`,
ten parts per class, one trains, nine test, each part in turn) on the
generated dataset (``make_hand_motions("both", n_subjects=1)``: 23 classes,
10 repeats, so one training motion per class) and on the real recordings in
``../shared/data`` (VMG30 glove, NATOPS; skipped when absent). For every
method it prints the mean recognition rate over the folds, its spread, and
the total fit + predict time, in one table from one run. MiniRocket (aeon,
the ``peers`` extra) is skipped when aeon is not installed.

With ``--open-set`` it prints instead the held-out-class protocol
(:class:`skcopula.model_selection.HeldOutClassSplit`): one class never
trains, its motions must be rejected; the open-set accuracy
(:func:`skcopula.model_selection.open_set_accuracy`) and the rejection
rates of unknown and of known motions, for eq. 11 with the paper's
``alpha=10`` and for learned thresholds.
"""

import argparse
import sys
import time
import warnings
from pathlib import Path

import numpy as np
from sklearn.base import BaseEstimator, ClassifierMixin
from sklearn.neighbors import KNeighborsClassifier
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import FunctionTransformer

from skcopula import CopulaTemplateClassifier, LowPassResampler
from skcopula.model_selection import InvertedStratifiedKFold
from skcopula.preprocessing import resample

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _peer_data import load  # noqa: E402

#: The configuration found best on the real recordings (docs/beyond.md).
BEST = {
    "pyramid": (1, 2, 4),
    "marginals": "quantiles",
    "n_quantiles": 3,
    "time_channel": True,
}


def _ec(n_points=None, cutoff=0.2, **params):
    return make_pipeline(
        LowPassResampler(n_points=n_points, cutoff=cutoff),
        CopulaTemplateClassifier(**params),
    )


def _registered(name):
    """A method of the benchmark registry, as ``skcopula benchmark`` runs it."""
    from skcopula.experiments.registry import make_method

    return make_method(name, random_state=0)


def _znormalised(X, n_points=64):
    A = resample(X, n_points, method="linear")
    std = A.std(axis=1, keepdims=True)
    A = (A - A.mean(axis=1, keepdims=True)) / np.where(std > 0, std, 1.0)
    return A.reshape(len(A), -1)


def _nn_euclidean():
    return make_pipeline(FunctionTransformer(_znormalised), KNeighborsClassifier(1))


class MiniRocketOnMotions(ClassifierMixin, BaseEstimator):
    """aeon's MiniRocketClassifier on motions linearly re-sampled to one length.

    The length is the median training length; aeon wants channel-major
    ``(n, m, T)`` arrays.
    """

    def __init__(self, random_state=0):
        self.random_state = random_state

    def _array(self, X):
        return np.transpose(resample(X, self.length_, method="linear"), (0, 2, 1))

    def fit(self, X, y):
        from aeon.classification.convolution_based import MiniRocketClassifier

        self.length_ = max(9, int(np.median([len(m) for m in X])))
        self.model_ = MiniRocketClassifier(random_state=self.random_state, n_jobs=1)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            self.model_.fit(self._array(X), np.asarray(y))
        self.classes_ = self.model_.classes_
        return self

    def predict(self, X):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            return self.model_.predict(self._array(X))


#: The baselines run at the paper's number of re-sampled points (fixed in
#: advance, not chosen on the folds); with every frame they are far weaker.
BASELINE_N_POINTS = 15


def _baseline(name):
    from skcopula.experiments.registry import N_POINTS_PARAM

    return _registered(name).set_params(**{N_POINTS_PARAM: BASELINE_N_POINTS})


METHODS = {
    "EC (paper)": lambda: _ec(),
    "EC pyramid": lambda: _ec(pyramid=(1, 2, 4)),
    "EC pyramid+marginals": lambda: _ec(
        pyramid=(1, 2, 4), marginals="quantiles", n_quantiles=3
    ),
    "EC pyramid+marginals+trend": lambda: _ec(**BEST),
    "EC best @15 points": lambda: _ec(n_points=15, **BEST),
    "EC best @64 points": lambda: _ec(n_points=64, **BEST),
    "EC best @64 unfiltered": lambda: _ec(n_points=64, cutoff=None, **BEST),
    "EC pyramid log-Euclidean": lambda: _ec(pyramid=(1, 2, 4), metric="log_euclidean"),
    "EC best+velocity @64 unfiltered": lambda: _ec(
        n_points=64, cutoff=None, velocity=True, **BEST
    ),
    "features+ridge": lambda: _registered("EC-features-ridge"),
    "features+velocity+ridge": lambda: _registered("EC-velocity-ridge"),
    "features+velocity+lagged+ridge": lambda: _registered("EC-lagged-ridge"),
    "TC": lambda: _baseline("TC"),
    "GMM": lambda: _baseline("GMM"),
    "HMM": lambda: _baseline("HMM"),
    "1-NN Euclidean (z-norm)": _nn_euclidean,
    "MiniRocket (aeon)": MiniRocketOnMotions,
}


def evaluate(factory, X, y, n_folds):
    """Mean and spread of the recognition rate, and the fit + predict seconds."""
    scores = []
    elapsed = 0.0
    cv = InvertedStratifiedKFold(n_splits=10)
    for fold, (train, test) in enumerate(cv.split(X, y)):
        if fold >= n_folds:
            break
        model = factory()
        start = time.perf_counter()
        model.fit([X[i] for i in train], y[train])
        pred = model.predict([X[i] for i in test])
        elapsed += time.perf_counter() - start
        scores.append(np.mean(np.asarray(pred) == y[test]))
    return np.mean(scores), np.std(scores), elapsed


OPEN_SET_METHODS = {
    "EC (paper), alpha=10": lambda: _ec(alpha=10.0),
    "EC (paper), alpha=learned": lambda: _ec(alpha="learned"),
    "EC best, alpha=learned": lambda: _ec(alpha="learned", **BEST),
    "EC best, alpha=learned q=1": lambda: _ec(
        alpha="learned", threshold_quantile=1.0, **BEST
    ),
}


def evaluate_open_set(factory, X, y, n_folds):
    """Open-set accuracy, rejection rate of unknown and of known motions."""
    from skcopula.model_selection import HeldOutClassSplit, open_set_accuracy

    scores, unknown_rejected, known_rejected = [], [], []
    cv = HeldOutClassSplit(n_splits=10, n_unknown_classes=1)
    for fold, (train, test) in enumerate(cv.split(X, y)):
        if fold >= n_folds:
            break
        model = factory().fit([X[i] for i in train], y[train])
        clf = model[-1]
        pred = np.asarray(model.predict([X[i] for i in test]), dtype=object)
        rejected = pred == clf.unknown_label_
        known = np.isin(y[test], clf.classes_)
        scores.append(
            open_set_accuracy(
                y[test].astype(object),
                pred,
                known_classes=clf.classes_,
                unknown_label=clf.unknown_label_,
            )
        )
        unknown_rejected.append(rejected[~known].mean())
        known_rejected.append(rejected[known].mean())
    return np.mean(scores), np.mean(unknown_rejected), np.mean(known_rejected)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--datasets", default="synthetic,vmg30,natops")
    parser.add_argument(
        "--methods", default=",".join(METHODS), help="comma-separated names"
    )
    parser.add_argument("--folds", type=int, default=10)
    parser.add_argument(
        "--open-set",
        action="store_true",
        help="print the held-out-class (open-set) table instead",
    )
    args = parser.parse_args(argv)
    if args.open_set:
        return main_open_set(args)
    methods = [m.strip() for m in args.methods.split(",")]
    print(f"1/10 protocol, {args.folds} folds; rate = mean (std) over folds")
    print(
        f"{'dataset':<10} {'method':<32} {'rate':>7} {'std':>6} {'fit+predict s':>14}"
    )
    for name in args.datasets.split(","):
        data = load(name)
        if data is None:
            print(f"{name:<10} (recordings not found, skipped)")
            continue
        X, y = data
        for method in methods:
            if method.startswith("MiniRocket"):
                try:
                    import aeon  # noqa: F401
                except ImportError:
                    print(f"{name:<10} {method:<32} (aeon not installed, skipped)")
                    continue
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                rate, spread, seconds = evaluate(METHODS[method], X, y, args.folds)
            print(
                f"{name:<10} {method:<32} {100 * rate:6.1f}% {100 * spread:5.1f} "
                f"{seconds:14.2f}",
                flush=True,
            )


def main_open_set(args):
    """The held-out-class protocol: one class never trains and must be rejected."""
    print(
        f"held-out-class protocol (HeldOutClassSplit, 1 unknown class), "
        f"{args.folds} folds"
    )
    print(
        f"{'dataset':<10} {'method':<32} {'open-set acc':>12} "
        f"{'unknown rejected':>16} {'known rejected':>14}"
    )
    for name in args.datasets.split(","):
        data = load(name)
        if data is None:
            print(f"{name:<10} (recordings not found, skipped)")
            continue
        X, y = data
        for method, factory in OPEN_SET_METHODS.items():
            acc, unk, kno = evaluate_open_set(factory, X, y, args.folds)
            print(
                f"{name:<10} {method:<32} {100 * acc:11.1f}% {100 * unk:15.1f}% "
                f"{100 * kno:13.1f}%",
                flush=True,
            )


if __name__ == "__main__":
    main()
