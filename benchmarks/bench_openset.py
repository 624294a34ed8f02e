"""Open-set recognition: rejection at a stated rate, measured like a detector.

Run: ``python benchmarks/bench_openset.py [--datasets all|synthetic,vmg30,...]
[--methods ...] [--folds 4] [--rate 0.05]``

On every set of the development panel in ``../shared/data`` (skipped when
absent) and on the generated data (``make_hand_motions("both",
n_subjects=1)``), :class:`~skcopula.model_selection.HeldOutClassSplit` holds a
quarter of the classes out of training in every split (their motions must be
rejected) and trains on one part in ``--folds`` of every known class. For
every method it prints, as mean over the splits:

- AUROC of unknown-vs-known for three unknown scores
  (:func:`~skcopula.model_selection.unknown_score`): the method's own
  (``kind="auto"``: the score :class:`~skcopula.rejection.OpenSetClassifier`
  thresholds, over its threshold; for ``CopulaRecognizer(reject_rate=...)``
  its ``unknown_distances``, decision plus shared-covariance Mahalanobis
  distance), the least score (``"nearest"``: the least distance, or minus
  the largest decision), and the least over the second least distance
  (``"ratio"``; ``"margin"`` for signed scores);
- the known motions rejected, beside the rate asked for;
- the unknown motions rejected;
- the open-set accuracy (known recognised as their class, unknown rejected).

MiniRocket (aeon, the ``peers`` extra) is the peer: its ridge classifier's
decision scores under the same :class:`~skcopula.rejection.OpenSetClassifier`.
Run the script with a Python that has aeon for that column; without aeon the
peer is skipped with a note.
"""

import argparse
import sys
import time
import warnings
from pathlib import Path

import numpy as np
from sklearn.base import BaseEstimator, TransformerMixin
from sklearn.linear_model import RidgeClassifierCV
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import StandardScaler

from skcopula import CopulaTemplateClassifier, LowPassResampler
from skcopula.model_selection import (
    HeldOutClassSplit,
    known_rejection_rate,
    open_set_accuracy,
    unknown_auroc,
    unknown_rejection_rate,
    unknown_score,
)
from skcopula.preprocessing import resample
from skcopula.rejection import OpenSetClassifier

DATA = Path(__file__).resolve().parents[2] / "shared" / "data"

#: UEA sets of the panel: short name -> (folder, problem name).
UEA = {
    "natops": ("uea-natops", "NATOPS"),
    "libras": ("uea-libras", "Libras"),
    "epilepsy": ("uea-epilepsy", "Epilepsy"),
    "racketsports": ("uea-racketsports", "RacketSports"),
    "uwave": ("uea-uwavegesturelibrary", "UWaveGestureLibrary"),
    "basicmotions": ("uea-basicmotions", "BasicMotions"),
}
DATASETS = ["synthetic", "vmg30", *UEA]


def load(name):
    """``(X, y)`` of a dataset as a list of motions, or None when absent."""
    from skcopula.datasets import make_hand_motions, read_trials, read_ts

    if name == "synthetic":
        X, y = make_hand_motions("both", n_subjects=1, random_state=0, return_X_y=True)
        return list(X), np.asarray(y)
    if name == "vmg30":
        folder = DATA / "vmg30-grasp"
        if not folder.is_dir():
            return None
        # The 23 glove sensors (the two quaternions are left out).
        X, y = read_trials(
            folder, pattern="*.txt", usecols=slice(2, 25), return_X_y=True
        )
        return list(X), np.asarray(y)
    folder, problem = UEA[name]
    if not (DATA / folder).is_dir():
        return None
    X, y = [], []
    for part in ("TRAIN", "TEST"):  # pooled: the benchmark makes its own splits
        Xp, yp = read_ts(DATA / folder / f"{problem}_{part}.ts", return_X_y=True)
        X.extend(list(Xp))
        y.extend(list(yp))
    return X, np.asarray(y)


# --------------------------------------------------------------------------
# Methods


def _registered(name):
    """A method of the registry, taking raw motions."""
    from skcopula.experiments.registry import make_method

    return make_method(name, random_state=0)


class ToAeon(TransformerMixin, BaseEstimator):
    """Motions linearly re-sampled to the median training length, channel-major."""

    def fit(self, X, y=None):
        self.length_ = max(9, int(np.median([len(m) for m in X])))
        return self

    def transform(self, X):
        return np.transpose(resample(X, self.length_, method="linear"), (0, 2, 1))


def _minirocket():
    """MiniRocket features, standardised, in a ridge classifier (decision scores)."""
    from aeon.transformations.collection.convolution_based import MiniRocket

    return make_pipeline(
        ToAeon(),
        MiniRocket(random_state=0, n_jobs=1),
        StandardScaler(),
        RidgeClassifierCV(alphas=np.logspace(-3, 3, 10)),
    )


def _has_aeon():
    try:
        import aeon  # noqa: F401
    except ImportError:
        return False
    return True


def methods(rate):
    """Name -> (factory, rate asked or None)."""
    table = {
        "EC alpha=10 (paper)": (
            lambda: make_pipeline(
                LowPassResampler(), CopulaTemplateClassifier(alpha=10.0)
            ),
            None,
        ),
        "EC-trend + OpenSet": (
            lambda: OpenSetClassifier(_registered("EC-trend"), reject_rate=rate),
            rate,
        ),
        "MiniRocket ridge + OpenSet": (
            lambda: OpenSetClassifier(_minirocket(), reject_rate=rate),
            rate,
        ),
    }
    try:
        from skcopula.recognizer import CopulaRecognizer
    except ImportError:
        print("note: skcopula.recognizer is absent; CopulaRecognizer is skipped.")
    else:
        table["CopulaRecognizer"] = (lambda: CopulaRecognizer(reject_rate=rate), rate)
    return table


# --------------------------------------------------------------------------
# Evaluation


def _aurocs(model, X, y, known):
    """AUROC of the method's own score, of the nearest and of the ratio score."""
    out = {}
    for kind in ("auto", "nearest", "ratio"):
        try:
            score = unknown_score(model, X, kind=kind)
        except ValueError:  # signed scores: the margin instead of the ratio
            score = unknown_score(model, X, kind="margin")
        out[kind] = unknown_auroc(y, score, known_classes=known)
    return out


def evaluate(factory, X, y, n_folds, seed=0):
    """Mean over the held-out-class splits of every open-set number."""
    n_classes = np.unique(y).size
    cv = HeldOutClassSplit(
        n_folds,
        n_unknown_classes=max(1, n_classes // 4),
        shuffle=True,
        random_state=seed,
    )
    rows = []
    start = time.perf_counter()
    for train, test in cv.split(X, y):
        model = factory()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            model.fit([X[i] for i in train], y[train])
            Xt, yt = [X[i] for i in test], y[test]
            pred = model.predict(Xt)
            known = model.classes_
            final = model[-1] if hasattr(model, "steps") else model
            label = final.unknown_label_
            row = _aurocs(model, Xt, yt, known)
        row["known_rejected"] = known_rejection_rate(
            yt, pred, known_classes=known, unknown_label=label
        )
        row["unknown_rejected"] = unknown_rejection_rate(
            yt, pred, known_classes=known, unknown_label=label
        )
        row["open_set"] = open_set_accuracy(
            yt, pred, known_classes=known, unknown_label=label
        )
        rows.append(row)
    mean = {k: float(np.mean([r[k] for r in rows])) for k in rows[0]}
    spread = {k: float(np.std([r[k] for r in rows], ddof=1)) for k in rows[0]}
    mean["seconds"] = time.perf_counter() - start
    return mean, spread


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--datasets", default="all")
    parser.add_argument("--methods", default="all", help="comma list of substrings")
    parser.add_argument("--folds", type=int, default=4)
    parser.add_argument("--rate", type=float, default=0.05)
    args = parser.parse_args(argv)
    names = DATASETS if args.datasets == "all" else args.datasets.split(",")
    table = methods(args.rate)
    if args.methods != "all":
        wanted = args.methods.split(",")
        table = {k: v for k, v in table.items() if any(w in k for w in wanted)}
    if not _has_aeon():
        table = {k: v for k, v in table.items() if "MiniRocket" not in k}
        print("note: aeon is not installed; the MiniRocket peer is skipped.")
    print(
        f"Held-out classes: a quarter of the classes never train; known classes "
        f"train on 1/{args.folds}; mean (std) over {args.folds} splits.\n"
    )
    header = (
        f"{'dataset':<13} {'method':<27} {'AUROC own':>9} {'nearest':>8} "
        f"{'ratio':>6} {'known rej (asked)':>18} {'unknown rej':>11} "
        f"{'open-set acc':>12} {'s':>5}"
    )
    print(header)
    print("-" * len(header))
    best = {}
    rejected = {}
    for name in names:
        data = load(name)
        if data is None:
            print(f"{name:<13} (absent: {DATA} not found)")
            continue
        X, y = data
        for method, (factory, asked) in table.items():
            m, s = evaluate(factory, X, y, args.folds)
            asked_txt = "  -  " if asked is None else f"{asked:5.0%}"
            print(
                f"{name:<13} {method:<27} {m['auto']:9.3f} {m['nearest']:8.3f} "
                f"{m['ratio']:6.3f} {m['known_rejected']:9.1%} ({asked_txt}) "
                f"{m['unknown_rejected']:11.1%} {m['open_set']:12.1%} "
                f"{m['seconds']:5.0f}",
                flush=True,
            )
            if name != "synthetic":  # the development panel: real recordings
                best.setdefault(method, []).append(
                    (m["auto"], max(m["auto"], m["nearest"], m["ratio"]))
                )
                if asked is not None:
                    rejected.setdefault(method, []).append(m["known_rejected"])
    print(
        "\nAUROC over the development panel (real recordings), mean (min): the "
        "method's own score, and the best of its three scores on each set "
        "(chosen on the test folds, so optimistic):"
    )
    for method, values in best.items():
        own, top = np.array(values).T
        print(
            f"  {method:<27} own {own.mean():.3f} ({own.min():.3f})   "
            f"best {top.mean():.3f} ({top.min():.3f})   over {len(own)} sets"
        )
    print("\nKnown motions rejected over the development panel, min - max (asked):")
    for method, values in rejected.items():
        values = np.array(values)
        print(f"  {method:<27} {values.min():5.1%} - {values.max():5.1%}")


if __name__ == "__main__":
    sys.exit(main())
