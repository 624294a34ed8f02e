"""The data contract: one validator for collections of motions.

A collection of motions is time-major: a 3-D array ``(n_motions, n_frames,
n_channels)``, or a list/tuple of 2-D arrays or pandas DataFrames, each
``(n_frames_i, n_channels)``. Motions may differ in length; they may not differ
in their number of channels.

The internal form returned by :func:`check_motions` is a float64 3-D ndarray
when every motion has the same length and a list of float64 2-D arrays
otherwise. Both support ``len``, integer indexing and iteration over motions,
so most code handles them alike; batched code tests ``isinstance(X,
np.ndarray)``. Beside the validator live what the package reads off a
validated collection: its channel count, lengths and channel names, and
:func:`motion_slices`, the one rule for taking it a part at a time. Class
labels are checked in :mod:`skcopula._labels`.
"""

import warnings

import numpy as np

from .exceptions import ChannelMajorWarning

__all__ = [
    "channel_names",
    "check_motions",
    "mark_time_major",
    "motion_lengths",
    "motion_slices",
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
    _refuse_complex(arr, f"{name}[{index}]")
    if arr.dtype.kind not in "biuf":
        try:
            arr = arr.astype(np.float64)
        except (TypeError, ValueError) as exc:
            # numpy's own class and words: a TypeError for an object that is
            # no number ("float() argument must be a string or a real number"),
            # a ValueError for a string that is none.
            raise type(exc)(
                f"{name}[{index}] holds non-numeric values (dtype {arr.dtype}); "
                f"every channel of a motion must be numeric: {exc}"
            ) from exc
    if arr.ndim != 2:
        raise ValueError(
            f"{name}[{index}] must be 2-D (n_frames, n_channels); got "
            f"{_describe(arr)}. Reshape your data: a single-channel motion is a "
            "column, motion.reshape(-1, 1)."
        )
    return np.ascontiguousarray(arr, dtype=np.float64), columns


def _refuse_complex(arr, where):
    """Raise a ValueError if ``arr`` holds complex numbers (scikit-learn's wording).

    ``astype(float)`` would drop the imaginary part with only numpy's
    ``ComplexWarning``; an object array of Python complex numbers is caught
    here too.
    """
    complex_ = arr.dtype.kind == "c" or (
        arr.dtype.kind == "O"
        and any(isinstance(v, complex | np.complexfloating) for v in arr.flat)
    )
    if complex_:
        raise ValueError(
            f"Complex data not supported: {where} holds complex values (dtype "
            f"{arr.dtype}); motions must be "
            "real. Pass the part you mean explicitly: np.real(X), np.abs(X) or "
            "np.angle(X)."
        )


def _check_finite(arr, where, allow_nan):
    """Raise a ValueError naming ``where`` if ``arr`` holds NaN or infinity.

    The fast path is one reduction without a temporary: the sum of finite
    values is finite unless it overflows, and NaN or infinity make it
    non-finite. Only when it is not finite are the values scanned, one motion
    (or one 2-D block) at a time, so that the boolean masks stay the size of
    one motion. With ``allow_nan`` the sum cannot tell NaN from infinity; the
    scan then runs whenever the sum is not finite.
    """
    with np.errstate(over="ignore", invalid="ignore"):
        if np.isfinite(arr.sum()):
            return
    blocks = arr if arr.ndim == 3 else arr[np.newaxis]
    for i in range(blocks.shape[0]):
        bad = np.isinf(blocks[i]) if allow_nan else ~np.isfinite(blocks[i])
        if bad.any():
            pos = np.argwhere(bad)[0]
            pos = (i, *pos) if arr.ndim == 3 else tuple(pos)
            break
    else:
        return  # the sum overflowed; every value is finite (or NaN, allowed)
    value = arr[tuple(pos)]
    kind = "NaN" if np.isnan(value) else "infinity"
    raise ValueError(
        f"{where} contains {kind} (first at index {tuple(int(p) for p in pos)}); "
        "motions must be finite. Interpolate or drop missing frames first."
    )


def _zero_channels(where, shape):
    """The message for a motion of zero channels (scikit-learn's phrase)."""
    return (
        f"{where} has 0 feature(s) (shape={tuple(int(d) for d in shape)}) while a "
        "minimum of 1 is required: a motion has zero channels."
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
    motions, names, _ = _check_motions(X, min_frames, allow_nan, name)
    if _is_marked(X):  # the internal form of marked motions stays marked
        motions = mark_time_major(motions)
    return motions, names


def _check_motions(X, min_frames, allow_nan, name):
    """:func:`check_motions`, also returning the index of the first DataFrame."""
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
                f"{_describe(X)}. Reshape your data.{hint}"
            )
        if X.shape[0] == 0:
            raise ValueError(f"{name} holds zero motions; at least one is needed.")
        _refuse_complex(X, name)
        try:
            arr = np.ascontiguousarray(X, dtype=np.float64)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{name} holds non-numeric values: {exc}") from exc
        if arr.shape[2] == 0:
            raise ValueError(_zero_channels(f"{name}[0]", arr.shape[1:]))
        if arr.shape[1] < min_frames:
            raise ValueError(
                f"{name} motions have {arr.shape[1]} frame(s); at least "
                f"{min_frames} are needed."
            )
        _check_finite(arr, name, allow_nan)
        return arr, None, None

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
    plain = _plain_motions(X, min_frames)
    if plain is not None:
        return plain, None, None

    motions = []
    columns0, first_frame = None, None
    for i, motion in enumerate(X):
        arr, columns = _as_float_motion(motion, i, name)
        # Every DataFrame is compared with the first one, whatever the list
        # holds besides: arrays between them must not switch the check off.
        if columns is not None:
            if first_frame is None:
                columns0, first_frame = columns, i
            elif columns != columns0:
                raise ValueError(
                    f"{name}[{i}] has columns {columns!r}, but {name}[{first_frame}] "
                    f"has {columns0!r}; every motion must have the same channels."
                )
        if arr.shape[1] == 0:
            raise ValueError(_zero_channels(f"{name}[{i}]", arr.shape))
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

    # The DataFrames' names, also when arrays come with them: the arrays then
    # are taken to hold those channels in that order (they could not say).
    feature_names = None
    if columns0 is not None and all(isinstance(c, str) for c in columns0):
        feature_names = np.asarray(columns0, dtype=object)

    lengths = {m.shape[0] for m in motions}
    if len(lengths) == 1:
        return np.stack(motions), feature_names, first_frame
    return motions, feature_names, first_frame


def _plain_motions(X, min_frames):
    """The internal form of a list of valid real 2-D arrays, checked in bulk.

    The common case (the motions of a reader or of a split), checked with a
    few operations on the whole collection instead of a pass per motion:
    every motion a real numeric 2-D ndarray, all of one channel count (at
    least 1) and of at least ``min_frames`` frames, and their sum finite
    (:func:`_check_finite`'s fast path). The result is the motion-by-motion
    loop's, value for value. None for anything else (DataFrames, nested
    lists, a motion any check refuses, a NaN even where allowed): the loop
    then gives its result or the error naming the motion.
    """
    if not all(
        isinstance(x, np.ndarray) and x.ndim == 2 and x.dtype.kind in "biuf" for x in X
    ):
        return None
    channels = {x.shape[1] for x in X}
    lengths = {x.shape[0] for x in X}
    if len(channels) != 1 or 0 in channels or min(lengths) < min_frames:
        return None
    with np.errstate(over="ignore", invalid="ignore"):
        if len(lengths) == 1:
            # plain arrays, as the loop's np.asarray makes them (no subclass)
            motions = np.stack([np.asarray(x) for x in X], dtype=np.float64)
            finite = np.isfinite(motions.sum())
        else:
            motions = [np.ascontiguousarray(x, dtype=np.float64) for x in X]
            finite = np.isfinite(sum(float(x.sum()) for x in motions))
    return motions if finite else None


class TimeMajorArray(np.ndarray):
    """A 3-D array of motions that skcopula made and knows to be time-major.

    A plain :class:`numpy.ndarray` in every respect; its type is the mark
    that :func:`mark_time_major` sets. Slices, fancy indexing and copies
    keep it (the folds of a cross-validation), :func:`numpy.asarray` drops
    it.
    """


def mark_time_major(X):
    """Declare motions produced by skcopula as time-major.

    Estimators warn (:class:`~skcopula.exceptions.ChannelMajorWarning`) when
    a motion has fewer frames than channels, the mark of an aeon / sktime
    channel-major array passed as it is. Motions re-sampled to a few points
    legitimately have fewer frames than channels (the paper re-samples 21
    channels to 5-20 points); the code that makes them returns them through
    this function. The mark is the type: a 3-D array becomes a
    :class:`TimeMajorArray` view (no copy), every motion of a list such a
    view of itself. Nothing is kept anywhere else, so whether a warning is
    given depends on the motions passed, never on what ran before.

    Parameters
    ----------
    X : ndarray or list of ndarray
        Motions in the internal form.

    Returns
    -------
    X : TimeMajorArray or list of TimeMajorArray
        Views of the same data.

    Examples
    --------
    >>> import numpy as np
    >>> X = mark_time_major(np.zeros((2, 5, 21)))
    >>> _is_marked(X[:1].copy()), _is_marked(np.zeros((2, 5, 22)))
    (True, False)
    """
    if isinstance(X, np.ndarray):
        return X.view(TimeMajorArray) if X.shape[1] < X.shape[2] else X
    return [
        np.asanyarray(m).view(TimeMajorArray) if np.shape(m)[0] < np.shape(m)[1] else m
        for m in X
    ]


def _is_marked(X):
    """Whether the motions as given carry the time-major mark."""
    if isinstance(X, TimeMajorArray):
        return True
    if isinstance(X, list | tuple) and len(X) > 0:
        return all(
            isinstance(m, TimeMajorArray) or np.shape(m)[0] >= np.shape(m)[1] for m in X
        )
    return False


def _warn_channel_major(X, motions, name="X"):
    """Warn when a motion has fewer frames than channels (an aeon array?)."""
    lengths = motion_lengths(motions)
    m = n_channels(motions)
    short = np.flatnonzero(lengths < m)
    if short.size == 0 or _is_marked(X):
        return
    i = int(short[0])
    warnings.warn(
        f"{name}[{i}] has {lengths[i]} frames and {m} channels "
        f"({short.size} of {lengths.size} motions have fewer frames than "
        "channels). Motions are time-major (n_frames, n_channels); an aeon or "
        "sktime array (n_cases, n_channels, n_timepoints) must be converted "
        "first with skcopula.convert.from_aeon. If the motions really are that "
        "short, silence this warning with warnings.filterwarnings('ignore', "
        "category=skcopula.exceptions.ChannelMajorWarning).",
        ChannelMajorWarning,
        stacklevel=3,
    )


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


def motion_slices(n_motions, bytes_per_motion, budget, max_motions=None):
    """Slices of consecutive motions whose working memory fits a budget.

    The one rule by which the package processes a collection of motions a
    part at a time: every slice, from where the previous one stopped, takes
    the most consecutive motions whose working memory adds up to at most
    ``budget`` (at least one motion, so a motion larger than the budget is a
    slice of its own; at most ``max_motions`` when given). With one size for
    every motion, every slice but the last holds ``budget //
    bytes_per_motion`` motions; with one size per motion (motions of
    different lengths), the slices hold different numbers of motions.

    Parameters
    ----------
    n_motions : int
        Number of motions.
    bytes_per_motion : int or array-like of shape (n_motions,)
        Working memory one motion needs: the same for every motion, or one
        value per motion. Sizes below 1 count as 1.
    budget : int
        Bytes a slice may take.
    max_motions : int, default=None
        Most motions per slice.

    Returns
    -------
    slices : list of slice

    Raises
    ------
    ValueError
        If ``bytes_per_motion`` is an array that is not 1-D with
        ``n_motions`` values.

    Examples
    --------
    >>> motion_slices(5, 100, 250)
    [slice(0, 2, None), slice(2, 4, None), slice(4, 5, None)]
    >>> motion_slices(5, [100, 200, 50, 300, 50], 250)
    [slice(0, 1, None), slice(1, 3, None), slice(3, 4, None), slice(4, 5, None)]
    """
    budget = int(budget)
    if np.ndim(bytes_per_motion) == 0:
        step = max(1, budget // max(1, int(bytes_per_motion)))
        if max_motions is not None:
            step = max(1, min(step, int(max_motions)))
        return [slice(s, min(s + step, n_motions)) for s in range(0, n_motions, step)]
    sizes = np.asarray(bytes_per_motion)
    if sizes.shape != (n_motions,):
        raise ValueError(
            f"bytes_per_motion must hold one size per motion ({n_motions}); "
            f"got an array of shape {sizes.shape}."
        )
    ends = np.cumsum(np.maximum(sizes.astype(np.int64), 1))
    slices, start = [], 0
    while start < n_motions:
        base = int(ends[start - 1]) if start else 0
        stop = max(int(np.searchsorted(ends, base + budget, side="right")), start + 1)
        if max_motions is not None:
            stop = min(stop, start + max(1, int(max_motions)))
        slices.append(slice(start, stop))
        start = stop
    return slices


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

    Warns
    -----
    ChannelMajorWarning
        When a motion has fewer frames than channels and ``X`` was not made
        by skcopula (see :func:`mark_time_major`): probably an aeon / sktime
        channel-major array, which :func:`skcopula.convert.from_aeon`
        converts.

    Examples
    --------
    >>> import numpy as np
    >>> class Estimator:
    ...     pass
    >>> est = Estimator()
    >>> validate_motions(est, np.zeros((3, 10, 2)), reset=True).shape
    (3, 10, 2)
    >>> est.n_features_in_
    2
    """
    motions, names, first_frame = _check_motions(
        X,
        kwargs.get("min_frames", 2),
        kwargs.get("allow_nan", False),
        kwargs.get("name", "X"),
    )
    _warn_channel_major(X, motions, kwargs.get("name", "X"))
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
            f"X has {m} features, but {type(estimator).__name__} is expecting "
            f"{estimator.n_features_in_} features as input: X has {m} channels, "
            f"but {type(estimator).__name__} was fitted with "
            f"{estimator.n_features_in_} channels."
        )
    fitted_names = getattr(estimator, "feature_names_in_", None)
    _warn_feature_names(estimator, fitted_names, names)
    if (
        fitted_names is not None
        and names is not None
        and list(names) != list(fitted_names)
    ):
        where = "X" if first_frame in (None, 0) else f"X[{first_frame}]"
        raise ValueError(
            f"The channel names of X differ from those seen in fit: {where} has "
            f"{list(names)!r}, expected {list(fitted_names)!r}."
        )
    return motions


def _warn_feature_names(estimator, fitted_names, names):
    """scikit-learn's warnings when names were seen in fit or now, not both."""
    owner = type(estimator).__name__
    if fitted_names is not None and names is None:
        warnings.warn(
            f"X does not have valid feature names, but {owner} was fitted with "
            "feature names (motions given as DataFrames); the arrays are taken "
            "to hold those channels in that order.",
            UserWarning,
            stacklevel=4,
        )
    elif fitted_names is None and names is not None:
        warnings.warn(
            f"X has feature names, but {owner} was fitted without feature names; "
            "the channels are matched by position.",
            UserWarning,
            stacklevel=4,
        )


def channel_names(estimator, n_channels):
    """The channel names of a fitted estimator, or ``ch0, ch1, ...``.

    The names are those :func:`validate_motions` kept in
    ``feature_names_in_`` (motions given as DataFrames with string columns),
    as ``str``; without them, ``ch0`` to ``ch{n_channels - 1}``.

    Parameters
    ----------
    estimator : estimator
        A fitted estimator.
    n_channels : int
        Number of channels, used when the estimator has no names.

    Returns
    -------
    names : list of str

    Examples
    --------
    >>> from sklearn.base import BaseEstimator
    >>> from skcopula._sequences import channel_names
    >>> channel_names(BaseEstimator(), 3)
    ['ch0', 'ch1', 'ch2']
    """
    names = getattr(estimator, "feature_names_in_", None)
    if names is None:
        return [f"ch{i}" for i in range(n_channels)]
    return [str(c) for c in names]
