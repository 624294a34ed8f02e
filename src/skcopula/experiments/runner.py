"""Run the paper's comparison: methods x re-sampled points x folds.

One evaluated cell is a method at ``k`` re-sampled points under one repeat
of a protocol: scikit-learn's :func:`~sklearn.model_selection.cross_validate`
of ``make_method(name, n_points=k, random_state=seed)`` on the raw motions,
scored with :data:`~skcopula.metrics.recognition_rate_scorer`. The
rates are exactly those of ``cross_val_score``; ``fit_time`` and
``score_time`` are the modelling and recognition times of every fold
(Fig. 9). ``n_jobs`` runs the folds of a cell in parallel with joblib, so
any :func:`joblib.parallel_config` backend applies (``backend="dask"``).

The protocols (one definition each, every page uses these):

``"tenth"``
    The paper's: :class:`~skcopula.model_selection.InvertedStratifiedKFold`
    with ten parts; one part of every class trains, the other nine test,
    each part in turn. Repeat ``r`` shuffles the parts with the seed
    ``random_state + r``; ``random_state=None`` keeps the data order.
``"pooled"``
    ``"tenth"`` on the motions of every subject pooled (the paper's
    "different persons" experiments); the splitter is the same, the data
    are all subjects.
``"loso"``
    :class:`~sklearn.model_selection.LeaveOneGroupOut` over ``groups`` (the
    subjects). Repeats only change the estimators' seeds.
"""

import sys
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from sklearn.metrics import confusion_matrix
from sklearn.model_selection import LeaveOneGroupOut, cross_validate

from .._compat import _safe_indexing
from .._labels import check_sequence_labels
from ..metrics import recognition_rate_scorer
from ..model_selection import InvertedStratifiedKFold
from .registry import available_methods, get_method, make_method

__all__ = [
    "PAPER_METHOD",
    "PROTOCOLS",
    "BenchmarkResult",
    "default_methods",
    "make_cv",
    "run_benchmark",
]

#: The evaluation protocols (see the module's docstring).
PROTOCOLS = ("tenth", "pooled", "loso")

#: The paper's method: the default of the confusion matrix.
PAPER_METHOD = "EC"

#: Columns of :attr:`BenchmarkResult.results`.
RESULT_COLUMNS = [
    "method",
    "k",
    "repeat",
    "fold",
    "rate",
    "fit_s",
    "predict_s",
    "n_train",
    "n_test",
]


def default_methods():
    """The rows of a benchmark run without ``methods``.

    The paper's methods (registered with ``paper=True``) in registration
    order, followed by the methods registered with ``default=True``.

    Returns
    -------
    names : list of str

    Examples
    --------
    >>> from skcopula.experiments.runner import default_methods
    >>> default_methods()[:4]
    ['EC', 'TC', 'GMM', 'HMM']
    """
    methods = [get_method(name) for name in available_methods()]
    paper = [m.name for m in methods if m.paper]
    return paper + [
        m.name for m in methods if getattr(m, "default", False) and not m.paper
    ]


def make_cv(protocol, *, n_splits=10, random_state=None):
    """Return the splitter of a protocol.

    Parameters
    ----------
    protocol : {"tenth", "pooled", "loso"}
        ``"tenth"`` and ``"pooled"``: one tenth of every class trains, nine
        tenths test (:class:`~skcopula.model_selection.InvertedStratifiedKFold`);
        ``"loso"``: leave one subject (group) out.
    n_splits : int, default=10
        Number of parts of ``"tenth"`` and ``"pooled"``; at least 2.
    random_state : int or None, default=None
        Seed of the shuffled parts; None keeps the data order.

    Returns
    -------
    cv : cross-validation splitter

    Examples
    --------
    >>> from skcopula.experiments.runner import make_cv
    >>> make_cv("tenth", random_state=0).get_n_splits()
    10
    >>> make_cv("loso")
    LeaveOneGroupOut()
    """
    if protocol == "loso":
        return LeaveOneGroupOut()
    if protocol not in PROTOCOLS:
        raise ValueError(f"protocol must be one of {PROTOCOLS}; got {protocol!r}.")
    if not isinstance(n_splits, int | np.integer) or n_splits < 2:
        raise ValueError(
            f"n_splits must be an int >= 2 (one part trains, the others test); "
            f"got {n_splits!r}."
        )
    return InvertedStratifiedKFold(
        int(n_splits), shuffle=random_state is not None, random_state=random_state
    )


@dataclass
class BenchmarkResult:
    """Everything a benchmark run measured.

    Returned by :func:`run_benchmark`; its fields are also its constructor's
    parameters.

    Parameters
    ----------
    results : DataFrame
        One row per method, k, repeat and fold: ``method``, ``k``, ``repeat``,
        ``fold``, ``rate`` (recognition rate of the fold's test motions),
        ``fit_s`` (modelling time), ``predict_s`` (recognition time),
        ``n_train``, ``n_test``.
    best_k : dict
        Per method, the k of the highest mean rate (the smallest such k);
        a method that failed at every k is absent. Chosen on the test folds.
    best_method : str
        The method of the highest mean rate at its best k.
    classes : ndarray
        The class labels, sorted.
    confusion : ndarray of shape (n_classes, n_classes) or None
        Confusion matrix of ``confusion_method`` at its best k, summed over
        the folds of the first repeat (rows: true class, columns:
        predicted); None when that method failed at every k.
    protocol : str
        The protocol.
    info : dict
        ``n_motions``, ``n_classes``, ``n_splits``, ``repeats``, ``n_points``
        and ``failures``: a list of ``(method, k, error)`` of the cells whose
        cross-validation raised (their rows have NaN rates and times).
    confusion_method : str, default=None
        The method of ``confusion``.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.experiments.runner import run_benchmark
    >>> rng = np.random.default_rng(1)
    >>> X = [rng.normal(size=(40, 3)) for _ in range(12)]
    >>> X = [x + i % 2 * x[:, [1, 0, 2]] for i, x in enumerate(X)]
    >>> result = run_benchmark(X, np.arange(12) % 2, methods=["EC"], n_points=[8],
    ...                        n_splits=3)
    >>> sorted(result.results.columns)[:4], result.best_method
    (['fit_s', 'fold', 'k', 'method'], 'EC')
    """

    results: pd.DataFrame
    best_k: dict
    best_method: str
    classes: np.ndarray
    confusion: np.ndarray
    protocol: str
    info: dict = field(default_factory=dict)
    confusion_method: str = None


def _check_n_points(n_points):
    """Return the sorted list of k values, each an int >= 2."""
    values = [n_points] if np.isscalar(n_points) else list(n_points)
    if not values:
        raise ValueError("n_points must hold at least one value.")
    for k in values:
        if not isinstance(k, int | np.integer) or isinstance(k, bool) or k < 2:
            raise ValueError(f"Every n_points value must be an int >= 2; got {k!r}.")
    return sorted({int(k) for k in values})


def _evaluate_cell(name, k, seed, X, y, groups, splits, n_jobs, keep):
    """Cross-validate one method at ``k`` points on the given folds."""
    return cross_validate(
        make_method(name, n_points=k, random_state=seed),
        X,
        y,
        groups=groups,
        cv=splits,
        scoring=recognition_rate_scorer,
        n_jobs=n_jobs,
        return_estimator=keep,
        error_score="raise",
    )


def _fold_confusion(out, splits, X, y, classes):
    """Sum the confusion matrices of the fold estimators on their test sets."""
    total = np.zeros((classes.size, classes.size), dtype=np.int64)
    for estimator, (_, test) in zip(out["estimator"], splits, strict=True):
        y_pred = estimator.predict(_safe_indexing(X, test))
        total += confusion_matrix(y[test], y_pred, labels=classes)
    return total


def run_benchmark(
    X,
    y,
    *,
    groups=None,
    methods=None,
    n_points=(5, 10, 15),
    protocol="tenth",
    n_splits=10,
    repeats=1,
    random_state=0,
    n_jobs=None,
    progress=False,
    confusion_method=None,
):
    """Compare methods over re-sampled points with cross-validation.

    Parameters
    ----------
    X : collection of motions
        A list of 2-D ``(T_i, m)`` motions or a 3-D array, raw (every method
        filters and re-samples inside its own pipeline).
    y : array-like of shape (n_motions,)
        Class labels.
    groups : array-like of shape (n_motions,), default=None
        Subject of every motion; required by ``protocol="loso"``.
    methods : list of str, default=None
        Registered method names; None runs :func:`default_methods`.
    n_points : int or list of int, default=(5, 10, 15)
        The numbers of re-sampled points ``k`` to sweep.
    protocol : {"tenth", "pooled", "loso"}, default="tenth"
        See :func:`make_cv`.
    n_splits : int, default=10
        Number of parts of ``"tenth"`` and ``"pooled"``.
    repeats : int, default=1
        Number of repetitions of the cross-validation; repeat ``r`` uses the
        seed ``random_state + r`` for the split and the estimators.
    random_state : int or None, default=0
        Base seed. None: unshuffled parts and unseeded estimators.
    n_jobs : int, default=None
        Number of folds run in parallel by ``cross_validate``.
    progress : bool, default=False
        Show a progress bar on stderr.
    confusion_method : str, default=None
        The method whose confusion matrix is kept; None: the paper's method
        (``PAPER_METHOD``) when it runs, else the first method.

    Returns
    -------
    result : BenchmarkResult

    Notes
    -----
    A (method, k) cell whose cross-validation raises (for example a
    configuration that needs more re-sampled points than ``k``) does not stop
    the run: its rows get NaN and the error is kept in ``info["failures"]``.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.experiments.runner import run_benchmark
    >>> rng = np.random.default_rng(0)
    >>> X = [rng.normal(size=(60, 3)) for _ in range(20)]
    >>> X = [x + i % 2 * x[:, [1, 0, 2]] for i, x in enumerate(X)]
    >>> y = np.arange(20) % 2
    >>> res = run_benchmark(X, y, methods=["EC"], n_points=[5, 10], n_splits=5)
    >>> res.results.shape
    (10, 9)
    >>> sorted(res.results.columns[:5])
    ['fold', 'k', 'method', 'rate', 'repeat']
    """
    from tqdm.auto import tqdm

    methods = default_methods() if methods is None else list(methods)
    if not methods:
        raise ValueError("methods must name at least one method.")
    for name in methods:
        get_method(name)
    if confusion_method is None:
        confusion_method = PAPER_METHOD if PAPER_METHOD in methods else methods[0]
    elif confusion_method not in methods:
        raise ValueError(
            f"confusion_method {confusion_method!r} is not one of the methods run: "
            f"{', '.join(methods)}."
        )
    ks = _check_n_points(n_points)
    if not isinstance(repeats, int | np.integer) or repeats < 1:
        raise ValueError(f"repeats must be an int >= 1; got {repeats!r}.")
    make_cv(protocol, n_splits=n_splits)  # checks protocol and n_splits
    y = check_sequence_labels(y, len(X))
    if protocol == "loso":
        if groups is None or np.unique(groups).size < 2:
            raise ValueError(
                "protocol='loso' needs groups with at least two subjects "
                "(the subject of every motion)."
            )
        groups = np.asarray(groups)
    classes = np.unique(y)

    rows, failures, kept = [], [], {}
    cells = [(name, k, r) for name in methods for k in ks for r in range(repeats)]
    bar = tqdm(cells, disable=not progress, file=sys.stderr, unit="cv", leave=False)
    for name, k, r in bar:
        bar.set_description(f"{name} k={k}")
        seed = None if random_state is None else int(random_state) + r
        keep = name == confusion_method and r == 0
        cv = make_cv(protocol, n_splits=n_splits, random_state=seed)
        splits = list(cv.split(X, y, groups))
        try:
            out = _evaluate_cell(name, k, seed, X, y, groups, splits, n_jobs, keep)
        except Exception as exc:  # noqa: BLE001 - recorded, reported
            failures.append((name, k, f"{type(exc).__name__}: {exc}"))
            nan = np.full(len(splits), np.nan)
            out = {"test_score": nan, "fit_time": nan, "score_time": nan}
            keep = False
        if keep:
            kept[k] = (out, splits)
        times = zip(out["test_score"], out["fit_time"], out["score_time"], strict=True)
        for fold, ((train, test), (score, fit, pred)) in enumerate(
            zip(splits, times, strict=True)
        ):
            rows.append((name, k, r, fold, score, fit, pred, len(train), len(test)))

    results = pd.DataFrame(rows, columns=RESULT_COLUMNS).astype({"rate": float})
    means = results.groupby(["method", "k"], sort=False)["rate"].mean()
    best_k, best_rate = {}, {}
    for name in methods:
        by_k = means[name]
        if by_k.notna().any():  # the first (smallest) k of the highest mean
            best_k[name], best_rate[name] = int(by_k.idxmax()), float(by_k.max())
    if not best_k:
        raise ValueError(
            "Every method failed at every n_points; first failure: "
            f"{failures[0][0]} k={failures[0][1]}: {failures[0][2]}"
        )
    confusion = None
    if confusion_method in best_k:
        out, splits = kept[best_k[confusion_method]]
        confusion = _fold_confusion(out, splits, X, y, classes)
    info = {
        "n_motions": len(X),
        "n_classes": int(classes.size),
        "n_splits": int(results.fold.max() + 1),
        "repeats": int(repeats),
        "n_points": ks,
        "failures": failures,
    }
    return BenchmarkResult(
        results,
        best_k,
        max(best_rate, key=best_rate.get),
        classes,
        confusion,
        protocol,
        info,
        confusion_method,
    )
