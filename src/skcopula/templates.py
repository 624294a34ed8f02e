"""The class templates and their held-out distances.

The plain functions beneath every template estimator: the template of each
class (eq. 9, or a Frechet mean) and the distance of every training motion
to its own class template rebuilt without it (in closed form for weighted
arithmetic means). Values are stacks of blocks ``(n_motions, n_blocks,
...)``; the metric names are those of :data:`skcopula.distances.METRICS`.

The labels of the nearest templates with the rejection of eq. 11 and the
other open-set label functions live in ``skcopula._unknown``, the block
weights of a pyramid (:func:`skcopula.pyramid_weights`) with the pyramid in
``skcopula._segments``; their public paths stay here.
"""

import numpy as np

from ._compat import _check_sample_weight
from ._labels import encode_known_labels
from ._segments import pyramid_weights
from ._unknown import (
    labels_dtype,
    nearest_labels,
    open_set_correct,
    resolve_unknown_label,
    with_unknown,
)
from .distances import METRICS, arithmetic_mean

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
