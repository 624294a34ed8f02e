"""Marginal summaries of motions: per-channel quantiles.

By Sklar's theorem a dependence matrix keeps none of the marginal
distributions: a hand that closes fully and one that closes half-way can give
the same copula. The per-channel quantiles of a motion are the simplest
summary of what the copula leaves out; :class:`skcopula.MarginalQuantiles`
and :class:`skcopula.features.DependenceFeatures` use them beside the
dependence matrices.
"""

from numbers import Integral

import numpy as np

from ._sequences import check_motions

__all__ = ["marginal_quantiles", "quantile_levels"]


def quantile_levels(n_quantiles):
    """Probabilities ``(k + 1/2) / n_quantiles`` of the marginal quantiles.

    Parameters
    ----------
    n_quantiles : int
        Number of quantiles per channel, at least 1.

    Returns
    -------
    levels : ndarray of shape (n_quantiles,)

    Examples
    --------
    >>> from skcopula.marginals import quantile_levels
    >>> quantile_levels(4)
    array([0.125, 0.375, 0.625, 0.875])
    """
    if (
        not isinstance(n_quantiles, Integral)
        or isinstance(n_quantiles, bool)
        or n_quantiles < 1
    ):
        raise ValueError(f"n_quantiles must be an integer >= 1; got {n_quantiles!r}.")
    return (np.arange(n_quantiles) + 0.5) / n_quantiles


def marginal_quantiles(X, n_quantiles=5):
    """Quantiles of every channel of every motion.

    Parameters
    ----------
    X : collection of motions
        A 3-D array ``(n_motions, n_frames, n_channels)`` or a list of 2-D
        motions.
    n_quantiles : int, default=5
        Number of quantiles, taken at the probabilities of
        :func:`quantile_levels` with linear interpolation between order
        statistics (:func:`numpy.quantile`'s default method).

    Returns
    -------
    quantiles : ndarray of shape (n_motions, n_channels, n_quantiles)

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.marginals import marginal_quantiles
    >>> motion = np.arange(11.0).reshape(11, 1)
    >>> marginal_quantiles([motion], n_quantiles=2)
    array([[[2.5, 7.5]]])
    """
    motions, _ = check_motions(X, min_frames=1)
    return quantiles_validated(motions, n_quantiles)


def quantiles_validated(motions, n_quantiles):
    """:func:`marginal_quantiles` of motions already validated (the internal form).

    One sort of every channel, then the linear interpolation between the two
    order statistics around position ``p (T - 1)`` (numpy's default method,
    faster than :func:`numpy.quantile`'s partitions for several quantiles at
    once, equal to it up to rounding); shape ``(n, m, n_quantiles)``.
    """
    levels = quantile_levels(n_quantiles)
    if isinstance(motions, np.ndarray):
        return sorted_quantiles(np.sort(motions, axis=1), n_quantiles)
    return np.stack(
        [_sorted_quantiles(np.sort(m, axis=0)[np.newaxis], levels)[0] for m in motions]
    )


def sorted_quantiles(S, n_quantiles):
    """:func:`quantiles_validated` of motions ``(n, T, m)`` already sorted along frames.

    For a caller that sorts the frames once for several uses (the
    recogniser's views); ``(n, m, n_quantiles)``, the same values.
    """
    return _sorted_quantiles(S, quantile_levels(n_quantiles))


def _sorted_quantiles(S, levels):
    """Quantiles ``(n, m, q)`` of motions ``(n, T, m)`` sorted along frames."""
    position = levels * (S.shape[1] - 1)
    low = np.floor(position).astype(np.intp)
    high = np.minimum(low + 1, S.shape[1] - 1)
    frac = (position - low)[None, :, None]
    q = S[:, low] * (1.0 - frac) + S[:, high] * frac
    return q.transpose(0, 2, 1)
