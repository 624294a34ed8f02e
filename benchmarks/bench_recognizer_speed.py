"""Speed of CopulaRecognizer's fit and predict against an earlier commit.

The package of a baseline commit (``--baseline``; by default the last commit
before the views were made faster) is extracted from git into a temporary
folder and imported beside the working tree's package, so that both run in
one process, in turn, on the same data under the same load of the machine.
For each dataset of the development panel (``benchmarks/_peer_data.py``;
an absent set is skipped) the recogniser is fitted on the first fold of the
paper's protocol (one tenth of every class,
:class:`~skcopula.model_selection.InvertedStratifiedKFold`) and predicts the
other nine tenths. The table gives, for the baseline and the working tree,
the least process CPU seconds over ``--repeats`` runs (the other jobs of a
shared machine move CPU time less than the wall clock) and their ratio
(baseline / new; above 1 is faster) of:

* ``fit``: :meth:`~skcopula.recognizer.CopulaRecognizer.fit` on the tenth;
* ``fit all``: ``fit`` on every motion of the set;
* ``predict``: ``predict`` and ``decision_function`` of the other motions;
* ``views``: their feature table (the fitted pipeline's ``"views"`` step);
* ``midranks``: the centred mid-ranks of their positions and velocities at
  the "autocorrelation" view's length (``_ranks.centred_midranks``, before
  it ``dependence._centred_midranks``).

The last column says whether both gave the same coefficients, decisions,
predictions, feature table and mid-ranks, bit for bit. BLAS runs on one
thread. Run from the repository (it needs its git history)::

    PYTHONPATH=src python benchmarks/bench_recognizer_speed.py
        [--datasets vmg30,natops,epilepsy,uwave] [--baseline REF] [--repeats 5]
"""

import argparse
import importlib
import shutil
import subprocess
import sys
import tarfile
import tempfile
import warnings
from io import BytesIO
from pathlib import Path

import numpy as np
from _harness import best_time, load, pin_threads

import skcopula
from skcopula.model_selection import InvertedStratifiedKFold

pin_threads()
HERE = Path(__file__).resolve().parent

#: The last commit before the faster views (mid-ranks, serial view, batched
#: re-sampling).
DEFAULT_BASELINE = "a6d3392"
DEFAULT_DATASETS = ("vmg30", "natops", "epilepsy", "uwave")
BASELINE_NAME = "skcopula_baseline"


def import_baseline(ref, folder):
    """Import the package of commit ``ref`` as :data:`BASELINE_NAME`."""
    run = subprocess.run(
        ["git", "-C", str(HERE.parent), "archive", ref, "src/skcopula"],
        capture_output=True,
    )
    if run.returncode != 0:
        raise SystemExit(
            f"git archive {ref} failed (the benchmark needs the git history of "
            f"the repository): {run.stderr.decode().strip()}"
        )
    archive = run.stdout
    with tarfile.open(fileobj=BytesIO(archive)) as tar:
        tar.extractall(folder, filter="data")
    shutil.move(Path(folder) / "src" / "skcopula", Path(folder) / BASELINE_NAME)
    sys.path.insert(0, str(folder))
    return importlib.import_module(BASELINE_NAME)


def serial_input(preprocessing, model, motions):
    """Positions and velocities of the motions at the serial view's length."""
    views = model.pipeline_["views"]
    S = preprocessing.resample(motions, views.serial_points_, method="linear")
    return np.concatenate([S[:, 1:], np.diff(S, axis=1)], axis=2)


def steps(package, X, y, X_train, y_train, X_test):
    """The timed steps of one package, as ``{name: callable}``."""

    def module(name):
        return importlib.import_module(f"{package.__name__}.{name}")

    recognizer = module("recognizer")
    try:
        midranks = module("_ranks").centred_midranks
    except ImportError:  # a baseline from before the rank engine's own module
        midranks = module("dependence")._centred_midranks
    model = recognizer.CopulaRecognizer().fit(X_train, y_train)
    motions = module("_sequences").validate_motions(model, X_test, reset=False)
    V = serial_input(module("preprocessing"), model, motions)
    return {
        "fit": lambda: recognizer.CopulaRecognizer().fit(X_train, y_train),
        "fit all": lambda: recognizer.CopulaRecognizer().fit(X, y),
        "predict": lambda: (model.predict(X_test), model.decision_function(X_test)),
        "views": lambda: model.pipeline_["views"].transform(motions),
        "midranks": lambda: midranks(V),
    }


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--datasets", default=",".join(DEFAULT_DATASETS))
    parser.add_argument("--baseline", default=DEFAULT_BASELINE)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args(argv)
    warnings.simplefilter("ignore")
    with tempfile.TemporaryDirectory() as folder:
        baseline = import_baseline(args.baseline, folder)
        packages = {"baseline": baseline, "new": skcopula}
        names = ("fit", "fit all", "predict", "views", "midranks")
        print(
            f"baseline {args.baseline} vs the working tree; CPU seconds, best of "
            f"{args.repeats}; ratio = baseline / new"
        )
        header = f"{'dataset':<12} {'train/test':>10}"
        for name in names:
            header += f" | {name + ' old':>12} {'new':>7} {'ratio':>5}"
        print(header + " | identical")
        for dataset in args.datasets.split(","):
            data = load(dataset)
            if data is None:
                print(f"{dataset:<12} (absent)")
                continue
            X, y = data[0], data[1]
            train, test = next(InvertedStratifiedKFold(10).split(X, y))
            X_train, y_train = [X[i] for i in train], y[train]
            X_test = [X[i] for i in test]
            timed = {
                key: steps(pkg, X, y, X_train, y_train, X_test)
                for key, pkg in packages.items()
            }
            times = {key: dict.fromkeys(names, np.inf) for key in packages}
            results = {key: {} for key in packages}
            for _ in range(args.repeats):  # in turn, so that load hits both
                for name in names:
                    for key in packages:
                        t, results[key][name] = best_time(timed[key][name], 1)
                        times[key][name] = min(times[key][name], t)
            old, new = results["baseline"], results["new"]
            same = (
                np.array_equal(old["fit"].coef_, new["fit"].coef_)
                and np.array_equal(old["fit all"].coef_, new["fit all"].coef_)
                and np.array_equal(old["predict"][0], new["predict"][0])
                and np.array_equal(old["predict"][1], new["predict"][1])
                and np.array_equal(old["views"], new["views"])
                and np.array_equal(old["midranks"], new["midranks"])
            )
            row = f"{dataset:<12} {len(train):>5}/{len(test):<4}"
            for name in names:
                old, new = times["baseline"][name], times["new"][name]
                row += f" | {old:>12.4f} {new:>7.4f} {old / new:>5.2f}"
            print(row + f" | {'yes' if same else 'NO'}")


if __name__ == "__main__":
    main()
