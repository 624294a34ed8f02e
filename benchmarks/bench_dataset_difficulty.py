"""How hard is the built-in dataset? Recognition rates under three protocols.

Prints, for ``make_hand_motions(kind, random_state=seed)``, the recognition
rate (mean and standard deviation over folds, in %) of the paper's method at
several numbers of re-sampled points, of the paper's baselines (TC, GMM, HMM
of :mod:`skcopula.baselines` with their defaults, on 15 re-sampled points)
and of a 1-nearest-neighbour baseline on re-sampled, flattened motions, under

* within one subject, the paper's 1/10 protocol (one trial of each class
  trains, the other nine test; ten folds per subject);
* the four subjects pooled, 1/10 (one repeat of every class and subject
  trains);
* leave-one-subject-out.

Every rate comes from scikit-learn's ``cross_val_score`` with explicit folds.

Usage::

    python benchmarks/bench_dataset_difficulty.py --kind grasp --seed 0
"""

import argparse
import time
import warnings

import numpy as np
from sklearn.model_selection import LeaveOneGroupOut, cross_val_score
from sklearn.neighbors import KNeighborsClassifier
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import FunctionTransformer

from skcopula import CopulaTemplateClassifier, LowPassResampler
from skcopula.baselines import (
    GMMSequenceClassifier,
    HMMSequenceClassifier,
    TimeClusteringClassifier,
)
from skcopula.datasets import make_hand_motions
from skcopula.exceptions import SkcopulaWarning


def _flatten(X):
    return np.asarray(X).reshape(len(X), -1)


def models():
    """The models compared, by name."""
    out = {
        f"EC k={k}": make_pipeline(
            LowPassResampler(n_points=k), CopulaTemplateClassifier()
        )
        for k in (5, 15, 60)
    }
    out["EC all frames"] = make_pipeline(LowPassResampler(), CopulaTemplateClassifier())
    for name, baseline in (
        ("TC", TimeClusteringClassifier),
        ("GMM", GMMSequenceClassifier),
        ("HMM", HMMSequenceClassifier),
    ):
        out[f"{name} k=15"] = make_pipeline(
            LowPassResampler(n_points=15), baseline(random_state=0)
        )
    out["1-NN k=30"] = make_pipeline(
        LowPassResampler(n_points=30),
        FunctionTransformer(_flatten),
        KNeighborsClassifier(n_neighbors=1),
    )
    return out


def protocols(groups, repeats):
    """Folds of the three protocols as lists of (train, test) index arrays."""
    within = [
        (
            np.flatnonzero((groups == s) & (repeats == r)),
            np.flatnonzero((groups == s) & (repeats != r)),
        )
        for s in np.unique(groups)
        for r in np.unique(repeats)
    ]
    pooled = [
        (np.flatnonzero(repeats == r), np.flatnonzero(repeats != r))
        for r in np.unique(repeats)
    ]
    loso = list(LeaveOneGroupOut().split(groups, groups=groups))
    return {"within 1/10": within, "pooled 1/10": pooled, "LOSO": loso}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--kind", default="grasp", choices=["grasp", "in_hand", "both"])
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--n-jobs", type=int, default=2)
    args = parser.parse_args(argv)

    start = time.perf_counter()
    data = make_hand_motions(args.kind, random_state=args.seed)
    print(
        f"make_hand_motions({args.kind!r}, random_state={args.seed}): "
        f"{len(data.data)} motions in {time.perf_counter() - start:.2f} s"
    )
    folds = protocols(np.asarray(data.groups), np.asarray(data.repeats))
    header = "| model | " + " | ".join(folds) + " |"
    print(header)
    print("|" + "---|" * (len(folds) + 1))
    with warnings.catch_warnings():
        # degenerate class models (one training motion) are expected here
        warnings.simplefilter("ignore", SkcopulaWarning)
        _table(models(), folds, data, args.n_jobs)


def _table(models, folds, data, n_jobs):
    """Print one Markdown row per model: mean +- sd over the folds of each."""
    for name, model in models.items():
        cells = []
        for cv in folds.values():
            scores = 100 * cross_val_score(
                model, data.data, data.target, cv=cv, n_jobs=n_jobs
            )
            cells.append(f"{scores.mean():.1f} +- {scores.std():.1f}")
        print(f"| {name} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
