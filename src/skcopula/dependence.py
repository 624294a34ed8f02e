"""Copula dependence matrices of motions: the rank engine.

Every function here takes one motion ``(n_frames, n_channels)`` and returns an
``(n_channels, n_channels)`` matrix, or a collection of motions (see the data
contract in :mod:`skcopula._sequences`) and returns ``(n_motions, n_channels,
n_channels)``. Motions of the same length are computed in one batch.

Conventions shared by every measure:

* ties get mid-ranks (average ranks), as :func:`scipy.stats.spearmanr`;
* a channel that is constant within a motion carries no dependence
  information: its off-diagonal entries are 0 and its diagonal entry is 1;
* the result is symmetric, has a unit diagonal, lies in [-1, 1] and is never
  NaN.
"""

import numpy as np
from scipy.stats import rankdata

from ._sequences import check_motions

__all__ = ["dependence_matrix", "spearman_matrix", "MEASURES"]


def _as_batches(X):
    """Validate ``X`` and return ``(single, batches, n)``.

    ``batches`` is a list of ``(indices, array3d)`` where each array holds the
    motions of one length.
    """
    single = isinstance(X, np.ndarray) and X.ndim == 2
    if single:
        X = X[np.newaxis]
    motions, _ = check_motions(X)
    if isinstance(motions, np.ndarray):
        return single, [(np.arange(motions.shape[0]), motions)], motions.shape[0]
    by_length = {}
    for i, motion in enumerate(motions):
        by_length.setdefault(motion.shape[0], []).append(i)
    batches = [
        (np.asarray(idx), np.stack([motions[i] for i in idx]))
        for idx in by_length.values()
    ]
    return single, batches, len(motions)


def _apply(X, kernel):
    """Run ``kernel`` (3-D batch -> (n, m, m)) over the batches of ``X``."""
    single, batches, n = _as_batches(X)
    m = batches[0][1].shape[2]
    out = np.empty((n, m, m))
    for idx, batch in batches:
        out[idx] = kernel(batch)
    return out[0] if single else out


def _correlation_of_ranks(R):
    """Pearson correlation of the rank columns of each motion in a 3-D batch.

    Constant columns (all ranks equal) get 0 off the diagonal and 1 on it.
    Mid-ranks are half-integers, so a non-constant column has a sum of squared
    deviations of at least 1/2 and the test below is exact.
    """
    Z = R - R.mean(axis=1, keepdims=True)
    cov = np.matmul(Z.transpose(0, 2, 1), Z)
    var = np.einsum("nii->ni", cov).copy()
    constant = var < 0.25
    std = np.sqrt(np.where(constant, 1.0, var))
    corr = cov / std[:, :, np.newaxis] / std[:, np.newaxis, :]
    corr[np.broadcast_to(constant[:, :, np.newaxis], corr.shape)] = 0.0
    corr[np.broadcast_to(constant[:, np.newaxis, :], corr.shape)] = 0.0
    np.clip(corr, -1.0, 1.0, out=corr)
    diag = np.arange(corr.shape[1])
    corr[:, diag, diag] = 1.0
    return corr


def _spearman_batch(batch):
    ranks = rankdata(batch, method="average", axis=1)
    return _correlation_of_ranks(ranks)


def spearman_matrix(X):
    """Spearman's rho between every pair of channels of each motion.

    Spearman's rho is the Pearson correlation of mid-ranks. Without ties it
    equals the empirical-copula form of eq. 8 of the paper exactly; with ties
    (quantised sensors) it stays in [-1, 1], where eq. 8 read literally does
    not.

    Parameters
    ----------
    X : array-like of shape (n_frames, n_channels), or a collection of motions
        One motion, or a 3-D array / list of motions.

    Returns
    -------
    rho : ndarray of shape (n_channels, n_channels) or (n_motions, n_channels, n_channels)
        Symmetric, unit diagonal. A constant channel has zero rho with every
        other channel.

    See Also
    --------
    dependence_matrix : Dispatch on the name of a measure.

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


MEASURES = {"spearman": spearman_matrix}
"""Registry of dependence measures by name."""


def dependence_matrix(X, measure="spearman"):
    """Dependence matrix of one motion or of each motion of a collection.

    Parameters
    ----------
    X : array-like of shape (n_frames, n_channels), or a collection of motions
        One motion, or a 3-D array / list of motions.
    measure : str, default="spearman"
        Name of a measure in :data:`MEASURES`.

    Returns
    -------
    matrix : ndarray of shape (n_channels, n_channels) or (n_motions, n_channels, n_channels)

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.dependence import dependence_matrix
    >>> dependence_matrix(np.arange(8.0).reshape(4, 2), measure="spearman")
    array([[1., 1.],
           [1., 1.]])
    """
    try:
        func = MEASURES[measure]
    except (KeyError, TypeError):
        raise ValueError(
            f"measure must be one of {sorted(MEASURES)}; got {measure!r}."
        ) from None
    return func(X)
