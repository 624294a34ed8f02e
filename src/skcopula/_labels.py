"""Class labels of a collection of motions: the one check and its encodings.

Every estimator's ``fit`` and the splitters validate their labels with
:func:`check_sequence_labels`, so that every defect of ``y`` has one message;
:func:`encode_sequence_labels` turns them into ``classes_`` and class
indices (two classes or more), :func:`encode_known_labels` into indices of
the classes a fitted estimator knows. The motions themselves are checked in
:mod:`skcopula._sequences`.
"""

import numbers

import numpy as np
from sklearn.utils.multiclass import type_of_target
from sklearn.utils.validation import column_or_1d

__all__ = [
    "check_sequence_labels",
    "encode_known_labels",
    "encode_sequence_labels",
]


def check_sequence_labels(y, n_motions, *, name="y", estimator=None):
    """Validate class labels for ``n_motions`` motions; return a 1-D array.

    The one label check of the package: every estimator's ``fit`` (and the
    splitters) call it, so that every defect has one message. A column
    vector ``(n, 1)`` is flattened with scikit-learn's
    :class:`~sklearn.exceptions.DataConversionWarning`, as scikit-learn's
    own classifiers do; the messages for a missing ``y`` and for labels of
    no class type use scikit-learn's phrases ("requires y to be passed",
    "Unknown label type").

    Parameters
    ----------
    y : array-like of shape (n_motions,)
        Class labels (integers, strings or booleans).
    n_motions : int
        Number of motions the labels belong to.
    name : str, default="y"
        Name of the argument, used in error messages.
    estimator : estimator instance, default=None
        The estimator being fitted, named in the message for a missing ``y``.

    Returns
    -------
    y : ndarray of shape (n_motions,)

    Raises
    ------
    ValueError
        If ``y`` is missing, not 1-D, of the wrong length, empty, holds NaN,
        infinity or None, continuous values, or a mix of numbers and strings.

    Examples
    --------
    >>> check_sequence_labels(["a", "b"], 2)
    array(['a', 'b'], dtype='<U1')
    >>> check_sequence_labels(["a", None], 2)
    Traceback (most recent call last):
    ...
    ValueError: y[1] is None (1 of 2 labels are None); every motion needs a label. ...
    """
    if y is None:
        owner = "This estimator" if estimator is None else type(estimator).__name__
        raise ValueError(
            f"{owner} requires {name} to be passed, but the target {name} is None: "
            "one class label per motion."
        )
    y = np.asarray(y)
    if y.ndim == 2 and y.shape[1] == 1:
        y = column_or_1d(y, warn=True)
    if y.ndim != 1:
        raise ValueError(
            f"{name} must be 1-D with one label per motion; got shape {y.shape}."
        )
    if y.shape[0] != n_motions:
        raise ValueError(
            f"{name} has {y.shape[0]} labels, but X holds {n_motions} motions."
        )
    if y.shape[0] == 0:
        raise ValueError(f"{name} is empty.")
    if y.dtype.kind == "f" and not np.isfinite(y).all():
        raise ValueError(f"{name} contains NaN or infinity.")
    if y.dtype.kind == "O":
        missing = [i for i, v in enumerate(y) if v is None]
        if missing:
            raise ValueError(
                f"{name}[{missing[0]}] is None ({len(missing)} of {y.shape[0]} "
                "labels are None); every motion needs a label. Drop the "
                "unlabelled motions or give them a class."
            )
        if any(
            isinstance(v, numbers.Real)
            and not isinstance(v, numbers.Integral)
            and not np.isfinite(v)
            for v in y
        ):
            raise ValueError(f"{name} contains NaN or infinity.")
    # type_of_target, not check_classification_targets: the latter warns when
    # most labels are unique, which one motion per class (the paper's
    # protocol) always is.
    target_type = type_of_target(y, input_name=name)
    if target_type not in ("binary", "multiclass"):
        kinds = sorted({type(v).__name__ for v in y.tolist()})
        raise ValueError(
            f"Unknown label type: {name} must hold class labels (integers, "
            f"strings or booleans, one kind); got target type {target_type!r} "
            f"(values of type {', '.join(kinds)}). Continuous values cannot be "
            "classes."
        )
    return y


def encode_sequence_labels(estimator, y, n_motions):
    """Validated labels as ``classes_`` and class indices; two classes or more.

    :func:`check_sequence_labels`, then scikit-learn's
    :class:`~sklearn.preprocessing.LabelEncoder` (``classes_`` sorted, in
    the labels' dtype); the estimator's ``fit`` keeps the classes.

    Parameters
    ----------
    estimator : estimator instance
        The estimator being fitted (named in the messages).
    y : array-like of shape (n_motions,)
        Class labels.
    n_motions : int
        Number of motions.

    Returns
    -------
    classes : ndarray of shape (n_classes,)
    y_encoded : ndarray of shape (n_motions,)
        Indices into ``classes``.

    Raises
    ------
    ValueError
        The errors of :func:`check_sequence_labels`, and for one class only.

    Examples
    --------
    >>> classes, y_encoded = encode_sequence_labels(None, ["b", "a", "b"], 3)
    >>> classes.tolist(), y_encoded.tolist()
    (['a', 'b'], [1, 0, 1])
    """
    from sklearn.preprocessing import LabelEncoder

    y = check_sequence_labels(y, n_motions, estimator=estimator)
    encoder = LabelEncoder()
    y_encoded = encoder.fit_transform(y)
    if len(encoder.classes_) < 2:
        owner = "The estimator" if estimator is None else type(estimator).__name__
        raise ValueError(
            f"{owner} needs motions of at least 2 classes; y holds one class "
            f"only ({encoder.classes_.tolist()[0]!r}), and at least two are "
            "needed to recognise anything."
        )
    return encoder.classes_, y_encoded


def encode_known_labels(classes, y, n_motions):
    """Validated labels as indices into the fitted ``classes``; no new label.

    Parameters
    ----------
    classes : ndarray of shape (n_classes,)
        The sorted ``classes_`` of a fitted estimator.
    y : array-like of shape (n_motions,)
        Class labels.
    n_motions : int
        Number of motions.

    Returns
    -------
    y_encoded : ndarray of shape (n_motions,)
        Indices into ``classes``.

    Raises
    ------
    ValueError
        The errors of :func:`check_sequence_labels`, and for a label that is
        not one of ``classes``.

    Examples
    --------
    >>> import numpy as np
    >>> encode_known_labels(np.array(["a", "b"]), ["b", "a"], 2).tolist()
    [1, 0]
    >>> encode_known_labels(np.array(["a", "b"]), ["c", "a"], 2)
    Traceback (most recent call last):
        ...
    ValueError: y holds labels that are not classes of the fitted estimator: ['c'].
    """
    y = check_sequence_labels(y, n_motions)
    unknown = ~np.isin(y, classes)
    if unknown.any():
        raise ValueError(
            f"y holds labels that are not classes of the fitted estimator: "
            f"{sorted(set(np.asarray(y)[unknown].tolist()), key=repr)!r}."
        )
    return np.searchsorted(classes, y)
