"""The data contract: one validator for collections of motions.

A collection of motions is time-major: a 3-D array ``(n_motions, n_frames,
n_channels)``, or a list/tuple of 2-D arrays or pandas DataFrames, each
``(n_frames_i, n_channels)``. Motions may differ in length; they may not differ
in their number of channels.

The internal form returned by :func:`check_motions` is a float64 3-D ndarray
when every motion has the same length and a list of float64 2-D arrays
otherwise. Both support ``len``, integer indexing and iteration over motions,
so most code handles them alike; batched code tests ``isinstance(X,
np.ndarray)``.
"""

import numbers

import numpy as np
from sklearn.utils.multiclass import type_of_target

__all__ = [
    "check_motions",
    "check_sequence_labels",
    "motion_lengths",
    "n_channels",
    "validate_motions",
]


def _describe(obj):
    """Return a short description of ``obj`` for error messages."""
    if isinstance(obj, np.ndarray):
        return f"a {obj.ndim}-D array of shape {obj.shape}"
    return f"an object of type {type(obj).__name__}"


def _as_float_motion(motion, index, name):
    """Convert one motion to a 2-D float64 array; return it and its columns."""
    columns = None
    if hasattr(motion, "columns") and hasattr(motion, "to_numpy"):
        columns = list(motion.columns)
        motion = motion.to_numpy()
    if isinstance(motion, str | bytes) or motion is None:
        raise TypeError(
            f"{name}[{index}] must be a 2-D array-like of shape "
            f"(n_frames, n_channels); got {_describe(motion)}."
        )
    try:
        arr = np.asarray(motion)
    except (TypeError, ValueError) as exc:
        raise ValueError(
            f"{name}[{index}] could not be read as a 2-D numeric array: {exc}"
        ) from exc
    if arr.dtype.kind in "cmMOSUV" or arr.dtype.kind not in "biuf":
        try:
            arr = arr.astype(np.float64)
        except (TypeError, ValueError) as exc:
            raise ValueError(
                f"{name}[{index}] holds non-numeric values (dtype {arr.dtype}); "
                "every channel of a motion must be numeric."
            ) from exc
        if np.iscomplexobj(arr):  # pragma: no cover - astype already refuses
            raise ValueError(f"{name}[{index}] holds complex values.")
    if arr.ndim != 2:
        raise ValueError(
            f"{name}[{index}] must be 2-D (n_frames, n_channels); got "
            f"{_describe(arr)}. A single-channel motion is a column: "
            "motion.reshape(-1, 1)."
        )
    return np.ascontiguousarray(arr, dtype=np.float64), columns


def _check_finite(arr, where, allow_nan):
    """Raise a ValueError naming ``where`` if ``arr`` holds NaN or infinity."""
    bad = np.isinf(arr) if allow_nan else ~np.isfinite(arr)
    if bad.any():
        pos = np.argwhere(bad)[0]
        value = arr[tuple(pos)]
        kind = "NaN" if np.isnan(value) else "infinity"
        raise ValueError(
            f"{where} contains {kind} (first at index {tuple(int(p) for p in pos)}); "
            "motions must be finite. Interpolate or drop missing frames first."
        )


def check_motions(X, *, min_frames=2, allow_nan=False, name="X"):
    """Validate a collection of motions and return it in the internal form.

    Parameters
    ----------
    X : array-like of shape (n_motions, n_frames, n_channels) or list
        A 3-D array, or a list/tuple of 2-D arrays or DataFrames
        ``(n_frames_i, n_channels)``.
    min_frames : int, default=2
        Least number of frames a motion must have.
    allow_nan : bool, default=False
        Whether NaN values are accepted (infinity never is).
    name : str, default="X"
        Name of the argument, used in error messages.

    Returns
    -------
    motions : ndarray of shape (n_motions, n_frames, n_channels) or list
        A float64 3-D array when all motions share one length, otherwise a
        list of float64 2-D arrays.
    feature_names : ndarray of str or None
        Column names when every motion is a DataFrame with string column
        names, otherwise None.

    Raises
    ------
    ValueError
        If the collection is empty, a motion is not 2-D, holds non-numeric,
        NaN or infinite values, is shorter than ``min_frames``, or the motions
        differ in their number of channels.
    TypeError
        If ``X`` is not a collection of motions at all.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula._sequences import check_motions
    >>> motions, names = check_motions([np.zeros((5, 3)), np.ones((7, 3))])
    >>> [m.shape for m in motions], names
    ([(5, 3), (7, 3)], None)
    >>> check_motions(np.zeros((4, 6, 2)))[0].shape
    (4, 6, 2)
    """
    if isinstance(X, np.ndarray) and X.dtype.kind != "O":
        if X.ndim != 3:
            hint = ""
            if X.ndim == 2:
                hint = (
                    " A single motion of shape (n_frames, n_channels) must be "
                    "wrapped: [motion] or motion[np.newaxis]."
                )
            raise ValueError(
                f"{name} must be a collection of motions: a 3-D array "
                f"(n_motions, n_frames, n_channels) or a list of 2-D arrays; got "
                f"{_describe(X)}.{hint}"
            )
        if X.shape[0] == 0:
            raise ValueError(f"{name} holds zero motions; at least one is needed.")
        arr, _ = _as_float_motion(X[0], 0, name)  # dtype check on one motion
        try:
            arr = np.ascontiguousarray(X, dtype=np.float64)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{name} holds non-numeric values: {exc}") from exc
        if arr.shape[2] == 0:
            raise ValueError(f"{name} has zero channels.")
        if arr.shape[1] < min_frames:
            raise ValueError(
                f"{name} motions have {arr.shape[1]} frame(s); at least "
                f"{min_frames} are needed."
            )
        _check_finite(arr, name, allow_nan)
        return arr, None

    if hasattr(X, "columns") and hasattr(X, "to_numpy"):
        raise TypeError(
            f"{name} is a single DataFrame; a collection of motions is a list "
            "of DataFrames (one per motion). Use skcopula.convert."
            "from_long_dataframe for long-format tables."
        )
    if isinstance(X, np.ndarray):  # object array of motions
        X = list(X)
    if not isinstance(X, list | tuple):
        raise TypeError(
            f"{name} must be a 3-D array or a list of 2-D motions; got {_describe(X)}."
        )
    if len(X) == 0:
        raise ValueError(f"{name} holds zero motions; at least one is needed.")

    motions = []
    columns0 = None
    all_frames = True
    for i, motion in enumerate(X):
        arr, columns = _as_float_motion(motion, i, name)
        if columns is None:
            all_frames = False
        elif i == 0:
            columns0 = columns
        elif all_frames and columns != columns0:
            raise ValueError(
                f"{name}[{i}] has columns {columns!r}, but {name}[0] has "
                f"{columns0!r}; every motion must have the same channels."
            )
        if arr.shape[1] == 0:
            raise ValueError(f"{name}[{i}] has zero channels.")
        if motions and arr.shape[1] != motions[0].shape[1]:
            raise ValueError(
                f"{name}[{i}] has {arr.shape[1]} channels, but {name}[0] has "
                f"{motions[0].shape[1]}; every motion must have the same channels."
            )
        if arr.shape[0] < min_frames:
            raise ValueError(
                f"{name}[{i}] has {arr.shape[0]} frame(s); at least {min_frames} "
                "are needed to compute dependence between channels."
            )
        _check_finite(arr, f"{name}[{i}]", allow_nan)
        motions.append(arr)

    feature_names = None
    if all_frames and all(isinstance(c, str) for c in columns0):
        feature_names = np.asarray(columns0, dtype=object)

    lengths = {m.shape[0] for m in motions}
    if len(lengths) == 1:
        return np.stack(motions), feature_names
    return motions, feature_names


def n_channels(motions):
    """Return the number of channels of validated motions.

    Examples
    --------
    >>> import numpy as np
    >>> n_channels(np.zeros((2, 5, 3)))
    3
    """
    return motions.shape[2] if isinstance(motions, np.ndarray) else motions[0].shape[1]


def motion_lengths(motions):
    """Return the number of frames of every validated motion as an int array.

    Examples
    --------
    >>> import numpy as np
    >>> motion_lengths([np.zeros((4, 2)), np.zeros((6, 2))])
    array([4, 6])
    """
    if isinstance(motions, np.ndarray):
        return np.full(motions.shape[0], motions.shape[1], dtype=np.intp)
    return np.array([m.shape[0] for m in motions], dtype=np.intp)


def validate_motions(estimator, X, *, reset, **kwargs):
    """Validate ``X`` for ``estimator`` and record or check its channels.

    With ``reset=True`` (in ``fit``) it sets ``n_features_in_`` and, when the
    motions are DataFrames with string columns, ``feature_names_in_``. With
    ``reset=False`` it checks that ``X`` has the channels seen in ``fit``.

    Parameters
    ----------
    estimator : estimator instance
        The estimator being fitted or used.
    X : collection of motions
        See :func:`check_motions`.
    reset : bool
        Whether this is a call from ``fit``.
    **kwargs
        Passed to :func:`check_motions`.

    Returns
    -------
    motions : ndarray or list
        The motions in the internal form.
    """
    motions, names = check_motions(X, **kwargs)
    m = n_channels(motions)
    if reset:
        estimator.n_features_in_ = m
        if names is not None:
            estimator.feature_names_in_ = names
        elif hasattr(estimator, "feature_names_in_"):
            del estimator.feature_names_in_
        return motions
    if m != estimator.n_features_in_:
        raise ValueError(
            f"X has {m} channels, but {type(estimator).__name__} was fitted with "
            f"{estimator.n_features_in_} channels."
        )
    fitted_names = getattr(estimator, "feature_names_in_", None)
    if (
        fitted_names is not None
        and names is not None
        and list(names) != list(fitted_names)
    ):
        raise ValueError(
            "The channel names of X differ from those seen in fit: got "
            f"{list(names)!r}, expected {list(fitted_names)!r}."
        )
    return motions


def check_sequence_labels(y, n_motions, *, name="y"):
    """Validate class labels for ``n_motions`` motions; return a 1-D array.

    Examples
    --------
    >>> check_sequence_labels(["a", "b"], 2)
    array(['a', 'b'], dtype='<U1')
    """
    if y is None:
        raise ValueError(f"{name} is required: one label per motion.")
    y = np.asarray(y)
    if y.ndim == 2 and y.shape[1] == 1:
        y = y.ravel()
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
    if y.dtype.kind == "O" and any(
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
        raise ValueError(
            f"{name} must hold class labels (integers or strings); got target "
            f"type {target_type!r}. Continuous values cannot be classes."
        )
    return y
