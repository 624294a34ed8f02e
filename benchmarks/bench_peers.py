"""Recognition rate and cost of skcopula's models beside their peers.

Run (one run, one table)::

    python benchmarks/bench_peers.py [--datasets vmg30,natops,...] [--methods ...]
                                     [--folds 10]
    python benchmarks/bench_peers.py --scale     # memory and cost of fit

Protocols: ``tenth`` (the paper's: :class:`~skcopula.InvertedStratifiedKFold`
with 10 parts per class, one part trains and nine test, each part in turn,
unshuffled) on the seven development-panel sets of ``../shared/data`` (see
``benchmarks/_peer_data.py``; a set that is absent is skipped) and on the
generated data with one subject (``synthetic``: 23 classes x 10 trials, one
training motion per class); ``loso`` (leave one subject out,
:class:`~sklearn.model_selection.LeaveOneGroupOut`) on the generated data
with four subjects (``synthetic-subjects``).

Methods: the paper's EC (``LowPassResampler()`` + ``CopulaTemplateClassifier()``,
every frame filtered), :class:`~skcopula.recognizer.CopulaRecognizer` with
its defaults, the paper's baselines TC, GMM and HMM of the method registry at
the paper's 15 re-sampled points (fixed in advance), 1-NN Euclidean on
motions linearly re-sampled to 64 frames and z-normalised per channel, and
MiniRocket (aeon's ``MiniRocketClassifier``, ``n_jobs=1``, on motions
linearly re-sampled to the median training length; skipped with a note when
aeon does not import; its numba kernels are compiled on a tiny warm-up fit
before the clock starts). Every fold runs every method in turn, so that the
load of the machine falls on all of them alike.

``--methods`` also takes any method of the registry
(:func:`skcopula.experiments.registry.available_methods`) by name, built by
``make_method(name, n_points=k, random_state=0)``: ``registry:NAME`` or
plain ``NAME`` (the names above win), with ``@k`` for its number of
re-sampled points (an int, or ``all`` for every frame). Without ``@k`` the
paper's baselines (``TC``, ``GMM``, ``HMM``, ``HMM-paper``) take the paper's
15 points and every other method 64 (``CopulaRecognizer``'s default). The
row says it: ``EC-trend @64``, ``EC @all``. For example
``--methods "EC (paper),registry:EC@64,EC-trend,EC-lagged-ridge@all,MiniRocket"``.

The table gives per dataset and method the mean recognition rate and its
standard deviation (``ddof=1``) over the folds and the total fit + predict
seconds (every method on one thread: the script sets ``OMP_NUM_THREADS``,
``OPENBLAS_NUM_THREADS``, ``MKL_NUM_THREADS`` and ``NUMBA_NUM_THREADS`` to 1
unless they are set); then per method the mean rate over the panel sets, the seconds
summed over them, and the ratio of those seconds to MiniRocket's.

``--ablation`` prints the table that chose the defaults of
:class:`~skcopula.recognizer.CopulaRecognizer`: the recognition rate of the
defaults and of one change at a time (a view left out, one expert alone,
other ``n_points``, a low-pass filter) on every panel set, over the first
``--folds`` inverted folds (3 unless given: the folds the defaults were
chosen on).

``--scale`` fits :class:`~skcopula.recognizer.CopulaRecognizer` on 1 250 to
10 000 generated motions of 300 frames x 21 channels, each size in a fresh
process on one thread, and prints the fit seconds (wall clock, and the
process's CPU time, which the load of other jobs on a shared machine
barely moves: read linearity in it) and the peak resident memory of the
process (input motions included).
"""

import argparse
import json
import os
import subprocess
import sys
import time
import warnings
from pathlib import Path

# One thread per process for every method (BLAS, OpenMP, numba), as n_jobs=1:
# on a shared machine, threaded BLAS calls slow down by an order of magnitude.
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from sklearn.base import BaseEstimator, ClassifierMixin  # noqa: E402
from sklearn.model_selection import LeaveOneGroupOut  # noqa: E402
from sklearn.neighbors import KNeighborsClassifier  # noqa: E402
from sklearn.pipeline import make_pipeline  # noqa: E402
from sklearn.preprocessing import FunctionTransformer  # noqa: E402

from skcopula import CopulaTemplateClassifier, LowPassResampler  # noqa: E402
from skcopula.model_selection import InvertedStratifiedKFold  # noqa: E402
from skcopula.preprocessing import resample  # noqa: E402
from skcopula.recognizer import VIEWS, CopulaRecognizer  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _peer_data import PANEL, load  # noqa: E402

#: The baselines run at the paper's number of re-sampled points (fixed in
#: advance, not chosen on the folds); with every frame they are far weaker.
BASELINE_N_POINTS = 15


def _baseline(name):
    """A baseline of the method registry at ``BASELINE_N_POINTS`` points."""
    from skcopula.experiments import registry

    try:
        return registry.make_method(name, n_points=BASELINE_N_POINTS, random_state=0)
    except TypeError:  # a registry whose factories take no n_points
        model = registry.make_method(name, random_state=0)
        return model.set_params(lowpassresampler__n_points=BASELINE_N_POINTS)


def _znormalised(X, n_points=64):
    A = resample(X, n_points, method="linear")
    std = A.std(axis=1, keepdims=True)
    A = (A - A.mean(axis=1, keepdims=True)) / np.where(std > 0, std, 1.0)
    return A.reshape(len(A), -1)


def _nn_euclidean():
    return make_pipeline(FunctionTransformer(_znormalised), KNeighborsClassifier(1))


class MiniRocketOnMotions(ClassifierMixin, BaseEstimator):
    """aeon's MiniRocketClassifier on motions linearly re-sampled to one length.

    The length is the median training length (at least 9, MiniRocket's
    shortest); aeon wants channel-major ``(n, m, T)`` arrays.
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


METHODS = {
    "EC (paper)": lambda: make_pipeline(LowPassResampler(), CopulaTemplateClassifier()),
    "CopulaRecognizer": CopulaRecognizer,
    "TC @15": lambda: _baseline("TC"),
    "GMM @15": lambda: _baseline("GMM"),
    "HMM @15": lambda: _baseline("HMM"),
    "1-NN Euclidean": _nn_euclidean,
    "MiniRocket": MiniRocketOnMotions,
}
BASELINES = ("TC @15", "GMM @15", "HMM @15")

#: Re-sampled points of a registry method named without ``@k``: the paper's 15
#: for its baselines, ``CopulaRecognizer``'s 64 for every other method.
REGISTRY_BASELINES = ("TC", "GMM", "HMM", "HMM-paper")
REGISTRY_N_POINTS = 64


def _registry_method(spec):
    """``(label, factory)`` of a registry method ``[registry:]NAME[@k]``, or None."""
    from skcopula.experiments import registry

    name = spec.removeprefix("registry:").strip()
    name, at, points = name.partition("@")
    name = name.strip()
    if name not in registry.available_methods():
        return None
    if not at:
        n_points = (
            BASELINE_N_POINTS if name in REGISTRY_BASELINES else REGISTRY_N_POINTS
        )
    elif points.strip() == "all":
        n_points = None
    elif points.strip().isdigit() and int(points) > 0:
        n_points = int(points)
    else:
        raise ValueError(
            f"method {spec!r}: the number of points after '@' must be a positive "
            f"int or 'all'; got {points!r}."
        )
    label = f"{name} @{'all' if n_points is None else n_points}"

    def factory():
        return registry.make_method(name, n_points=n_points, random_state=0)

    return label, factory


def resolve_methods(specs):
    """``{label: factory}`` of the methods named in ``specs``, in order.

    A name of :data:`METHODS` is taken as it is (unless it starts with
    ``registry:``); any other name must be a registry method.
    """
    from skcopula.experiments import registry

    resolved, unknown = {}, []
    for spec in specs:
        if spec in METHODS and not spec.startswith("registry:"):
            label, factory = spec, METHODS[spec]
        else:
            found = _registry_method(spec)
            if found is None:
                unknown.append(spec)
                continue
            label, factory = found
        if label in resolved:
            raise ValueError(f"method {spec!r} is named twice (as {label!r}).")
        resolved[label] = factory
    if unknown:
        raise ValueError(
            f"unknown methods {unknown}; known: {list(METHODS)} and the registry's "
            f"{registry.available_methods()} (optionally registry:NAME@k)."
        )
    return resolved


def _aeon_available():
    try:
        import aeon  # noqa: F401
    except ImportError:
        return False
    return True


def _warm_up_minirocket():
    """Compile MiniRocket's numba kernels outside the timed folds."""
    rng = np.random.default_rng(0)
    X = [rng.normal(size=(20, 2)) for _ in range(6)]
    MiniRocketOnMotions().fit(X, np.repeat([0, 1], 3)).predict(X)


def _splits(X, y, groups, n_folds):
    if groups is not None:
        splits = LeaveOneGroupOut().split(X, y, groups)
    else:
        splits = InvertedStratifiedKFold(n_splits=10).split(X, y)
    return [s for _, s in zip(range(n_folds), splits, strict=False)]


def evaluate(methods, X, y, splits, factories=None):
    """Rates per fold and total fit + predict seconds of every method.

    ``factories`` maps the names to factories (:data:`METHODS` by default).
    """
    factories = METHODS if factories is None else factories
    rates = {m: [] for m in methods}
    seconds = dict.fromkeys(methods, 0.0)
    for train, test in splits:
        X_train, X_test = [X[i] for i in train], [X[i] for i in test]
        for method in methods:
            model = factories[method]()
            start = time.perf_counter()
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                model.fit(X_train, y[train])
                pred = model.predict(X_test)
            seconds[method] += time.perf_counter() - start
            rates[method].append(float(np.mean(np.asarray(pred) == y[test])))
    return rates, seconds


def _fmt_rate(values):
    mean = 100 * np.mean(values)
    std = 100 * np.std(values, ddof=1) if len(values) > 1 else float("nan")
    return f"{mean:5.1f}% | {std:4.1f}"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--datasets", default=",".join((*PANEL, "synthetic", "synthetic-subjects"))
    )
    parser.add_argument(
        "--methods",
        default=",".join(METHODS),
        help="comma-separated names: the script's, or [registry:]NAME[@k] of the "
        "method registry",
    )
    parser.add_argument("--folds", type=int, default=None, help="10 (3 for --ablation)")
    parser.add_argument("--scale", action="store_true", help="memory and cost of fit")
    parser.add_argument(
        "--ablation", action="store_true", help="the table behind the defaults"
    )
    parser.add_argument("--scale-child", type=int, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.scale_child:
        return _scale_child(args.scale_child)
    if args.scale:
        return main_scale()
    if args.ablation:
        return main_ablation(args.folds or 3)
    args.folds = args.folds or 10
    try:
        factories = resolve_methods([m.strip() for m in args.methods.split(",")])
    except ValueError as error:
        parser.error(str(error))
    methods = list(factories)
    if "MiniRocket" in methods:
        if _aeon_available():
            _warm_up_minirocket()
        else:
            print("MiniRocket skipped: aeon is not installed (the peers extra).")
            methods.remove("MiniRocket")
    print(
        f"rate = mean | std (ddof=1) over the folds ({args.folds} inverted folds of "
        "the 1/10 protocol; leave-one-subject-out on synthetic-subjects); "
        "seconds = fit + predict summed over the folds\n"
    )
    print("| dataset | protocol | method | rate | std | fit+predict s |")
    print("|---|---|---|---|---|---|")
    summary = {m: [] for m in methods}
    panel_seconds = dict.fromkeys(methods, 0.0)
    for name in args.datasets.split(","):
        data = load(name)
        if data is None:
            print(f"| {name} | | (recordings not found, skipped) | | | |")
            continue
        X, y, groups = (*data, None)[:3]
        protocol = "loso" if groups is not None else "tenth"
        splits = _splits(X, y, groups, args.folds)
        rates, seconds = evaluate(methods, X, y, splits, factories)
        for method in methods:
            print(
                f"| {name} | {protocol} | {method} | {_fmt_rate(rates[method])} | "
                f"{seconds[method]:.2f} |",
                flush=True,
            )
        if name in PANEL:
            for method in methods:
                summary[method].append(np.mean(rates[method]))
                panel_seconds[method] += seconds[method]
    if any(summary.values()):
        n_sets = len(next(iter(summary.values())))
        print(
            f"\nPanel ({n_sets} sets): mean rate, summed seconds, time / MiniRocket's"
        )
        print("| method | panel mean | fit+predict s | x MiniRocket |")
        print("|---|---|---|---|")
        ref = panel_seconds.get("MiniRocket")
        for method in methods:
            ratio = f"{panel_seconds[method] / ref:.2f}" if ref else "-"
            print(
                f"| {method} | {100 * np.mean(summary[method]):.1f}% | "
                f"{panel_seconds[method]:.2f} | {ratio} |"
            )
    return 0


#: One change at a time from CopulaRecognizer's defaults.
ABLATION = {
    "defaults": {},
    **{
        f"without {view}": {"views": tuple(v for v in VIEWS if v != view)}
        for view in VIEWS
    },
    "ridge expert only": {"experts": ("ridge",)},
    "template expert only": {"experts": ("template",)},
    "n_points=32": {"n_points": 32},
    "n_points=128": {"n_points": 128},
    "low-pass cutoff=0.3": {"cutoff": 0.3},
}


def main_ablation(n_folds):
    """Panel rates of CopulaRecognizer's defaults and of one change at a time."""
    data = {name: load(name) for name in PANEL}
    data = {k: v for k, v in data.items() if v is not None}
    print(
        f"CopulaRecognizer, one change at a time; mean rate over the first {n_folds} "
        "inverted folds of the 1/10 protocol\n"
    )
    print("| variant | " + " | ".join(data) + " | panel mean |")
    print("|---|" + "---|" * (len(data) + 1))
    for variant, params in ABLATION.items():
        rates = []
        for X, y in data.values():
            splits = _splits(X, y, None, n_folds)
            scores = []
            for train, test in splits:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    model = CopulaRecognizer(**params).fit(
                        [X[i] for i in train], y[train]
                    )
                    pred = model.predict([X[i] for i in test])
                scores.append(np.mean(pred == y[test]))
            rates.append(100 * np.mean(scores))
        print(
            f"| {variant} | "
            + " | ".join(f"{r:.1f}" for r in rates)
            + f" | {np.mean(rates):.1f} |",
            flush=True,
        )
    return 0


def _scale_data(n_motions, n_frames=300, n_channels=21, n_classes=10, seed=0):
    """Smoothed random walks with a class-dependent mixing of the channels."""
    rng = np.random.default_rng(seed)
    mixing = rng.normal(size=(n_classes, n_channels, n_channels)) / np.sqrt(n_channels)
    y = np.arange(n_motions) % n_classes
    X = np.empty((n_motions, n_frames, n_channels))
    for start in range(0, n_motions, 500):
        stop = min(start + 500, n_motions)
        walk = np.cumsum(rng.normal(size=(stop - start, n_frames, n_channels)), axis=1)
        X[start:stop] = np.einsum("ntc,ncd->ntd", walk, mixing[y[start:stop]])
    return X, y


def _scale_child(n_motions):
    import resource

    X, y = _scale_data(n_motions)
    start, cpu = time.perf_counter(), time.process_time()
    CopulaRecognizer().fit(X, y)
    seconds = time.perf_counter() - start
    cpu = time.process_time() - cpu
    peak_kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    print(
        json.dumps(
            {
                "n": n_motions,
                "seconds": seconds,
                "cpu": cpu,
                "peak_mib": peak_kib / 1024,
            }
        )
    )
    return 0


def main_scale(sizes=(1250, 2500, 5000, 10000)):
    """Fit seconds and peak memory of CopulaRecognizer on 300 x 21 motions."""
    print("CopulaRecognizer().fit on n motions of 300 frames x 21 channels, 10 classes")
    print(
        "| motions | input MiB | fit s (wall) | CPU s | CPU s per 1000 motions "
        "| peak RSS MiB |"
    )
    print("|---|---|---|---|---|---|")
    for n in sizes:
        out = subprocess.run(
            [sys.executable, __file__, "--scale-child", str(n)],
            capture_output=True,
            text=True,
            check=True,
        )
        r = json.loads(out.stdout.strip().splitlines()[-1])
        print(
            f"| {n} | {n * 300 * 21 * 8 / 2**20:.0f} | {r['seconds']:.1f} | "
            f"{r['cpu']:.1f} | {1000 * r['cpu'] / n:.2f} | {r['peak_mib']:.0f} |",
            flush=True,
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
