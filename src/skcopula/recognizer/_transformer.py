"""Validated motions of any lengths -> the feature table of the views."""

import numpy as np
from sklearn import get_config
from sklearn.base import BaseEstimator, TransformerMixin
from sklearn.utils.validation import check_is_fitted

from .._memory import check_fits_in_memory
from .._sequences import channel_names, check_motions, mark_time_major, motion_slices
from ..features import DependenceFeatures
from ..preprocessing import LowPassResampler
from ._serial import _serial_points, serial_lags
from ._views import IMAGE_MAX_CHANNELS, LAGS, VIEW_TABLE, VIEWS, ViewBatch

#: Most motions per batch when features are computed (``_BATCH_BYTES`` bounds
#: the memory; fewer, larger batches of short motions spend less time in
#: Python per motion).
_BATCH = 512
#: Working memory of one batch (bytes): the features of a batch and the
#: temporaries of its views (of its re-sampled frames, velocities and ranks)
#: are about ``_BATCH_COPIES`` copies of its features and of its re-sampled
#: positions and velocities (measured with tracemalloc); they must fit in
#: ``_BATCH_BYTES``.
_BATCH_BYTES = 16 * 2**20
_BATCH_COPIES = 8


def _budget():
    """Bytes of one batch: ``_BATCH_BYTES``, or less under ``working_memory``."""
    return min(_BATCH_BYTES, get_config()["working_memory"] * 2**20)


def _batches(n_motions, values_per_motion):
    """Slices of consecutive motions whose working memory fits in one batch.

    At most ``_BATCH`` motions, fewer when ``_BATCH_COPIES`` times their
    ``values_per_motion`` floats (features and re-sampled values) would
    exceed ``_BATCH_BYTES`` (or scikit-learn's ``working_memory``,
    :func:`sklearn.set_config`), at least one. Every motion's features
    depend on that motion alone, so the batches change no value.
    """
    per_motion = 8 * _BATCH_COPIES * max(1, values_per_motion)
    return motion_slices(n_motions, per_motion, _budget(), _BATCH)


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
    ``copula_image_`` says whether the ``"dependence"`` view holds the
    copula image (motions of at most ``IMAGE_MAX_CHANNELS`` channels); a
    model fitted before the image existed has no such attribute and keeps
    its features without it.
    """

    def __init__(self, views=VIEWS, n_points=64, cutoff=None):
        self.views = views
        self.n_points = n_points
        self.cutoff = cutoff

    def _raw(self, motions, out):
        """Unscaled features of a batch of motions, view by view, into ``out``."""
        batch = ViewBatch(motions, self)
        for view, columns in zip(self.views, self.view_slices_, strict=True):
            block = np.asarray(VIEW_TABLE[view].features(batch))
            expected = (len(out), columns.stop - columns.start)
            if block.shape != expected:
                raise ValueError(
                    f"view {view!r} gave features of shape {block.shape} for "
                    f"{expected[0]} motions; its width is {expected[1]} columns."
                )
            out[:, columns] = block

    def _names(self, channels):
        names = []
        for view, columns in zip(self.views, self.view_slices_, strict=True):
            named = list(VIEW_TABLE[view].names(self, channels))
            if len(named) != columns.stop - columns.start:
                raise ValueError(
                    f"view {view!r} names {len(named)} columns; its width is "
                    f"{columns.stop - columns.start}."
                )
            names.extend(named)
        return np.asarray(names, dtype=object)

    def _layout(self, m):
        """Column slices of the views and the channel groups of scaled columns."""
        self.view_slices_ = []
        self._groups = []
        start = 0
        for view in self.views:
            entry = VIEW_TABLE[view]
            width = entry.width(self, m)
            if entry.groups is not None:
                self._groups.append(start + entry.groups(self, m))
            self.view_slices_.append(slice(start, start + width))
            start += width
        self.n_features_out_ = start

    def _batches(self, n_motions):
        """:func:`_batches` of the features and re-sampled values of a motion."""
        frames = max(self.n_points, getattr(self, "serial_points_", 0))
        values = self.n_features_out_ + frames * 2 * self.n_features_in_
        return _batches(n_motions, values)

    def _feature_chunks(self, n_motions):
        """Slices of motions whose features fit in one batch's working memory.

        The same budget as :meth:`_batches` (so ``working_memory`` bounds
        the vote's chunks too); every motion's decision depends on that
        motion alone, so the chunks change no value.
        """
        return motion_slices(n_motions, 8 * self.n_features_out_, _budget())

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
        self.copula_image_ = m <= IMAGE_MAX_CHANNELS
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
