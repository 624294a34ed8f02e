"""Recognition rate and cost of skcopula's models beside their peers.

Run (one run, one table)::

    python benchmarks/bench_peers.py [--datasets vmg30,natops,...] [--methods ...]
                                     [--folds 10] [--cache FILE]
    python benchmarks/bench_peers.py --protocol default   # the archive's split
    python benchmarks/bench_peers.py --learning-curve     # 1/10, 1/4, 1/2, default
    python benchmarks/bench_peers.py --scale     # memory and cost of fit

Protocols: ``tenth`` (the default; the paper's:
:class:`~skcopula.InvertedStratifiedKFold` with 10 parts per class, one
part trains and nine test, each part in turn, unshuffled) on the eight
development-panel sets of ``../shared/data`` (see
``benchmarks/_peer_data.py``; a set that is absent is skipped) and on the
generated data with one subject (``synthetic``: 23 classes x 10 trials, one
training motion per class); ``loso`` (leave one subject out,
:class:`~sklearn.model_selection.LeaveOneGroupOut`) on the generated data
with four subjects (``synthetic-subjects``). ``--protocol default`` is the
``.ts`` files' own ``TRAIN``/``TEST`` split of the seven UEA panel sets (the
protocol of every published figure on them; VMG30 has none and is skipped),
one table with HIVE-COTE 2's published figure as a reference column where
one exists (:data:`HC2_DEFAULT`, not run here). ``--learning-curve`` trains
on a stratified 1/10, 1/4 and 1/2 of the pooled motions of every panel set
(``--repeats`` seeded repeats, 5 by default; the rest tests), then on the
default split.

Methods: the paper's EC (``LowPassResampler()`` + ``CopulaTemplateClassifier()``,
every frame filtered), :class:`~skcopula.recognizer.CopulaRecognizer` with
its defaults, the paper's baselines TC, GMM and HMM of the method registry at
the paper's 15 re-sampled points (fixed in advance), 1-NN Euclidean on
motions linearly re-sampled to 64 frames and z-normalised per channel, and
aeon's peers (the ``peers`` extra; MultiRocket-Hydra also needs ``torch``;
a peer whose package does not import is skipped with a note):
``MiniRocket`` (``MiniRocketClassifier``) on motions linearly re-sampled to
the median training length, ``MiniRocket @64`` (re-sampled to 64 frames:
its cheaper configuration on long motions), ``MultiRocket-Hydra``
(``MultiRocketHydraClassifier``) and ``QUANT`` (``QUANTClassifier``) at the
median training length, every one with ``n_jobs=1``. Motions shorter than
a peer takes are re-sampled up (PenDigits' 8 frames to 9 for MiniRocket, 10
for MultiRocket-Hydra). Their numba kernels are compiled on a tiny warm-up
fit before the clock starts. Every fold runs every method in turn, so that
the load of the machine falls on all of them alike. A peer that raises on
a set is reported as failing there. ``--cache FILE`` keeps the peers'
results (a JSON file keyed by set, split, peer and aeon version) so that a
second run re-fits only skcopula's models; the peers' seconds are then
those of the run that measured them.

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
seconds, wall clock and the process's CPU time (every method on one
thread: the script sets ``OMP_NUM_THREADS``, ``OPENBLAS_NUM_THREADS``,
``MKL_NUM_THREADS`` and ``NUMBA_NUM_THREADS`` to 1 unless they are set);
then per method the mean rate over the panel sets, the seconds summed over
them, and the ratio of its CPU seconds to MiniRocket's: to the faster of
its two configurations if that one's panel mean is within a point of the
other's, else to the more accurate one.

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
import subprocess
import sys
import warnings
from functools import partial
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _harness  # noqa: E402

# One thread per process for every method (BLAS, OpenMP, numba), as n_jobs=1:
# on a shared machine, threaded BLAS calls slow down by an order of magnitude.
_harness.pin_threads()

import numpy as np  # noqa: E402
from _harness import (  # noqa: E402
    PANEL,
    UEA,
    AeonOnMotions,
    default_split,
    load,
    registered,
    timed,
)
from sklearn.model_selection import LeaveOneGroupOut  # noqa: E402
from sklearn.neighbors import KNeighborsClassifier  # noqa: E402
from sklearn.pipeline import make_pipeline  # noqa: E402
from sklearn.preprocessing import FunctionTransformer  # noqa: E402

from skcopula.model_selection import InvertedStratifiedKFold  # noqa: E402
from skcopula.preprocessing import resample  # noqa: E402
from skcopula.recognizer import VIEWS, CopulaRecognizer  # noqa: E402

#: The baselines run at the paper's number of re-sampled points (fixed in
#: advance, not chosen on the folds); with every frame they are far weaker.
BASELINE_N_POINTS = 15


def _baseline(name):
    """A baseline of the method registry at ``BASELINE_N_POINTS`` points."""
    return registered(name, n_points=BASELINE_N_POINTS)


def _znormalised(X, n_points=64):
    A = resample(X, n_points, method="linear")
    std = A.std(axis=1, keepdims=True)
    A = (A - A.mean(axis=1, keepdims=True)) / np.where(std > 0, std, 1.0)
    return A.reshape(len(A), -1)


def _nn_euclidean():
    return make_pipeline(FunctionTransformer(_znormalised), KNeighborsClassifier(1))


#: The aeon peers of the tables: label -> (peer, length).
PEERS = {
    "MiniRocket": ("minirocket", "median"),
    "MiniRocket @64": ("minirocket", 64),
    "MultiRocket-Hydra": ("multirocket-hydra", "median"),
    "QUANT": ("quant", "median"),
}
#: Package each peer needs beyond aeon.
PEER_PACKAGES = {"MultiRocket-Hydra": ("aeon", "torch")}

#: HIVE-COTE 2's published accuracy (%) on the archive's default split
#: (Middlehurst et al., Machine Learning 110, 2021; results file
#: MTSC-SOTA-DefaultTrainTest.csv of the hivecote2-2021 results repository),
#: the figures quoted in the project's issue; no figure for the others.
HC2_DEFAULT = {
    "libras": 93.3,
    "epilepsy": 100.0,
    "natops": 89.4,
    "racketsports": 90.8,
    "uwave": 92.8,
    "basicmotions": 100.0,
}


def _peer(label):
    peer, length = PEERS[label]
    return lambda: AeonOnMotions(peer, length)


#: The recogniser without its neighbour and trees experts (its defaults
#: before either).
LINEAR_EXPERTS = ("ridge", "template")

METHODS = {
    "EC (paper)": lambda: registered("EC"),
    "CopulaRecognizer": CopulaRecognizer,
    "CopulaRecognizer linear": lambda: CopulaRecognizer(experts=LINEAR_EXPERTS),
    "TC @15": lambda: _baseline("TC"),
    "GMM @15": lambda: _baseline("GMM"),
    "HMM @15": lambda: _baseline("HMM"),
    "1-NN Euclidean": _nn_euclidean,
    **{label: _peer(label) for label in PEERS},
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
        return registered(name, n_points=n_points)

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


def _missing_packages(label):
    """Packages a peer needs that do not import (empty for skcopula's methods)."""
    if label not in PEERS:
        return []
    import importlib.util

    needed = PEER_PACKAGES.get(label, ("aeon",))
    return [p for p in needed if importlib.util.find_spec(p) is None]


def _available(methods):
    """The methods whose packages import; a note for each one skipped."""
    kept = []
    for method in methods:
        missing = _missing_packages(method)
        if missing:
            print(
                f"{method} skipped: {', '.join(missing)} not installed (the peers "
                "extra; MultiRocket-Hydra also needs torch)."
            )
        else:
            kept.append(method)
    return kept


def _warm_up(methods, factories):
    """Compile the peers' numba kernels outside the timed folds."""
    rng = np.random.default_rng(0)
    X = [rng.normal(size=(20, 2)) for _ in range(8)]
    y = np.repeat([0, 1], 4)
    for method in methods:
        if method in PEERS:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                factories[method]().fit(X, y).predict(X)


def _splits(X, y, groups, n_folds):
    if groups is not None:
        splits = LeaveOneGroupOut().split(X, y, groups)
    else:
        splits = InvertedStratifiedKFold(n_splits=10).split(X, y)
    return [s for _, s in zip(range(n_folds), splits, strict=False)]


class ResultCache:
    """Rates and seconds of the aeon peers, kept in a JSON file between runs.

    A peer's result on one split of one set does not depend on skcopula's
    code, so a run that only changes the recogniser re-uses it instead of
    re-fitting the peers (the seconds are those of the run that made it).
    The key names the set, the split, the peer and aeon's version. Only
    :data:`PEERS` are cached; with ``path=None`` nothing is.
    """

    def __init__(self, path=None):
        self.path = None if path is None else Path(path)
        self.data = {}
        if self.path is not None and self.path.exists():
            self.data = json.loads(self.path.read_text())

    @staticmethod
    def _key(dataset, split, method):
        from importlib.metadata import version

        return f"{dataset}|{split}|{method}|aeon {version('aeon')}"

    def get(self, dataset, split, method):
        if self.path is None or method not in PEERS:
            return None
        return self.data.get(self._key(dataset, split, method))

    def put(self, dataset, split, method, result):
        if self.path is None or method not in PEERS:
            return
        # Another run may have added results since: keep them too.
        if self.path.exists():
            self.data = {**json.loads(self.path.read_text()), **self.data}
        self.data[self._key(dataset, split, method)] = result
        self.path.parent.mkdir(parents=True, exist_ok=True)
        tmp = self.path.with_suffix(".tmp")
        tmp.write_text(json.dumps(self.data, indent=0, sort_keys=True))
        tmp.replace(self.path)  # atomic: a killed run leaves the old file


def evaluate(methods, X, y, splits, factories=None, cache=None, dataset=None):
    """Rates per split and fit + predict seconds (wall, CPU) of every method.

    ``splits`` are ``(train, test)`` pairs, or ``(key, train, test)``
    triples whose ``key`` names the split in ``cache`` (a
    :class:`ResultCache`, for the peers). ``factories`` maps the names to
    factories (:data:`METHODS` by default). Returns ``rates, wall, cpu``:
    a list of rates per method and their summed wall-clock and CPU
    seconds (the process's, every thread included).
    """
    factories = METHODS if factories is None else factories
    cache = ResultCache() if cache is None else cache
    rates = {m: [] for m in methods}
    wall = dict.fromkeys(methods, 0.0)
    cpu = dict.fromkeys(methods, 0.0)
    for i, split in enumerate(splits):
        key, train, test = split if len(split) == 3 else (f"split{i}", *split)
        X_train, X_test = [X[i] for i in train], [X[i] for i in test]
        for method in methods:
            result = cache.get(dataset, key, method)
            if result is None:
                model = factories[method]()
                fitted = (model, method, X_train, y[train], X_test, y[test])
                rate, wall_s, cpu_s = timed(partial(_rate, *fitted, dataset, key))
                result = {"rate": rate, "wall": wall_s, "cpu": cpu_s}
                cache.put(dataset, key, method, result)
            rates[method].append(result["rate"])
            wall[method] += result["wall"]
            cpu[method] += result["cpu"]
    return rates, wall, cpu


def _rate(model, method, X_train, y_train, X_test, y_test, dataset, key):
    """Recognition rate of ``model`` fitted and tested; nan for a failing peer."""
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            model.fit(X_train, y_train)
            pred = model.predict(X_test)
        return float(np.mean(np.asarray(pred) == y_test))
    except Exception as error:  # a peer that fails: say so, go on
        if method not in PEERS:
            raise
        print(f"{method} failed on {dataset} ({key}): {error!r}")
        return float("nan")


def _fmt_rate(values):
    mean = 100 * np.mean(values)
    std = 100 * np.std(values, ddof=1) if len(values) > 1 else float("nan")
    return f"{mean:5.1f}% | {std:4.1f}"


def _mean_std(values):
    if np.isnan(values).any():
        return "fails"
    if len(values) == 1:
        return f"{100 * values[0]:.1f}"
    return f"{100 * np.mean(values):.1f} ± {100 * np.std(values, ddof=1):.1f}"


#: The peers a recogniser is measured against ("the best peer").
BEST_OF = ("MiniRocket", "MultiRocket-Hydra", "QUANT")


def _reference_minirocket(means, cpu):
    """The MiniRocket configuration the cost is measured against.

    The faster of the median-length and the 64-frame configurations (CPU
    seconds over the panel) if its panel mean is within a point of the
    other's, else the more accurate one. ``means`` and ``cpu`` map the
    methods to their panel mean (%) and summed CPU seconds.
    """
    present = [m for m in ("MiniRocket", "MiniRocket @64") if m in cpu]
    if len(present) < 2:
        return present[0] if present else None
    fast, slow = sorted(present, key=lambda m: cpu[m])
    return fast if means[fast] >= means[slow] - 1.0 else slow


def _panel_summary(methods, summary, panel_wall, panel_cpu, what):
    """Print the panel mean, summed seconds and cost against MiniRocket."""
    if not any(summary.values()):
        return
    n_sets = len(next(iter(summary.values())))
    # A peer that failed on a set has no panel mean (nan, printed as such).
    means = {m: 100 * np.mean(summary[m]) for m in methods}
    ref = _reference_minirocket(means, panel_cpu)
    print(
        f"\nPanel ({n_sets} sets, {what}): mean rate, fit + predict seconds summed "
        f"over the sets, CPU seconds / {ref or 'MiniRocket'}'s"
        + (
            " (the faster MiniRocket configuration within a point of the other's "
            "panel mean)"
            if ref
            else ""
        )
    )
    print("| method | panel mean | wall s | CPU s | x MiniRocket (CPU) |")
    print("|---|---|---|---|---|")
    for method in methods:
        ratio = f"{panel_cpu[method] / panel_cpu[ref]:.2f}" if ref else "-"
        print(
            f"| {method} | {means[method]:.1f}% | {panel_wall[method]:.1f} | "
            f"{panel_cpu[method]:.1f} | {ratio} |"
        )


def main_tenth(methods, factories, datasets, n_folds, cache):
    """The 1/10 protocol (and loso on the generated subjects): one long table."""
    print(
        f"rate = mean | std (ddof=1) over the folds ({n_folds} inverted folds of "
        "the 1/10 protocol; leave-one-subject-out on synthetic-subjects); "
        "seconds = fit + predict summed over the folds (wall clock and CPU)\n"
    )
    print("| dataset | protocol | method | rate | std | wall s | CPU s |")
    print("|---|---|---|---|---|---|---|")
    summary = {m: [] for m in methods}
    panel_wall = dict.fromkeys(methods, 0.0)
    panel_cpu = dict.fromkeys(methods, 0.0)
    for name in datasets:
        data = load(name)
        if data is None:
            print(f"| {name} | | (recordings not found, skipped) | | | | |")
            continue
        X, y, groups = (*data, None)[:3]
        protocol = "loso" if groups is not None else "tenth"
        splits = [
            (f"{protocol}{i}", *s) for i, s in enumerate(_splits(X, y, groups, n_folds))
        ]
        rates, wall, cpu = evaluate(methods, X, y, splits, factories, cache, name)
        for method in methods:
            print(
                f"| {name} | {protocol} | {method} | {_fmt_rate(rates[method])} | "
                f"{wall[method]:.2f} | {cpu[method]:.2f} |",
                flush=True,
            )
        if name in PANEL:
            for method in methods:
                summary[method].append(np.mean(rates[method]))
                panel_wall[method] += wall[method]
                panel_cpu[method] += cpu[method]
    _panel_summary(methods, summary, panel_wall, panel_cpu, "1/10")
    return 0


def _wide_cells(rates, methods):
    """Rate cells of the methods, then the best peer's and the recogniser's gap."""
    cells = [_mean_std(rates[m]) for m in methods]
    peers = [m for m in BEST_OF if m in rates and not np.isnan(rates[m]).any()]
    if not peers or "CopulaRecognizer" not in rates:
        return [*cells, "", ""]
    best = max(peers, key=lambda m: np.mean(rates[m]))
    diff = 100 * (np.mean(rates["CopulaRecognizer"]) - np.mean(rates[best]))
    return [*cells, f"{100 * np.mean(rates[best]):.1f} ({best})", f"{diff:+.1f}"]


def main_default(methods, factories, datasets, cache):
    """The archive's own train/test split of every UEA panel set."""
    print(
        "Default split (the .ts files' own TRAIN and TEST), accuracy in %; the "
        "peers see motions linearly re-sampled to the median training length "
        "(MiniRocket @64: to 64 frames; PenDigits' 8 frames go up to 9 for "
        "MiniRocket, 10 for MultiRocket-Hydra); HIVE-COTE 2: published figures "
        "(Middlehurst et al. 2021), not run here\n"
    )
    header = " | ".join(methods)
    print(
        f"| set (train/test) | {header} | HIVE-COTE 2 (published) | best peer | "
        "CopulaRecognizer - best |"
    )
    print("|---|" + "---|" * (len(methods) + 3))
    summary = {m: [] for m in methods}
    panel_wall = dict.fromkeys(methods, 0.0)
    panel_cpu = dict.fromkeys(methods, 0.0)
    seconds = []
    for name in datasets:
        data = load(name) if name in UEA else None  # the UEA sets have files
        split = None if data is None else default_split(name, len(data[1]))
        if split is None:
            print(f"| {name} | (no default split or not found, skipped) |")
            continue
        X, y = data[:2]
        train, test = split
        rates, wall, cpu = evaluate(
            methods, X, y, [("default", train, test)], factories, cache, name
        )
        hc2 = HC2_DEFAULT.get(name)
        cells = _wide_cells(rates, methods)
        cells.insert(len(methods), "-" if hc2 is None else f"{hc2:.1f}")
        print(
            f"| {name} ({len(train)}/{len(test)}) | " + " | ".join(cells) + " |",
            flush=True,
        )
        seconds.append((name, wall, cpu))
        for method in methods:
            summary[method].append(rates[method][0])
            panel_wall[method] += wall[method]
            panel_cpu[method] += cpu[method]
    print("\nfit + predict seconds, CPU (wall)")
    print("| set | " + " | ".join(methods) + " |")
    print("|---|" + "---|" * len(methods))
    for name, wall, cpu in seconds:
        cells = [f"{cpu[m]:.1f} ({wall[m]:.1f})" for m in methods]
        print(f"| {name} | " + " | ".join(cells) + " |")
    _panel_summary(methods, summary, panel_wall, panel_cpu, "default split")
    return 0


#: Training fractions of the learning curve, and its seeded repeats.
CURVE_FRACTIONS = (0.1, 0.25, 0.5)
CURVE_REPEATS = 5


def _curve_splits(y, fraction, repeats=CURVE_REPEATS):
    """Stratified ``fraction`` of the pooled motions trains, the rest tests."""
    from sklearn.model_selection import StratifiedShuffleSplit

    # At least one training motion per class, at least one test motion.
    n_train = max(int(round(fraction * len(y))), len(np.unique(y)))
    cv = StratifiedShuffleSplit(repeats, train_size=n_train, random_state=0)
    return [
        (f"curve{fraction:g}/{i}", train, test)
        for i, (train, test) in enumerate(cv.split(np.zeros(len(y)), y))
    ]


def main_curve(methods, factories, datasets, cache, repeats=CURVE_REPEATS):
    """Learning curve: 1/10, 1/4, 1/2 of the pooled motions, then the default split."""
    print(
        f"Learning curve: a stratified 1/10, 1/4 and 1/2 of the pooled motions "
        f"trains, the rest tests ({repeats} seeded repeats, mean ± std, "
        "ddof=1), then the archive's default split (one split); accuracy in %, "
        "peers as in --protocol default\n"
    )
    print(
        "| set | training | per class | " + " | ".join(methods) + " | best peer | "
        "CopulaRecognizer - best |"
    )
    print("|---|---|---|" + "---|" * (len(methods) + 2))
    gaps = {}
    for name in datasets:
        data = load(name)
        if data is None:
            print(f"| {name} | (recordings not found, skipped) |")
            continue
        X, y = data[:2]
        sizes = [
            (f"1/{round(1 / f)}", _curve_splits(y, f, repeats)) for f in CURVE_FRACTIONS
        ]
        split = default_split(name, len(y))
        if split is not None:
            sizes.append(("default", [("default", *split)]))
        for size, splits in sizes:
            rates, _, _ = evaluate(methods, X, y, splits, factories, cache, name)
            per_class = np.median(np.unique(y[splits[0][1]], return_counts=True)[1])
            cells = _wide_cells(rates, methods)
            print(
                f"| {name} | {size} | {per_class:g} | " + " | ".join(cells) + " |",
                flush=True,
            )
            peers = [m for m in BEST_OF if m in rates and not np.isnan(rates[m]).any()]
            if peers and "CopulaRecognizer" in rates:
                best = max(np.mean(rates[m]) for m in peers)
                diff = 100 * (np.mean(rates["CopulaRecognizer"]) - best)
                gaps.setdefault(size, []).append((name, diff))
    if gaps:
        print("\nCopulaRecognizer - best peer, per training size")
        print("| training | mean | worst (set) | sets within 2 points |")
        print("|---|---|---|---|")
        for size, values in gaps.items():
            worst = min(values, key=lambda v: v[1])
            within = sum(d >= -2.0 for _, d in values)
            print(
                f"| {size} | {np.mean([d for _, d in values]):+.1f} | "
                f"{worst[1]:+.1f} ({worst[0]}) | {within} of {len(values)} |"
            )
    return 0


#: Methods of each protocol when --methods is not given.
DEFAULT_METHODS = {
    "tenth": tuple(METHODS),
    "default": ("CopulaRecognizer", "CopulaRecognizer linear", *PEERS),
    "curve": (
        "CopulaRecognizer",
        "CopulaRecognizer linear",
        "MiniRocket",
        "MultiRocket-Hydra",
        "QUANT",
    ),
}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--datasets",
        default=None,
        help="comma-separated; the panel and the generated data at --protocol "
        "tenth, the panel otherwise",
    )
    parser.add_argument(
        "--methods",
        default=None,
        help="comma-separated names: the script's, or [registry:]NAME[@k] of the "
        "method registry",
    )
    parser.add_argument(
        "--protocol",
        choices=("tenth", "default"),
        default="tenth",
        help="tenth: the paper's 1/10 (inverted folds); default: the .ts files' "
        "own train/test split",
    )
    parser.add_argument(
        "--learning-curve",
        action="store_true",
        help="1/10, 1/4, 1/2 of the pooled motions (5 seeded repeats) and the "
        "default split",
    )
    parser.add_argument("--folds", type=int, default=None, help="10 (3 for --ablation)")
    parser.add_argument(
        "--repeats",
        type=int,
        default=CURVE_REPEATS,
        help="seeded repeats of every learning-curve size (5)",
    )
    parser.add_argument(
        "--cache",
        default=None,
        help="JSON file keeping the aeon peers' results between runs (none by default)",
    )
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
    mode = "curve" if args.learning_curve else args.protocol
    names = DEFAULT_METHODS[mode] if args.methods is None else args.methods.split(",")
    try:
        factories = resolve_methods([m.strip() for m in names])
    except ValueError as error:
        parser.error(str(error))
    methods = _available(list(factories))
    _warm_up(methods, factories)
    cache = ResultCache(args.cache)
    if args.datasets is None:
        extra = ("synthetic", "synthetic-subjects") if mode == "tenth" else ()
        datasets = (*PANEL, *extra)
    else:
        datasets = args.datasets.split(",")
    if mode == "curve":
        return main_curve(methods, factories, datasets, cache, args.repeats)
    if mode == "default":
        return main_default(methods, factories, datasets, cache)
    return main_tenth(methods, factories, datasets, args.folds or 10, cache)


#: One change at a time from CopulaRecognizer's defaults.
ABLATION = {
    "defaults": {},
    **{
        f"without {view}": {"views": tuple(v for v in VIEWS if v != view)}
        for view in VIEWS
    },
    "without neighbour": {"experts": ("ridge", "template", "trees")},
    "without trees": {"experts": ("ridge", "template", "neighbour")},
    "ridge and template only": {"experts": LINEAR_EXPERTS},
    "ridge expert only": {"experts": ("ridge",)},
    "template expert only": {"experts": ("template",)},
    "neighbour expert only": {"experts": ("neighbour",)},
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
    _, seconds, cpu = timed(lambda: CopulaRecognizer().fit(X, y))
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
