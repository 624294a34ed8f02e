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

from numbers import Integral, Real

import numpy as np
from sklearn.base import BaseEstimator, TransformerMixin, _fit_context
from sklearn.utils._param_validation import Interval, StrOptions
from sklearn.utils.validation import check_is_fitted

from . import dependence
from ._sequences import motion_lengths, validate_motions
from .marginals import marginal_quantiles, quantile_levels

__all__ = [
    "DependenceFeatures",
    "check_lags",
    "check_measures",
    "check_pyramid",
    "lag_frames",
    "lagged_spearman",
    "pyramid_blocks",
    "split_segments",
    "with_velocity",
]

_SYMBOLS = {"spearman": "rho", "kendall": "tau", "gini": "gamma", "blomqvist": "beta"}


def check_measures(measure):
    """Return ``measure`` as a tuple of registered measure names.

    Parameters
    ----------
    measure : str or sequence of str
        Names in :data:`skcopula.dependence.MEASURES`.

    Returns
    -------
    measures : tuple of str

    Examples
    --------
    >>> from skcopula.features import check_measures
    >>> check_measures("spearman")
    ('spearman',)
    """
    names = (measure,) if isinstance(measure, str) else tuple(measure)
    known = sorted(dependence.MEASURES)
    if len(names) == 0 or len(set(names)) != len(names):
        raise ValueError(
            f"measure must be a name or a non-empty sequence of distinct names "
            f"from {known}; got {measure!r}."
        )
    for name in names:
        if name not in dependence.MEASURES:
            raise ValueError(f"measure must be one of {known}; got {name!r}.")
    return names


def check_pyramid(pyramid):
    """Return the pyramid levels as a tuple of distinct positive integers.

    Parameters
    ----------
    pyramid : sequence of int
        Number of equal segments of every level, e.g. ``(1, 2, 4)``.

    Returns
    -------
    levels : tuple of int

    Examples
    --------
    >>> from skcopula.features import check_pyramid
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

    Parameters
    ----------
    lags : sequence of float
        Lags as fractions of a segment's length, e.g. ``(0.1, 0.25)``.

    Returns
    -------
    lags : tuple of float

    Examples
    --------
    >>> from skcopula.features import check_lags
    >>> check_lags([0.1, 0.25])
    (0.1, 0.25)
    """
    try:
        values = tuple(lags)
    except TypeError:
        values = None
    if (
        not values
        or any(
            not isinstance(v, Real) or isinstance(v, bool) or not 0.0 < v < 1.0
            for v in values
        )
        or len(set(values)) != len(values)
    ):
        raise ValueError(
            "lags must be a non-empty sequence of distinct numbers strictly "
            "between 0 and 1 (fractions of the segment length), e.g. (0.1, 0.25); "
            f"got {lags!r}."
        )
    return tuple(float(v) for v in values)


def lag_frames(lag, n_frames):
    """Frame offset of a lag given as a fraction of a motion of ``n_frames``.

    ``d = max(1, rint(lag * n_frames))``, rounded half to even
    (:func:`numpy.rint`); the lagged pairs are frames ``t`` and ``t + d``
    for ``t < n_frames - d``.

    Parameters
    ----------
    lag : float
        Fraction of the motion length, in (0, 1).
    n_frames : int
        Number of frames of the motion (or segment).

    Returns
    -------
    d : int
        The offset in frames, at least 1.

    Raises
    ------
    ValueError
        If fewer than two frames overlap (``n_frames - d < 2``).

    Examples
    --------
    >>> from skcopula.features import lag_frames
    >>> lag_frames(0.25, 50), lag_frames(0.01, 20)
    (12, 1)
    """
    d = max(1, int(np.rint(lag * n_frames)))
    if n_frames - d < 2:
        raise ValueError(
            f"lag {lag:g} is {d} frames of a motion (or pyramid segment) of "
            f"{n_frames} frames, which leaves {n_frames - d} overlapping frames; "
            "a lagged rank correlation needs at least 2. Use smaller lags, fewer "
            "pyramid levels or more re-sampled points."
        )
    return d


def _lagged_batch(batch, lag):
    n, n_frames, m = batch.shape
    d = lag_frames(lag, n_frames)
    lead = dependence._centred_midranks(batch[:, :-d])
    follow = dependence._centred_midranks(batch[:, d:])
    cov = np.matmul(lead, follow.transpose(0, 2, 1))
    # Sums of squares of centred half-integer mid-ranks: exactly 0 for a
    # constant stretch of a channel, at least 1/2 otherwise.
    var_lead = np.einsum("nit,nit->ni", lead, lead)
    var_follow = np.einsum("nit,nit->ni", follow, follow)
    constant = (var_lead <= 0)[:, :, None] | (var_follow <= 0)[:, None, :]
    scale = np.sqrt(
        np.where(var_lead > 0, var_lead, 1.0)[:, :, None]
        * np.where(var_follow > 0, var_follow, 1.0)[:, None, :]
    )
    out = cov / scale
    out[constant] = 0.0
    np.clip(out, -1.0, 1.0, out=out)
    return out


def lagged_spearman(X, lag):
    """Spearman's rho of every channel now against every channel later.

    Entry ``[i, j]`` is Spearman's rho (mid-ranks) between channel ``i`` at
    frames ``t`` and channel ``j`` at frames ``t + d``, over the ``T - d``
    overlapping frames, with ``d = lag_frames(lag, T)`` (see
    :func:`lag_frames`): a fraction of the length, so that it does not
    change when a motion is re-timed. Positive ``[i, j]`` means that where
    ``i`` is high, ``j`` is high ``d`` frames later (``i`` leads ``j``). The
    matrix is not symmetric and its diagonal is each channel's rank
    autocorrelation. A channel constant on the leading or the lagging frames
    has 0 with every channel.

    Parameters
    ----------
    X : array-like of shape (n_frames, n_channels) or collection of motions
        One motion, or a 3-D array / list of 2-D motions.
    lag : float
        Lag as a fraction of each motion's length, in (0, 1).

    Returns
    -------
    rho : ndarray of shape (n_channels, n_channels) or (n_motions, n_channels, n_channels)

    Raises
    ------
    ValueError
        If a motion is too short for the lag (fewer than two overlapping
        frames).

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.features import lagged_spearman
    >>> t = np.arange(40.0)
    >>> x = np.column_stack([np.sin(t / 3), np.sin((t - 4) / 3)])
    >>> rho = lagged_spearman(x, 0.1)  # 4 frames
    >>> print(round(float(rho[0, 1]), 6), bool(rho[1, 0] < 0.5))
    1.0 True
    """
    lag = check_lags([lag])[0]
    return dependence._apply(X, lambda batch: _lagged_batch(batch, lag))


def _bounds(n_frames, n_segments):
    return np.rint(np.linspace(0.0, n_frames, n_segments + 1)).astype(np.intp)


def split_segments(motions, n_segments):
    """Cut every motion into ``n_segments`` consecutive segments of equal length.

    Segment ``s`` of a motion of ``T`` frames runs from frame
    ``round(s T / L)`` to ``round((s + 1) T / L)`` (exclusive).

    Parameters
    ----------
    motions : ndarray of shape (n_motions, n_frames, n_channels) or list
        Validated motions (see :func:`skcopula._sequences.check_motions`).
    n_segments : int
        Number of segments ``L``.

    Returns
    -------
    segments : list of length n_segments
        Segment ``s`` of every motion, as a 3-D array or a list of 2-D arrays.

    Raises
    ------
    ValueError
        If a motion has fewer than ``2 * n_segments`` frames (a segment needs
        two frames to have a dependence).

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.features import split_segments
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
        b = _bounds(motions.shape[1], n_segments)
        return [motions[:, b[s] : b[s + 1]] for s in range(n_segments)]
    bounds = [_bounds(m.shape[0], n_segments) for m in motions]
    return [
        [m[b[s] : b[s + 1]] for m, b in zip(motions, bounds, strict=True)]
        for s in range(n_segments)
    ]


def with_velocity(motions):
    """Append the first differences of every channel as more channels.

    A motion ``x`` of ``T`` frames becomes ``[x[1:], x[1:] - x[:-1]]`` of
    ``T - 1`` frames and ``2 m`` channels: frame ``t`` holds the positions at
    ``t`` and the velocities that led to them (``np.diff``).

    Parameters
    ----------
    motions : ndarray of shape (n_motions, n_frames, n_channels) or list
        Validated motions (see :func:`skcopula._sequences.check_motions`).

    Returns
    -------
    augmented : ndarray of shape (n_motions, n_frames - 1, 2 * n_channels) or list
        A 3-D array for a 3-D input, a list of 2-D arrays otherwise.

    Raises
    ------
    ValueError
        If a motion has fewer than three frames (two velocities are needed
        for a dependence).

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.features import with_velocity
    >>> X = np.array([[[0.0], [1.0], [3.0]]])
    >>> with_velocity(X)[0].tolist()
    [[1.0, 1.0], [3.0, 2.0]]
    """
    shortest = int(motion_lengths(motions).min())
    if shortest < 3:
        raise ValueError(
            "velocity=True needs motions of at least 3 frames (two first "
            f"differences); the shortest motion has {shortest}."
        )
    if isinstance(motions, np.ndarray):
        return np.concatenate([motions[:, 1:], np.diff(motions, axis=1)], axis=2)
    return [np.column_stack([m[1:], np.diff(m, axis=0)]) for m in motions]


def _with_time(segment):
    """Append the frame index as a last channel to every motion of a segment."""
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
    """Dependence matrices and marginal quantiles of every pyramid segment.

    Parameters
    ----------
    motions : ndarray or list
        Validated motions.
    measures : tuple of str, default=("spearman",)
        Dependence measures.
    pyramid : tuple of int, default=(1,)
        Levels (number of equal segments).
    n_quantiles : int or None, default=None
        Number of marginal quantiles per channel and segment; None computes
        no marginals.
    time_channel : bool, default=False
        Whether the dependence matrices get a last channel, time (the frame
        index), so that they also hold every channel's rank correlation with
        time in the segment: its trend, rising (+1) or falling (-1). Rank
        measures see the same time channel whatever the length or speed.
    velocity : bool, default=False
        Whether the first differences of the channels join them before the
        motion is cut (:func:`with_velocity`): ``2 m`` channels, positions
        first, in the dependence matrices and in the marginals.
    lags : tuple of float or None, default=None
        Lags as fractions of the segment length; for each, the lagged
        Spearman matrix of every segment (:func:`lagged_spearman`, without
        the time channel). None computes none.

    Returns
    -------
    blocks : list of tuple
        ``(kind, measure, level, segment, values)`` with ``kind`` either
        ``"dependence"`` (values of shape ``(n_motions, m, m)``, or ``m + 1``
        with ``time_channel``), ``"lagged"`` (``measure`` is the lag, values
        ``(n_motions, m, m)``, not symmetric; after the dependence blocks of
        their segment) or
        ``"marginal"`` (``measure`` None, values ``(n_motions, m,
        n_quantiles)``, after all the others); ``segment`` counts from 1.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.features import pyramid_blocks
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
            timed = _with_time(segment) if time_channel else segment
            for measure in measures:
                values = dependence.dependence_matrix(timed, measure=measure)
                blocks.append(("dependence", measure, level, s, values))
            for lag in lags or ():
                values = lagged_spearman(segment, lag)
                blocks.append(("lagged", lag, level, s, values))
            if n_quantiles is not None:
                values = marginal_quantiles(segment, n_quantiles)
                marginal.append(("marginal", None, level, s, values))
    return blocks + marginal


class DependenceFeatures(TransformerMixin, BaseEstimator):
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
        (:func:`with_velocity`, named ``d(a)``): the dependence of positions
        and velocities, and the quantiles of the velocities.
    lags : tuple of float or None, default=None
        Lags as fractions (in (0, 1)) of every segment's length. For each
        lag, all ``m * m`` entries of the lagged Spearman matrix of every
        segment (:func:`lagged_spearman`; channel ``a`` now against channel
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
    skcopula.CopulaTemplateClassifier : Nearest template on the same blocks.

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
        return (
            check_measures(self.measure),
            check_pyramid(self.pyramid),
            self.n_quantiles if self.marginals == "quantiles" else None,
            None if self.lags is None else check_lags(self.lags),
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
        measures, pyramid, n_quantiles, lags = self._settings()
        motions = validate_motions(self, X, reset=True)
        if self.velocity:
            motions = with_velocity(motions)
        split_segments(motions, max(pyramid))  # fail early on short motions
        if lags is not None:  # and on motions too short for the largest lag
            for length in np.unique(motion_lengths(motions)):
                for level in pyramid:
                    segment = int(np.diff(_bounds(int(length), level)).min())
                    lag_frames(max(lags), segment)
        m = self.n_features_in_ * (2 if self.velocity else 1)
        md = m + 1 if self.time_channel else m
        per_segment = len(measures) * md * (md - 1) // 2
        if lags is not None:
            per_segment += len(lags) * m * m
        if n_quantiles is not None:
            per_segment += m * n_quantiles
        self.n_features_out_ = per_segment * sum(pyramid)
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
        measures, pyramid, n_quantiles, lags = self._settings()
        motions = validate_motions(self, X, reset=False)
        m = self.n_features_in_ * (2 if self.velocity else 1)
        md = m + (1 if self.time_channel else 0)
        iu = np.triu_indices(md, k=1)
        columns = []
        for kind, _, _, _, values in pyramid_blocks(
            motions,
            measures=measures,
            pyramid=pyramid,
            n_quantiles=n_quantiles,
            time_channel=self.time_channel,
            velocity=self.velocity,
            lags=lags,
        ):
            if kind == "dependence":
                columns.append(values[:, iu[0], iu[1]])
            elif kind == "lagged":
                columns.append(values.reshape(values.shape[0], -1))
            else:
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
        measures, pyramid, n_quantiles, lags = self._settings()
        if input_features is None:
            input_features = getattr(self, "feature_names_in_", None)
        if input_features is None:
            channels = [f"ch{i}" for i in range(self.n_features_in_)]
        else:
            channels = [str(c) for c in input_features]
            if len(channels) != self.n_features_in_:
                raise ValueError(
                    f"input_features has {len(channels)} names, but the transformer "
                    f"was fitted with {self.n_features_in_} channels."
                )
        if self.velocity:
            channels = channels + [f"d({c})" for c in channels]
        dep_channels = channels + (["time"] if self.time_channel else [])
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

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        tags.input_tags.two_d_array = False
        tags.input_tags.three_d_array = True
        return tags
