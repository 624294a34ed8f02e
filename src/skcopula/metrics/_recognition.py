"""Recognition and open-set scores of classified motions, and their scorers.

Scores. The recognition rate counts a rejected motion (one predicted as the
estimator's unknown label) as wrong. Every metric below is a plain function of
``(y_true, y_pred)`` taking ``unknown_label=`` explicitly, so
``make_scorer(recognition_rate, unknown_label=-1)`` works; the ``*_scorer``
objects are ``scorer(estimator, X, y)`` callables for ``scoring=`` that read
the unknown label from the fitted estimator's ``unknown_label_`` (through a
:class:`~sklearn.pipeline.Pipeline` or a fitted search's
``best_estimator_``). An estimator without ``unknown_label_`` is taken to
never reject.
"""

import numbers
from inspect import signature

import numpy as np
from sklearn.metrics import roc_auc_score
from sklearn.utils.validation import check_consistent_length

from .._compat import _BaseScorer
from .._pipelines import final_estimator, through_steps
from .._scores import score_matrix
from .._unknown import open_set_correct

__all__ = [
    "known_rejection_rate",
    "known_rejection_rate_scorer",
    "make_open_set_scorer",
    "open_set_accuracy",
    "open_set_accuracy_scorer",
    "recognised_accuracy",
    "recognised_accuracy_scorer",
    "recognition_rate",
    "recognition_rate_scorer",
    "rejection_rate",
    "rejection_rate_scorer",
    "unknown_auroc",
    "unknown_auroc_scorer",
    "unknown_rejection_at",
    "unknown_rejection_at_scorer",
    "unknown_rejection_rate",
    "unknown_rejection_rate_scorer",
    "unknown_score",
]


def _check_targets(y_true, y_pred, sample_weight):
    """Return 1-D ``y_true``, ``y_pred`` and the weights (None or floats)."""
    y_true = np.asarray(y_true)
    y_pred = np.asarray(y_pred)
    for name, arr in (("y_true", y_true), ("y_pred", y_pred)):
        if arr.ndim != 1:
            raise ValueError(f"{name} must be 1-D; got shape {arr.shape}.")
    if sample_weight is not None:
        sample_weight = np.asarray(sample_weight, dtype=np.float64)
        if sample_weight.ndim != 1:
            raise ValueError(f"sample_weight must be 1-D; got {sample_weight.shape}.")
    check_consistent_length(y_true, y_pred, sample_weight)
    if y_true.shape[0] == 0:
        raise ValueError("y_true and y_pred are empty; at least one motion is needed.")
    if sample_weight is not None:
        if not np.isfinite(sample_weight).all() or (sample_weight < 0).any():
            raise ValueError("sample_weight must be finite and non-negative.")
        if sample_weight.sum() == 0:
            raise ValueError("sample_weight sums to zero.")
    return y_true, y_pred, sample_weight


def _rejected(y_pred, unknown_label):
    """Boolean mask of the predictions equal to ``unknown_label``."""
    if unknown_label is None:
        return np.zeros(y_pred.shape[0], dtype=bool)
    # An object array compares element by element whatever the label types.
    return np.asarray(y_pred.astype(object) == unknown_label, dtype=bool)


def _mean(mask, sample_weight):
    """(Weighted) fraction of True in ``mask``."""
    return float(np.average(mask, weights=sample_weight))


def recognition_rate(y_true, y_pred, *, unknown_label=None, sample_weight=None):
    """Fraction of motions recognised as their own class; rejections are wrong.

    A motion is correct when its prediction equals its true label and is not
    the unknown label. This equals plain accuracy unless ``unknown_label`` is
    also a label in ``y_true``; then a prediction of that label still counts
    as a rejection, hence wrong.

    Parameters
    ----------
    y_true : array-like of shape (n_motions,)
        True labels.
    y_pred : array-like of shape (n_motions,)
        Predicted labels; ``unknown_label`` marks a rejected motion.
    unknown_label : object or None, default=None
        The label of a rejected motion; None if nothing is rejected.
    sample_weight : array-like of shape (n_motions,), default=None
        Weights of the motions.

    Returns
    -------
    rate : float
        In ``[0, 1]``.

    Examples
    --------
    >>> from skcopula.metrics import recognition_rate
    >>> recognition_rate([1, 1, 2, 2], [1, -1, 2, 1], unknown_label=-1)
    0.5
    """
    y_true, y_pred, sample_weight = _check_targets(y_true, y_pred, sample_weight)
    correct = (y_true == y_pred) & ~_rejected(y_pred, unknown_label)
    return _mean(correct, sample_weight)


def rejection_rate(y_true, y_pred, *, unknown_label=None, sample_weight=None):
    """Fraction of motions rejected (predicted as ``unknown_label``).

    A diagnostic, not a score to maximise: do not use it as the ``refit``
    score of a search.

    Parameters
    ----------
    y_true : array-like of shape (n_motions,)
        True labels (only their number is used).
    y_pred : array-like of shape (n_motions,)
        Predicted labels.
    unknown_label : object or None, default=None
        The label of a rejected motion; None gives 0.0.
    sample_weight : array-like of shape (n_motions,), default=None
        Weights of the motions.

    Returns
    -------
    rate : float
        In ``[0, 1]``.

    Examples
    --------
    >>> from skcopula.metrics import rejection_rate
    >>> rejection_rate(["a", "b", "b", "a"], ["a", "unknown", "b", "unknown"],
    ...                unknown_label="unknown")
    0.5
    """
    y_true, y_pred, sample_weight = _check_targets(y_true, y_pred, sample_weight)
    return _mean(_rejected(y_pred, unknown_label), sample_weight)


def recognised_accuracy(y_true, y_pred, *, unknown_label=None, sample_weight=None):
    """Accuracy on the motions that were not rejected.

    Parameters
    ----------
    y_true : array-like of shape (n_motions,)
        True labels.
    y_pred : array-like of shape (n_motions,)
        Predicted labels.
    unknown_label : object or None, default=None
        The label of a rejected motion; None gives plain accuracy.
    sample_weight : array-like of shape (n_motions,), default=None
        Weights of the motions.

    Returns
    -------
    accuracy : float
        In ``[0, 1]``; 0.0 when every motion (or all the weight) is rejected.

    Examples
    --------
    >>> from skcopula.metrics import recognised_accuracy
    >>> recognised_accuracy([1, 1, 2, 2], [1, -1, 2, 1], unknown_label=-1)
    0.666...
    >>> recognised_accuracy([1, 2], [-1, -1], unknown_label=-1)
    0.0
    """
    y_true, y_pred, sample_weight = _check_targets(y_true, y_pred, sample_weight)
    kept = ~_rejected(y_pred, unknown_label)
    weights = np.ones(kept.shape[0]) if sample_weight is None else sample_weight
    if weights[kept].sum() == 0:
        return 0.0
    return _mean(y_true[kept] == y_pred[kept], weights[kept])


#: The parameters of the open-set metrics of predicted labels, shared by
#: their docstrings (``{open_set_parameters}``).
_OPEN_SET_PARAMETERS = """\
y_true : array-like of shape (n_motions,)
    True labels, including those of classes never trained.
y_pred : array-like of shape (n_motions,)
    Predicted labels.
known_classes : array-like
    The classes the estimator was trained on (its ``classes_``).
unknown_label : object
    The label of a rejected motion.
sample_weight : array-like of shape (n_motions,), default=None
    Weights of the motions."""


def _open_set_parameters(func):
    """Write the shared open-set parameters into ``func``'s docstring.

    The fragment takes the indentation of the placeholder's line (docstrings
    are dedented by the compiler from Python 3.13).
    """
    doc = func.__doc__
    line = next(x for x in doc.splitlines() if "{open_set_parameters}" in x)
    indent = line[: len(line) - len(line.lstrip())]
    text = _OPEN_SET_PARAMETERS.replace("\n", "\n" + indent)
    func.__doc__ = doc.replace("{open_set_parameters}", text)
    return func


@_open_set_parameters
def open_set_accuracy(
    y_true, y_pred, *, known_classes, unknown_label, sample_weight=None
):
    """Accuracy when motions of classes without a template must be rejected.

    A motion of a known class (one in ``known_classes``) is correct when it
    is predicted as its class; rejecting it is wrong. A motion of any other
    class is correct when it is rejected (predicted as ``unknown_label``).

    Parameters
    ----------
    {open_set_parameters}

    Returns
    -------
    accuracy : float
        In ``[0, 1]``.

    Examples
    --------
    >>> from skcopula.metrics import open_set_accuracy
    >>> y_true = [1, 1, 2, 3, 3]  # class 3 was never trained
    >>> y_pred = [1, -1, 2, -1, 2]
    >>> open_set_accuracy(y_true, y_pred, known_classes=[1, 2], unknown_label=-1)
    0.6
    """
    y_true, y_pred, sample_weight = _check_targets(y_true, y_pred, sample_weight)
    correct = open_set_correct(y_true, y_pred, known_classes, unknown_label)
    return _mean(correct, sample_weight)


def _known_mask(y_true, known_classes):
    """Boolean mask of the motions whose class is one of ``known_classes``."""
    known_classes = np.asarray(known_classes, dtype=object).ravel()
    if known_classes.size == 0:
        raise ValueError("known_classes is empty; give the classes trained on.")
    return np.isin(y_true.astype(object), known_classes)


@_open_set_parameters
def known_rejection_rate(
    y_true, y_pred, *, known_classes, unknown_label, sample_weight=None
):
    """Fraction of the motions of known classes that are rejected.

    The false-rejection rate: what
    :class:`~skcopula.rejection.OpenSetClassifier`'s ``reject_rate`` states
    in advance, measured on test motions.

    Parameters
    ----------
    {open_set_parameters}

    Returns
    -------
    rate : float
        In ``[0, 1]``; NaN when no motion is of a known class.

    See Also
    --------
    unknown_rejection_rate : The same for the motions of unknown classes.

    Examples
    --------
    >>> from skcopula.metrics import known_rejection_rate
    >>> y_true = [1, 1, 1, 1, 3]  # class 3 was never trained
    >>> y_pred = [1, -1, 1, 1, -1]
    >>> known_rejection_rate(y_true, y_pred, known_classes=[1, 2], unknown_label=-1)
    0.25
    """
    return _rejected_among(
        y_true, y_pred, known_classes, unknown_label, sample_weight, known=True
    )


@_open_set_parameters
def unknown_rejection_rate(
    y_true, y_pred, *, known_classes, unknown_label, sample_weight=None
):
    """Fraction of the motions of unknown classes that are rejected.

    The detection rate of the rejection: the motions it should reject and
    does, measured on test motions of classes held out of training.

    Parameters
    ----------
    {open_set_parameters}

    Returns
    -------
    rate : float
        In ``[0, 1]``; NaN when every motion is of a known class.

    See Also
    --------
    known_rejection_rate : The same for the motions of known classes.

    Examples
    --------
    >>> from skcopula.metrics import unknown_rejection_rate
    >>> y_true = [1, 1, 3, 3]  # class 3 was never trained
    >>> y_pred = [1, -1, -1, 1]
    >>> unknown_rejection_rate(y_true, y_pred, known_classes=[1, 2], unknown_label=-1)
    0.5
    """
    return _rejected_among(
        y_true, y_pred, known_classes, unknown_label, sample_weight, known=False
    )


def _rejected_among(y_true, y_pred, known_classes, unknown_label, weights, known):
    """Weighted fraction rejected among the known (or the unknown) motions."""
    y_true, y_pred, weights = _check_targets(y_true, y_pred, weights)
    among = _known_mask(y_true, known_classes) == known
    w = np.ones(y_true.shape[0]) if weights is None else weights
    if w[among].sum() == 0:
        return float("nan")
    return _mean(_rejected(y_pred, unknown_label)[among], w[among])


def _check_scores(y_true, y_score, known_classes, sample_weight):
    """Validate unknown scores; return the unknown mask, scores and weights."""
    y_true = np.asarray(y_true)
    y_score = np.asarray(y_score, dtype=np.float64)
    if y_score.ndim != 1:
        raise ValueError(
            f"y_score must be 1-D (one unknown score per motion); got shape "
            f"{y_score.shape}."
        )
    y_true, _, sample_weight = _check_targets(y_true, y_true, sample_weight)
    check_consistent_length(y_true, y_score)
    if np.isnan(y_score).any():
        raise ValueError("y_score contains NaN.")
    # Infinite scores (a threshold at zero) keep their rank.
    finite = y_score[np.isfinite(y_score)]
    top = finite.max(initial=0.0) + 1.0
    bottom = finite.min(initial=0.0) - 1.0
    y_score = np.clip(y_score, bottom, top)
    unknown = ~_known_mask(y_true, known_classes)
    if unknown.all() or not unknown.any():
        raise ValueError(
            "Scoring unknown-vs-known needs motions of known and of unknown "
            f"classes; got {int(unknown.sum())} of unknown classes out of "
            f"{unknown.size}."
        )
    return unknown, y_score, sample_weight


def unknown_auroc(y_true, y_score, *, known_classes, sample_weight=None):
    """Area under the ROC curve of unknown-vs-known motions.

    The motions of classes not in ``known_classes`` are the positives and
    ``y_score`` (higher = more unknown, e.g. :func:`unknown_score`) ranks
    them: 1.0 when every unknown motion scores above every known one, 0.5
    for a score that does not tell them apart. It does not depend on any
    threshold.

    Parameters
    ----------
    y_true : array-like of shape (n_motions,)
        True labels, including those of classes never trained.
    y_score : array-like of shape (n_motions,)
        Unknown-ness of every motion, higher is more unknown.
    known_classes : array-like
        The classes the estimator was trained on.
    sample_weight : array-like of shape (n_motions,), default=None
        Weights of the motions.

    Returns
    -------
    auroc : float
        In ``[0, 1]``.

    See Also
    --------
    unknown_score : Unknown-ness of the motions for a fitted model.
    sklearn.metrics.roc_auc_score : The computation.

    Examples
    --------
    >>> from skcopula.metrics import unknown_auroc
    >>> y_true = ["a", "a", "b", "z", "z"]  # "z" was never trained
    >>> unknown_auroc(y_true, [0.1, 0.4, 0.2, 0.9, 0.3], known_classes=["a", "b"])
    0.833...
    """
    unknown, y_score, sample_weight = _check_scores(
        y_true, y_score, known_classes, sample_weight
    )
    return float(roc_auc_score(unknown, y_score, sample_weight=sample_weight))


def unknown_rejection_at(
    y_true, y_score, *, known_classes, false_rejection=0.05, sample_weight=None
):
    """Unknown motions rejected by the threshold that rejects a stated share of known.

    The detection rate at a fixed false-rejection rate (a point of the ROC
    curve): the threshold is the ``1 - false_rejection`` quantile of the
    scores of the known motions, so that ``false_rejection`` of them are
    rejected, and the result is the fraction of unknown motions above it.
    The threshold is set on the test motions themselves (an oracle), so
    this measures the score, not a rejection rule; the rule's own rate is
    :func:`known_rejection_rate`.

    Parameters
    ----------
    y_true : array-like of shape (n_motions,)
        True labels, including those of classes never trained.
    y_score : array-like of shape (n_motions,)
        Unknown-ness of every motion, higher is more unknown.
    known_classes : array-like
        The classes the estimator was trained on.
    false_rejection : float in [0, 1), default=0.05
        Fraction of known motions the threshold rejects.
    sample_weight : array-like of shape (n_motions,), default=None
        Weights of the motions (weighted quantile and fraction).

    Returns
    -------
    rate : float
        In ``[0, 1]``.

    Examples
    --------
    >>> from skcopula.metrics import unknown_rejection_at
    >>> y_true = [0] * 10 + [9, 9]  # class 9 was never trained
    >>> scores = list(range(10)) + [8.0, 20]
    >>> unknown_rejection_at(y_true, scores, known_classes=[0], false_rejection=0.1)
    0.5
    """
    if not isinstance(false_rejection, numbers.Real) or not (0 <= false_rejection < 1):
        raise ValueError(
            f"false_rejection must be a number in [0, 1); got {false_rejection!r}."
        )
    unknown, y_score, sample_weight = _check_scores(
        y_true, y_score, known_classes, sample_weight
    )
    w = np.ones(unknown.size) if sample_weight is None else sample_weight
    known_scores = y_score[~unknown]
    if sample_weight is None:
        threshold = np.quantile(known_scores, 1.0 - false_rejection)
    else:
        threshold = np.quantile(
            known_scores,
            1.0 - false_rejection,
            weights=w[~unknown],
            method="inverted_cdf",
        )
    if w[unknown].sum() == 0:
        return float("nan")
    return _mean(y_score[unknown] > threshold, w[unknown])


# --------------------------------------------------------------------------
# Unknown-ness of any fitted model

_UNKNOWN_KINDS = ("auto", "nearest", "ratio", "margin")


def _check_kind(kind):
    """Raise a ValueError unless ``kind`` names an unknown score."""
    if kind not in _UNKNOWN_KINDS:
        raise ValueError(f"kind must be one of {_UNKNOWN_KINDS}; got {kind!r}.")


def _classes(estimator):
    """The classes a fitted estimator was trained on, or None."""
    classes = getattr(estimator, "classes_", None)
    if classes is None:
        classes = getattr(final_estimator(estimator), "classes_", None)
    return classes


def unknown_score(estimator, X, *, kind="auto"):
    """How unknown every motion is to a fitted model; higher is more unknown.

    Works for any fitted classifier, also inside a
    :class:`~sklearn.pipeline.Pipeline` or a fitted search. The motions'
    scores to the classes are the distances of a template classifier (its
    ``transform``, one column per class), else minus ``decision_function``,
    else minus ``predict_proba``; lower is closer.

    Parameters
    ----------
    estimator : fitted classifier, Pipeline or search
        The model trained on the known classes.
    X : collection of motions
        Motions to score.
    kind : {"auto", "nearest", "ratio", "margin"}, default="auto"
        ``"nearest"``: the least score (the distance to the nearest
        template). ``"ratio"``: the least distance over the second least
        (distances only): near 1 when two templates are about as near, so a
        motion between classes scores high even if near both. ``"margin"``:
        minus the gap between the second least and the least score.
        ``"auto"``: the estimator's own ``unknown_score`` when it has one
        (:class:`~skcopula.rejection.OpenSetClassifier`: the score it
        thresholds over its threshold; for
        ``CopulaRecognizer(reject_rate=...)`` its decision plus a
        Mahalanobis distance in its feature table, the best score measured
        for it), ``"nearest"`` otherwise.

    Returns
    -------
    scores : ndarray of shape (n_motions,)

    Raises
    ------
    ValueError
        If ``kind`` is not one of the above, or ``"ratio"`` is asked of
        scores that are not distances.

    See Also
    --------
    unknown_auroc : How well a score tells unknown from known motions.
    skcopula.rejection.OpenSetClassifier : A threshold on the score.

    Examples
    --------
    >>> import numpy as np
    >>> from sklearn.neighbors import NearestCentroid
    >>> from skcopula.metrics import unknown_score
    >>> X = np.array([[0.0], [0.2], [5.0], [5.2]])
    >>> clf = NearestCentroid().fit(X, [0, 0, 1, 1])
    >>> near, between = unknown_score(clf, np.array([[0.1], [2.6]]))
    >>> bool(between > near)  # halfway between the classes is more unknown
    True
    """
    _check_kind(kind)
    if kind == "auto":
        holder, Xt = through_steps(estimator, X, "unknown_score")
        if holder is not None:
            return np.asarray(holder.unknown_score(Xt), dtype=np.float64)
        kind = "nearest"
    classes = _classes(estimator)
    if classes is None:
        raise ValueError(
            f"{type(estimator).__name__} has no classes_; the unknown score "
            "needs a fitted classifier."
        )
    try:
        S = score_matrix(estimator, X, len(classes))
    except TypeError:
        if not hasattr(estimator, "predict_proba"):
            raise
        S = -np.asarray(estimator.predict_proba(X), dtype=np.float64)
    if kind == "nearest":
        return S.min(axis=1)
    two = np.partition(S, 1, axis=1)[:, :2]
    if kind == "margin":
        return two[:, 0] - two[:, 1]
    if (S < 0).any():
        raise ValueError(
            "kind='ratio' needs distances (non-negative scores), as a template "
            f"classifier's transform gives; {type(estimator).__name__} gives "
            "signed scores. Use kind='margin'."
        )
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = two[:, 0] / two[:, 1]
    return np.where(two[:, 1] > 0, ratio, 1.0)


# --------------------------------------------------------------------------
# Scorers


def _unknown_label(estimator):
    """The fitted estimator's ``unknown_label_``, or None if it never rejects."""
    if hasattr(estimator, "unknown_label_"):
        return estimator.unknown_label_
    return getattr(final_estimator(estimator), "unknown_label_", None)


class _OpenSetScorer(_BaseScorer):
    """``scorer(estimator, X, y)`` of a metric, reading the estimator's state.

    The unknown label (for metrics taking ``unknown_label``) and the known
    classes (``known_classes``) come from the fitted estimator. The metric
    gets the predictions, or the unknown scores with
    ``response="unknown_score"``. Metadata such as ``sample_weight`` is
    routed as by scikit-learn's scorers (``set_score_request``).
    """

    def __init__(self, score_func, sign, kwargs, response_method, kind, name):
        super().__init__(score_func, sign, kwargs, response_method)
        self._kind = kind
        self._name = name

    def _score(self, method_caller, estimator, X, y_true, **kwargs):
        self._warn_overlap(
            message=(
                "There is an overlap between set kwargs of this scorer instance "
                "and passed metadata. Please pass them either as kwargs or as "
                "metadata, but not both."
            ),
            kwargs=kwargs,
        )
        params = signature(self._score_func).parameters
        state = {}
        if "unknown_label" in params and "unknown_label" not in self._kwargs:
            state["unknown_label"] = _unknown_label(estimator)
        if "known_classes" in params and "known_classes" not in self._kwargs:
            classes = _classes(estimator)
            if classes is None:
                raise ValueError(
                    f"{type(estimator).__name__} has no classes_; the open-set "
                    "score needs the classes the estimator was trained on."
                )
            state["known_classes"] = classes
        if self._response_method == "unknown_score":
            response = unknown_score(estimator, X, kind=self._kind)
        else:
            response = estimator.predict(X)
        return self._sign * self._score_func(
            y_true, response, **state, **self._kwargs, **kwargs
        )

    def __repr__(self):
        return self._name


def make_open_set_scorer(
    metric, *, response="predict", kind="auto", greater_is_better=True, **kwargs
):
    """A scorer of a recognition or open-set metric, for ``scoring=``.

    Like :func:`sklearn.metrics.make_scorer`, but the metric's
    ``unknown_label`` and ``known_classes`` arguments are read from the
    fitted estimator (its ``unknown_label_`` and ``classes_``, through a
    Pipeline or a fitted search), and ``response="unknown_score"`` gives the
    metric the motions' :func:`unknown_score` instead of the predictions.

    Under ``sklearn.set_config(enable_metadata_routing=True)`` the scorer
    routes metadata as scikit-learn's scorers do: ``sample_weight`` reaches
    the metric after ``scorer.set_score_request(sample_weight=True)`` and
    passing it unrequested raises ``UnsetMetadataPassedError``. Build a new
    scorer to request metadata rather than changing the shared module-level
    ``*_scorer`` objects.

    Parameters
    ----------
    metric : callable
        ``metric(y_true, y_pred_or_score, **kwargs)`` returning a float.
    response : {"predict", "unknown_score"}, default="predict"
        What the metric gets as its second argument.
    kind : {"auto", "nearest", "ratio", "margin"}, default="auto"
        The unknown score, with ``response="unknown_score"`` (see
        :func:`unknown_score`).
    greater_is_better : bool, default=True
        Whether a higher metric is better (else the score is negated).
        Further keyword arguments are fixed arguments of the metric.

    Returns
    -------
    scorer : callable
        ``scorer(estimator, X, y)``.

    Examples
    --------
    >>> import sklearn
    >>> from skcopula.metrics import make_open_set_scorer, recognition_rate
    >>> with sklearn.config_context(enable_metadata_routing=True):
    ...     weighted = make_open_set_scorer(recognition_rate).set_score_request(
    ...         sample_weight=True
    ...     )
    >>> weighted
    recognition_rate_scorer
    """
    if response not in ("predict", "unknown_score"):
        raise ValueError(
            f"response must be 'predict' or 'unknown_score'; got {response!r}."
        )
    _check_kind(kind)
    name = f"{getattr(metric, '__name__', 'metric')}_scorer"
    if kind != "auto":
        name = f"{name}(kind={kind!r})"
    sign = 1 if greater_is_better else -1
    return _OpenSetScorer(metric, sign, kwargs, response, kind, name)


recognition_rate_scorer = make_open_set_scorer(recognition_rate)
"""Scorer ``scorer(estimator, X, y)`` of :func:`recognition_rate`.

Examples
--------
>>> from sklearn.dummy import DummyClassifier
>>> from skcopula.metrics import recognition_rate_scorer
>>> clf = DummyClassifier(strategy="constant", constant=1).fit([[0]] * 3, [1, 2, 1])
>>> round(recognition_rate_scorer(clf, [[0]] * 3, [1, 2, 1]), 3)
0.667
"""

rejection_rate_scorer = make_open_set_scorer(rejection_rate)
"""Scorer ``scorer(estimator, X, y)`` of :func:`rejection_rate`."""

recognised_accuracy_scorer = make_open_set_scorer(recognised_accuracy)
"""Scorer ``scorer(estimator, X, y)`` of :func:`recognised_accuracy`."""

open_set_accuracy_scorer = make_open_set_scorer(open_set_accuracy)
"""Scorer ``scorer(estimator, X, y)`` of :func:`open_set_accuracy`.

The known classes are the estimator's ``classes_``.
"""

known_rejection_rate_scorer = make_open_set_scorer(known_rejection_rate)
"""Scorer ``scorer(estimator, X, y)`` of :func:`known_rejection_rate`.

A diagnostic (the false-rejection rate), not a score to maximise.
"""

unknown_rejection_rate_scorer = make_open_set_scorer(unknown_rejection_rate)
"""Scorer ``scorer(estimator, X, y)`` of :func:`unknown_rejection_rate`."""

unknown_auroc_scorer = make_open_set_scorer(unknown_auroc, response="unknown_score")
"""Scorer ``scorer(estimator, X, y)`` of :func:`unknown_auroc` on :func:`unknown_score`.

The test motions must include motions of classes the estimator was not
trained on (:class:`HeldOutClassSplit`).
"""

unknown_rejection_at_scorer = make_open_set_scorer(
    unknown_rejection_at, response="unknown_score"
)
"""Scorer of :func:`unknown_rejection_at` (5% false rejection) on :func:`unknown_score`."""
