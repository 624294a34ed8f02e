"""Templates, leave-one-out distances and nearest-template labels.

The plain functions beneath every template estimator: the template of each
class (eq. 9, or a Frechet mean), the distance of every training motion to
its own class template rebuilt without it (in closed form for weighted
arithmetic means), and the labels of the nearest templates with the
rejection of eq. 11. Values are stacks of blocks ``(n_motions, n_blocks,
...)``; the metric names are those of :data:`skcopula.distances.METRICS`.
"""

from numbers import Integral, Real

import numpy as np

from ._compat import _check_sample_weight, shown
from ._segments import check_pyramid
from ._sequences import encode_known_labels
from .distances import METRICS, _weights, arithmetic_mean

__all__ = [
    "class_templates",
    "class_weights",
    "labels_dtype",
    "leave_one_out_distances",
    "leave_one_out_factor",
    "nearest_labels",
    "open_set_correct",
    "with_unknown",
    "pyramid_weights",
    "resolve_unknown_label",
    "training_leave_one_out_distances",
    "weighted_templates",
]


def weighted_templates(matrices, y_encoded, n_classes, sample_weight=None):
    """Weighted mean of the values of each class (eq. 9), all classes at once.

    Parameters
    ----------
    matrices : ndarray of shape (n_motions, ...)
        Dependence matrix (or any array) of every training motion.
    y_encoded : ndarray of shape (n_motions,)
        Class index of every motion, in ``range(n_classes)``.
    n_classes : int
        Number of classes.
    sample_weight : ndarray of shape (n_motions,), default=None
        Non-negative weight of every motion; None weighs all equally.

    Returns
    -------
    templates : ndarray of shape (n_classes, ...)

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.templates import weighted_templates
    >>> M = np.array([np.eye(2), np.ones((2, 2)), np.ones((2, 2))])
    >>> weighted_templates(M, np.array([0, 0, 1]), 2, np.array([1.0, 3.0, 1.0]))[0]
    array([[1.  , 0.75],
           [0.75, 1.  ]])
    """
    n = matrices.shape[0]
    weights = np.ones(n) if sample_weight is None else np.asarray(sample_weight)
    onehot = np.zeros((n_classes, n))
    onehot[y_encoded, np.arange(n)] = weights
    totals = onehot.sum(axis=1)
    flat = onehot @ matrices.reshape(n, -1) / totals[:, np.newaxis]
    return flat.reshape(n_classes, *matrices.shape[1:])


def class_templates(
    values, y_encoded, n_classes, sample_weight=None, *, metric="tnorm"
):
    """Template of every class and block under the mean of ``metric``.

    Parameters
    ----------
    values : ndarray of shape (n_motions, n_blocks, ...)
        Blocks of every training motion.
    y_encoded : ndarray of shape (n_motions,)
        Class index of every motion, in ``range(n_classes)``.
    n_classes : int
        Number of classes.
    sample_weight : ndarray of shape (n_motions,), default=None
        Non-negative weights; None weighs all equally.
    metric : str, default="tnorm"
        A name of :data:`skcopula.distances.METRICS`; its mean builds the
        templates (eq. 9 for ``"tnorm"`` and ``"minkowski"``, Frechet means
        for the SPD metrics).

    Returns
    -------
    templates : ndarray of shape (n_classes, n_blocks, ...)

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.templates import class_templates
    >>> M = np.array([np.eye(2), 4 * np.eye(2), np.eye(2)])[:, np.newaxis]
    >>> class_templates(M, np.array([0, 0, 1]), 2, metric="log_euclidean")[0, 0]
    array([[2., 0.],
           [0., 2.]])
    """
    mean = METRICS[metric][0]
    if mean is arithmetic_mean:
        return weighted_templates(values, y_encoded, n_classes, sample_weight)
    n = values.shape[0]
    weights = np.ones(n) if sample_weight is None else np.asarray(sample_weight)
    out = np.empty((n_classes, *values.shape[1:]))
    for k in range(n_classes):
        idx = np.flatnonzero((y_encoded == k) & (weights > 0))
        for b in range(values.shape[1]):
            out[k, b] = mean(values[idx, b], weights[idx])
    return out


def class_weights(sample_weight, y_encoded, classes):
    """Validated template weights; every class needs a positive total.

    Parameters
    ----------
    sample_weight : array-like of shape (n_motions,) or None
        Non-negative weight of every motion in its class template; None
        weighs all motions equally.
    y_encoded : ndarray of shape (n_motions,)
        Class index of every motion.
    classes : ndarray of shape (n_classes,)
        The class labels (named in the message).

    Returns
    -------
    weights : ndarray of shape (n_motions,)

    Raises
    ------
    ValueError
        If a weight is negative, or the weights of a class sum to zero (it
        would have no template).

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.templates import class_weights
    >>> class_weights(None, np.array([0, 1, 1]), np.array(["a", "b"])).tolist()
    [1.0, 1.0, 1.0]
    >>> class_weights([1.0, 0.0, 0.0], np.array([0, 1, 1]), np.array(["a", "b"]))
    Traceback (most recent call last):
        ...
    ValueError: sample_weight sums to zero for class(es) ['b']; every class needs a positive total weight to have a template.
    """
    weights = _check_sample_weight(
        sample_weight, np.empty(len(y_encoded)), ensure_non_negative=True
    )
    totals = np.bincount(y_encoded, weights=weights, minlength=len(classes))
    if np.any(totals <= 0):
        raise ValueError(
            f"sample_weight sums to zero for class(es) {classes[totals <= 0].tolist()}; "
            "every class needs a positive total weight to have a template."
        )
    return weights


def training_leave_one_out_distances(
    classes, values, y, sample_weight=None, *, metric, t, block_weights
):
    """Leave-one-out distances of a fitted template estimator's training blocks.

    ``y`` is encoded with the fitted ``classes`` (a label outside them is
    refused), ``sample_weight`` checked as in ``fit``
    (:func:`class_weights`); then :func:`leave_one_out_distances`.

    Parameters
    ----------
    classes : ndarray of shape (n_classes,)
        The fitted ``classes_``.
    values : ndarray of shape (n_motions, n_blocks, ...)
        The training blocks.
    y : array-like of shape (n_motions,)
        Their labels.
    sample_weight : array-like of shape (n_motions,), default=None
        The weights of ``fit``.
    metric, t, block_weights
        Those of :func:`leave_one_out_distances`.

    Returns
    -------
    distances : ndarray of shape (n_motions,)
        ``inf`` for the only motion of positive weight of its class.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.templates import training_leave_one_out_distances
    >>> values = np.array([[[0.0]], [[2.0]], [[5.0]]])[:, np.newaxis]
    >>> training_leave_one_out_distances(
    ...     np.array(["a", "b"]), values, ["a", "a", "b"], None,
    ...     metric="tnorm", t=2, block_weights=np.ones(1),
    ... ).tolist()
    [2.0, 2.0, inf]
    """
    y_encoded = encode_known_labels(classes, y, values.shape[0])
    weights = class_weights(sample_weight, y_encoded, classes)
    return leave_one_out_distances(
        values,
        y_encoded,
        len(classes),
        weights,
        metric=metric,
        t=t,
        block_weights=block_weights,
    )


def leave_one_out_distances(
    values, y_encoded, n_classes, sample_weight=None, *, metric, t, block_weights
):
    """Distance of every motion to its own class template rebuilt without it.

    For the weighted arithmetic mean (``"tnorm"``, ``"minkowski"``) this is
    closed form and linear in the motions: the template without motion
    ``i`` is ``(W P - w_i U_i) / (W - w_i)``, so ``U_i`` minus it is
    ``W / (W - w_i)`` times ``U_i - P``, and both distances are norms of
    that difference. The Frechet means of the SPD metrics are recomputed
    once per motion.

    Parameters
    ----------
    values : ndarray of shape (n_motions, n_blocks, ...)
        Blocks of every training motion.
    y_encoded : ndarray of shape (n_motions,)
        Class index of every motion.
    n_classes : int
        Number of classes.
    sample_weight : ndarray of shape (n_motions,), default=None
        Weights of the templates; None weighs all equally.
    metric : str
        A name of :data:`skcopula.distances.METRICS`.
    t : float
        Order of the distance.
    block_weights : ndarray of shape (n_blocks,)
        Weight of every block in the distance.

    Returns
    -------
    distances : ndarray of shape (n_motions,)
        ``inf`` for a motion that is the only one of positive weight in its
        class (there is no template without it). A motion of zero weight is
        not in its template: its distance is to the template itself.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.templates import leave_one_out_distances
    >>> U = np.array([[[0.0]], [[2.0]], [[5.0]]])[:, np.newaxis]
    >>> leave_one_out_distances(U, np.array([0, 0, 1]), 2, metric="tnorm", t=2,
    ...                         block_weights=np.ones(1))
    array([ 2.,  2., inf])
    """
    n = values.shape[0]
    weights = np.ones(n) if sample_weight is None else np.asarray(sample_weight)
    mean, distance = METRICS[metric]
    factor = leave_one_out_factor(y_encoded, n_classes, weights)
    alone = np.isinf(factor)
    out = np.full(n, np.inf)
    if mean is arithmetic_mean:
        templates = weighted_templates(values, y_encoded, n_classes, weights)
        for k in range(n_classes):
            idx = np.flatnonzero((y_encoded == k) & ~alone)
            if idx.size:
                d = distance(values[idx], templates[k : k + 1], t, block_weights)
                out[idx] = d[:, 0] * factor[idx]
        return out
    for i in np.flatnonzero(~alone):
        others = np.flatnonzero((y_encoded == y_encoded[i]) & (weights > 0))
        others = others[others != i]
        template = np.stack(
            [mean(values[others, b], weights[others]) for b in range(values.shape[1])]
        )
        out[i] = distance(values[i : i + 1], template[np.newaxis], t, block_weights)[
            0, 0
        ]
    return out


def leave_one_out_factor(y_encoded, n_classes, sample_weight=None):
    """How much farther every motion is from its class mean rebuilt without it.

    The weighted mean of a class without motion ``i`` is
    ``(W P - w_i x_i) / (W - w_i)`` (``W`` the class's total weight, ``P``
    its mean), so ``x_i`` minus it is ``W / (W - w_i)`` times ``x_i - P``:
    with unit weights the factor ``n / (n - 1)`` of a class of ``n``
    motions. Every closed-form leave-one-out distance to an arithmetic
    template is that factor times the distance to the template (its square
    for a squared distance).

    Parameters
    ----------
    y_encoded : ndarray of shape (n_motions,)
        Class index of every motion.
    n_classes : int
        Number of classes.
    sample_weight : ndarray of shape (n_motions,), default=None
        Weights of the templates; None weighs all equally.

    Returns
    -------
    factor : ndarray of shape (n_motions,)
        ``W / (W - w_i)``; ``inf`` for a motion that is the only one of
        positive weight in its class (there is no template without it).

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.templates import leave_one_out_factor
    >>> leave_one_out_factor(np.array([0, 0, 0, 1]), 2)
    array([1.5, 1.5, 1.5, inf])
    """
    y_encoded = np.asarray(y_encoded)
    weights = (
        np.ones(len(y_encoded))
        if sample_weight is None
        else np.asarray(sample_weight, dtype=np.float64)
    )
    totals = np.bincount(y_encoded, weights=weights, minlength=n_classes)[y_encoded]
    rest = totals - weights
    alone = rest <= 1e-12 * totals
    return np.where(alone, np.inf, totals / np.where(alone, 1.0, rest))


def pyramid_weights(pyramid, level_weights=None, n_measures=1):
    """Block weights of a temporal pyramid: each level's mean segment.

    The blocks are in the order of :class:`skcopula.CopulaMatrices` (level,
    segment, measure). Level ``L`` of weight ``w_L`` (normalised to sum 1)
    gives each of its ``L`` segments and ``n_measures`` measures the weight
    ``w_L / (L * n_measures)``: a distance summed with these weights is the
    mean segment distance of every level, averaged over the measures, the
    levels weighted by ``level_weights``.

    Parameters
    ----------
    pyramid : sequence of int
        Levels (number of equal segments), e.g. ``(1, 2, 4)``.
    level_weights : array-like of shape (len(pyramid),), default=None
        Non-negative weights of the levels; None weighs them equally.
    n_measures : int, default=1
        Number of measures (dependence blocks per segment).

    Returns
    -------
    weights : ndarray of shape (sum(pyramid) * n_measures,)
        They sum to 1.

    Examples
    --------
    >>> from skcopula.templates import pyramid_weights
    >>> pyramid_weights((1, 2)).tolist()
    [0.5, 0.25, 0.25]
    """
    levels = check_pyramid(pyramid)
    if isinstance(n_measures, bool) or not isinstance(n_measures, int | np.integer):
        raise ValueError(f"n_measures must be an integer >= 1; got {n_measures!r}.")
    if n_measures < 1:
        raise ValueError(f"n_measures must be an integer >= 1; got {n_measures!r}.")
    w = _weights(level_weights, len(levels), "level_weights")
    return np.concatenate(
        [
            np.full(level * n_measures, wl / level / n_measures)
            for level, wl in zip(levels, w, strict=True)
        ]
    )


def resolve_unknown_label(unknown_label, classes, *, can_reject=True):
    """The label of rejected motions: ``"auto"`` resolved against the classes.

    ``"auto"`` is -1 for numeric classes (one less than the least class when
    -1 is a class) and ``"unknown"`` otherwise (with underscores appended
    while it is a class), so that it never collides. An explicit label that
    is one of the classes is refused when the estimator can reject
    (``can_reject``); otherwise nothing is ever rejected and the label is
    returned as it is, whatever the classes.

    Parameters
    ----------
    unknown_label : int, str or "auto"
        The label asked for.
    classes : ndarray
        The classes, sorted.
    can_reject : bool, default=True
        Whether the estimator can reject a motion.

    Returns
    -------
    label : int or str

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.templates import resolve_unknown_label
    >>> resolve_unknown_label("auto", np.array(["a", "b"]))
    'unknown'
    >>> resolve_unknown_label("auto", np.array([-1, 1]))
    -2
    """
    label = unknown_label
    known = classes.tolist()
    if isinstance(label, str) and label == "auto":
        if classes.dtype.kind in "iufb":
            label = -1 if -1 not in known else int(min(known)) - 1
        else:
            label = "unknown"
            while label in known:
                label = f"{label}_"
    if can_reject and any(c == label for c in known):
        raise ValueError(
            f"unknown_label={shown(label)!r} is one of the classes {known}; "
            "choose a label no training motion has."
        )
    return label


def nearest_labels(distances, classes, thresholds=None, unknown_label=None):
    """Class of the nearest template, or ``unknown_label`` beyond its threshold.

    Parameters
    ----------
    distances : ndarray of shape (n_motions, n_classes)
        Distance of every motion to every template.
    classes : ndarray of shape (n_classes,)
        Label of every template.
    thresholds : ndarray of shape (n_classes,), default=None
        A motion whose least distance exceeds the threshold of that template
        is rejected; None rejects nothing.
    unknown_label : int or str, default=None
        Label of rejected motions.

    Returns
    -------
    labels : ndarray of shape (n_motions,)
        The classes' dtype, or object when a rejected label does not fit it.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.templates import nearest_labels
    >>> D = np.array([[0.1, 0.9], [0.8, 0.7]])
    >>> nearest_labels(D, np.array(["a", "b"]), np.array([0.5, 0.5]), "unknown")
    array(['a', 'unknown'], dtype='<U7')
    """
    nearest = distances.argmin(axis=1)
    labels = classes[nearest]
    if thresholds is None:
        return labels
    least = distances[np.arange(len(nearest)), nearest]
    return with_unknown(labels, least > thresholds[nearest], unknown_label)


def labels_dtype(classes, unknown_label):
    """The dtype of predictions that may hold ``unknown_label`` among ``classes``.

    The classes' dtype when the label fits it: an integer in the range of
    integer classes (so that -1 never wraps to 255 among ``uint8`` classes),
    a real number among float classes, a string among string classes (the
    string dtype widened to the longer of the two). Otherwise ``object``, so
    that a number is never turned into a string or the reverse, nor a label
    into a boolean. It depends on the classes and the label only, so that
    the dtype of ``predict`` does not depend on the motions of the batch.

    Parameters
    ----------
    classes : ndarray of shape (n_classes,)
        The classes.
    unknown_label : int, float or str
        Label of a rejected motion.

    Returns
    -------
    dtype : numpy.dtype

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.templates import labels_dtype
    >>> labels_dtype(np.array([1, 2], dtype=np.uint8), -1)
    dtype('O')
    >>> labels_dtype(np.array(["a", "b"]), "unknown")
    dtype('<U7')
    """
    dtype = np.asarray(classes).dtype
    is_str = isinstance(unknown_label, str | np.str_)
    is_int = isinstance(unknown_label, Integral) and not isinstance(
        unknown_label, bool | np.bool_
    )
    is_real = isinstance(unknown_label, Real) and not isinstance(
        unknown_label, bool | np.bool_
    )
    if dtype.kind == "U" and is_str:
        return np.dtype(f"<U{max(dtype.itemsize // 4, len(unknown_label))}")
    if dtype.kind in "iu" and is_int:
        info = np.iinfo(dtype)
        if info.min <= int(unknown_label) <= info.max:
            return dtype
    if dtype.kind == "f" and is_real:
        return dtype
    return np.dtype(object)


def with_unknown(labels, reject, unknown_label):
    """``labels`` with the rejected entries replaced by ``unknown_label``.

    The result has the dtype of :func:`labels_dtype` whether or not a motion
    is rejected, so that a batch's rejections never change it.

    Parameters
    ----------
    labels : ndarray of shape (n_motions,)
        Predicted classes.
    reject : ndarray of bool of shape (n_motions,)
        Which motions are rejected.
    unknown_label : int or str
        Label of the rejected motions.

    Returns
    -------
    labels : ndarray of shape (n_motions,)

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.templates import with_unknown
    >>> with_unknown(np.array([1, 2]), np.array([False, True]), -1)
    array([ 1, -1])
    >>> with_unknown(np.array([1, 2]), np.array([False, True]), "unknown")
    array([1, 'unknown'], dtype=object)
    >>> with_unknown(np.array([1, 2]), np.array([False, False]), "unknown")
    array([1, 2], dtype=object)
    """
    out = labels.astype(labels_dtype(labels, unknown_label))
    out[reject] = unknown_label
    return out


def open_set_correct(y_true, y_pred, known_classes, unknown_label):
    """Which predictions are right when unknown classes must be rejected.

    A motion of a known class (one of ``known_classes``) is right when it is
    predicted as its class, not rejected; a motion of any other class is
    right when it is rejected (predicted as ``unknown_label``). With
    ``unknown_label=None`` nothing counts as rejected: plain accuracy.

    Parameters
    ----------
    y_true, y_pred : ndarray of shape (n_motions,)
        True and predicted labels.
    known_classes : array-like
        The classes trained on.
    unknown_label : object or None
        The label of a rejected motion; None when the model cannot reject.

    Returns
    -------
    correct : ndarray of bool of shape (n_motions,)

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.templates import open_set_correct
    >>> open_set_correct(np.array([1, 1, 3]), np.array([1, -1, -1]), [1, 2], -1)
    array([ True, False,  True])
    """
    y_true, y_pred = np.asarray(y_true), np.asarray(y_pred)
    known = np.isin(y_true.astype(object), np.asarray(known_classes, dtype=object))
    if unknown_label is None:
        rejected = np.zeros(y_pred.shape[0], dtype=bool)
    else:  # an object array compares element by element whatever the types
        rejected = np.asarray(y_pred.astype(object) == unknown_label, dtype=bool)
    same = np.asarray(y_true.astype(object) == y_pred.astype(object), dtype=bool)
    return np.where(known, same & ~rejected, rejected)
