"""Copula dependence matrices of motions: the rank engine.

Every measure here takes one motion ``(n_frames, n_channels)`` and returns an
``(n_channels, n_channels)`` matrix, or a collection of motions (see the data
contract in :mod:`skcopula._sequences`) and returns ``(n_motions, n_channels,
n_channels)``. Motions of the same length are computed in one batch; a list of
motions of different lengths is grouped by length.

The four measures are the copula measures of concordance the paper names
(Spearman's rho, Kendall's tau, Gini's gamma and Blomqvist's beta), in their
sample versions (Nelsen, 2006, Ch. 5). Conventions shared by every measure:

* ties are the normal case (quantised sensors). Rank-based measures use
  mid-ranks (average ranks), as :func:`scipy.stats.spearmanr`; Kendall's tau
  is tau-b, as :func:`scipy.stats.kendalltau`; Blomqvist's beta leaves out
  the frames that lie on a median;
* a channel that is constant within a motion carries no dependence
  information: its off-diagonal entries are 0 and its diagonal entry is 1;
* the result is symmetric, has a unit diagonal, lies in [-1, 1] and is never
  NaN.

The literal construction of the paper, the empirical copula (eq. 5), its
frequency (eq. 6) and Spearman's rho computed from it (eq. 8), is kept as a
reference implementation (:func:`empirical_copula`, :func:`copula_frequency`,
:func:`spearman_from_copula`). It costs O(n^3) per pair of channels and is
meant for tests and benchmarks, not for use.

References
----------
R. B. Nelsen, *An Introduction to Copulas*, 2nd ed., Springer, 2006.

N. Blomqvist, "On a measure of dependence between two random variables",
*Ann. Math. Statist.* 21(4), 593-600, 1950.
"""

import numpy as np

from ._memory import check_fits_in_memory
from ._ranks import centred_midranks, chunks, clip_correlation, normalised_gram
from ._sequences import check_motions

__all__ = [
    "MEASURES",
    "blomqvist_matrix",
    "check_measures",
    "copula_frequency",
    "dependence_matrix",
    "empirical_copula",
    "gini_matrix",
    "kendall_matrix",
    "lag_frames",
    "lagged_spearman",
    "spearman_from_copula",
    "spearman_from_ranks",
    "spearman_matrix",
]


def _as_batches(X):
    """Validate ``X`` and return ``(single, motions)`` in the internal form."""
    single = isinstance(X, np.ndarray) and X.ndim == 2
    if single:
        X = X[np.newaxis]
    motions, _ = check_motions(X)
    return single, motions


def _by_length(motions):
    """``[(indices, array3d)]``: validated motions grouped by length."""
    if isinstance(motions, np.ndarray):
        return [(np.arange(motions.shape[0]), motions)]
    groups = {}
    for i, motion in enumerate(motions):
        groups.setdefault(motion.shape[0], []).append(i)
    return [
        (np.asarray(idx), np.stack([motions[i] for i in idx]))
        for idx in groups.values()
    ]


def _run_kernel(motions, kernel):
    """Run ``kernel`` (3-D batch -> (n, a, b)) over validated motions."""
    m = motions.shape[2] if isinstance(motions, np.ndarray) else motions[0].shape[1]
    check_fits_in_memory(
        8 * len(motions) * m * m,
        f"the {m} x {m} dependence matrices of {len(motions)} motions",
        "Use fewer channels (or fewer motions at a time).",
    )
    batches = _by_length(motions)
    first = kernel(batches[0][1])
    if len(batches) == 1:
        return first
    out = np.empty((len(motions), *first.shape[1:]))
    out[batches[0][0]] = first
    for idx, batch in batches[1:]:
        out[idx] = kernel(batch)
    return out


def _apply(X, kernel):
    """Validate ``X`` (one motion or a collection), then run ``kernel``."""
    single, motions = _as_batches(X)
    out = _run_kernel(motions, kernel)
    return out[0] if single else out


def spearman_from_ranks(ranks):
    """Spearman matrix from the mid-ranks of the frames of every channel.

    The product of the centred mid-ranks under the constant-channel rule of
    every measure: what :func:`spearman_matrix` computes after ranking,
    for callers that maintain the ranks themselves (a sliding window that
    updates them frame by frame, :class:`skcopula.StreamingRecognizer`).

    Parameters
    ----------
    ranks : array-like of shape (n_frames, n_channels) or (n_motions, n_frames, n_channels)
        Mid-ranks (average ranks of ties) from 1 to ``n_frames`` of every
        channel; half-integers, so that the result is exact to rounding.

    Returns
    -------
    rho : ndarray of shape (n_channels, n_channels) or (n_motions, n_channels, n_channels)

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.dependence import spearman_from_ranks
    >>> spearman_from_ranks(np.array([[1.0, 2.0, 2.0], [2.0, 3.0, 2.0], [3.0, 1.0, 2.0]]))
    array([[ 1. , -0.5,  0. ],
           [-0.5,  1. ,  0. ],
           [ 0. ,  0. ,  1. ]])
    """
    arr = np.asarray(ranks, dtype=np.float64)
    single = arr.ndim == 2
    if single:
        arr = arr[np.newaxis]
    if arr.ndim != 3:
        raise ValueError(
            f"ranks must be 2-D (n_frames, n_channels) or 3-D; got shape {arr.shape}."
        )
    centred = arr.transpose(0, 2, 1) - (arr.shape[1] + 1) / 2.0
    cov = np.matmul(centred, centred.transpose(0, 2, 1))
    out = normalised_gram(cov, np.einsum("nii->ni", cov))
    return out[0] if single else out


def _spearman_batch(batch):
    n, n_frames, m = batch.shape
    cov = np.empty((n, m, m))
    # Small chunks of motions keep the rank temporaries in cache.
    for part in chunks(n, 8 * n_frames * m):
        ranks = centred_midranks(batch[part])
        np.matmul(ranks, ranks.transpose(0, 2, 1), out=cov[part])
    # Sums of products of half-integers: exact, so a constant channel has a
    # variance of exactly 0 and any other one of at least 1/2.
    return normalised_gram(cov, np.einsum("nii->ni", cov))


def spearman_matrix(X):
    r"""Spearman's rho between every pair of channels of each motion.

    The sample version of Spearman's rho with mid-ranks: the Pearson
    correlation of the average ranks :math:`R_k, S_k` of the frames,

    .. math::

        \rho_n = \frac{\sum_k (R_k - \bar R)(S_k - \bar S)}
                      {\sqrt{\sum_k (R_k - \bar R)^2 \sum_k (S_k - \bar S)^2}},

    as :func:`scipy.stats.spearmanr`. Without ties it equals the paper's
    empirical-copula form (eq. 8; Nelsen 2006, Sec. 5.6) and the classic
    :math:`1 - 6 \sum d_k^2 / (n (n^2 - 1))` exactly; with ties it stays in
    [-1, 1], where eq. 8 read literally does not (see
    :func:`spearman_from_copula`).

    Parameters
    ----------
    X : array-like of shape (n_frames, n_channels), or a collection of motions
        One motion, or a 3-D array / list of motions.

    Returns
    -------
    rho : ndarray of shape (n_channels, n_channels) or (n_motions, n_channels, n_channels)
        Symmetric, unit diagonal, in [-1, 1]. A constant channel has zero rho
        with every other channel.

    See Also
    --------
    dependence_matrix : Dispatch on the name of a measure.
    spearman_from_copula : The literal eq. 5-8 construction for one pair.

    References
    ----------
    R. B. Nelsen, *An Introduction to Copulas*, 2nd ed., Springer, 2006,
    Sec. 5.1.2 and 5.6.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.dependence import spearman_matrix
    >>> motion = np.array([[1.0, 2.0, 5.0], [2.0, 4.0, 5.0], [3.0, 1.0, 5.0]])
    >>> spearman_matrix(motion)
    array([[ 1. , -0.5,  0. ],
           [-0.5,  1. ,  0. ],
           [ 0. ,  0. ,  1. ]])
    """
    return _apply(X, _spearman_batch)


def _kendall_batch(batch):
    n, n_frames, m = batch.shape
    # The Gram matrix holds integer counts bounded by the number of pairs of
    # frames; below 2**24 float32 represents every partial sum exactly, so
    # the faster single-precision product loses nothing.
    exact32 = n_frames * (n_frames - 1) // 2 < 2**24
    dtype = np.float32 if exact32 else np.float64
    out = np.empty((n, m, m))
    for part in chunks(n, 2 * np.dtype(dtype).itemsize * n_frames * m):
        values = batch[part]
        k = values.shape[0]
        gram = np.zeros((k, m, m), dtype=dtype)
        later = np.empty((k, n_frames - 1, m), dtype=dtype)
        earlier = np.empty_like(later)
        # Every pair of frames (f, f + lag) once: one vectorised block per lag,
        # sign(x[f + lag] - x[f]) = [x[f + lag] > x[f]] - [x[f + lag] < x[f]].
        for lag in range(1, n_frames):
            a, b = values[:, lag:], values[:, :-lag]
            signs, other = later[:, : n_frames - lag], earlier[:, : n_frames - lag]
            np.greater(a, b, out=signs)
            np.less(a, b, out=other)
            np.subtract(signs, other, out=signs)
            gram += np.matmul(signs.transpose(0, 2, 1), signs)
        gram = gram.astype(np.float64)
        # The diagonal is the number of pairs not tied in each channel, zero
        # only for a constant channel.
        out[part] = normalised_gram(gram, np.einsum("nii->ni", gram))
    return out


def kendall_matrix(X):
    r"""Kendall's tau-b between every pair of channels of each motion.

    For two channels over the :math:`n_0 = T (T - 1) / 2` pairs of frames
    :math:`k < l`, with :math:`P` concordant pairs, :math:`Q` discordant pairs,
    :math:`U` pairs tied in the first channel only and :math:`V` in the second
    only,

    .. math::

        \tau_b = \frac{P - Q}{\sqrt{(P + Q + U)(P + Q + V)}}
               = \frac{\sum_{k<l} s^x_{kl} s^y_{kl}}
                      {\sqrt{\sum_{k<l} (s^x_{kl})^2 \sum_{k<l} (s^y_{kl})^2}},
        \qquad s^x_{kl} = \operatorname{sign}(x_l - x_k),

    as :func:`scipy.stats.kendalltau` (``variant="b"``) and
    ``pandas.DataFrame.corr(method="kendall")``. Without ties it is the sample
    version of Kendall's tau (Nelsen 2006, Sec. 5.1.1). The sums of sign
    products form a Gram matrix, computed for all channel pairs at once with
    one matrix product per lag ``l - k``: O(T^2 m^2) per motion, vectorised
    over the motions of a batch, in exact integer arithmetic.

    Parameters
    ----------
    X : array-like of shape (n_frames, n_channels), or a collection of motions
        One motion, or a 3-D array / list of motions.

    Returns
    -------
    tau : ndarray of shape (n_channels, n_channels) or (n_motions, n_channels, n_channels)
        Symmetric, unit diagonal, in [-1, 1]. A constant channel has zero tau
        with every other channel.

    See Also
    --------
    dependence_matrix : Dispatch on the name of a measure.

    References
    ----------
    R. B. Nelsen, *An Introduction to Copulas*, 2nd ed., Springer, 2006,
    Sec. 5.1.1.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.dependence import kendall_matrix
    >>> motion = np.array([[1.0, 2.0, 5.0], [2.0, 4.0, 5.0], [3.0, 1.0, 5.0]])
    >>> kendall_matrix(motion)
    array([[ 1.        , -0.33333333,  0.        ],
           [-0.33333333,  1.        ,  0.        ],
           [ 0.        ,  0.        ,  1.        ]])
    """
    return _apply(X, _kendall_batch)


def _gini_batch(batch):
    n, n_frames, m = batch.shape
    first, second = np.triu_indices(m, 1)
    norm = float((n_frames * n_frames) // 2)
    out = np.zeros((n, m, m))
    for part in chunks(n, 8 * 3 * n_frames * max(1, first.size)):
        ranks = centred_midranks(batch[part])
        a, b = ranks[:, first], ranks[:, second]
        # With centred ranks, |R + S - T - 1| = |a + b| and |R - S| = |a - b|.
        total = (np.abs(a + b) - np.abs(a - b)).sum(axis=-1)
        view = out[part]
        view[:, first, second] = total / norm
        view[:, second, first] = view[:, first, second]
    return clip_correlation(out)


def gini_matrix(X):
    r"""Gini's gamma (rank association) between every pair of channels.

    The rank-based sample version (Nelsen 2006, pp. 180-182): with the ranks
    :math:`R_k, S_k` of the frames of two channels,

    .. math::

        \gamma_n = \frac{1}{\lfloor T^2 / 2 \rfloor}
                   \sum_{k=1}^{T} \left( |R_k + S_k - T - 1| - |R_k - S_k| \right).

    Ties get mid-ranks. Without ties :math:`\gamma_n` reaches 1 and -1 exactly
    for comonotone and countermonotone channels. With ties it stays in
    [-1, 1]: for the centred ranks :math:`a_k, b_k`, :math:`|a + b| - |a - b|
    = 2 \operatorname{sign}(ab) \min(|a|, |b|)`, and averaging ranks over a
    tie group only lowers :math:`\sum_k |a_k|`; mid-ranks shrink it towards
    0, so two identical channels with ties have a gamma below 1. The diagonal
    is 1 by convention (a channel is comonotone with itself), and a constant
    channel, whose centred mid-ranks are all 0, has zero gamma with every
    other channel. Repeating every frame r times leaves gamma unchanged when
    T is even (the normaliser is then exactly :math:`T^2 / 2`).

    Parameters
    ----------
    X : array-like of shape (n_frames, n_channels), or a collection of motions
        One motion, or a 3-D array / list of motions.

    Returns
    -------
    gamma : ndarray of shape (n_channels, n_channels) or (n_motions, n_channels, n_channels)
        Symmetric, unit diagonal, in [-1, 1].

    See Also
    --------
    dependence_matrix : Dispatch on the name of a measure.

    References
    ----------
    R. B. Nelsen, *An Introduction to Copulas*, 2nd ed., Springer, 2006,
    pp. 180-182.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.dependence import gini_matrix
    >>> motion = np.array([[1.0, 2.0, 5.0], [2.0, 4.0, 5.0], [3.0, 1.0, 5.0]])
    >>> gini_matrix(motion)
    array([[ 1. , -0.5,  0. ],
           [-0.5,  1. ,  0. ],
           [ 0. ,  0. ,  1. ]])
    """
    return _apply(X, _gini_batch)


def _blomqvist_batch(batch):
    n, n_frames, m = batch.shape
    gram = np.empty((n, m, m))
    counted = np.empty((n, m, m))
    for part in chunks(n, 8 * 3 * n_frames * m):
        # The side of the median from mid-ranks, which are strictly increasing
        # in the values and whose median (a multiple of 1/4) is exact, so no
        # rounding of the mean of the two middle values can move a frame.
        ranks = centred_midranks(batch[part])
        side = np.sign(ranks - np.median(ranks, axis=-1, keepdims=True))
        np.matmul(side, side.transpose(0, 2, 1), out=gram[part])
        off = np.abs(side)
        np.matmul(off, off.transpose(0, 2, 1), out=counted[part])
    empty = counted == 0
    out = gram / np.where(empty, 1.0, counted)
    out[empty] = 0.0
    return clip_correlation(out)


def blomqvist_matrix(X):
    r"""Blomqvist's beta (medial correlation) between every pair of channels.

    The population version is :math:`\beta = 4 C(1/2, 1/2) - 1` (Nelsen 2006,
    p. 182). Its sample version is Blomqvist's medial
    correlation: with :math:`\tilde x, \tilde y` the medians of the two
    channels, :math:`n_1` the number of frames in the first or third quadrant
    around :math:`(\tilde x, \tilde y)` and :math:`n_2` the number in the
    second or fourth,

    .. math::

        \beta_n = \frac{n_1 - n_2}{n_1 + n_2}
                = \frac{\sum_k \operatorname{sign}(x_k - \tilde x)
                        \operatorname{sign}(y_k - \tilde y)}
                       {\sum_k |\operatorname{sign}(x_k - \tilde x)
                        \operatorname{sign}(y_k - \tilde y)|}.

    Frames on either median line are left out (Blomqvist's rule for ties
    with the median). Without ties and with an even number of frames it
    equals :math:`4 C_n(1/2, 1/2) - 1` of the empirical copula. A constant
    channel lies on its median everywhere and has zero beta with every other
    channel; so does a pair with no frame off both medians. The diagonal is 1.

    Parameters
    ----------
    X : array-like of shape (n_frames, n_channels), or a collection of motions
        One motion, or a 3-D array / list of motions.

    Returns
    -------
    beta : ndarray of shape (n_channels, n_channels) or (n_motions, n_channels, n_channels)
        Symmetric, unit diagonal, in [-1, 1].

    See Also
    --------
    dependence_matrix : Dispatch on the name of a measure.

    References
    ----------
    R. B. Nelsen, *An Introduction to Copulas*, 2nd ed., Springer, 2006, p. 182.
    N. Blomqvist, "On a measure of dependence between two random variables",
    *Ann. Math. Statist.* 21(4), 593-600, 1950.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.dependence import blomqvist_matrix
    >>> motion = np.array([[1.0, 2.0], [2.0, 4.0], [3.0, 1.0], [4.0, 3.0]])
    >>> blomqvist_matrix(motion)
    array([[1., 0.],
           [0., 1.]])
    """
    return _apply(X, _blomqvist_batch)


MEASURES = {
    "spearman": spearman_matrix,
    "kendall": kendall_matrix,
    "gini": gini_matrix,
    "blomqvist": blomqvist_matrix,
}
"""Registry of dependence measures by name."""

# The batch kernel of every measure (validated 3-D batch -> (n, m, m)), for
# callers that validated the motions already. A new measure is a kernel, a
# public function ``_apply(X, kernel)`` and one entry in each table.
_KERNELS = {
    "spearman": _spearman_batch,
    "kendall": _kendall_batch,
    "gini": _gini_batch,
    "blomqvist": _blomqvist_batch,
}


def check_measures(measure):
    """Return ``measure`` as a tuple of registered measure names.

    Parameters
    ----------
    measure : str or sequence of str
        Names in :data:`MEASURES`.

    Returns
    -------
    measures : tuple of str

    Examples
    --------
    >>> from skcopula.dependence import check_measures
    >>> check_measures("spearman")
    ('spearman',)
    """
    names = (measure,) if isinstance(measure, str) else tuple(measure)
    known = sorted(MEASURES)
    if len(names) == 0 or len(set(names)) != len(names):
        raise ValueError(
            f"measure must be a name or a non-empty sequence of distinct names "
            f"from {known}; got {measure!r}."
        )
    for name in names:
        if not isinstance(name, str) or name not in MEASURES:
            raise ValueError(f"measure must be one of {known}; got {name!r}.")
    return names


def dependence_matrix(X, measure="spearman"):
    """Dependence matrix of one motion or of each motion of a collection.

    Parameters
    ----------
    X : array-like of shape (n_frames, n_channels), or a collection of motions
        One motion, or a 3-D array / list of motions.
    measure : str, default="spearman"
        Name of a measure in :data:`MEASURES`: ``"spearman"``, ``"kendall"``,
        ``"gini"`` or ``"blomqvist"``.

    Returns
    -------
    matrix : ndarray of shape (n_channels, n_channels) or (n_motions, n_channels, n_channels)

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.dependence import dependence_matrix
    >>> dependence_matrix(np.arange(8.0).reshape(4, 2), measure="kendall")
    array([[1., 1.],
           [1., 1.]])
    """
    if not isinstance(measure, str) or measure not in MEASURES:
        raise ValueError(f"measure must be one of {sorted(MEASURES)}; got {measure!r}.")
    return MEASURES[measure](X)


def _dependence_validated(motions, measure):
    """:func:`dependence_matrix` of motions already in the internal form."""
    return _run_kernel(motions, _KERNELS[measure])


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
    >>> from skcopula.dependence import lag_frames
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


def _check_lag(lag, *, given=None):
    """Return ``lag`` as a float strictly between 0 and 1.

    The error names ``given`` (the caller's whole sequence of lags) if set.
    """
    ok = isinstance(lag, int | float | np.number) and not isinstance(lag, bool)
    if not (ok and 0.0 < float(lag) < 1.0):
        raise ValueError(
            "lags must be a non-empty sequence of distinct numbers strictly "
            "between 0 and 1 (fractions of the segment length), e.g. (0.1, 0.25); "
            f"got {lag if given is None else given!r}."
        )
    return float(lag)


def _lagged_batch(batch, lag):
    d = lag_frames(lag, batch.shape[1])
    lead = centred_midranks(batch[:, :-d])
    follow = centred_midranks(batch[:, d:])
    cov = np.matmul(lead, follow.transpose(0, 2, 1))
    var_lead = np.einsum("nit,nit->ni", lead, lead)
    var_follow = np.einsum("nit,nit->ni", follow, follow)
    return normalised_gram(cov, var_lead, var_follow)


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
    >>> from skcopula.dependence import lagged_spearman
    >>> t = np.arange(40.0)
    >>> x = np.column_stack([np.sin(t / 3), np.sin((t - 4) / 3)])
    >>> rho = lagged_spearman(x, 0.1)  # 4 frames
    >>> print(round(float(rho[0, 1]), 6), bool(rho[1, 0] < 0.5))
    1.0 True
    """
    lag = _check_lag(lag)
    return _apply(X, lambda batch: _lagged_batch(batch, lag))


def _lagged_validated(motions, lag):
    """:func:`lagged_spearman` of motions already in the internal form."""
    return _run_kernel(motions, lambda batch: _lagged_batch(batch, lag))


# The literal construction of the paper (Section II.B), for reference.


def _check_pair(x, y):
    """Validate two channels of one motion for the literal construction."""
    pair = []
    for name, v in (("x", x), ("y", y)):
        try:
            arr = np.asarray(v, dtype=np.float64)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{name} must be a 1-D numeric array: {exc}") from exc
        if arr.ndim != 1:
            raise ValueError(f"{name} must be 1-D; got shape {arr.shape}.")
        if arr.shape[0] < 2:
            raise ValueError(
                f"{name} has {arr.shape[0]} value(s); at least 2 are needed."
            )
        if not np.isfinite(arr).all():
            raise ValueError(f"{name} contains NaN or infinity.")
        pair.append(arr)
    if pair[0].shape != pair[1].shape:
        raise ValueError(
            f"x and y must have the same length; got {pair[0].shape[0]} and "
            f"{pair[1].shape[0]}."
        )
    return pair


def empirical_copula(x, y):
    r"""The bivariate empirical copula on its grid, literally (eq. 5).

    .. math::

        C_n\left(\frac{i}{n}, \frac{j}{n}\right) =
        \frac{\#\{k : x_k \le x_{(i)},\ y_k \le y_{(j)}\}}{n},
        \qquad 1 \le i, j \le n,

    with :math:`x_{(i)}` the order statistics (Deheuvels 1979; Nelsen 2006,
    Def. 5.6.1). Every entry is a count over the sample: O(n^3) time and
    O(n^2) memory, on purpose, as the reference the fast engine is tested
    against.

    Parameters
    ----------
    x, y : array-like of shape (n,)
        Two channels of one motion.

    Returns
    -------
    grid : ndarray of shape (n, n)
        ``grid[i - 1, j - 1]`` is :math:`C_n(i/n, j/n)`.

    See Also
    --------
    copula_frequency : Eq. 6.
    spearman_from_copula : Eq. 8.

    Examples
    --------
    >>> from skcopula.dependence import empirical_copula
    >>> empirical_copula([1.0, 2.0, 3.0], [3.0, 1.0, 2.0]) * 3
    array([[0., 0., 1.],
           [1., 1., 2.],
           [1., 2., 3.]])
    """
    x, y = _check_pair(x, y)
    below_x = (x[np.newaxis, :] <= np.sort(x)[:, np.newaxis]).astype(np.float64)
    below_y = (y[np.newaxis, :] <= np.sort(y)[:, np.newaxis]).astype(np.float64)
    return below_x @ below_y.T / x.shape[0]


def copula_frequency(x, y):
    r"""The empirical copula frequency on its grid, literally (eq. 6).

    .. math::

        c_n\left(\frac{i}{n}, \frac{j}{n}\right) =
        \begin{cases} 1/n & \text{if } (x_{(i)}, y_{(j)})
        \text{ is an element of the sample,} \\ 0 & \text{otherwise.}
        \end{cases}

    Without ties its double cumulative sum is the empirical copula (eq. 7).
    O(n^3) time, O(n^2) memory.

    Parameters
    ----------
    x, y : array-like of shape (n,)
        Two channels of one motion.

    Returns
    -------
    frequency : ndarray of shape (n, n)
        ``frequency[i - 1, j - 1]`` is :math:`c_n(i/n, j/n)`.

    Examples
    --------
    >>> from skcopula.dependence import copula_frequency
    >>> copula_frequency([1.0, 2.0, 3.0], [3.0, 1.0, 2.0]) * 3
    array([[0., 0., 1.],
           [1., 0., 0.],
           [0., 1., 0.]])
    """
    x, y = _check_pair(x, y)
    at_x = (x[np.newaxis, :] == np.sort(x)[:, np.newaxis]).astype(np.float64)
    at_y = (y[np.newaxis, :] == np.sort(y)[:, np.newaxis]).astype(np.float64)
    return ((at_x @ at_y.T) > 0) / x.shape[0]


def spearman_from_copula(x, y):
    r"""Spearman's rho from the empirical copula grid, literally (eq. 8).

    .. math::

        \rho = \frac{12}{n^2 - 1} \sum_{i=1}^{n} \sum_{j=1}^{n}
        \left[ C_n\left(\frac{i}{n}, \frac{j}{n}\right)
               - \frac{i}{n} \cdot \frac{j}{n} \right]

    (Nelsen 2006, Sec. 5.6). Without ties this equals :func:`spearman_matrix`
    exactly. With ties it is not a correlation any more and can leave
    [-1, 1]; the engine uses mid-ranks instead. O(n^3) time through
    :func:`empirical_copula`.

    Parameters
    ----------
    x, y : array-like of shape (n,)
        Two channels of one motion.

    Returns
    -------
    rho : float

    Examples
    --------
    >>> from skcopula.dependence import spearman_from_copula
    >>> spearman_from_copula([1.0, 2.0, 3.0], [3.0, 1.0, 2.0])
    -0.5
    """
    grid = empirical_copula(x, y)
    n = grid.shape[0]
    u = np.arange(1, n + 1) / n
    return float(12.0 / (n * n - 1) * (grid - np.outer(u, u)).sum())
