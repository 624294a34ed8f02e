"""Tabular features from copula dependence: pyramid levels and marginals.

A temporal pyramid cuts every motion into ``L`` equal segments for each level
``L`` of ``pyramid`` (level 1 is the whole motion, level 2 its halves, level 4
its quarters) and computes one dependence matrix per segment, so that the
order of the phases of a motion (reach, close, hold) is kept, which one
global matrix discards. Marginal quantiles per segment keep what the copula
leaves out (Sklar's theorem). Lagged rank correlations (channel ``i`` now
against channel ``j`` a fixed fraction of the segment later) keep which
channel leads which, which a same-time dependence matrix discards. First
differences (velocities) can join the
positions as channels, so that the copula also holds how positions and
velocities of different channels move together (phase relations: one limb
rising while another one stops). :class:`DependenceFeatures` lays all of it
out as a 2-D feature table for any scikit-learn estimator.
"""

from numbers import Integral

import numpy as np
from sklearn.base import BaseEstimator, TransformerMixin
from sklearn.utils.validation import check_is_fitted

from ._compat import Interval, MotionInputMixin, StrOptions, _fit_context
from ._persistence import VersionedPickleMixin
from ._segments import (
    check_lags,
    check_pyramid,
    check_pyramid_motions,
    pyramid_blocks,
    segment_bounds,
)
from ._sequences import channel_names, motion_lengths, validate_motions
from .dependence import check_measures, lag_frames
from .marginals import quantile_levels

__all__ = ["DependenceFeatures"]

_SYMBOLS = {"spearman": "rho", "kendall": "tau", "gini": "gamma", "blomqvist": "beta"}


class DependenceFeatures(
    VersionedPickleMixin, MotionInputMixin, TransformerMixin, BaseEstimator
):
    """Copula dependence of motions (and their marginals) as tabular features.

    Every motion becomes one row: the upper triangle (without the unit
    diagonal) of its dependence matrix for every measure and every pyramid
    segment, followed, with ``marginals="quantiles"``, by the quantiles of
    every channel in every segment. Any scikit-learn classifier can learn on
    the result (``make_pipeline(DependenceFeatures(), RidgeClassifierCV())``).

    Parameters
    ----------
    measure : str or tuple of str, default="spearman"
        Dependence measure(s), names of :data:`skcopula.dependence.MEASURES`.
    pyramid : tuple of int, default=(1,)
        Temporal pyramid: each entry is a level, the number of equal segments
        the motion is cut into. ``(1,)`` is one matrix per motion (the paper).
    marginals : {None, "quantiles"}, default=None
        Whether to append per-channel marginal quantiles of every segment.
    n_quantiles : int, default=5
        Number of quantiles per channel, at probabilities ``(k + 1/2) / q``.
    time_channel : bool, default=False
        Whether to add time as a last channel of the dependence matrices,
        giving every channel's rank correlation with time in every segment
        (named ``rho[a,time]@L.s``).
    velocity : bool, default=False
        Whether the first differences of every channel join the channels
        (named ``d(a)``): the dependence of positions
        and velocities, and the quantiles of the velocities.
    lags : tuple of float or None, default=None
        Lags as fractions (in (0, 1)) of every segment's length. For each
        lag, all ``m * m`` entries of the lagged Spearman matrix of every
        segment (:func:`skcopula.dependence.lagged_spearman`; channel ``a`` now against channel
        ``b`` ``d`` frames later, ``d = max(1, rint(lag * T))`` for a
        segment of ``T`` frames), named ``rho[a->b]@lag0.1@L.s``. They keep
        which channel leads which, and do not change when a motion is
        re-timed. None (the default) adds none.

    Attributes
    ----------
    n_features_in_ : int
        Number of channels.
    feature_names_in_ : ndarray of shape (n_features_in_,)
        Channel names, when ``fit`` was given DataFrames with string columns.
    n_features_out_ : int
        Number of output columns.

    See Also
    --------
    skcopula.CopulaMatrices : The same dependence blocks as matrix stacks.

    Notes
    -----
    Output column names (``get_feature_names_out``): ``rho[a,b]@L.s`` is
    Spearman's rho between channels ``a`` and ``b`` in segment ``s`` (from 1)
    of level ``L``; Kendall, Gini and Blomqvist use ``tau``, ``gamma``,
    ``beta``. ``rho[a->b]@lag0.1@L.s`` is Spearman's rho between channel
    ``a`` and channel ``b`` a tenth of the segment later (``lags``); per
    segment these follow the same-time entries. ``q50[a]@L.s`` is the 50 % quantile of channel ``a``. Channel
    names are ``feature_names_in_`` or ``ch0, ch1, ...``.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.features import DependenceFeatures
    >>> X = np.random.default_rng(0).normal(size=(4, 20, 3))
    >>> features = DependenceFeatures(pyramid=(1, 2)).fit(X)
    >>> features.transform(X).shape
    (4, 9)
    >>> list(features.get_feature_names_out()[:3])
    ['rho[ch0,ch1]@1.1', 'rho[ch0,ch2]@1.1', 'rho[ch1,ch2]@1.1']
    """

    _parameter_constraints: dict = {
        "measure": [str, tuple, list],
        "pyramid": [tuple, list],
        "marginals": [StrOptions({"quantiles"}), None],
        "n_quantiles": [Interval(Integral, 1, None, closed="left")],
        "time_channel": ["boolean"],
        "velocity": ["boolean"],
        "lags": [tuple, list, None],
    }

    def __init__(
        self,
        measure="spearman",
        *,
        pyramid=(1,),
        marginals=None,
        n_quantiles=5,
        time_channel=False,
        velocity=False,
        lags=None,
    ):
        self.measure = measure
        self.pyramid = pyramid
        self.marginals = marginals
        self.n_quantiles = n_quantiles
        self.time_channel = time_channel
        self.velocity = velocity
        self.lags = lags

    def _settings(self):
        """Resolved parameters; ``fit`` keeps them, so set_params waits for fit."""
        return (
            check_measures(self.measure),
            check_pyramid(self.pyramid),
            self.n_quantiles if self.marginals == "quantiles" else None,
            None if self.lags is None else check_lags(self.lags),
            bool(self.time_channel),
            bool(self.velocity),
        )

    @_fit_context(prefer_skip_nested_validation=True)
    def fit(self, X, y=None):
        """Validate the parameters and record the channels of ``X``.

        Parameters
        ----------
        X : collection of motions
            A 3-D array or a list of 2-D motions (arrays or DataFrames).
        y : None
            Ignored.

        Returns
        -------
        self : DependenceFeatures
        """
        measures, pyramid, n_quantiles, lags, time_channel, velocity = self._settings()
        motions = validate_motions(self, X, reset=True)
        # Fail early on motions too short for the pyramid (or the lags below).
        motions = check_pyramid_motions(motions, pyramid, velocity)
        if lags is not None:
            for length in np.unique(motion_lengths(motions)):
                for level in pyramid:
                    segment = int(np.diff(segment_bounds(int(length), level)).min())
                    lag_frames(max(lags), segment)
        m = self.n_features_in_ * (2 if velocity else 1)
        md = m + 1 if time_channel else m
        per_segment = len(measures) * md * (md - 1) // 2
        if lags is not None:
            per_segment += len(lags) * m * m
        if n_quantiles is not None:
            per_segment += m * n_quantiles
        self.n_features_out_ = per_segment * sum(pyramid)
        self._settings_ = self._settings()
        return self

    def transform(self, X):
        """Dependence (and marginal) features of every motion.

        Parameters
        ----------
        X : collection of motions
            A 3-D array or a list of 2-D motions.

        Returns
        -------
        features : ndarray of shape (n_motions, n_features_out_)
        """
        check_is_fitted(self)
        measures, pyramid, n_quantiles, lags, time_channel, velocity = self._settings_
        motions = validate_motions(self, X, reset=False)
        m = self.n_features_in_ * (2 if velocity else 1)
        md = m + (1 if time_channel else 0)
        iu = np.triu_indices(md, k=1)
        columns = []
        for kind, _, _, _, values in pyramid_blocks(
            motions,
            measures=measures,
            pyramid=pyramid,
            n_quantiles=n_quantiles,
            time_channel=time_channel,
            velocity=velocity,
            lags=lags,
        ):
            if kind == "dependence":  # the upper triangle of a symmetric matrix
                columns.append(values[:, iu[0], iu[1]])
            else:  # lagged matrices (not symmetric) and marginal quantiles
                columns.append(values.reshape(values.shape[0], -1))
        return np.concatenate(columns, axis=1)

    def get_feature_names_out(self, input_features=None):
        """Names of the output columns (see the class Notes).

        Parameters
        ----------
        input_features : array-like of str, default=None
            Channel names; default ``feature_names_in_`` or ``ch0, ch1, ...``.

        Returns
        -------
        names : ndarray of str of shape (n_features_out_,)
        """
        check_is_fitted(self)
        measures, pyramid, n_quantiles, lags, time_channel, velocity = self._settings_
        if input_features is None:
            channels = channel_names(self, self.n_features_in_)
        else:
            channels = [str(c) for c in input_features]
            if len(channels) != self.n_features_in_:
                raise ValueError(
                    f"input_features has {len(channels)} names, but the transformer "
                    f"was fitted with {self.n_features_in_} channels."
                )
        if velocity:
            channels = channels + [f"d({c})" for c in channels]
        dep_channels = channels + (["time"] if time_channel else [])
        iu = np.triu_indices(len(dep_channels), k=1)
        names = []
        marginal = []
        if n_quantiles is not None:
            percents = [f"q{100 * p:g}" for p in quantile_levels(n_quantiles)]
        for level in pyramid:
            for s in range(1, level + 1):
                tag = f"@{level}.{s}"
                for measure in measures:
                    symbol = _SYMBOLS.get(measure, measure)
                    names.extend(
                        f"{symbol}[{dep_channels[a]},{dep_channels[b]}]{tag}"
                        for a, b in zip(*iu, strict=True)
                    )
                for lag in lags or ():
                    names.extend(
                        f"rho[{a}->{b}]@lag{lag:g}{tag}"
                        for a in channels
                        for b in channels
                    )
                if n_quantiles is not None:
                    marginal.extend(
                        f"{p}[{c}]{tag}" for c in channels for p in percents
                    )
        return np.asarray(names + marginal, dtype=object)
