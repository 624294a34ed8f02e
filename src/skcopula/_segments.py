"""Segments of motions and the block machinery beyond the paper (private).

A temporal pyramid cuts every motion into ``L`` equal segments for each level
``L`` (level 1 is the whole motion, level 2 its halves ...); every segment
gives one *block*: a dependence matrix per measure, lagged matrices, or
marginal quantiles. Velocities (first differences) can join the channels
before the cut, time (the frame index) can join them inside every segment.

Every function here takes motions already validated by
:func:`skcopula._sequences.check_motions` (a float 3-D array or a list of
2-D arrays): the estimators validate once at their public boundary.
"""

from numbers import Integral

import numpy as np

from . import dependence
from ._sequences import motion_lengths
from .distances import _weights
from .marginals import quantiles_validated

__all__ = [
    "check_lags",
    "check_pyramid",
    "check_pyramid_motions",
    "pyramid_blocks",
    "pyramid_weights",
    "segment_bounds",
    "split_segments",
    "with_time",
    "with_velocity",
]


def check_pyramid(pyramid):
    """Return the pyramid levels as a tuple of distinct positive integers.

    Examples
    --------
    >>> from skcopula._segments import check_pyramid
    >>> check_pyramid([1, 2, 4])
    (1, 2, 4)
    """
    try:
        levels = tuple(pyramid)
    except TypeError:
        levels = None
    if (
        not levels
        or any(
            not isinstance(v, Integral) or isinstance(v, bool) or v < 1 for v in levels
        )
        or len(set(levels)) != len(levels)
    ):
        raise ValueError(
            "pyramid must be a non-empty sequence of distinct integers >= 1 (the "
            f"number of equal segments of each level), e.g. (1, 2, 4); got {pyramid!r}."
        )
    return tuple(int(v) for v in levels)


def check_lags(lags):
    """Return the lags as a tuple of distinct fractions strictly between 0 and 1.

    Examples
    --------
    >>> from skcopula._segments import check_lags
    >>> check_lags([0.1, 0.25])
    (0.1, 0.25)
    """
    try:
        values = tuple(lags)
    except TypeError:
        values = ()
    if not values or len(set(values)) != len(values):
        dependence._check_lag(None, given=lags)  # raises the message for lags
    return tuple(dependence._check_lag(v, given=lags) for v in values)


def check_pyramid_motions(motions, pyramid, velocity):
    """Refuse, at fit, motions too short for the pyramid (and velocities).

    Returns the motions the pyramid cuts: with their velocities if
    ``velocity``.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula._segments import check_pyramid_motions
    >>> check_pyramid_motions(np.zeros((2, 9, 3)), (1, 2), velocity=True).shape
    (2, 8, 6)
    >>> check_pyramid_motions(np.zeros((2, 5, 3)), (1, 4), velocity=False)
    Traceback (most recent call last):
        ...
    ValueError: pyramid level 4 needs motions of at least 8 frames (two per segment); the shortest motion has 5. Use fewer levels or more re-sampled points.
    """
    if velocity:
        motions = with_velocity(motions)
    split_segments(motions, max(pyramid))
    return motions


def segment_bounds(n_frames, n_segments):
    """Frame bounds of ``n_segments`` equal segments: ``round(s T / L)``.

    Examples
    --------
    >>> from skcopula._segments import segment_bounds
    >>> segment_bounds(10, 3).tolist()
    [0, 3, 7, 10]
    """
    return np.rint(np.linspace(0.0, n_frames, n_segments + 1)).astype(np.intp)


def split_segments(motions, n_segments):
    """Cut every motion into ``n_segments`` consecutive segments of equal length.

    Segment ``s`` of a motion of ``T`` frames runs from frame
    ``round(s T / L)`` to ``round((s + 1) T / L)`` (exclusive). A motion of
    fewer than ``2 * n_segments`` frames is refused (a segment needs two
    frames to have a dependence).

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula._segments import split_segments
    >>> [s.shape for s in split_segments(np.zeros((3, 10, 2)), 2)]
    [(3, 5, 2), (3, 5, 2)]
    """
    shortest = int(motion_lengths(motions).min())
    if shortest < 2 * n_segments:
        raise ValueError(
            f"pyramid level {n_segments} needs motions of at least "
            f"{2 * n_segments} frames (two per segment); the shortest motion has "
            f"{shortest}. Use fewer levels or more re-sampled points."
        )
    if isinstance(motions, np.ndarray):
        b = segment_bounds(motions.shape[1], n_segments)
        return [motions[:, b[s] : b[s + 1]] for s in range(n_segments)]
    bounds = [segment_bounds(m.shape[0], n_segments) for m in motions]
    return [
        [m[b[s] : b[s + 1]] for m, b in zip(motions, bounds, strict=True)]
        for s in range(n_segments)
    ]


def with_velocity(motions, *, channel_major=False):
    """Append the first differences of every channel as more channels.

    A motion ``x`` of ``T`` frames becomes ``[x[1:], x[1:] - x[:-1]]`` of
    ``T - 1`` frames and ``2 m`` channels: frame ``t`` holds the positions at
    ``t`` and the velocities that led to them (``np.diff``). Motions of
    fewer than three frames are refused. With ``channel_major`` (a 3-D
    array only) the result is ``(n, 2 m, T - 1)``, built in one pass (the
    rows a ranking of every channel reads), with the same values.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula._segments import with_velocity
    >>> with_velocity(np.array([[[0.0], [1.0], [3.0]]]))[0].tolist()
    [[1.0, 1.0], [3.0, 2.0]]
    >>> with_velocity(np.array([[[0.0], [1.0], [3.0]]]), channel_major=True)[0].tolist()
    [[1.0, 3.0], [1.0, 2.0]]
    """
    shortest = int(motion_lengths(motions).min())
    if shortest < 3:
        raise ValueError(
            "velocity=True needs motions of at least 3 frames (two first "
            f"differences); the shortest motion has {shortest}."
        )
    if channel_major:
        St = np.asarray(motions).transpose(0, 2, 1)
        n, m, T = St.shape
        rows = np.empty((n, 2 * m, T - 1))
        rows[:, :m] = St[:, :, 1:]
        # the subtraction of np.diff, so the same values bit for bit
        np.subtract(St[:, :, 1:], St[:, :, :-1], out=rows[:, m:])
        return rows
    if isinstance(motions, np.ndarray):
        return np.concatenate([motions[:, 1:], np.diff(motions, axis=1)], axis=2)
    return [np.column_stack([m[1:], np.diff(m, axis=0)]) for m in motions]


def with_time(segment):
    """Append the frame index as a last channel to every motion of a segment.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula._segments import with_time
    >>> with_time(np.zeros((1, 3, 1)))[0].tolist()
    [[0.0, 0.0], [0.0, 1.0], [0.0, 2.0]]
    """
    if isinstance(segment, np.ndarray):
        n, T, _ = segment.shape
        time = np.broadcast_to(np.arange(T, dtype=np.float64)[None, :, None], (n, T, 1))
        return np.concatenate([segment, time], axis=2)
    return [
        np.column_stack([m, np.arange(m.shape[0], dtype=np.float64)]) for m in segment
    ]


def pyramid_blocks(
    motions,
    *,
    measures=("spearman",),
    pyramid=(1,),
    n_quantiles=None,
    time_channel=False,
    velocity=False,
    lags=None,
):
    """Dependence matrices, lagged matrices and marginal quantiles per segment.

    Returns a list of ``(kind, measure, level, segment, values)``: per level,
    per segment (from 1), the ``"dependence"`` blocks of every measure
    (``(n, m, m)``, ``m + 1`` with ``time_channel``), then the ``"lagged"``
    blocks (``measure`` is the lag, not symmetric, without the time channel);
    the ``"marginal"`` blocks (``measure`` None, ``(n, m, n_quantiles)``)
    come after all the others, in the same level and segment order.
    ``measures=()`` computes no dependence block.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula._segments import pyramid_blocks
    >>> X = np.random.default_rng(0).normal(size=(2, 8, 3))
    >>> [(b[0], b[2], b[3], b[4].shape) for b in pyramid_blocks(X, pyramid=(1, 2))]
    [('dependence', 1, 1, (2, 3, 3)), ('dependence', 2, 1, (2, 3, 3)), ('dependence', 2, 2, (2, 3, 3))]
    """
    if velocity:
        motions = with_velocity(motions)
    blocks = []
    marginal = []
    for level in pyramid:
        segments = [motions] if level == 1 else split_segments(motions, level)
        for s, segment in enumerate(segments, start=1):
            timed = with_time(segment) if time_channel and measures else segment
            for measure in measures:
                values = dependence._dependence_validated(timed, measure)
                blocks.append(("dependence", measure, level, s, values))
            for lag in lags or ():
                values = dependence._lagged_validated(segment, lag)
                blocks.append(("lagged", lag, level, s, values))
            if n_quantiles is not None:
                values = quantiles_validated(segment, n_quantiles)
                marginal.append(("marginal", None, level, s, values))
    return blocks + marginal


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
    >>> from skcopula import pyramid_weights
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


def map_chunks(func, motions, n_jobs=None):
    """``func(motions)`` computed over chunks of motions by ``n_jobs`` threads.

    ``func`` maps validated motions to an array whose first axis is the
    motion; the chunks' results are concatenated. Threads, not processes:
    the rank engine spends its time in numpy sorts and matrix products that
    release the GIL, and threads copy no motion. None or 1 (or too few
    motions to share, :data:`_MIN_CHUNK` per worker) computes in the calling
    thread, so the default is the serial path itself.
    """
    from joblib import Parallel, delayed, effective_n_jobs

    n = len(motions)
    # effective_n_jobs(None) honours joblib.parallel_config (1 outside it).
    workers = effective_n_jobs(n_jobs)
    workers = min(workers, n // _MIN_CHUNK)
    if workers <= 1:
        return func(motions)
    bounds = np.linspace(0, n, workers + 1).astype(int)
    parts = Parallel(n_jobs=workers, prefer="threads")(
        delayed(func)(motions[a:b])
        for a, b in zip(bounds[:-1], bounds[1:], strict=True)
    )
    return np.concatenate(parts)


#: Least number of motions per worker of :func:`map_chunks`: below it, the
#: cost of starting a thread pool is not recovered.
_MIN_CHUNK = 256
