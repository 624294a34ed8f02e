"""The recommended recogniser: copula views, ridge votes and class templates.

:class:`CopulaRecognizer` is the model this library recommends for hand
motions when the question is "which model should I use on my recordings?".
It takes raw motions of any length, re-samples them to one length, and
describes every motion by six *views*, each a piece of its copula or of its
marginals (Sklar's theorem splits a distribution into both):

``"dependence"``
    Spearman's rho between every pair of channels, of channels with their
    velocities (first differences) and of every channel with time (its
    trend), over the whole motion (:class:`~skcopula.DependenceFeatures`
    with ``time_channel=True, velocity=True``).
``"lagged"``
    Spearman's rho of every channel now against every channel 10% and 25%
    of the motion later (which channel leads which), with the same-time
    rho of the positions (``DependenceFeatures(lags=(0.1, 0.25))``).
``"autocorrelation"``
    Spearman's rho of every channel and velocity with itself 1, 2, 4, ...
    frames later, up to half the motion (the serial copula: how smooth,
    how periodic, at every octave of time scales). This view sees the
    motions at their own time resolution: re-sampled to the median length
    of the training motions (at least ``n_points``, at most 256 frames),
    not to ``n_points``, so that the fine time scales of long recordings
    are not lost.
``"quantiles"``
    Five quantiles of every channel and of every velocity over the whole
    motion (:func:`skcopula.marginals.marginal_quantiles`).
``"segments"``
    Three quantiles of every channel and velocity in each half and each
    quarter of the motion (where the motion is, phase by phase).
``"increments"``
    Five quantiles of the increments ``x[t + d] - x[t]`` of every channel at
    three time scales, ``d`` of 1/64, 1/16 and 1/4 of the motion (how fast it
    moves, at several scales).

Three experts judge the views, the third only with enough motions. The ridge expert gives every view its own
ridge classifier (one-vs-rest targets, the penalty chosen from ``alphas``
by the closed-form leave-one-out error, :func:`loo_ridge`) and sums their
votes; the template expert compares a motion with one template per class,
the mean of its training motions' features (the paper's eq. 9 carried over
to the views). Both are calibrated on their leave-one-out decisions and
pooled; that part is linear in the features, up to a term common to all
classes (``coef_``, named by ``feature_names_out_``): a weighted sum of
rank correlations and quantiles. The trees expert,
extremely randomised trees on the same feature table (QUANT's settings),
joining with at least 64 training motions, 5 a class, is what grows
with the number of training motions; its out-of-bag votes and the linear part's
leave-one-out decisions weigh the two in the pool (least held-out
log-loss), and ``feature_importances_`` name the rank correlations and
quantiles it rests on.
"""

import warnings
from numbers import Integral, Real

import numpy as np
from scipy.optimize import minimize, minimize_scalar
from scipy.special import log_softmax, softmax
from sklearn import get_config
from sklearn.base import BaseEstimator, ClassifierMixin, TransformerMixin, clone
from sklearn.pipeline import Pipeline
from sklearn.utils.metaestimators import available_if
from sklearn.utils.validation import check_is_fitted

from ._compat import shown
from ._covariance import SharedCovariance, class_locations
from ._memory import check_fits_in_memory
from ._persistence import VersionedPickleMixin
from ._sequences import (
    channel_names,
    check_motions,
    encode_sequence_labels,
    mark_time_major,
    motion_slices,
    validate_motions,
)
from .dependence import _centred_midranks_rows, _chunks, _normalised_gram
from .features import DependenceFeatures
from .marginals import quantile_levels
from .preprocessing import LowPassResampler, low_pass
from .rejection import OpenSetMixin, model_can_reject
from .templates import weighted_templates

__all__ = ["CopulaRecognizer", "loo_ridge", "serial_lags"]

#: The views, in the order of the feature table.
VIEWS = (
    "dependence",
    "lagged",
    "autocorrelation",
    "quantiles",
    "segments",
    "increments",
)
#: The experts that judge the view features, pooled.
EXPERTS = ("ridge", "template", "trees")
#: The default experts: all three (the trees join only with enough motions,
#: :data:`TREES_MIN_PER_CLASS` and :data:`TREES_MIN_MOTIONS`).
DEFAULT_EXPERTS = EXPERTS
#: The trees expert: extremely randomised trees with QUANT's settings (a
#: tenth of the features tried at every split, entropy), bootstrap samples
#: for out-of-bag decisions. ``N_TREES`` trees up to ``TREE_MOTIONS /
#: N_TREES`` training motions, then ``TREE_MOTIONS`` divided by their
#: number, at least ``MIN_TREES``: the fit's cost (trees times motions)
#: stops growing with the motions. With 32 trees instead of 200 PenDigits'
#: default split lost 0.6 points (96.9 against 97.5), its 1/10 protocol
#: 0.6 with 36 (96.6 against 97.2); Libras (180 motions) lost 1.1 and 1.7
#: points with 100 and 50 trees, RacketSports (151) 0 and 0.7.
N_TREES = 200
MIN_TREES = 32
TREE_MOTIONS = 40_000
TREE_MAX_FEATURES = 0.1
#: Training motions the trees expert needs to join the pool beside a linear
#: expert: every class at least ``TREES_MIN_PER_CLASS``, and at least
#: ``TREES_MIN_MOTIONS`` in all. Below (the paper's 1/10 protocol on NATOPS,
#: Epilepsy, RacketSports, UWave: 27 to 44 motions, 5 to 7 a class) their
#: bootstrap trees have about ten nodes, their out-of-bag votes are few, and
#: they moved those sets' rates by 0.1 to 1.6 points at 7 to 10 times the
#: linear experts' cost; from 90 motions (Libras at 1/4 of its motions, 6 a
#: class) on they gain 1.7 to 7 points. Both thresholds were chosen on the
#: development panel's learning curve and 1/10 protocol.
TREES_MIN_PER_CLASS = 5
TREES_MIN_MOTIONS = 64
#: Lags of the "lagged" view, fractions of the motion length.
LAGS = (0.1, 0.25)
#: Longest re-sampled length of the "autocorrelation" view (frames).
SERIAL_MAX_POINTS = 256
#: Time scales of the "increments" view, fractions of the motion length.
INCREMENT_SCALES = (1 / 64, 1 / 16, 1 / 4)
#: Segments (pyramid levels) of the "segments" view.
SEGMENT_LEVELS = (2, 4)
#: Quantiles per channel: whole motion and increments, and per segment.
N_QUANTILES = 5
N_SEGMENT_QUANTILES = 3
#: Default ridge penalties (leave-one-out choice among them).
DEFAULT_ALPHAS = tuple(float(a) for a in np.logspace(-2, 4, 13))
#: Motions per batch when features are computed (bounds the memory).
_BATCH = 256
#: Working memory of one batch (bytes): the features of a batch and the
#: temporaries of its views (of its re-sampled frames, velocities and ranks)
#: are about ``_BATCH_COPIES`` copies of its features and of its re-sampled
#: positions and velocities (measured with tracemalloc); they must fit in
#: ``_BATCH_BYTES``.
_BATCH_BYTES = 16 * 2**20
_BATCH_COPIES = 8


def _batches(n_motions, values_per_motion):
    """Slices of consecutive motions whose working memory fits in one batch.

    At most ``_BATCH`` motions, fewer when ``_BATCH_COPIES`` times their
    ``values_per_motion`` floats (features and re-sampled values) would
    exceed ``_BATCH_BYTES`` (or scikit-learn's ``working_memory``,
    :func:`sklearn.set_config`), at least one. Every motion's features
    depend on that motion alone, so the batches change no value.
    """
    budget = min(_BATCH_BYTES, get_config()["working_memory"] * 2**20)
    per_motion = 8 * _BATCH_COPIES * max(1, values_per_motion)
    return motion_slices(n_motions, per_motion, budget, _BATCH)


def _quantiles(V, n_quantiles):
    """:func:`~skcopula.marginals.marginal_quantiles` of equal-length motions.

    The same linear interpolation between order statistics, from one sort of
    every channel (faster than :func:`numpy.quantile`'s partitions for
    several quantiles at once); shape ``(n, m, n_quantiles)``.
    """
    S = np.sort(V, axis=1)
    position = quantile_levels(n_quantiles) * (V.shape[1] - 1)
    low = np.floor(position).astype(np.intp)
    high = np.minimum(low + 1, V.shape[1] - 1)
    frac = (position - low)[None, :, None]
    q = S[:, low] * (1.0 - frac) + S[:, high] * frac
    return q.transpose(0, 2, 1)


#: Most bytes of a table of motions of different lengths that
#: :class:`_LinearResampling` copies at once (a longer motion is its own
#: table, not copied).
_TABLE_BYTES = 4 * 2**20


class _LinearResampling:
    """Validated motions linearly re-sampled to any length, in one pass each.

    ``resample(n_points)`` gives the values of ``LowPassResampler(n_points,
    cutoff=None, method="linear").transform`` bit for bit (the same grid
    from :func:`numpy.linspace`, the same products and sum) for many motions
    at once rather than one motion at a time: the motions are stacked in
    ``(frames, channels)`` tables (an equal-length batch is one table
    without a copy, motions of different lengths are copied into tables of
    at most ``_TABLE_BYTES``, built once for every length) and every
    re-sampled frame is a pair of rows of its table.
    """

    def __init__(self, motions):
        self.n_motions = len(motions)
        if isinstance(motions, np.ndarray):
            n, T, m = motions.shape
            frames = np.full(n, T, dtype=np.intp)
            self.tables = [(slice(0, n), motions.reshape(n * T, m), frames)]
            return
        frames = np.array([len(x) for x in motions], dtype=np.intp)
        row_bytes = 8 * motions[0].shape[1]
        self.tables = []
        for part in motion_slices(len(motions), row_bytes * frames, _TABLE_BYTES):
            if part.stop == part.start + 1:
                table = motions[part.start]
            else:
                table = np.concatenate(motions[part])
            self.tables.append((part, table, frames[part]))

    def resample(self, n_points):
        if len(self.tables) == 1:
            return self._resample(*self.tables[0][1:], n_points)
        m = self.tables[0][1].shape[1]
        out = np.empty((self.n_motions, n_points, m))
        for part, table, frames in self.tables:
            out[part] = self._resample(table, frames, n_points)
        return out

    @staticmethod
    def _resample(table, frames, n_points):
        grid = np.linspace(0.0, frames - 1.0, n_points, axis=1)  # (n, n_points)
        left = np.minimum(np.floor(grid).astype(np.intp), (frames - 2)[:, None])
        frac = (grid - left)[:, :, np.newaxis]
        left += (np.cumsum(frames) - frames)[:, None]
        out = np.take(table, left, axis=0)
        out *= 1.0 - frac
        right = np.take(table, left + 1, axis=0)
        right *= frac
        out += right
        return out


def _velocity(Z):
    """Positions and first differences, ``(n, T - 1, 2 m)``."""
    return np.concatenate([Z[:, 1:], np.diff(Z, axis=1)], axis=2)


def _increment_frames(n_frames):
    return tuple(max(1, int(np.rint(s * n_frames))) for s in INCREMENT_SCALES)


def _increments(Z):
    """Increments at every scale, cropped to the frames all scales have."""
    steps = _increment_frames(Z.shape[1])
    T = Z.shape[1] - max(steps)
    return np.concatenate([(Z[:, d:] - Z[:, :-d])[:, -T:] for d in steps], axis=2)


def serial_lags(n_frames):
    """Lags of the "autocorrelation" view: 1, 2, 4, ... up to ``n_frames / 2``.

    Parameters
    ----------
    n_frames : int
        Frames of the re-sampled motions (at least 2).

    Returns
    -------
    lags : tuple of int

    Examples
    --------
    >>> from skcopula.recognizer import serial_lags
    >>> serial_lags(64), serial_lags(206)
    ((1, 2, 4, 8, 16, 32), (1, 2, 4, 8, 16, 32, 64))
    """
    return tuple(2**k for k in range(int(np.log2(n_frames / 2.0)) + 1))


def _serial_points(lengths, n_points):
    """Re-sampled length of the "autocorrelation" view, from training lengths."""
    median = int(np.rint(np.median(lengths)))
    return int(np.clip(median, n_points, max(n_points, SERIAL_MAX_POINTS)))


def _velocity_rows(S):
    """Channel-major positions and first differences, ``(n, 2 m, T - 1)``.

    The rows :func:`_velocity` would give after a transpose, built in one
    pass: ``S[:, 1:]`` and ``S[:, 1:] - S[:, :-1]`` (the subtraction of
    :func:`numpy.diff`, so the same values bit for bit).
    """
    St = S.transpose(0, 2, 1)
    n, m, T = St.shape
    rows = np.empty((n, 2 * m, T - 1))
    rows[:, :m] = St[:, :, 1:]
    np.subtract(St[:, :, 1:], St[:, :, :-1], out=rows[:, m:])
    return rows


def _serial_ranks(S, lags, spearman=False):
    """Serial rank correlations of positions and velocities, from one ranking.

    ``S`` are re-sampled motions ``(n, T, m)``; the channels are their
    positions and velocities (:func:`_velocity`) over the last ``T - 1``
    frames, ranked once per channel a cache-sized chunk of motions at a
    time. Returns the features of :func:`_rank_autocorrelation` and, with
    ``spearman``, the Spearman matrices ``(n, 2 m + 1, 2 m + 1)`` of the
    channels and time (the frame index, last) that
    ``DependenceFeatures(time_channel=True, velocity=True)`` computes from the
    same ranks (None otherwise). Every sum is of products of half-integers,
    exact in any order, so either equals its own computation bit for bit.
    """
    n, T, m = S.shape
    frames = T - 1
    out = np.empty((n, 2 * m, len(lags)))
    gram = np.empty((n, 2 * m + 1, 2 * m + 1)) if spearman else None
    time = np.arange(frames) - (frames - 1) / 2  # the time channel's ranks
    for part in _chunks(n, 8 * 2 * m * frames):
        c = _centred_midranks_rows(_velocity_rows(S[part]).reshape(-1, frames))
        if lags:
            block = out[part].reshape(-1, len(lags))
            for j, d in enumerate(lags):  # a dot product per row (matmul's loop)
                block[:, j] = np.matmul(c[:, None, :-d], c[:, d:, None])[:, 0, 0]
            norm = np.einsum("rt,rt->r", c, c)
            block /= np.where(norm > 0, norm, 1.0)[:, None]
            block[norm == 0] = 0.0  # a constant channel
        if spearman:
            c = c.reshape(-1, 2 * m, frames)
            g = gram[part]
            g[:, : 2 * m, : 2 * m] = np.matmul(c, c.transpose(0, 2, 1))
            g[:, : 2 * m, -1] = g[:, -1, : 2 * m] = c @ time
            g[:, -1, -1] = time @ time
    if spearman:
        gram = _normalised_gram(gram, np.einsum("nii->ni", gram))
    return out.transpose(0, 2, 1).reshape(n, -1), gram


def _rank_autocorrelation(S, lags):
    """Serial rank correlation of every channel and velocity at every lag.

    ``S`` are re-sampled motions ``(n, T, m)``; the channels are their
    positions and velocities (:func:`_velocity`) over the last ``T - 1``
    frames. With ``c`` the centred mid-ranks of a channel over the whole
    motion, ``r_d = sum_t c[t] c[t + d] / sum_t c[t]^2`` (the classic rank
    autocorrelation coefficient: one ranking per channel serves every lag,
    in frames); a constant channel has 0. Columns lag by lag, channels
    within (see :func:`_serial_ranks`).
    """
    return _serial_ranks(S, lags)[0]


def _segment_quantiles(V):
    T = V.shape[1]
    out = []
    for level in SEGMENT_LEVELS:
        bounds = np.rint(np.linspace(0.0, T, level + 1)).astype(np.intp)
        for s in range(level):
            seg = V[:, bounds[s] : bounds[s + 1]]
            out.append(_quantiles(seg, N_SEGMENT_QUANTILES).reshape(len(V), -1))
    return np.concatenate(out, axis=1)


def _quantile_names(channels, n_quantiles, tag):
    percents = [f"q{100 * p:g}" for p in quantile_levels(n_quantiles)]
    return [f"{p}[{c}]{tag}" for c in channels for p in percents]


class _CopulaViews(TransformerMixin, BaseEstimator):
    """Validated motions of any lengths -> the feature table of the views.

    Motions are low-pass filtered once when ``cutoff`` is set, then
    re-sampled to ``n_points`` frames (``resampler_``) for every
    view but ``"autocorrelation"``, which sees them re-sampled to
    ``serial_points_`` frames (``serial_resampler_``: the median training
    length, see :func:`_serial_points`), at lags ``serial_lags_``. Fitted
    ``view_slices_`` give each view's columns, ``scale_`` divides the
    quantile columns by their channel's spread in training (dependence
    columns are rank correlations in [-1, 1] and stay as they are).
    """

    def __init__(self, views=VIEWS, n_points=64, cutoff=None):
        self.views = views
        self.n_points = n_points
        self.cutoff = cutoff

    def _raw(self, motions, out):
        """Unscaled features of a batch of motions, view by view, into ``out``."""
        blocks = []
        if self.cutoff is not None:  # one filter for both re-samplings
            motions = low_pass(motions, cutoff=self.cutoff)
        # The re-samplings of resampler_ and serial_resampler_, batched; 64
        # frames may be fewer than the channels.
        resampling = _LinearResampling(motions)
        Z = mark_time_major(resampling.resample(self.resampler_.n_points))
        velocity = serial = None
        # The dependence view (dependence_'s values) from the ranks of the
        # positions and velocities, which at the same length are the ones
        # the serial view ranks: then one ranking serves both.
        spearman = "dependence" in self.views
        shared = spearman and "autocorrelation" in self.views
        shared = shared and self.serial_points_ == self.n_points
        lags = self.serial_lags_ if shared else ()
        for view in self.views:
            if view in ("quantiles", "segments") and velocity is None:
                velocity = _velocity(Z)
            ranked = view == "dependence" or (view == "autocorrelation" and shared)
            if ranked and serial is None:
                serial = _serial_ranks(Z, lags, spearman=spearman)
            if view == "dependence":
                iu = np.triu_indices(serial[1].shape[1], k=1)
                blocks.append(serial[1][:, iu[0], iu[1]])
            elif view == "lagged":
                blocks.append(self.lagged_.transform(Z))
            elif view == "autocorrelation" and shared:
                blocks.append(serial[0])
            elif view == "autocorrelation":
                S = resampling.resample(self.serial_resampler_.n_points)
                blocks.append(_rank_autocorrelation(S, self.serial_lags_))
            elif view == "quantiles":
                q = _quantiles(velocity, N_QUANTILES)
                blocks.append(q.reshape(len(Z), -1))
            elif view == "segments":
                blocks.append(_segment_quantiles(velocity))
            else:
                q = _quantiles(_increments(Z), N_QUANTILES)
                blocks.append(q.reshape(len(Z), -1))
        for block, columns in zip(blocks, self.view_slices_, strict=True):
            out[:, columns] = block

    def _names(self, channels):
        names = []
        velocity = list(channels) + [f"d({c})" for c in channels]
        for view in self.views:
            if view == "dependence":
                names.extend(self.dependence_.get_feature_names_out(channels))
            elif view == "lagged":
                names.extend(self.lagged_.get_feature_names_out(channels))
            elif view == "autocorrelation":
                names.extend(
                    f"rho[{c}->{c}]@lag{lag}/{self.serial_points_}"
                    for lag in self.serial_lags_
                    for c in velocity
                )
            elif view == "quantiles":
                names.extend(_quantile_names(velocity, N_QUANTILES, ""))
            elif view == "segments":
                for level in SEGMENT_LEVELS:
                    for s in range(1, level + 1):
                        names.extend(
                            _quantile_names(
                                velocity, N_SEGMENT_QUANTILES, f"@{level}.{s}"
                            )
                        )
            else:
                steps = [f"{s:g}" for s in INCREMENT_SCALES]
                inc = [f"inc{d}({c})" for d in steps for c in channels]
                names.extend(_quantile_names(inc, N_QUANTILES, ""))
        return np.asarray(names, dtype=object)

    def _layout(self, m):
        """Column slices of the views and the channel groups of quantile columns."""
        self.view_slices_ = []
        self._groups = []
        start = 0
        for view in self.views:
            if view == "dependence":
                width = self.dependence_.n_features_out_
            elif view == "lagged":
                width = self.lagged_.n_features_out_
            elif view == "autocorrelation":
                width = len(self.serial_lags_) * 2 * m
            elif view == "quantiles":
                width = 2 * m * N_QUANTILES
                cols = np.arange(start, start + width).reshape(2 * m, -1)
                self._groups.append(cols)
            elif view == "segments":
                width = sum(SEGMENT_LEVELS) * 2 * m * N_SEGMENT_QUANTILES
                cols = np.arange(start, start + width).reshape(
                    -1, 2 * m, N_SEGMENT_QUANTILES
                )
                self._groups.append(cols.transpose(1, 0, 2).reshape(2 * m, -1))
            else:
                width = len(INCREMENT_SCALES) * m * N_QUANTILES
                cols = np.arange(start, start + width).reshape(-1, N_QUANTILES)
                self._groups.append(cols)
            self.view_slices_.append(slice(start, start + width))
            start += width
        self.n_features_out_ = start

    def _batches(self, n_motions):
        """:func:`_batches` of the features and re-sampled values of a motion."""
        frames = max(self.n_points, getattr(self, "serial_points_", 0))
        values = self.n_features_out_ + frames * 2 * self.n_features_in_
        return _batches(n_motions, values)

    def _unscaled(self, motions):
        motions, _ = check_motions(motions)
        out = np.empty((len(motions), self.n_features_out_))
        for batch in self._batches(len(motions)):
            self._raw(motions[batch], out[batch])
        return out

    def _resampler(self, n_points):
        # The low-pass filter, if any, runs once in _raw for both lengths.
        return LowPassResampler(n_points=n_points, cutoff=None, method="linear")

    def fit_transform(self, motions, y=None):
        m = motions[0].shape[1]
        self.n_features_in_ = m
        self.resampler_ = self._resampler(self.n_points).fit(motions[:1])
        self.serial_points_ = _serial_points([len(x) for x in motions], self.n_points)
        self.serial_lags_ = serial_lags(self.serial_points_)
        self.serial_resampler_ = self._resampler(self.serial_points_).fit(motions[:1])
        # The dependence views read the channel count and check the length.
        first = mark_time_major(self.resampler_.transform(motions[:1]))
        self.dependence_ = DependenceFeatures(time_channel=True, velocity=True)
        self.dependence_.fit(first)
        self.lagged_ = DependenceFeatures(lags=LAGS).fit(first)
        self._layout(m)
        # the feature table, and about 100 bytes of name a feature: refuse early
        check_fits_in_memory(
            self.n_features_out_ * (8 * len(motions) + 100),
            f"the {self.n_features_out_} features of {len(motions)} motions of "
            f"{m} channels",
            "Use fewer channels.",
        )
        self.feature_names_out_ = self._names(channel_names(self, m))
        F = self._unscaled(motions)
        # One spread per channel and view for the quantile columns (so that a
        # channel in millimetres and one in degrees weigh the same); the rank
        # correlations are on one scale already and are left as they are.
        self.scale_ = np.ones(self.n_features_out_)
        for cols in self._groups:
            for row in cols:
                block = F[:, row]
                with np.errstate(over="ignore"):
                    spread = np.sqrt(np.mean((block - block.mean(axis=0)) ** 2))
                if not np.isfinite(spread):  # squares of 1e154 and more overflow
                    peak = np.max(np.abs(block))
                    unit = block / peak
                    spread = peak * np.sqrt(np.mean((unit - unit.mean(axis=0)) ** 2))
                self.scale_[row] = spread if spread > 0 else 1.0
        F /= self.scale_  # in place: the table is the largest array of fit
        return F

    def fit(self, motions, y=None):
        self.fit_transform(motions)
        return self

    def transform(self, motions):
        check_is_fitted(self)
        F = self._unscaled(motions)
        F /= self.scale_
        return F


def loo_ridge(X, Y, alphas):
    """Ridge regression with an intercept, the penalty chosen by leave-one-out.

    The leave-one-out predictions of every penalty come in closed form from
    one eigendecomposition (of the Gram matrix when there are fewer motions
    than features, of the covariance otherwise): with the hat matrix ``H``,
    the prediction of motion ``i`` by a model fitted without it is
    ``y_i - (y_i - (H y)_i) / (1 - H_ii)``. The penalty with the least mean
    squared leave-one-out error is kept (the largest one among equals), as
    :class:`sklearn.linear_model.RidgeCV` does.

    Parameters
    ----------
    X : ndarray of shape (n_samples, n_features)
    Y : ndarray of shape (n_samples, n_targets)
    alphas : sequence of float
        Penalties, all positive.

    Returns
    -------
    alpha : float
        The chosen penalty.
    coef : ndarray of shape (n_features, n_targets)
    intercept : ndarray of shape (n_targets,)
    loo : ndarray of shape (n_samples, n_targets)
        Leave-one-out predictions at the chosen penalty.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.recognizer import loo_ridge
    >>> rng = np.random.default_rng(0)
    >>> X = rng.normal(size=(20, 3))
    >>> Y = X @ np.array([[1.0], [2.0], [0.0]]) + 0.1 * rng.normal(size=(20, 1))
    >>> alpha, coef, intercept, loo = loo_ridge(X, Y, [0.01, 1.0, 100.0])
    >>> alpha, coef.round(1).ravel().tolist()
    (0.01, [1.0, 2.0, -0.0])
    """
    X = np.asarray(X, dtype=np.float64)
    Y = np.asarray(Y, dtype=np.float64)
    n, p = X.shape
    x_mean = X.mean(axis=0)
    y_mean = Y.mean(axis=0)
    Xc = X - x_mean
    Yc = Y - y_mean
    if n <= p:
        s, Q = np.linalg.eigh(Xc @ Xc.T)
        s = np.clip(s, 0.0, None)
        V = None
    else:
        Q, sv, Vt = np.linalg.svd(Xc, full_matrices=False)
        s = sv**2
        V = Vt.T
    QtY = Q.T @ Yc
    Q2 = Q**2
    best = None
    for alpha in sorted(float(a) for a in alphas):
        f = s / (s + alpha)
        fitted = Q @ (f[:, None] * QtY) + y_mean
        # The intercept adds 1/n to every leverage (the columns of Q are
        # orthogonal to the constant for the centred X).
        leverage = Q2 @ f + 1.0 / n
        residual = (Y - fitted) / np.maximum(1.0 - leverage, 1e-12)[:, None]
        error = float(np.mean(residual**2))
        if best is None or error <= best[0]:
            best = (error, alpha, Y - residual)
    _, alpha, loo = best
    if V is None:
        coef = Xc.T @ (Q @ (QtY / (s + alpha)[:, None]))
    else:
        coef = V @ ((np.sqrt(s) / (s + alpha))[:, None] * QtY)
    intercept = y_mean - x_mean @ coef
    return alpha, coef, intercept, loo


def _fit_temperature(decision, y_index):
    """Temperature of the softmax with the least log-loss on held-out decisions."""

    def log_loss(log_t):
        p = log_softmax(decision / np.exp(log_t), axis=1)
        return -np.mean(p[np.arange(len(p)), y_index])

    result = minimize_scalar(log_loss, bounds=(-7.0, 7.0), method="bounded")
    return float(np.exp(result.x))


def _pool_weights(decisions, y_index, held):
    """Weight of every expert's decision: least log-loss of their weighted sum.

    ``decisions`` maps the experts to their held-out decisions of the
    training motions ``(n, n_classes)``; the weights (between ``e^-7`` and
    ``e^7``, fitted on their logarithms) minimise the log-loss of the
    softmax of the weighted sum on the motions ``held`` (those with a
    held-out decision), so that an expert that held out badly, or that says
    what another already says, gets little weight. With fewer than two such
    motions the first expert alone decides.
    """
    names = list(decisions)
    if held.sum() < 2:
        return {name: float(i == 0) for i, name in enumerate(names)}
    parts = [decisions[name][held] for name in names]
    rows = np.arange(int(held.sum())), y_index[held]

    def log_loss(log_w):
        pooled = sum(np.exp(w) * d for w, d in zip(log_w, parts, strict=True))
        return -np.mean(log_softmax(pooled, axis=1)[rows])

    bounds = [(-7.0, 7.0)] * len(names)
    result = minimize(log_loss, np.zeros(len(names)), method="L-BFGS-B", bounds=bounds)
    return {name: float(np.exp(w)) for name, w in zip(names, result.x, strict=True)}


def _n_trees(n_motions):
    """Trees of the trees expert fitted on ``n_motions`` motions."""
    return int(np.clip(TREE_MOTIONS // max(n_motions, 1), MIN_TREES, N_TREES))


def _view_weights(F, view_slices):
    """Mean of the features and a weight per column: views of equal mean square.

    Every view's columns get ``1 / sqrt(n_views * e)``, ``e`` the mean over
    the motions of the squared norm of the view's centred features, so that
    every view weighs the same in a squared distance of weighted features.
    """
    mean = F.mean(axis=0)
    weights = np.ones(F.shape[1])
    for sl in view_slices:
        centred = F[:, sl] - mean[sl]
        norm = np.mean(np.einsum("ij,ij->i", centred, centred))
        weights[sl] = 1.0 / np.sqrt(max(norm, 1e-300) * len(view_slices))
    return mean, weights


def _squared_distances(G, templates):
    """Squared Euclidean distances of the rows of G to every template."""
    d = (
        np.einsum("ij,ij->i", G, G)[:, None]
        - 2.0 * G @ templates.T
        + np.einsum("ij,ij->i", templates, templates)[None, :]
    )
    return np.maximum(d, 0.0)


class _PooledVote(ClassifierMixin, BaseEstimator):
    """Two experts on the view features, pooled: ridge votes and templates.

    ``y`` are class indices ``0 .. K-1``. The ridge expert is one
    leave-one-out ridge per view (targets +1 for the class, -1 for the
    others), its decision the sum of the views'. The template expert is the
    nearest class mean (a template, as in the paper's eq. 9) of the centred
    features, every view weighted so that its mean squared norm is
    ``1 / n_views``. Each expert's decision is divided by a temperature
    fitted on its leave-one-out decisions (the ridge's in closed form, the
    templates' by rebuilding the own-class mean without the motion), and the
    pooled decision is their mean: a log-linear pool, in which an expert that
    held out badly has a large temperature and little say.
    """

    def __init__(
        self,
        view_slices=None,
        alphas=DEFAULT_ALPHAS,
        experts=DEFAULT_EXPERTS,
        random_state=0,
    ):
        self.view_slices = view_slices
        self.alphas = alphas
        self.experts = experts
        self.random_state = random_state

    def _ridge(self, F, Y):
        self.alpha_ = []
        coef = np.zeros((Y.shape[1], F.shape[1]))
        intercept = np.zeros(Y.shape[1])
        loo = np.zeros_like(Y)
        for sl in self.view_slices:
            alpha, w, b, held_out = loo_ridge(F[:, sl], Y, self.alphas)
            self.alpha_.append(alpha)
            coef[:, sl] = w.T
            intercept += b
            loo += held_out
        return coef, intercept, loo

    def _templates(self, F, y):
        self.mean_, self.weights_ = _view_weights(F, self.view_slices)
        G = (F - self.mean_) * self.weights_
        counts = np.bincount(y, minlength=self.n_classes_).astype(np.float64)
        templates = weighted_templates(G, y, self.n_classes_)  # eq. 9
        loo = _squared_distances(G, templates)
        own = counts[y]
        rows = np.arange(len(y))
        # Without motion i its class mean moves away from it: x - m' equals
        # n / (n - 1) (x - m); a class of one motion has no template left.
        with np.errstate(divide="ignore"):
            loo[rows, y] = np.where(
                own > 1, loo[rows, y] * (own / np.maximum(own - 1, 1)) ** 2, np.inf
            )
        return templates, loo

    def fit(self, F, y):
        y = np.asarray(y)
        self.n_classes_ = int(y.max()) + 1
        self.n_features_in_ = F.shape[1]
        Y = -np.ones((len(y), self.n_classes_))
        Y[np.arange(len(y)), y] = 1.0
        # Motions whose class has another motion: the only ones with a
        # meaningful held-out decision.
        held = np.bincount(y, minlength=self.n_classes_)[y] > 1
        self.temperatures_ = {}
        loo_parts = []
        if "ridge" in self.experts:
            self.ridge_coef_, self.ridge_intercept_, loo = self._ridge(F, Y)
            t = _fit_temperature(loo[held], y[held]) if held.sum() >= 2 else 1.0
            self.temperatures_["ridge"] = t
            loo_parts.append(loo / t)
        if "template" in self.experts:
            self.templates_, loo = self._templates(F, y)
            if held.sum() >= 2:
                finite = np.where(np.isfinite(loo[held]), loo[held], np.nan)
                filled = np.where(np.isnan(finite), np.nanmax(finite), finite)
                t = _fit_temperature(-filled, y[held])
            else:  # one motion per class: the typical gap between templates
                gaps = _squared_distances(self.templates_, self.templates_)
                gap = np.median(gaps[np.triu_indices(self.n_classes_, 1)])
                t = float(gap) if gap > 0 else 1.0
            self.temperatures_["template"] = t
            loo_parts.append(-loo / t)
        self.held_out_ = held
        linear = sum(loo_parts) / len(loo_parts) if loo_parts else 0.0
        self.pool_weights_ = {"linear": 1.0} if loo_parts else {}
        counts = np.bincount(y, minlength=self.n_classes_)
        enough = counts.min() >= TREES_MIN_PER_CLASS and len(y) >= TREES_MIN_MOTIONS
        if "trees" in self.experts and (not loo_parts or enough):
            loo_trees = self._trees(F, y)
            parts = {"linear": linear} if loo_parts else {}
            parts["trees"] = loo_trees
            self.pool_weights_ = _pool_weights(parts, y, held)
            linear = self.pool_weights_.get("linear", 0.0) * linear
            linear = linear + self.pool_weights_["trees"] * loo_trees
        self.loo_decision_ = linear
        if held.sum() >= 2:
            self.temperature_ = _fit_temperature(self.loo_decision_[held], y[held])
        else:
            self.temperature_ = 1.0
        self._linear_part()
        return self

    def _trees(self, F, y):
        """Fit the trees expert; its out-of-bag log-probabilities."""
        from sklearn.ensemble import ExtraTreesClassifier

        self.trees_ = ExtraTreesClassifier(
            n_estimators=_n_trees(len(y)),
            max_features=TREE_MAX_FEATURES,
            criterion="entropy",
            bootstrap=True,
            oob_score=True,
            random_state=self.random_state,
            n_jobs=1,
        )
        with warnings.catch_warnings():  # a motion in every bootstrap sample
            warnings.simplefilter("ignore", UserWarning)
            self.trees_.fit(F, y)
        oob = np.nan_to_num(self.trees_.oob_decision_function_, nan=0.0)
        # A motion no tree left out has no held-out vote: uniform.
        oob[oob.sum(axis=1) == 0] = 1.0 / self.n_classes_
        return self._log_votes(oob)

    def _log_votes(self, proba):
        """Log of the trees' vote shares, floored at half a tree's vote."""
        return np.log(np.maximum(proba, 0.5 / len(self.trees_.estimators_)))

    def _linear_part(self):
        """The decision as one linear model, up to a term common to all classes."""
        n_experts = len(self.temperatures_)
        coef = 0.0
        intercept = 0.0
        if "ridge" in self.temperatures_:
            t = self.temperatures_["ridge"]
            coef = coef + self.ridge_coef_ / t
            intercept = intercept + self.ridge_intercept_ / t
        if "template" in self.temperatures_:
            t = self.temperatures_["template"]
            # -|G - c|^2 = -|G|^2 + 2 G.c - |c|^2 with G = (F - mean) * weights
            scaled = self.templates_ * self.weights_
            coef = coef + 2.0 * scaled / t
            intercept = (
                intercept
                - (
                    2.0 * scaled @ self.mean_
                    + np.einsum("ij,ij->i", self.templates_, self.templates_)
                )
                / t
            )
        weight = self.pool_weights_.get("linear", 0.0)
        self.coef_ = weight * coef / max(n_experts, 1)
        self.intercept_ = weight * intercept / max(n_experts, 1)
        if isinstance(self.coef_, float):  # the trees expert alone
            self.coef_ = np.zeros((self.n_classes_, self.n_features_in_))
            self.intercept_ = np.zeros(self.n_classes_)

    def _linear_decision(self, F):
        """The ridge and template experts' pooled decision (before weighting).

        Row by row: every product is an ``einsum`` (a sum over the features
        of one row at a time), not a matrix product, whose rounding depends
        on the number of rows; so a motion's decision is the one it has
        alone, bit for bit, in a batch of any size.
        """
        parts = []
        if "ridge" in self.temperatures_:
            ridge = np.einsum("ij,kj->ik", F, self.ridge_coef_)
            parts.append((ridge + self.ridge_intercept_) / self.temperatures_["ridge"])
        if "template" in self.temperatures_:
            G = (F - self.mean_) * self.weights_
            t = self.templates_
            distances = (
                np.einsum("ij,ij->i", G, G)[:, None]
                - 2.0 * np.einsum("ij,kj->ik", G, t)
                + np.einsum("ij,ij->i", t, t)[None, :]
            )
            distances = np.maximum(distances, 0.0)
            parts.append(-distances / self.temperatures_["template"])
        return sum(parts) / len(parts)

    def decision_function(self, F):
        """Pooled decision; a motion's is the one it has alone, bit for bit.

        The linear part is computed row by row (:meth:`_linear_decision`);
        the trees' votes of a motion do not depend on the rows predicted
        with it either (every tree's leaf values are summed tree by tree,
        row by row).
        """
        F = np.asarray(F)
        decision = 0.0
        weight = self.pool_weights_.get("linear", 0.0)
        if weight:
            decision = weight * self._linear_decision(F)
        if "trees" in self.pool_weights_:
            votes = self._log_votes(self.trees_.predict_proba(F))
            decision = decision + self.pool_weights_["trees"] * votes
        return decision

    def predict(self, F):
        return np.argmax(self.decision_function(F), axis=1)


class CopulaRecognizer(
    VersionedPickleMixin, OpenSetMixin, ClassifierMixin, BaseEstimator
):
    """Recommended hand-motion recogniser: copula views, ridge votes and templates.

    Raw motions of any length go in. Each is re-sampled to ``n_points``
    frames (linear interpolation, after an optional low-pass filter) and
    described by six views (see the module documentation): rank
    correlations of channels, velocities and time (``"dependence"``),
    lead-lag rank correlations (``"lagged"``), rank autocorrelations at
    lags of 1, 2, 4, ... frames (``"autocorrelation"``, on the motions
    re-sampled to their median training length instead, between
    ``n_points`` and 256 frames), marginal quantiles of channels
    and velocities over the whole motion (``"quantiles"``) and per half and
    quarter (``"segments"``), and quantiles of increments at three time
    scales (``"increments"``). Three experts judge the features
    (``"ridge"``, ``"template"``, and ``"trees"`` with at least 64 training
    motions, 5 a class):

    * ``"ridge"``: every view trains a ridge classifier whose penalty is
      chosen among ``alphas`` by its closed-form leave-one-out error
      (:func:`loo_ridge`); the expert's decision is the sum of the views'.
    * ``"template"``: one template per class, the mean of its training
      motions' features (every view weighted to the same mean squared norm),
      and minus the squared distance to it, as the paper's nearest template.
    * ``"trees"``: extremely randomised trees on the whole feature table
      (a tenth of the features tried at every split, entropy, as QUANT;
      bootstrap samples), the logarithm of their vote shares; its capacity
      grows with the number of training motions, where the linear experts
      saturate. 200 trees up to 200 training motions, then 40 000 divided
      by their number (at least 32), so that the fit's cost stops growing
      with the motions. Beside a linear expert it joins only with at least
      64 training motions and 5 in every class (below, the model is the
      linear experts' alone): on the archive's default splits it raised
      the panel mean from 92.6% to 96.0%, at the paper's 1/10 protocol
      only PenDigits has that many (89.8% to 96.6%), and the cost stays
      below a fifth of MiniRocket's (``docs/recognizer.md``).

    Each linear expert's decision is divided by a temperature fitted on its
    own leave-one-out decisions of the training motions, and their mean (a
    log-linear pool) is the linear part: an expert that held out badly gets
    a large temperature and little say, so it leans on the templates with
    two motions per class and on the ridge votes with more. The linear part
    and the trees' votes are then summed with the weights of least log-loss
    on the held-out decisions (the linear part's leave-one-out, the trees'
    out-of-bag votes): ``pool_weights_``.
    The defaults were chosen once on a panel of seven public recording sets
    (``docs/recognizer.md`` gives the evidence); everything that depends on
    the data (penalties, temperatures, the resolution of the
    autocorrelation view) is chosen in ``fit`` from the
    training motions alone.

    Parameters
    ----------
    n_points : int, default=64
        Frames every motion is re-sampled to, at least 5 (the shortest length
        at which every view is defined; the defaults were chosen at 64, and
        few points lose the lagged and segment views' detail). Longer or
        shorter motions are brought to this length by linear interpolation.
    cutoff : float or None, default=None
        Cut-off of the zero-phase low-pass filter applied before
        re-sampling, a fraction of the Nyquist frequency in (0, 1); None
        (the default) filters nothing.
    views : tuple of str, default=("dependence", "lagged", "autocorrelation", \
"quantiles", "segments", "increments")
        The views, distinct names among the six above.
    experts : tuple of str, default=("ridge", "template", "trees")
        The experts pooled, distinct names among ``"ridge"``,
        ``"template"`` and ``"trees"``. Without ``"trees"``, or with fewer
        than 64 training motions or a class of fewer than 5 beside a
        linear expert,
        the decision is one linear model of the features (``coef_``).
    alphas : sequence of float, default=13 values from 1e-2 to 1e4
        Ridge penalties; each view keeps the one with the least
        leave-one-out error.
    reject_rate : float in [0, 1) or None, default=None
        With a number, open-set rejection: the model is wrapped in
        :class:`~skcopula.rejection.OpenSetClassifier` with this
        false-rejection rate, which thresholds :meth:`unknown_distances`
        (minus the decision plus a shared-covariance Mahalanobis distance
        in the feature table) on their closed-form held-out values
        (:meth:`leave_one_out_unknown_distances`), and ``predict`` gives
        ``unknown_label_`` to a rejected motion. The class of a motion that
        is not rejected is that of ``reject_rate=None``. None rejects
        nothing.
    random_state : int, RandomState instance or None, default=0
        Seed of the trees expert's bootstrap samples and random splits
        (ignored without ``"trees"``); the default makes ``fit`` repeatable.

    Attributes
    ----------
    classes_ : ndarray of shape (n_classes,)
        Class labels.
    n_features_in_ : int
        Number of channels.
    feature_names_in_ : ndarray of shape (n_features_in_,)
        Channel names, when ``fit`` was given DataFrames with string columns.
    pipeline_ : Pipeline
        The fitted internal pipeline: ``("views", ...)`` (motions to the
        feature table: its ``resampler_`` and ``serial_resampler_`` are the
        two fitted :class:`~skcopula.LowPassResampler`, ``serial_points_``
        and ``serial_lags_`` the resolution and lags of the autocorrelation
        view) and ``("vote", ...)`` (the pooled experts, decisions by class
        index).
    feature_names_out_ : ndarray of str of shape (n_features_out,)
        Names of the features (``rho[a,b]@1.1``, ``rho[a->b]@lag0.1@1.1``,
        ``q50[d(a)]``, ``q50[a]@4.2``, ``q10[inc0.25(a)]``; see
        :class:`~skcopula.DependenceFeatures` for the rank-correlation
        names; ``rho[a->a]@lag4/206`` is a rank autocorrelation at a lag of
        4 frames of motions re-sampled to 206).
    view_slices_ : list of slice
        Columns of each view in the feature table, in the order of ``views``.
    alpha_ : list of float
        The penalty chosen for each view (empty without the ridge expert).
    temperatures_ : dict
        Temperature of each linear expert (ridge, template), fitted on its
        leave-one-out decisions.
    pool_weights_ : dict
        Weight of the linear part (``"linear"``) and of the trees' log-votes
        (``"trees"``) in the decision, fitted on their held-out decisions.
    coef_ : ndarray of shape (n_classes, n_features_out)
        The linear part of the decision as one linear model of the features,
        its pool weight included: ``features @ coef_.T + intercept_ +
        pool_weights_["trees"] * log(votes)`` (``votes`` the trees' vote
        shares, floored at half a tree's vote) differs from
        ``decision_function`` only by a term that is the same for every
        class; without the trees expert ``coef_`` alone gives the same
        predictions and probabilities. Large entries name the rank
        correlations and quantiles a class rests on.
    intercept_ : ndarray of shape (n_classes,)
    feature_importances_ : ndarray of shape (n_features_out,)
        The trees' impurity-based importance of every feature (named by
        ``feature_names_out_``), when the trees expert is in the pool.
    temperature_ : float
        Softmax temperature of ``predict_proba``, fitted on the pooled
        leave-one-out decisions.
    reject_rate_ : float or None
        The false-rejection rate (``reject_rate``), resolved in ``fit``.
    open_set_ : OpenSetClassifier
        The fitted rejection wrapper, when ``reject_rate`` is a number.
    unknown_label_ : int or str
        Label of a rejected motion, when ``reject_rate`` is a number.

    See Also
    --------
    skcopula.CopulaTemplateClassifier : The paper's method (nearest template).
    skcopula.DependenceFeatures : The rank-correlation features.
    skcopula.rejection.OpenSetClassifier : Open-set rejection of any model.

    Notes
    -----
    With ``reject_rate`` set the model follows the package's open-set
    convention (:class:`skcopula.rejection.OpenSetMixin`): ``score`` is the
    open-set accuracy, ``decision_function`` and ``predict_proba`` are given
    a known class (``predict`` is their argmax wherever it rejects nothing)
    and ``unknown_score`` exists (only then).

    One training motion per class: no motion has a held-out decision, so
    the ridge temperature is 1 (its targets are +-1), the template
    temperature is the median squared distance between templates, and the
    trees do not join (fewer than 5 motions per class).

    The features are computed in batches of at most 256 motions and about
    16 MiB of working memory. ``predict``, ``decision_function``,
    ``predict_proba``, ``unknown_score`` and ``unknown_distances`` run the
    views batch by batch (and the vote on the features of as many motions
    as fit in one batch's working memory, the linear part row by row), so
    their extra memory is about one batch's whatever the number of motions
    (below the input's size from a few hundred motions of 300 x 21 on), and
    the decision of a motion does not depend on the motions predicted with
    it, bit for bit. ``fit`` holds the feature table (``n_motions x
    n_features_out`` floats). ``sample_weight`` is not supported. With two classes
    ``decision_function`` has one column (positive for ``classes_[1]``), as
    in scikit-learn.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.recognizer import CopulaRecognizer
    >>> rng = np.random.default_rng(0)
    >>> def motion(k):
    ...     n = int(rng.integers(60, 100))
    ...     t = np.linspace(0, 1, n)[:, None]
    ...     return np.sin(2 * np.pi * (k + 1) * t + [0, 1, 2]) + 0.1 * rng.normal(size=(n, 3))
    >>> X = [motion(k) for k in (0, 1, 2) for _ in range(4)]
    >>> y = np.repeat(["a", "b", "c"], 4)
    >>> model = CopulaRecognizer().fit(X, y)
    >>> model.predict([motion(1), motion(2)]).tolist()
    ['b', 'c']
    >>> model.predict_proba([motion(0)]).shape
    (1, 3)
    """

    def __init__(
        self,
        *,
        n_points=64,
        cutoff=None,
        views=VIEWS,
        experts=DEFAULT_EXPERTS,
        alphas=DEFAULT_ALPHAS,
        reject_rate=None,
        random_state=0,
    ):
        self.n_points = n_points
        self.cutoff = cutoff
        self.views = views
        self.experts = experts
        self.alphas = alphas
        self.reject_rate = reject_rate
        self.random_state = random_state

    @staticmethod
    def _names(value, allowed, name):
        names = (value,) if isinstance(value, str) else tuple(value)
        if (
            not names
            or len(set(names)) != len(names)
            or any(v not in allowed for v in names)
        ):
            raise ValueError(
                f"{name} must be a non-empty sequence of distinct names from "
                f"{list(allowed)}; got {value!r}."
            )
        return names

    def _check_params(self):
        n = self.n_points
        if not isinstance(n, Integral) or isinstance(n, bool) or n < 5:
            raise ValueError(f"n_points must be an integer >= 5; got {shown(n)!r}.")
        c = self.cutoff
        if c is not None and (
            not isinstance(c, Real) or isinstance(c, bool) or not 0.0 < c < 1.0
        ):
            raise ValueError(
                "cutoff must be None or a fraction of the Nyquist frequency in "
                f"(0, 1); got {shown(c)!r}."
            )
        views = self._names(self.views, VIEWS, "views")
        experts = self._names(self.experts, EXPERTS, "experts")
        try:
            alphas = np.asarray(self.alphas, dtype=np.float64).ravel()
        except (TypeError, ValueError):
            alphas = np.array([])
        if alphas.size == 0 or not np.all(np.isfinite(alphas)) or np.any(alphas <= 0):
            raise ValueError(
                f"alphas must be a non-empty sequence of positive numbers; got "
                f"{self.alphas!r}."
            )
        r = self.reject_rate
        if r is not None and (
            not isinstance(r, Real) or isinstance(r, bool) or not 0.0 <= r < 1.0
        ):
            raise ValueError(
                f"reject_rate must be None or in [0, 1); got {shown(r)!r}."
            )
        rs = self.random_state
        if not (
            rs is None
            or isinstance(rs, np.random.RandomState)
            or (isinstance(rs, Integral) and not isinstance(rs, bool) and rs >= 0)
        ):
            raise ValueError(
                "random_state must be None, a non-negative int or a "
                f"numpy.random.RandomState; got {shown(rs)!r}."
            )
        return views, experts, tuple(alphas.tolist())

    def fit(self, X, y):
        """Fit the views and the pooled experts on training motions.

        Parameters
        ----------
        X : collection of motions
            A 3-D array ``(n_motions, n_frames, n_channels)`` or a list of
            2-D motions (arrays or DataFrames) of any lengths (at least 2
            frames each).
        y : array-like of shape (n_motions,)
            Class labels; at least two classes. A class may have a single
            motion.

        Returns
        -------
        self : CopulaRecognizer
        """
        views, experts, alphas = self._check_params()
        # A refit keeps nothing of the previous one (open_set_, the unknown
        # score's state ...), whatever reject_rate was then.
        for name in [n for n in vars(self) if n.endswith("_") or n == "_unknown_state"]:
            if not name.startswith("__"):
                delattr(self, name)
        self.reject_rate_ = self.reject_rate
        if self.reject_rate_ is not None:
            return self._fit_open_set(X, y)
        motions = validate_motions(self, X, reset=True)
        self.classes_, y_index = encode_sequence_labels(self, y, len(motions))
        copula_views = _CopulaViews(
            views=views, n_points=self.n_points, cutoff=self.cutoff
        )
        F = copula_views.fit_transform(motions)
        vote = _PooledVote(
            view_slices=copula_views.view_slices_,
            alphas=alphas,
            experts=experts,
            random_state=self.random_state,
        )
        vote.fit(F, y_index)
        self.pipeline_ = Pipeline([("views", copula_views), ("vote", vote)])
        self.feature_names_out_ = copula_views._names(
            channel_names(self, self.n_features_in_)
        )
        self.view_slices_ = list(copula_views.view_slices_)
        self.alpha_ = list(getattr(vote, "alpha_", []))
        self.temperatures_ = dict(vote.temperatures_)
        self.pool_weights_ = dict(vote.pool_weights_)
        if hasattr(vote, "trees_"):
            self.feature_importances_ = vote.trees_.feature_importances_
        self.coef_ = vote.coef_
        self.intercept_ = vote.intercept_
        self.temperature_ = vote.temperature_
        return self

    def _fit_open_set(self, X, y):
        from .rejection import OpenSetClassifier

        inner = clone(self).set_params(reject_rate=None)
        self.open_set_ = OpenSetClassifier(inner, reject_rate=self.reject_rate_)
        self.open_set_.fit(X, y)
        fitted = self.open_set_.estimator_
        for name, value in vars(fitted).items():
            if name.endswith("_") and not name.startswith("_"):
                setattr(self, name, value)
        self.reject_rate_ = self.reject_rate
        self.unknown_label_ = self.open_set_.unknown_label_
        return self

    def leave_one_out_distances(self, X, y, sample_weight=None):
        """Held-out score of every training motion to its own class.

        Minus the pooled leave-one-out decision of motion ``i`` for its class,
        from a model fitted on ``(X, y)`` (lower is closer); ``inf`` for the
        motion of a class of one motion, which has no held-out decision.
        :class:`~skcopula.rejection.OpenSetClassifier` sets its thresholds
        on these.

        Parameters
        ----------
        X : collection of motions
            Training motions.
        y : array-like of shape (n_motions,)
            Their labels.
        sample_weight : None
            Not supported; must be None.

        Returns
        -------
        scores : ndarray of shape (n_motions,)
        """
        if sample_weight is not None:
            raise ValueError("CopulaRecognizer does not support sample_weight.")
        model = clone(self).set_params(reject_rate=None).fit(X, y)
        vote = model.pipeline_[-1]
        y_index = np.searchsorted(model.classes_, np.asarray(y))
        scores = -vote.loo_decision_[np.arange(len(y_index)), y_index]
        return np.where(vote.held_out_, scores, np.inf)

    def _batched(self, X, score, width=None):
        """``score(features)`` of the motions of X, a chunk at a time.

        The views run on one batch of motions at a time (:func:`_batches`),
        so no re-sampled copy of the input is held; ``score`` gets the
        features of as many motions as fit in one batch's working memory
        (``_BATCH_BYTES``; the trees' votes cost much less in one call than in
        many), never the feature table of all motions at once.
        """
        check_is_fitted(self, "pipeline_")
        motions = validate_motions(self, X, reset=False)
        views = self.pipeline_["views"]
        out = np.empty((len(motions), width or len(self.classes_)))
        row_bytes = 8 * views.n_features_out_
        for chunk in motion_slices(len(motions), row_bytes, _BATCH_BYTES):
            out[chunk] = score(views.transform(motions[chunk]))
        return out

    def _decision(self, X):
        """Pooled decisions ``(n, n_classes)``, a chunk of motions at a time."""
        check_is_fitted(self, "pipeline_")
        vote = self.pipeline_["vote"]
        return self._batched(X, vote.decision_function)

    def decision_function(self, X):
        """Pooled decision of the experts, one column per class.

        Parameters
        ----------
        X : collection of motions

        Returns
        -------
        scores : ndarray of shape (n_motions, n_classes) or (n_motions,)
            Higher means more likely; with two classes one column, the
            difference of the two classes' decisions, positive for
            ``classes_[1]``.
        """
        scores = self._decision(X)
        return scores[:, 1] - scores[:, 0] if scores.shape[1] == 2 else scores

    def predict(self, X):
        """Class of the largest decision (or ``unknown_label_`` if rejected).

        Parameters
        ----------
        X : collection of motions

        Returns
        -------
        labels : ndarray of shape (n_motions,)
        """
        if hasattr(self, "open_set_"):
            return self.open_set_.predict(X)
        scores = self._decision(X)
        return self.classes_[np.argmax(scores, axis=1)]

    def predict_proba(self, X):
        """Softmax of the pooled decisions at the fitted temperature.

        Parameters
        ----------
        X : collection of motions

        Returns
        -------
        proba : ndarray of shape (n_motions, n_classes)
            Rows sum to 1, columns in the order of ``classes_``.
        """
        return softmax(self._decision(X) / self.temperature_, axis=1)

    def _can_reject(self):
        fitted = hasattr(self, "reject_rate_")
        return (self.reject_rate_ if fitted else self.reject_rate) is not None

    @available_if(model_can_reject)
    def unknown_score(self, X):
        """How unknown every motion is (above 1: rejected); with ``reject_rate``.

        Available only when the model can reject (fitted, or to be fitted,
        with ``reject_rate`` set).

        Parameters
        ----------
        X : collection of motions

        Returns
        -------
        scores : ndarray of shape (n_motions,)
            See :meth:`skcopula.rejection.OpenSetClassifier.unknown_score`.
        """
        check_is_fitted(self, "open_set_")
        return self.open_set_.unknown_score(X)

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        tags.input_tags.two_d_array = False
        tags.input_tags.three_d_array = True
        return tags

    # ------------------------------------------------------------------
    # Unknown-ness (open-set rejection)

    def leave_one_out_unknown_distances(self, X, y, sample_weight=None):
        """Held-out unknown score of every training motion to its own class.

        The score of :meth:`unknown_distances` (lower is closer) of motion
        ``i`` to its class by a model that did not see it: its pooled
        leave-one-out decision and its leave-one-out Mahalanobis distance
        to its class mean, both in closed form; ``inf`` for the motion of a
        class of one motion, which has none.
        :class:`~skcopula.rejection.OpenSetClassifier` sets its thresholds
        on these (rather than on :meth:`leave_one_out_distances`) and
        thresholds :meth:`unknown_distances`. A model already fitted on
        ``(X, y)`` (as the rejection piece's is) keeps what
        :meth:`unknown_distances` needs; otherwise a copy is fitted on them
        here.

        Parameters
        ----------
        X : collection of motions
            Training motions.
        y : array-like of shape (n_motions,)
            Their labels.
        sample_weight : None
            Not supported; must be None.

        Returns
        -------
        scores : ndarray of shape (n_motions,)
        """
        if sample_weight is not None:
            raise ValueError("CopulaRecognizer does not support sample_weight.")
        y = np.asarray(y)
        model, F = self, None
        if hasattr(self, "pipeline_"):
            F = self.pipeline_[:-1].transform(validate_motions(self, X, reset=False))
        if F is None or not self._trained_on(F, y):
            model = clone(self).set_params(reject_rate=None).fit(X, y)
            F = model.pipeline_[:-1].transform(validate_motions(model, X, reset=False))
        return model._fit_unknown(F, y)

    def _trained_on(self, F, y):
        """Whether this model was fitted on the motions of features ``F``, ``y``.

        Their number, the classes and (with the template expert) the class
        templates must agree.
        """
        vote = self.pipeline_[-1]
        if len(y) != vote.loo_decision_.shape[0]:
            return False
        if not np.array_equal(np.unique(y), self.classes_):
            return False
        if not hasattr(vote, "templates_"):
            return True
        y_index = np.searchsorted(self.classes_, y)
        G = (F - vote.mean_) * vote.weights_
        means = weighted_templates(G, y_index, len(vote.templates_))
        return bool(np.allclose(means, vote.templates_, rtol=1e-7, atol=1e-9))

    def _standardised(self, F):
        """Features centred and every view weighted to the same mean square."""
        state = self._unknown_state
        return (F - state["mean"]) * state["weights"]

    def _fit_unknown(self, F, y):
        """Fit the unknown score on the training features; held-out scores."""
        vote = self.pipeline_[-1]
        y_index = np.searchsorted(self.classes_, y)
        n_classes = len(self.classes_)
        mean, weights = _view_weights(F, self.view_slices_)
        self._unknown_state = {"mean": mean, "weights": weights}
        mahalanobis = SharedCovariance(self._standardised(F), y_index)
        rows = np.arange(len(y_index))
        decision = -vote.loo_decision_[rows, y_index]
        decision = np.where(vote.held_out_, decision, np.nan)
        parts = []
        for name, held in (
            ("decision", decision),
            ("mahalanobis", mahalanobis.held_out_),
        ):
            locations, spread, _ = class_locations(held, y_index, n_classes)
            self._unknown_state[name] = (locations, spread)
            parts.append((held - locations[y_index]) / spread)
        self._unknown_state["model"] = mahalanobis.state()
        held_out = parts[0] + parts[1]
        return np.where(np.isfinite(held_out), held_out, np.inf)

    def _has_unknown_state(self):
        return hasattr(self, "_unknown_state")

    @available_if(_has_unknown_state)
    def unknown_distances(self, X):
        """Unknown-ness of every motion to every class; lower is closer.

        The sum of two standardised scores of the motion to class ``k``:
        minus its pooled decision, and its squared Mahalanobis distance to
        the class mean in the feature table (every view weighted to the same
        mean square, one covariance of the within-class residuals shrunk by
        Ledoit-Wolf). Each is shifted by the median of the class's held-out
        training scores and divided by their pooled median absolute
        deviation, so 0 is a typical training motion of the class. Available
        once :meth:`leave_one_out_unknown_distances` has run on the training
        motions of this fitted model, as
        :class:`~skcopula.rejection.OpenSetClassifier` (and ``reject_rate``)
        does in ``fit``; the rejection thresholds the score of a motion's
        recognised class (that of its largest decision).

        Parameters
        ----------
        X : collection of motions

        Returns
        -------
        scores : ndarray of shape (n_motions, n_classes)
        """
        return self._decision_and_unknown(X)[1]

    def _decision_and_unknown(self, X):
        """Pooled decisions and :meth:`unknown_distances`, from one pass of the views.

        Both ``(n_motions, n_classes)``; the decisions are those of
        :meth:`_decision`, bit for bit (row by row). Open-set
        rejection needs the two together.
        """
        check_is_fitted(self, "_unknown_state")
        state = self._unknown_state
        (dl, ds), (ml, ms) = state["decision"], state["mahalanobis"]
        vote = self.pipeline_[-1]
        k = len(self.classes_)

        def score(F):
            # The decisions as _decision computes them (row by row); the
            # distances a chunk at a time (matrix products).
            decision = vote.decision_function(F)
            distances = SharedCovariance.distances_of(
                state["model"], self._standardised(F)
            )
            unknown = (-decision - dl) / ds + (distances - ml) / ms
            return np.hstack([decision, unknown])

        both = self._batched(X, score, width=2 * k)
        return both[:, :k], both[:, k:]
