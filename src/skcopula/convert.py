"""Conversions between skcopula's motions and other libraries' conventions.

skcopula's motions are time-major: a list of ``(T_i, m)`` arrays or a 3-D
array ``(n, T, m)``. These helpers convert to and from

* aeon / sktime ``numpy3D``: channel-major ``(n, m, T)``, or a list of
  ``(m, T_i)`` arrays for unequal lengths;
* tslearn: ``(n, T_max, m)`` padded with NaN at the end;
* hmmlearn: the frames of all motions concatenated ``(sum T_i, m)`` plus
  ``lengths``;
* a pandas long table: one row per frame with columns ``id``, ``time`` and
  one column per channel.
"""

import numpy as np

from ._sequences import check_motions, mark_time_major, motion_lengths

__all__ = [
    "from_aeon",
    "from_hmmlearn",
    "from_long_dataframe",
    "from_tslearn",
    "to_aeon",
    "to_hmmlearn",
    "to_long_dataframe",
    "to_tslearn",
]


def _py(value):
    """A numpy scalar as the Python value, for readable messages."""
    return value.item() if isinstance(value, np.generic) else value


def _motions(X, allow_nan=True):
    return check_motions(X, min_frames=1, allow_nan=allow_nan)[0]


def to_aeon(X):
    """Convert motions to aeon's channel-major collection.

    Parameters
    ----------
    X : collection of motions
        Time-major motions ``(T_i, m)``.

    Returns
    -------
    Xa : ndarray of shape (n_motions, n_channels, n_frames) or list
        A 3-D array when all motions have one length, else a list of
        ``(m, T_i)`` arrays.

    Examples
    --------
    >>> import numpy as np
    >>> to_aeon(np.zeros((2, 5, 3))).shape
    (2, 3, 5)
    >>> [a.shape for a in to_aeon([np.zeros((4, 3)), np.zeros((6, 3))])]
    [(3, 4), (3, 6)]
    """
    motions = _motions(X)
    if isinstance(motions, np.ndarray):
        return np.ascontiguousarray(motions.transpose(0, 2, 1))
    return [np.ascontiguousarray(m.T) for m in motions]


def from_aeon(X):
    """Convert aeon's channel-major collection to time-major motions.

    Parameters
    ----------
    X : ndarray of shape (n, m, T) or list of (m, T_i) arrays
        An aeon / sktime ``numpy3D`` collection or its unequal-length list.

    Returns
    -------
    motions : ndarray of shape (n, T, m) or list of (T_i, m) arrays
        Time-major, and marked so (``mark_time_major``):
        short motions with more channels than frames do not warn.

    Examples
    --------
    >>> import numpy as np
    >>> from_aeon(np.zeros((2, 3, 5))).shape
    (2, 5, 3)
    """
    if isinstance(X, np.ndarray) and X.dtype.kind != "O":
        if X.ndim != 3:
            raise ValueError(
                f"X must be a 3-D aeon collection (n, m, T); got shape {X.shape}."
            )
        return mark_time_major(_motions(X.transpose(0, 2, 1)))
    X = list(X)
    for i, a in enumerate(X):
        if np.ndim(a) != 2:
            raise ValueError(f"X[{i}] must be 2-D (m, T); got shape {np.shape(a)}.")
    return mark_time_major(_motions([np.asarray(a).T for a in X]))


def to_tslearn(X):
    """Convert motions to tslearn's NaN-padded array.

    Parameters
    ----------
    X : collection of motions

    Returns
    -------
    Xt : ndarray of shape (n_motions, max_frames, n_channels)
        Shorter motions padded with NaN at the end.

    Examples
    --------
    >>> import numpy as np
    >>> Xt = to_tslearn([np.ones((2, 1)), np.ones((3, 1))])
    >>> Xt[:, :, 0]
    array([[ 1.,  1., nan],
           [ 1.,  1.,  1.]])
    """
    motions = _motions(X, allow_nan=False)
    if isinstance(motions, np.ndarray):
        return motions.copy()
    lengths = motion_lengths(motions)
    out = np.full((len(motions), lengths.max(), motions[0].shape[1]), np.nan)
    for i, m in enumerate(motions):
        out[i, : m.shape[0]] = m
    return out


def from_tslearn(X):
    """Convert tslearn's NaN-padded array to motions, dropping the padding.

    A frame is padding when every channel is NaN; trailing padding frames are
    dropped.

    Parameters
    ----------
    X : ndarray of shape (n, T_max, m)

    Returns
    -------
    motions : ndarray of shape (n, T, m) or list of (T_i, m) arrays

    Examples
    --------
    >>> import numpy as np
    >>> X = np.array([[[1.0], [2.0], [np.nan]], [[1.0], [2.0], [3.0]]])
    >>> [m.shape for m in from_tslearn(X)]
    [(2, 1), (3, 1)]
    """
    X = np.asarray(X, dtype=float)
    if X.ndim != 3:
        raise ValueError(f"X must be 3-D (n, T_max, m); got shape {X.shape}.")
    motions = []
    for i, m in enumerate(X):
        frames = ~np.isnan(m).all(axis=1)
        n = frames.nonzero()[0].max() + 1 if frames.any() else 0
        if n == 0:
            raise ValueError(f"X[{i}] holds only NaN padding.")
        motions.append(m[:n])
    return _motions(motions)


def to_hmmlearn(X):
    """Convert motions to hmmlearn's concatenated frames and lengths.

    Parameters
    ----------
    X : collection of motions

    Returns
    -------
    frames : ndarray of shape (sum of n_frames, n_channels)
    lengths : ndarray of shape (n_motions,)

    Examples
    --------
    >>> import numpy as np
    >>> frames, lengths = to_hmmlearn([np.zeros((2, 3)), np.ones((4, 3))])
    >>> frames.shape, lengths
    ((6, 3), array([2, 4]))
    """
    motions = _motions(X)
    lengths = motion_lengths(motions)
    return np.concatenate(list(motions)), lengths


def from_hmmlearn(X, lengths):
    """Split hmmlearn's concatenated frames back into motions.

    Parameters
    ----------
    X : ndarray of shape (n_frames_total, m)
    lengths : array-like of int
        Frames of every motion; they must sum to ``len(X)``.

    Returns
    -------
    motions : ndarray of shape (n, T, m) or list of (T_i, m) arrays

    Examples
    --------
    >>> import numpy as np
    >>> [m.shape for m in from_hmmlearn(np.zeros((6, 3)), [2, 4])]
    [(2, 3), (4, 3)]
    """
    X = np.asarray(X, dtype=float)
    lengths = np.asarray(lengths)
    if X.ndim != 2:
        raise ValueError(f"X must be 2-D (n_frames, m); got shape {X.shape}.")
    if lengths.ndim != 1 or lengths.dtype.kind not in "iu" or (lengths < 1).any():
        raise ValueError("lengths must be a 1-D array of positive integers.")
    if lengths.sum() != X.shape[0]:
        raise ValueError(
            f"lengths sum to {lengths.sum()}, but X has {X.shape[0]} frames."
        )
    return _motions(np.split(X, np.cumsum(lengths)[:-1]))


def to_long_dataframe(X, *, channel_names=None, ids=None):
    """Convert motions to a long DataFrame: one row per frame.

    Parameters
    ----------
    X : collection of motions
    channel_names : list of str, default=None
        Channel column names; None uses the DataFrames' columns or
        ``channel_0, channel_1, ...``.
    ids : array-like, default=None
        One id per motion; None numbers them from 0.

    Returns
    -------
    frame : DataFrame
        Columns ``id``, ``time`` (frame index within the motion) and the
        channels.

    Examples
    --------
    >>> import numpy as np
    >>> df = to_long_dataframe([np.zeros((2, 2)), np.ones((1, 2))],
    ...                        channel_names=["a", "b"])
    >>> df.columns.tolist(), df["id"].tolist(), df["time"].tolist()
    (['id', 'time', 'a', 'b'], [0, 0, 1], [0, 1, 0])
    """
    import pandas as pd

    motions, names = check_motions(X, min_frames=1, allow_nan=True)
    m = motions[0].shape[1]
    if channel_names is None:
        channel_names = (
            list(names) if names is not None else [f"channel_{j}" for j in range(m)]
        )
    if len(channel_names) != m:
        raise ValueError(
            f"channel_names has {len(channel_names)} names for {m} channels."
        )
    taken = {"id", "time"}
    seen = set()
    for name in channel_names:
        if name in seen or name in taken:
            raise ValueError(
                f"channel_names names the column {name!r} twice (or as id/time); "
                "every column of the table must have its own name."
            )
        seen.add(name)
    lengths = motion_lengths(motions)
    if ids is None:
        ids = np.arange(len(lengths))
    ids = np.asarray(ids)
    if ids.shape != (len(lengths),):
        raise ValueError(f"ids must hold one id per motion ({len(lengths)}).")
    missing = np.flatnonzero(pd.isna(ids))
    if missing.size:
        raise ValueError(
            f"ids must not be missing: the motions {missing[:5].tolist()} have "
            f"{_py(ids[missing[0]])!r}; from_long_dataframe refuses rows without id."
        )
    repeated = pd.Index(ids).duplicated(keep=False)
    if repeated.any():
        dup = _py(ids[repeated][0])
        where = np.flatnonzero(repeated & (ids == dup)).tolist()
        raise ValueError(
            f"ids must be unique: {dup!r} is given to the motions {where}; their "
            "frames would merge into one motion when the table is read back."
        )
    frames = np.concatenate(list(motions))
    out = pd.DataFrame(frames, columns=list(channel_names))
    out.insert(0, "time", np.concatenate([np.arange(n) for n in lengths]))
    out.insert(0, "id", np.repeat(ids, lengths))
    return out


def _time_keys(times, time_column):
    """The values the frames are sorted by: numbers for a column of text.

    A column of numbers written as text (``"10"``, ``"2"``) is sorted as
    numbers, never as text (which puts 10 before 2); text that is not a
    number raises a ``ValueError`` naming it.
    """
    import pandas as pd

    if times.dtype.kind not in "OSU" and not isinstance(times.dtype, pd.StringDtype):
        return times
    numbers = pd.to_numeric(times.where(times.notna()), errors="coerce")
    bad = numbers.isna() & times.notna()
    if bad.any():
        row = bad.to_numpy().nonzero()[0][0]
        raise ValueError(
            f"the time column {time_column!r} holds {times.iloc[row]!r} (row "
            f"{row}), which is not a number; times written as text are sorted "
            "as numbers. Convert the column (pd.to_numeric, pd.to_datetime) first."
        )
    return numbers


def from_long_dataframe(frame, *, id_column="id", time_column="time"):
    """Convert a long DataFrame (one row per frame) to motions.

    Rows are grouped by ``id_column`` in order of first appearance and sorted
    by ``time_column`` within a motion (a time column of numbers written as
    text is sorted as numbers; text that is not a number is refused); every
    other column is a channel.
    Nothing is dropped or merged silently: a missing id or time, or two rows
    with one id and one time, raise a ``ValueError``.

    Parameters
    ----------
    frame : DataFrame
    id_column, time_column : str, default="id", "time"

    Returns
    -------
    motions : list of DataFrame
        One DataFrame per motion with the channel columns (so channel names
        reach ``feature_names_in_``).
    ids : ndarray
        The id of every motion.

    Raises
    ------
    ValueError
        If a column is missing, there is no channel column, an id or a time
        is missing (NaN / None), or an id has two rows at one time (which is
        what two motions under one id look like).

    Examples
    --------
    >>> import pandas as pd
    >>> df = pd.DataFrame({"id": [7, 7, 8], "time": [1, 0, 0], "a": [2.0, 1.0, 5.0]})
    >>> motions, ids = from_long_dataframe(df)
    >>> motions[0]["a"].tolist(), ids.tolist()
    ([1.0, 2.0], [7, 8])
    """
    for col in (id_column, time_column):
        if col not in frame.columns:
            raise ValueError(
                f"frame has no column {col!r}; it has {list(frame.columns)!r}."
            )
    channels = [c for c in frame.columns if c not in (id_column, time_column)]
    if not channels:
        raise ValueError("frame has no channel column besides id and time.")
    missing_id = np.flatnonzero(frame[id_column].isna().to_numpy())
    if missing_id.size:
        rows = missing_id[:5].tolist()
        raise ValueError(
            f"{missing_id.size} rows have a missing id (rows {rows}"
            f"{', ...' if missing_id.size > 5 else ''}); every frame must "
            f"belong to a motion. Fill or drop them in column {id_column!r}."
        )
    order = _time_keys(frame[time_column], time_column)
    motions, ids = [], []
    for key, part in frame.groupby(id_column, sort=False):
        times = order.loc[part.index]
        n_missing = int(times.isna().sum())
        if n_missing:
            key = _py(key)
            raise ValueError(
                f"{n_missing} row{'s' if n_missing > 1 else ''} of id {key!r} "
                f"{'have' if n_missing > 1 else 'has'} a missing time in column "
                f"{time_column!r}; the order of the frames is unknown."
            )
        repeated = times.duplicated(keep=False)
        if repeated.any():
            t = _py(times[repeated].iloc[0])
            raise ValueError(
                f"id {_py(key)!r} has {int((times == t).sum())} rows at time {t!r}; "
                "a motion has one frame per time. Two motions under one id? "
                "Give them distinct ids."
            )
        part = part.iloc[np.argsort(times.to_numpy(), kind="stable")]
        motions.append(part[channels].reset_index(drop=True))
        ids.append(key)
    return motions, np.asarray(ids)
