"""Speed and recognition of the baselines next to the empirical-copula method.

Run from the repository root::

    python benchmarks/bench_baselines.py            # speed + real data
    python benchmarks/bench_baselines.py --quick    # fewer folds on real data
    python benchmarks/bench_baselines.py --sweep    # other configurations

Part 1 times ``fit`` and ``predict`` of every method, side by side in one run,
on paper-sized synthetic data (23 classes x 10 motions of about 300 frames x
21 channels, ``make_hand_motions("both", n_subjects=1, random_state=0)``):
(a) on the raw motions, all 230 training and all 230 predicted; (b) one fold
of the paper's 1/10 protocol (one motion per class trains, nine test) after
``LowPassResampler(n_points=k)`` for k = 15 and 30.

Part 2 measures recognition rates at the paper's 1/10 protocol
(:class:`~skcopula.model_selection.InvertedStratifiedKFold`, ten parts per
class, one trains, each in turn) on the same synthetic data and on the real
recordings in ``../shared/data`` when they are present: the VMG30 glove
grasps and UEA NATOPS (train and test files pooled).
"""

import argparse
import time
import warnings
from pathlib import Path

import numpy as np

from skcopula import CopulaTemplateClassifier, LowPassResampler
from skcopula.baselines import (
    PAPER_HMM_PARAMS,
    GMMSequenceClassifier,
    HMMSequenceClassifier,
    TimeClusteringClassifier,
)
from skcopula.datasets import make_hand_motions
from skcopula.exceptions import DegenerateModelWarning
from skcopula.model_selection import InvertedStratifiedKFold

DATA = Path(__file__).resolve().parents[2] / "shared" / "data"


def methods():
    """The compared methods, in their default configurations."""
    return {
        "EC (copula)": CopulaTemplateClassifier(),
        "TC (fcm)": TimeClusteringClassifier(),
        "GMM": GMMSequenceClassifier(random_state=0),
        "HMM": HMMSequenceClassifier(random_state=0),
        "HMM paper-like": HMMSequenceClassifier(**PAPER_HMM_PARAMS, random_state=0),
    }


def _timed(func, repeat=3):
    """Best wall time of ``repeat`` calls of ``func`` and its last result."""
    best, out = np.inf, None
    for _ in range(repeat):
        start = time.perf_counter()
        out = func()
        best = min(best, time.perf_counter() - start)
    return best, out


def bench_speed():
    X, y = make_hand_motions("both", n_subjects=1, random_state=0, return_X_y=True)
    lengths = [len(m) for m in X]
    print(
        f"synthetic paper-sized data: {len(X)} motions, {len(set(y))} classes, "
        f"{min(lengths)}-{max(lengths)} frames, {X[0].shape[1]} channels"
    )
    train, test = next(InvertedStratifiedKFold(n_splits=10).split(X, y))
    resampled = {k: LowPassResampler(n_points=k).fit_transform(X) for k in (15, 30)}
    header = (
        f"{'method':<16}{'fit raw':>10}{'pred raw':>10}"
        f"{'fit k=15':>10}{'pred k=15':>10}{'fit k=30':>10}{'pred k=30':>10}"
        f"{'x EC k=30':>10}"
    )
    print(header)
    rows = {}
    for name, est in methods().items():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DegenerateModelWarning)
            fit_raw, _ = _timed(lambda est=est: est.fit(X, y), repeat=1)
            pred_raw, _ = _timed(lambda est=est: est.predict(X), repeat=1)
            cells = [fit_raw, pred_raw]
            for k in (15, 30):
                Xk = resampled[k]
                fit_k, _ = _timed(lambda est=est, Xk=Xk: est.fit(Xk[train], y[train]))
                pred_k, _ = _timed(lambda est=est, Xk=Xk: est.predict(Xk[test]))
                cells += [fit_k, pred_k]
        rows[name] = cells
        ratio = (cells[4] + cells[5]) / (
            rows["EC (copula)"][4] + rows["EC (copula)"][5]
        )
        print(f"{name:<16}" + "".join(f"{c:>9.3f}s" for c in cells) + f"{ratio:>9.1f}x")
    return rows


def _vmg30():
    folder = DATA / "vmg30-grasp"
    if not folder.is_dir():
        return None
    try:
        from skcopula.datasets import read_trials

        return read_trials(
            folder, pattern="*.txt", usecols=slice(2, None), return_X_y=True
        )
    except ImportError:  # pragma: no cover - readers not available
        X, y = [], []
        for path in sorted(folder.glob("*/*.txt")):
            X.append(np.loadtxt(path, delimiter=",")[:, 2:])
            y.append(path.parent.name)
        return X, np.array(y)


def _natops():
    folder = DATA / "uea-natops"
    if not folder.is_dir():
        return None
    from skcopula.datasets import read_ts

    parts = [
        read_ts(folder / f"NATOPS_{s}.ts", return_X_y=True) for s in ("TRAIN", "TEST")
    ]
    return parts[0][0] + parts[1][0], np.concatenate([parts[0][1], parts[1][1]])


def bench_recognition(n_points_list=(15, 30), n_folds=10):
    synthetic = make_hand_motions("both", n_subjects=1, random_state=0, return_X_y=True)
    datasets = {
        "synthetic (make_hand_motions, 1 subject)": synthetic,
        "VMG30 grasps": _vmg30(),
        "NATOPS": _natops(),
    }
    for name, data in datasets.items():
        if data is None:
            print(f"{name}: not present under {DATA}, skipped")
            continue
        X, y = data
        X = list(X)
        y = np.asarray(y)
        print(
            f"\n{name}: {len(X)} motions, {len(set(y))} classes, "
            f"{X[0].shape[1]} channels; 1/10 protocol, {n_folds} folds; "
            "recognition rate mean (std) and fit+predict seconds per fold"
        )
        print(
            f"{'method':<16}" + "".join(f"{'k=' + str(k):>22}" for k in n_points_list)
        )
        splits = list(InvertedStratifiedKFold(n_splits=10).split(X, y))[:n_folds]
        resampled = {
            k: LowPassResampler(n_points=k).fit_transform(X) for k in n_points_list
        }
        for method, est in methods().items():
            cells = []
            for k in n_points_list:
                Xk = resampled[k]
                rates, seconds = [], []
                for train, test in splits:
                    start = time.perf_counter()
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore", DegenerateModelWarning)
                        pred = est.fit(Xk[train], y[train]).predict(Xk[test])
                    seconds.append(time.perf_counter() - start)
                    rates.append(np.mean(pred == y[test]))
                cells.append(
                    f"{100 * np.mean(rates):5.1f}% ({100 * np.std(rates):4.1f}) "
                    f"{np.mean(seconds):5.2f}s"
                )
            print(f"{method:<16}" + "".join(f"{c:>22}" for c in cells))


def sweep_configurations():
    """Alternative configurations: 3 folds, n_points=20, real and synthetic."""
    configurations = {
        "TC default": TimeClusteringClassifier(),
        "TC clustering=gk": TimeClusteringClassifier(clustering="gk"),
        "TC n_clusters=3": TimeClusteringClassifier(3),
        "TC n_clusters=8": TimeClusteringClassifier(8),
        "TC time_weight=0.1": TimeClusteringClassifier(time_weight=0.1),
        "GMM default": GMMSequenceClassifier(random_state=0),
        "GMM init=kmeans": GMMSequenceClassifier(init_params="kmeans", random_state=0),
        "GMM diag": GMMSequenceClassifier(covariance_type="diag", random_state=0),
        "GMM n_components=1": GMMSequenceClassifier(1, random_state=0),
        "GMM bic": GMMSequenceClassifier("bic", random_state=0),
        "GMM reg_covar=0.01": GMMSequenceClassifier(reg_covar=0.01, random_state=0),
        "GMM reg_covar=0.1": GMMSequenceClassifier(reg_covar=0.1, random_state=0),
        "HMM default": HMMSequenceClassifier(random_state=0),
        "HMM covars_prior=0.01": HMMSequenceClassifier(
            covars_prior=0.01, random_state=0
        ),
        "HMM covars_prior=0.1": HMMSequenceClassifier(covars_prior=0.1, random_state=0),
        "HMM covars_prior=3": HMMSequenceClassifier(covars_prior=3.0, random_state=0),
        "HMM n_states=2": HMMSequenceClassifier(2, random_state=0),
        "HMM n_states=8": HMMSequenceClassifier(8, random_state=0),
        "HMM ergodic": HMMSequenceClassifier(topology="ergodic", random_state=0),
    }
    synthetic = make_hand_motions("both", n_subjects=2, random_state=1, return_X_y=True)
    datasets = {"VMG30": _vmg30(), "NATOPS": _natops(), "synth-2subj": synthetic}
    prepared = {}
    for name, data in datasets.items():
        if data is None:
            print(f"{name}: not present under {DATA}, skipped")
            continue
        X, y = list(data[0]), np.asarray(data[1])
        Xk = LowPassResampler(n_points=20).fit_transform(X)
        splits = list(InvertedStratifiedKFold(n_splits=10).split(Xk, y))[:3]
        prepared[name] = (Xk, y, splits)
    print("\nconfigurations, 1/10 protocol, 3 folds, n_points=20: recognition rate")
    print(f"{'configuration':<24}" + "".join(f"{name:>12}" for name in prepared))
    for label, est in configurations.items():
        cells = []
        for Xk, y, splits in prepared.values():
            rates = []
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", DegenerateModelWarning)
                for train, test in splits:
                    pred = est.fit(Xk[train], y[train]).predict(Xk[test])
                    rates.append(np.mean(pred == y[test]))
            cells.append(f"{100 * np.mean(rates):11.1f}%")
        print(f"{label:<24}" + "".join(cells))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="3 folds on real data")
    parser.add_argument("--no-speed", action="store_true", help="skip part 1")
    parser.add_argument(
        "--sweep", action="store_true", help="only the configuration sweep"
    )
    args = parser.parse_args()
    if args.sweep:
        sweep_configurations()
        return
    if not args.no_speed:
        bench_speed()
    bench_recognition(n_folds=3 if args.quick else 10)


if __name__ == "__main__":
    main()
