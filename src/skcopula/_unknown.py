"""The unknown label of open-set predictions (private).

An estimator that can reject a motion predicts ``unknown_label`` for it:
:func:`resolve_unknown_label` turns ``"auto"`` into a label no class has,
:func:`labels_dtype` and :func:`with_unknown` put it among the predicted
classes without changing the dtype from batch to batch,
:func:`nearest_labels` rejects beyond the thresholds of the nearest
templates (eq. 11), and :func:`open_set_correct` says which predictions are
right when unknown classes must be rejected. The public paths of these
functions are in :mod:`skcopula.templates`.
"""

from numbers import Integral, Real

import numpy as np

from ._messages import shown

__all__ = [
    "labels_dtype",
    "nearest_labels",
    "open_set_correct",
    "resolve_unknown_label",
    "with_unknown",
]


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
