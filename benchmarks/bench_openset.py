"""Open-set recognition: rejection at a stated rate, measured like a detector.

Run: ``python benchmarks/bench_openset.py [--datasets all|synthetic,vmg30,...]
[--methods ...] [--folds 4] [--rate 0.05] [--repeats 3] [--per-class]
[--tenth]``

On every set of the development panel in ``../shared/data`` (skipped when
absent) and on the generated data (``make_hand_motions("both",
n_subjects=1)``), :class:`~skcopula.model_selection.HeldOutClassSplit` holds a
quarter of the classes out of training in every split (their motions must be
rejected) and trains on one part in ``--folds`` of every known class. For
every method it prints, as mean over the splits:

- AUROC of unknown-vs-known for three unknown scores
  (:func:`~skcopula.metrics.unknown_score`): the method's own
  (``kind="auto"``: the score :class:`~skcopula.rejection.OpenSetClassifier`
  thresholds, over its threshold; for ``CopulaRecognizer(reject_rate=...)``
  its ``unknown_distances``, decision plus shared-covariance Mahalanobis
  distance), the least score (``"nearest"``: the least distance, or minus
  the largest decision), and the least over the second least distance
  (``"ratio"``; ``"margin"`` for signed scores);
- the known motions rejected, beside the rate asked for;
- the unknown motions rejected;
- the open-set accuracy (known recognised as their class, unknown rejected).

``--repeats R`` runs ``R`` shuffles of the held-out classes (seeds ``0 ..
R-1``) and prints the standard error of the mean AUROC over all the splits:
with a quarter of four or six classes, each split holds out one class, and
which one it is moves the AUROC more than any change of score does.
``--per-class`` adds, for every dataset, the three held-out classes of least
AUROC, each with its closed-set error once it trains (one part in
``--folds`` of its motions joins the training ones): a class that is still
taken for a known one when it trains has a near twin, and the panel summary
gives the mean AUROC of the classes with and without one.

``--tenth`` prints instead, for the methods with a stated rate, the known
motions rejected at the paper's protocol (every class known, one tenth of
every class trains, 10 folds, in recording order and shuffled): how far the
rate can be off with two or three training motions per class.

MiniRocket (aeon, the ``peers`` extra) is the peer: its ridge classifier's
decision scores under the same :class:`~skcopula.rejection.OpenSetClassifier`.
Run the script with a Python that has aeon for that column; without aeon the
peer is skipped with a note.
"""

import argparse
import sys
import time
import warnings

import numpy as np
from _harness import DATA, PANEL, has_aeon, load, minirocket_ridge, registered
from sklearn.pipeline import make_pipeline

from skcopula import CopulaTemplateClassifier, LowPassResampler
from skcopula._pipelines import final_estimator
from skcopula.metrics import (
    known_rejection_rate,
    open_set_accuracy,
    unknown_auroc,
    unknown_rejection_rate,
    unknown_score,
)
from skcopula.model_selection import HeldOutClassSplit, InvertedStratifiedKFold
from skcopula.rejection import OpenSetClassifier

DATASETS = ["synthetic", *PANEL]


# --------------------------------------------------------------------------
# Methods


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
            lambda: OpenSetClassifier(registered("EC-trend"), reject_rate=rate),
            rate,
        ),
        "MiniRocket ridge + OpenSet": (
            lambda: OpenSetClassifier(minirocket_ridge(), reject_rate=rate),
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
    """AUROC of the method's own score, of the nearest and of the ratio score.

    Also returns the method's own score (``kind="auto"``) of every motion.
    """
    out = {}
    for kind in ("auto", "nearest", "ratio"):
        try:
            score = unknown_score(model, X, kind=kind)
        except ValueError:  # signed scores: the margin instead of the ratio
            score = unknown_score(model, X, kind="margin")
        out[kind] = unknown_auroc(y, score, known_classes=known)
        if kind == "auto":
            own = score
    return out, own


def _class_aurocs(score, yt, known):
    """AUROC of every held-out class alone: its motions against the known ones."""
    is_known = np.isin(yt, known)
    out = {}
    for label in np.unique(yt[~is_known]):
        keep = is_known | (yt == label)
        out[label] = unknown_auroc(yt[keep], score[keep], known_classes=known)
    return out


def _twin_error(factory, X, y, train, test, label, n_folds):
    """Closed-set error on a held-out class once it trains like the known ones.

    One part in ``n_folds`` of the class's test motions joins the training
    motions; the error is the share of its other motions not recognised as
    it but taken for a known class (a rejection is no confusion, and counts
    as right). A class with a near twin among the known ones keeps a large
    error even when it trains: no score built from the known classes alone
    can be expected to reject it well.
    """
    own = test[y[test] == label]
    rng = np.random.default_rng(0)
    n_train = min(max(1, round(len(own) / n_folds)), len(own) - 1)
    extra = rng.choice(own, size=n_train, replace=False)
    rest = np.setdiff1d(own, extra)
    fit_on = np.concatenate([train, extra])
    model = factory()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        model.fit([X[i] for i in fit_on], y[fit_on])
        pred = model.predict([X[i] for i in rest])
    rejected = getattr(final_estimator(model), "unknown_label_", None)
    return float(np.mean((pred != label) & (pred != rejected)))


def evaluate(factory, X, y, n_folds, seeds=(0,), per_class=False):
    """Every open-set number over the held-out-class splits of every seed.

    Returns the mean and the standard error over the splits (``ddof=1``
    standard deviation over the square root of their number) of every
    number, and, with ``per_class``, every held-out class's
    ``(AUROC of the method's own score, closed-set error once it trains)``
    averaged over the splits that held it out.
    """
    n_classes = np.unique(y).size
    rows = []
    classes = {}
    start = time.perf_counter()
    for seed in seeds:
        cv = HeldOutClassSplit(
            n_folds,
            n_unknown_classes=max(1, n_classes // 4),
            shuffle=True,
            random_state=seed,
        )
        for train, test in cv.split(X, y):
            model = factory()
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)
                model.fit([X[i] for i in train], y[train])
                Xt, yt = [X[i] for i in test], y[test]
                pred = model.predict(Xt)
                known = model.classes_
                label = final_estimator(model).unknown_label_
                row, own = _aurocs(model, Xt, yt, known)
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
            if per_class:
                for c, auroc in _class_aurocs(own, yt, known).items():
                    error = _twin_error(factory, X, y, train, test, c, n_folds)
                    classes.setdefault(c, []).append((auroc, error))
    mean = {k: float(np.mean([r[k] for r in rows])) for k in rows[0]}
    se = {
        k: float(np.std([r[k] for r in rows], ddof=1) / np.sqrt(len(rows)))
        for k in rows[0]
    }
    mean["seconds"] = time.perf_counter() - start
    mean["splits"] = len(rows)
    per = {c: tuple(np.mean(v, axis=0)) for c, v in classes.items()}
    return mean, se, per


def _present(names):
    """``(name, X, y)`` of every dataset that is present; a line for the others."""
    for name in names:
        data = load(name)
        if data is None:
            print(f"{name:<13} (absent: {DATA} not found)")
            continue
        yield (name, *data)


def known_rejection_tenth(factory, X, y):
    """Known motions rejected at the paper's 1/10 protocol, folds shuffled or not.

    Every class is known (closed set): ``InvertedStratifiedKFold(10)``, one
    tenth of every class trains and the rest tests, with the parts in
    recording order and shuffled (seed 0); the mean over the 10 folds of
    :func:`~skcopula.metrics.known_rejection_rate`.
    """
    out = {}
    for shuffle in (False, True):
        cv = InvertedStratifiedKFold(
            10, shuffle=shuffle, random_state=0 if shuffle else None
        )
        rates = []
        for train, test in cv.split(X, y):
            model = factory()
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)
                model.fit([X[i] for i in train], y[train])
                pred = model.predict([X[i] for i in test])
            rates.append(
                known_rejection_rate(
                    y[test],
                    pred,
                    known_classes=model.classes_,
                    unknown_label=final_estimator(model).unknown_label_,
                )
            )
        out["shuffled" if shuffle else "in order"] = float(np.mean(rates))
    return out


def main_tenth(names, table):
    """The ``--tenth`` table: the stated rate at few training motions per class."""
    print(
        "Known motions rejected at the paper's protocol (1/10 of every class "
        "trains, 10 folds), every class known:\n"
    )
    print(
        f"{'dataset':<13} {'method':<27} {'train/class':>11} "
        f"{'in order':>9} {'shuffled':>9} (asked)"
    )
    for name, X, y in _present(names):
        per_class = int(np.median(np.unique(y, return_counts=True)[1])) // 10
        for method, (factory, asked) in table.items():
            if asked is None:
                continue
            rates = known_rejection_tenth(factory, X, y)
            print(
                f"{name:<13} {method:<27} {per_class:11d} "
                f"{rates['in order']:9.1%} {rates['shuffled']:9.1%} ({asked:.0%})",
                flush=True,
            )


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--datasets", default="all")
    parser.add_argument("--methods", default="all", help="comma list of substrings")
    parser.add_argument("--folds", type=int, default=4)
    parser.add_argument("--rate", type=float, default=0.05)
    parser.add_argument(
        "--repeats",
        type=int,
        default=3,
        help="shuffles of the held-out classes (seeds 0 .. R-1), --folds splits each",
    )
    parser.add_argument(
        "--per-class",
        action="store_true",
        help="also every held-out class's AUROC and its closed-set error once it "
        "trains (one more fit per held-out class and split)",
    )
    parser.add_argument(
        "--tenth",
        action="store_true",
        help="instead: known motions rejected at the paper's 1/10 protocol",
    )
    args = parser.parse_args(argv)
    if args.repeats < 1:
        parser.error(f"--repeats must be at least 1; got {args.repeats}")
    names = DATASETS if args.datasets == "all" else args.datasets.split(",")
    table = methods(args.rate)
    if args.methods != "all":
        wanted = args.methods.split(",")
        table = {k: v for k, v in table.items() if any(w in k for w in wanted)}
    if not has_aeon():
        table = {k: v for k, v in table.items() if "MiniRocket" not in k}
        print("note: aeon is not installed; the MiniRocket peer is skipped.")
    if args.tenth:
        return main_tenth(names, table)
    seeds = tuple(range(args.repeats))
    print(
        f"Held-out classes: a quarter of the classes never train; known classes "
        f"train on 1/{args.folds}; mean over {args.folds * args.repeats} splits "
        f"({args.repeats} shuffle(s) of the classes x {args.folds}); 'se' is the "
        "standard error of the mean AUROC over the splits.\n"
    )
    header = (
        f"{'dataset':<13} {'method':<27} {'AUROC own':>9} {'se':>5} {'nearest':>8} "
        f"{'ratio':>6} {'known rej (asked)':>18} {'unknown rej':>11} "
        f"{'open-set acc':>12} {'s':>5}"
    )
    print(header)
    print("-" * len(header))
    best = {}
    rejected = {}
    classes = {}
    for name, X, y in _present(names):
        for method, (factory, asked) in table.items():
            m, se, per = evaluate(factory, X, y, args.folds, seeds, args.per_class)
            asked_txt = "  -  " if asked is None else f"{asked:5.0%}"
            print(
                f"{name:<13} {method:<27} {m['auto']:9.3f} {se['auto']:5.3f} "
                f"{m['nearest']:8.3f} {m['ratio']:6.3f} "
                f"{m['known_rejected']:9.1%} ({asked_txt}) "
                f"{m['unknown_rejected']:11.1%} {m['open_set']:12.1%} "
                f"{m['seconds']:5.0f}",
                flush=True,
            )
            if per:
                weakest = sorted(per.items(), key=lambda item: item[1][0])[:3]
                print(
                    f"{'':<13}   weakest held-out classes (AUROC, error once "
                    "trained): "
                    + ", ".join(f"{c} {a:.3f} {e:.0%}" for c, (a, e) in weakest)
                )
                if name != "synthetic":
                    classes.setdefault(method, []).extend(per.values())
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
    if classes:
        print(
            "\nHeld-out classes of the panel by their closed-set error once they "
            "train (a near twin among the known classes when it is 10% or more):"
            " mean AUROC of the method's own score (number of classes)"
        )
        for method, values in classes.items():
            auroc, error = np.array(values).T
            twin = error >= 0.10
            alone, paired = (
                f"{auroc[group].mean():.3f} ({group.sum()})" if group.any() else "-"
                for group in (~twin, twin)
            )
            print(f"  {method:<27} error < 10%: {alone}   error >= 10%: {paired}")


if __name__ == "__main__":
    sys.exit(main())
