"""The views of the recogniser, one entry each in :data:`VIEW_TABLE`.

A view maps a batch of validated motions to columns of the feature table.
Its entry (a :class:`View`) gives the three things the views transformer
needs of it: ``features(batch)``, the ``(n_motions, width)`` columns of a
:class:`ViewBatch`; ``names(views, channels)``, their names; ``width(views,
m)``, their count for ``m`` channels (known before any feature is computed,
to refuse a table that cannot fit in memory). ``views`` is the fitted
transformer (its ``n_points``, ``serial_points_``, ``serial_lags_``,
``dependence_``, ``lagged_`` and ``copula_image_``). A fourth, optional,
``groups(views, m)`` gives the columns that are divided by their spread
in training, one row of column indices (within the view) per group:
every quantile of a channel shares its channel's spread; a view without
groups (rank correlations, already on one scale) is left as it is.
"""

from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from .._resampling import LinearResampling
from .._segments import segment_bounds, with_velocity
from .._sequences import mark_time_major
from ..marginals import quantile_levels, quantiles_validated, sorted_quantiles
from ..preprocessing import low_pass
from ._serial import _rank_autocorrelation, _serial_ranks

__all__ = ["VIEWS", "VIEW_TABLE", "View", "ViewBatch", "copula_image"]

#: Lags of the "lagged" view, fractions of the motion length.
LAGS = (0.1, 0.25)
#: Time scales of the "increments" view, fractions of the motion length.
INCREMENT_SCALES = (1 / 64, 1 / 16, 1 / 4)
#: Segments (pyramid levels) of the "segments" view.
SEGMENT_LEVELS = (2, 4)
#: Quantiles per channel: whole motion and increments, and per segment.
N_QUANTILES = 5
N_SEGMENT_QUANTILES = 3
#: The "dependence" view's copula image: the empirical copula of every pair
#: among the channels and their velocities at the grid points ``(u, v)`` of
#: these levels (3 x 3 values a pair), ...
IMAGE_LEVELS = (0.25, 0.5, 0.75)
#: ... for motions of at most this many channels (2 m channels and
#: velocities give m (2 m - 1) pairs: 66 pairs, 594 columns, at 6 channels;
#: at 24 channels the image would be 10 152 columns, see
#: ``docs/recognizer.md``).
IMAGE_MAX_CHANNELS = 6


class View(NamedTuple):
    """One view of the recogniser: its features, their names, their count.

    An entry of :data:`VIEW_TABLE`. ``views`` below is the fitted views
    transformer: its ``n_points``, ``n_features_in_`` and fitted
    ``serial_points_``, ``serial_lags_``, ``dependence_``, ``lagged_`` and
    ``copula_image_``.

    Attributes
    ----------
    features : callable
        ``features(batch)``: the view's columns ``(batch.n_motions, width)``
        of one batch of validated motions, a ``ViewBatch`` (its
        ``positions`` at ``n_points`` frames, ``velocity``,
        ``resampled(n_points)``, and ``views``).
    names : callable
        ``names(views, channels)``: the names of the columns, from the
        channel names.
    width : callable
        ``width(views, m)``: the number of columns for ``m`` channels.
    groups : callable or None, default=None
        ``groups(views, m)``: column indices within the view, one row per
        group; every group is divided by its spread in training (the
        quantiles of one channel share its spread). None leaves the columns
        as they are (rank correlations, on one scale already).
    """

    features: Callable
    names: Callable
    width: Callable
    groups: Callable | None = None


class ViewBatch:
    """A batch of validated motions and what several views share, computed once.

    The motions are low-pass filtered once when the transformer has a
    ``cutoff``; :meth:`resampled` re-samples them linearly to any length
    (once per length), :attr:`positions` at ``n_points`` frames,
    :attr:`velocity` their positions and first differences,
    :attr:`sorted_velocity` those sorted along the frames;
    :meth:`shared` keeps any other intermediate result of the batch.
    """

    def __init__(self, motions, views):
        if views.cutoff is not None:  # one filter for every re-sampling
            motions = low_pass(motions, cutoff=views.cutoff)
        self.views = views
        self.n_motions = len(motions)
        self._resampling = LinearResampling(motions)
        self._cache = {}

    def shared(self, key, compute):
        """``compute()``, computed once per batch under ``key``."""
        if key not in self._cache:
            self._cache[key] = compute()
        return self._cache[key]

    def resampled(self, n_points):
        """The motions linearly re-sampled to ``n_points``, ``(n, n_points, m)``."""
        # 64 frames may be fewer than the channels: marked time-major.
        return self.shared(
            ("resampled", n_points),
            lambda: mark_time_major(self._resampling.resample(n_points)),
        )

    @property
    def positions(self):
        """The motions at ``n_points`` frames."""
        return self.resampled(self.views.resampler_.n_points)

    @property
    def velocity(self):
        """Positions and first differences at ``n_points``, ``(n, T - 1, 2 m)``."""
        return self.shared("velocity", lambda: with_velocity(self.positions))

    @property
    def sorted_velocity(self):
        """:attr:`velocity` sorted along the frames (quantiles and copula image)."""
        return self.shared("sorted velocity", lambda: np.sort(self.velocity, axis=1))


def _quantile_names(channels, n_quantiles, tag=""):
    percents = [f"q{100 * p:g}" for p in quantile_levels(n_quantiles)]
    return [f"{p}[{c}]{tag}" for c in channels for p in percents]


def _velocity_names(channels):
    return list(channels) + [f"d({c})" for c in channels]


# ---------------------------------------------------------------------------
# "dependence" and "autocorrelation": one ranking serves both


def _shares_ranks(views):
    """Whether both views rank the same frames (the serial view at n_points)."""
    return (
        "dependence" in views.views
        and "autocorrelation" in views.views
        and views.serial_points_ == views.n_points
    )


def _ranks(batch):
    """The serial ranks of the positions at n_points (see :func:`_serial_ranks`)."""
    views = batch.views
    lags = views.serial_lags_ if _shares_ranks(views) else ()
    spearman = "dependence" in views.views
    return batch.shared(
        "ranks", lambda: _serial_ranks(batch.positions, lags, spearman=spearman)
    )


def _dependence(batch):
    gram = _ranks(batch)[1]
    iu = np.triu_indices(gram.shape[1], k=1)
    rho = gram[:, iu[0], iu[1]]
    if not _has_image(batch.views):
        return rho
    image = copula_image(batch.velocity, sorted_values=batch.sorted_velocity)
    return np.concatenate([rho, image], axis=1)


def _has_image(views):
    """Whether the fitted views hold the copula image (False if fitted before it)."""
    return getattr(views, "copula_image_", False)


def copula_image(V, levels=IMAGE_LEVELS, sorted_values=None):
    """The empirical copula of every pair of channels at a grid of points.

    For channels ``a < b`` of a motion of ``n`` frames, the paper's
    empirical copula (eq. 5; Deheuvels 1979) at ``(i / n, j / n)`` with
    ``i = floor(u n)`` and ``j = floor(v n)`` for every ``u`` and ``v`` in
    ``levels``: the share of frames at or below the ``i``-th smallest value
    of ``a`` and the ``j``-th smallest of ``b``, ties included. A rank-space
    picture of how the two channels move together, coarser than the full
    grid and finer than their Spearman's rho (a functional of it, eq. 8).

    Parameters
    ----------
    V : ndarray of shape (n_motions, n_frames, k)
        Validated motions (here: positions and velocities).
    levels : sequence of float in (0, 1]
        The grid's levels ``u``; ``floor(u n)`` must be at least 1.
    sorted_values : ndarray of shape (n_motions, n_frames, k), default=None
        ``np.sort(V, axis=1)`` when the caller has it already.

    Returns
    -------
    image : ndarray of shape (n_motions, k (k - 1) / 2 * len(levels) ** 2)
        Pair by pair (``a < b`` in row-major order), ``u`` then ``v``.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.recognizer._views import copula_image
    >>> V = np.array([[[1.0, 3.0], [2.0, 1.0], [3.0, 2.0], [4.0, 4.0]]])
    >>> copula_image(V, levels=(0.5,)).tolist()  # frames 2 of 4: x <= 2, y <= 2
    [[0.25]]
    """
    n, T, k = V.shape
    g = len(levels)
    order = np.floor(np.asarray(levels) * T).astype(np.intp)  # i = floor(u n)
    if sorted_values is None:
        sorted_values = np.sort(V, axis=1)
    thresholds = sorted_values[:, order - 1, :, np.newaxis]  # (n, level, channel, 1)
    below = np.ascontiguousarray(V.transpose(0, 2, 1))[:, np.newaxis] <= thresholds
    # Counts of frames: integers, exact in float32 below 2**24 frames whatever
    # the order of the sums (and the cheaper product); rows (level, channel).
    dtype = np.float32 if T < 2**24 else np.float64
    below = below.reshape(n, g * k, T).astype(dtype)
    counts = np.matmul(below, below.transpose(0, 2, 1)).reshape(n, -1)
    # pair (a < b) by pair, u then v: entry (u k + a, v k + b)
    a, b = np.triu_indices(k, k=1)
    u = np.arange(g) * k
    pick = (u[:, None] + a[:, None, None]) * (g * k) + u + b[:, None, None]
    return counts[:, pick.reshape(-1)].astype(np.float64) / T


def _image_width(views, m):
    k = 2 * m
    return k * (k - 1) // 2 * len(IMAGE_LEVELS) ** 2 if _has_image(views) else 0


def _dependence_names(views, channels):
    names = list(views.dependence_.get_feature_names_out(channels))
    if not _has_image(views):
        return names
    series = _velocity_names(channels)
    levels = [f"{u:g}" for u in IMAGE_LEVELS]
    return names + [
        f"C[{series[a]},{series[b]}]@{u},{v}"
        for a in range(len(series))
        for b in range(a + 1, len(series))
        for u in levels
        for v in levels
    ]


def _autocorrelation(batch):
    views = batch.views
    if _shares_ranks(views):
        return _ranks(batch)[0]
    S = batch.resampled(views.serial_resampler_.n_points)
    return _rank_autocorrelation(S, views.serial_lags_)


def _autocorrelation_names(views, channels):
    return [
        f"rho[{c}->{c}]@lag{lag}/{views.serial_points_}"
        for lag in views.serial_lags_
        for c in _velocity_names(channels)
    ]


# ---------------------------------------------------------------------------
# The marginal views: quantiles of positions, velocities and increments


def _segment_quantiles(V):
    out = []
    for level in SEGMENT_LEVELS:
        bounds = segment_bounds(V.shape[1], level)
        for s in range(level):
            seg = V[:, bounds[s] : bounds[s + 1]]
            out.append(
                quantiles_validated(seg, N_SEGMENT_QUANTILES).reshape(len(V), -1)
            )
    return np.concatenate(out, axis=1)


def _segment_names(views, channels):
    return [
        name
        for level in SEGMENT_LEVELS
        for s in range(1, level + 1)
        for name in _quantile_names(
            _velocity_names(channels), N_SEGMENT_QUANTILES, f"@{level}.{s}"
        )
    ]


def _segment_groups(views, m):
    width = sum(SEGMENT_LEVELS) * 2 * m * N_SEGMENT_QUANTILES
    cols = np.arange(width).reshape(-1, 2 * m, N_SEGMENT_QUANTILES)
    return cols.transpose(1, 0, 2).reshape(2 * m, -1)


def _increment_frames(n_frames):
    return tuple(max(1, int(np.rint(s * n_frames))) for s in INCREMENT_SCALES)


def _increments(Z):
    """Increments at every scale, cropped to the frames all scales have."""
    steps = _increment_frames(Z.shape[1])
    T = Z.shape[1] - max(steps)
    return np.concatenate([(Z[:, d:] - Z[:, :-d])[:, -T:] for d in steps], axis=2)


def _increment_names(views, channels):
    steps = [f"{s:g}" for s in INCREMENT_SCALES]
    return _quantile_names(
        [f"inc{d}({c})" for d in steps for c in channels], N_QUANTILES
    )


#: Every view of the recogniser: name -> :class:`View`. One entry adds a
#: view, which ``CopulaRecognizer(views=...)`` then accepts by its name.
VIEW_TABLE = {
    "dependence": View(
        features=_dependence,
        names=_dependence_names,
        width=lambda views, m: (
            views.dependence_.n_features_out_ + _image_width(views, m)
        ),
    ),
    "lagged": View(
        features=lambda batch: batch.views.lagged_.transform(batch.positions),
        names=lambda views, channels: views.lagged_.get_feature_names_out(channels),
        width=lambda views, m: views.lagged_.n_features_out_,
    ),
    "autocorrelation": View(
        features=_autocorrelation,
        names=_autocorrelation_names,
        width=lambda views, m: len(views.serial_lags_) * 2 * m,
    ),
    "quantiles": View(
        features=lambda batch: sorted_quantiles(
            batch.sorted_velocity, N_QUANTILES
        ).reshape(batch.n_motions, -1),
        names=lambda views, channels: _quantile_names(
            _velocity_names(channels), N_QUANTILES
        ),
        width=lambda views, m: 2 * m * N_QUANTILES,
        groups=lambda views, m: np.arange(2 * m * N_QUANTILES).reshape(2 * m, -1),
    ),
    "segments": View(
        features=lambda batch: _segment_quantiles(batch.velocity),
        names=_segment_names,
        width=lambda views, m: sum(SEGMENT_LEVELS) * 2 * m * N_SEGMENT_QUANTILES,
        groups=_segment_groups,
    ),
    "increments": View(
        features=lambda batch: quantiles_validated(
            _increments(batch.positions), N_QUANTILES
        ).reshape(batch.n_motions, -1),
        names=_increment_names,
        width=lambda views, m: len(INCREMENT_SCALES) * m * N_QUANTILES,
        groups=lambda views, m: np.arange(
            len(INCREMENT_SCALES) * m * N_QUANTILES
        ).reshape(-1, N_QUANTILES),
    ),
}
#: The default views, in the order of the feature table.
VIEWS = tuple(VIEW_TABLE)
