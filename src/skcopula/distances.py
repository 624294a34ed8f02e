"""Distances between dependence matrices and the paper's template threshold.

Eq. 10 of the paper: the t-norm distance ``D_t = (sum_ij |u_ij - p_ij|^t)^(1/t)``
over every entry of the two matrices, ``t >= 1``; ``t = inf`` is the maximum
norm. Eq. 11: the threshold of a template ``th_P = sum_ij |p_ij| / alpha``.
"""

import math

import numpy as np

from .riemann import _as_stack, log_euclidean_distances, riemann_distances

__all__ = ["dependence_distances", "template_thresholds", "tnorm_distances"]

_CHUNK_ENTRIES = 4_000_000  # bound on the temporary (chunk, n_templates, m*m)


def tnorm_distances(U, P, t=2.0):
    """t-norm distance (eq. 10) between every matrix of ``U`` and of ``P``.

    Parameters
    ----------
    U : array-like of shape (n_motions, m, m) or (m, m)
        Dependence matrices of the observed motions.
    P : array-like of shape (n_templates, m, m) or (m, m)
        Templates.
    t : float, default=2.0
        Order of the norm, ``t >= 1``; ``numpy.inf`` gives the maximum norm.

    Returns
    -------
    D : ndarray of shape (n_motions, n_templates)

    Notes
    -----
    The sum runs over all ``m * m`` entries, as in the paper, so every
    off-diagonal difference counts twice (both triangles) and the unit
    diagonals contribute nothing.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.distances import tnorm_distances
    >>> U = np.array([[1.0, 0.5], [0.5, 1.0]])
    >>> P = np.array([[1.0, 0.0], [0.0, 1.0]])
    >>> tnorm_distances(U, P, t=1)
    array([[1.]])
    >>> tnorm_distances(U, P, t=np.inf)
    array([[0.5]])
    """
    U = _as_stack(U, "U", finite=False)
    P = _as_stack(P, "P", finite=False)
    if U.shape[1] != P.shape[1]:
        raise ValueError(
            f"U holds {U.shape[1]}x{U.shape[1]} matrices but P holds "
            f"{P.shape[1]}x{P.shape[1]}."
        )
    if not (isinstance(t, int | float | np.floating | np.integer) and t >= 1):
        raise ValueError(f"t must be a real number >= 1 or inf; got {t!r}.")
    u = U.reshape(U.shape[0], -1)
    p = P.reshape(P.shape[0], -1)
    out = np.empty((u.shape[0], p.shape[0]))
    step = max(1, _CHUNK_ENTRIES // max(1, p.size))
    for start in range(0, u.shape[0], step):
        diff = np.abs(u[start : start + step, np.newaxis, :] - p[np.newaxis])
        if math.isinf(t):
            out[start : start + step] = diff.max(axis=2)
        elif t == 1:
            out[start : start + step] = diff.sum(axis=2)
        elif t == 2:
            out[start : start + step] = np.sqrt(np.einsum("ncj,ncj->nc", diff, diff))
        else:
            out[start : start + step] = np.power(np.power(diff, t).sum(axis=2), 1.0 / t)
    return out


def template_thresholds(P, alpha):
    """Recognition threshold of each template (eq. 11).

    Parameters
    ----------
    P : array-like of shape (n_templates, m, m) or (m, m)
        Templates.
    alpha : float
        Positive divisor; the threshold is ``100 / alpha`` percent of the
        template's total absolute value. The paper uses ``alpha = 10``.

    Returns
    -------
    thresholds : ndarray of shape (n_templates,)

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.distances import template_thresholds
    >>> template_thresholds(np.array([[1.0, -0.4], [-0.4, 1.0]]), alpha=10)
    array([0.28])
    """
    P = _as_stack(P, "P", finite=False)
    if not alpha > 0:
        raise ValueError(f"alpha must be positive; got {alpha!r}.")
    return np.abs(P).sum(axis=(1, 2)) / alpha


METRICS = ("tnorm", "log_euclidean", "riemann")
"""Names of the distances :func:`dependence_distances` knows."""


def dependence_distances(U, P, *, metric="tnorm", t=2.0):
    """Distance between dependence matrices under a named metric.

    Parameters
    ----------
    U : array-like of shape (n_motions, m, m) or (m, m)
        Dependence matrices of the observed motions.
    P : array-like of shape (n_templates, m, m) or (m, m)
        Templates.
    metric : {"tnorm", "log_euclidean", "riemann"}, default="tnorm"
        ``"tnorm"`` is eq. 10 (:func:`tnorm_distances`, order ``t``);
        the others are the SPD distances of :mod:`skcopula.riemann` (give
        them shrunk matrices).
    t : float, default=2.0
        Order of the t-norm; ignored by the other metrics.

    Returns
    -------
    D : ndarray of shape (n_motions, n_templates)

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.distances import dependence_distances
    >>> dependence_distances(np.diag([np.e, 1.0]), np.eye(2), metric="riemann")
    array([[1.]])
    """
    if metric == "tnorm":
        return tnorm_distances(U, P, t)
    if metric == "log_euclidean":
        return log_euclidean_distances(U, P)
    if metric == "riemann":
        return riemann_distances(U, P)
    raise ValueError(f"metric must be one of {list(METRICS)}; got {metric!r}.")
