"""The metrics of dependence matrices: under each, a distance and its mean.

A metric is the pair a template estimator needs: the distance that compares
a motion's matrices with a template, and the mean that makes the template
(the weighted mean of eq. 9 for the t-norm, the Frechet mean, the matrix
nearest to the class's under the distance, for the SPD geometries). The two
halves are one geometry and live together; :data:`METRICS` is their table.

Eq. 10 of the paper: the t-norm distance ``D_t = (sum_ij |u_ij - p_ij|^t)^(1/t)``
over every entry of the two matrices, ``t >= 1``; ``t = inf`` is the maximum
norm. Eq. 11: the threshold of a template ``th_P = sum_ij |p_ij| / alpha``.

A Spearman matrix is also a correlation matrix of ranks: symmetric and
positive semi-definite, singular when a motion has fewer frames than
channels. Shrunk towards the identity, ``(1 - e) P + e I``
(:func:`shrink`), it is positive definite, and the geometry of symmetric
positive-definite (SPD) matrices applies: the log-Euclidean distance
``||log U - log P||`` with its closed-form Frechet mean
``exp(sum_i w_i log P_i)``, and the affine-invariant (Riemannian) distance
``||log(P^{-1/2} U P^{-1/2})||`` with its Frechet (Karcher) mean. Measures
other than Spearman's rho need not give positive semi-definite matrices;
eigenvalues below :data:`EIGEN_FLOOR` are raised to it before any logarithm,
so the functions never return NaN.

Every distance here has an order ``t`` (default 2): the t-norm of the
entries of the difference (eq. 10), of the difference of the matrix
logarithms (log-Euclidean) or of the logarithms of the generalised
eigenvalues (affine-invariant; a Schatten norm, affine-invariant for every
``t``). ``t = 2`` gives the usual SPD distances. Any finite ``t`` is computed
stably: the differences are divided by their largest magnitude before the
power and the result multiplied back, so no power under- or overflows.

:data:`METRICS` is the one table ``{name: (mean, distance)}`` the template
estimators use: ``mean(M, weights)`` is the template of one block of one
class, ``distance(U, P, t, block_weights)`` compares stacks of blocks
``(n, n_blocks, ...)`` with templates ``(n_templates, n_blocks, ...)``.
"""

import math

import numpy as np

from ._messages import shown
from ._sequences import motion_slices

__all__ = [
    "EIGEN_FLOOR",
    "METRICS",
    "arithmetic_mean",
    "dependence_distances",
    "log_euclidean_distances",
    "log_euclidean_mean",
    "riemann_distances",
    "riemann_mean",
    "shrink",
    "spd_function",
    "template_thresholds",
    "tnorm_distances",
]

EIGEN_FLOOR = 1e-8
"""Least eigenvalue kept before a matrix logarithm or inverse square root."""

#: Bound on the temporary ``(chunk, n_templates, m * m)`` of the t-norm
#: distances: 4 million float64 entries.
_CHUNK_BYTES = 8 * 4_000_000


def _as_stack(M, name, *, finite=True, square=True):
    """``M`` as a float stack ``(n, ...)``: square matrices ``(n, m, m)``.

    A single matrix becomes a stack of one. With ``finite``, NaN and infinity
    are refused; without ``square``, any stack of 2-D arrays ``(n, a, b)``.
    """
    M = np.asarray(M, dtype=np.float64)
    if M.ndim == 2:
        M = M[np.newaxis]
    if M.ndim != 3 or (square and M.shape[1] != M.shape[2]):
        what = "square matrix" if square else "2-D array"
        raise ValueError(
            f"{name} must be a {what} or a stack of them (n, a, b); got shape "
            f"{M.shape}."
        )
    if finite and not np.isfinite(M).all():
        raise ValueError(f"{name} contains NaN or infinity.")
    return M


def _check_same_size(U, P):
    if U.shape[1:] != P.shape[1:]:
        raise ValueError(
            f"U holds {'x'.join(map(str, U.shape[1:]))} matrices but P holds "
            f"{'x'.join(map(str, P.shape[1:]))}."
        )


def _check_pair(U, P, t, *, finite=True, square=True):
    """``U`` and ``P`` as stacks of blocks of one size (:func:`_as_stack`), and ``t``."""
    U = _as_stack(U, "U", finite=finite, square=square)
    P = _as_stack(P, "P", finite=finite, square=square)
    _check_same_size(U, P)
    return U, P, _check_t(t)


def _check_t(t):
    if not (
        isinstance(t, int | float | np.floating | np.integer)
        and not isinstance(t, bool)
        and t >= 1
    ):
        raise ValueError(f"t must be a real number >= 1 or inf; got {shown(t)!r}.")
    return float(t)


def _norm(a, t, axis):
    """``(sum |a|^t)^(1/t)`` over ``axis``, stably for every ``t >= 1``.

    Finite ``t`` other than 1 and 2 divide by the largest magnitude first:
    ``s (sum (|a| / s)^t)^(1/t)``, whose terms lie in [0, 1] and whose sum
    is at least 1, so neither the power nor the root under- or overflows.
    """
    a = np.abs(a)
    if math.isinf(t):
        return a.max(axis=axis)
    if t == 1:
        return a.sum(axis=axis)
    if t == 2:
        return np.sqrt((a * a).sum(axis=axis))
    s = a.max(axis=axis, keepdims=True)
    safe = np.where(s > 0, s, 1.0)
    total = np.power(a / safe, t).sum(axis=axis)
    return np.squeeze(s, axis=axis) * np.power(total, 1.0 / t)


def tnorm_distances(U, P, t=2.0):
    """t-norm distance (eq. 10) between every matrix of ``U`` and of ``P``.

    Parameters
    ----------
    U : array-like of shape (n_motions, a, b) or (a, b)
        Dependence matrices (or any 2-D blocks) of the observed motions.
    P : array-like of shape (n_templates, a, b) or (a, b)
        Templates.
    t : float, default=2.0
        Order of the norm, ``t >= 1``; ``numpy.inf`` gives the maximum norm.
        Any finite ``t`` is computed stably (see the module notes).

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
    U, P, t = _check_pair(U, P, t, finite=False, square=False)
    u = U.reshape(U.shape[0], -1)
    p = P.reshape(P.shape[0], -1)
    out = np.empty((u.shape[0], p.shape[0]))
    # One motion's temporary is all templates' entries: p.nbytes.
    for part in motion_slices(u.shape[0], p.nbytes, _CHUNK_BYTES):
        diff = u[part, np.newaxis, :] - p[np.newaxis]
        if t == 2:  # the paper's default: one product, no temporary of |diff|
            out[part] = np.sqrt(np.einsum("ncj,ncj->nc", diff, diff))
        else:
            out[part] = _norm(diff, t, axis=2)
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
    P = _as_stack(P, "P", finite=False, square=False)
    if not alpha > 0:
        raise ValueError(f"alpha must be positive; got {shown(alpha)!r}.")
    return np.abs(P).sum(axis=(1, 2)) / alpha


# --------------------------------------------------------------------------
# SPD geometry


def shrink(M, shrinkage):
    """Shrink symmetric matrices towards the identity: ``(1 - e) M + e I``.

    Parameters
    ----------
    M : array-like of shape (..., m, m)
        Symmetric matrices (dependence matrices have a unit diagonal, which
        shrinkage keeps).
    shrinkage : float
        ``e`` in [0, 1].

    Returns
    -------
    shrunk : ndarray of the shape of ``M``

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.distances import shrink
    >>> shrink(np.ones((2, 2)), 0.25)
    array([[1.  , 0.75],
           [0.75, 1.  ]])
    """
    arr = np.asarray(M, dtype=np.float64)
    if not 0.0 <= shrinkage <= 1.0:
        raise ValueError(f"shrinkage must lie in [0, 1]; got {shown(shrinkage)!r}.")
    out = (1.0 - shrinkage) * arr
    diag = np.arange(arr.shape[-1])
    out[..., diag, diag] += shrinkage
    return out


def spd_function(M, func, *, floor=True):
    """Apply ``func`` to the eigenvalues of symmetric matrices.

    With ``floor`` (for functions of SPD matrices such as the logarithm),
    eigenvalues are first raised to :data:`EIGEN_FLOOR`.

    Parameters
    ----------
    M : array-like of shape (..., m, m)
        Symmetric matrices.
    func : callable
        Elementwise function of an eigenvalue array, e.g. ``numpy.log``.
    floor : bool, default=True
        Whether to raise the eigenvalues to :data:`EIGEN_FLOOR` first; False
        for functions of any symmetric matrix, such as the exponential.

    Returns
    -------
    F : ndarray of the shape of ``M``
        ``V diag(func(max(lambda, floor))) V^T``.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.distances import spd_function
    >>> spd_function(np.diag([1.0, 4.0]), np.sqrt)
    array([[1., 0.],
           [0., 2.]])
    """
    arr = np.asarray(M, dtype=np.float64)
    vals, vecs = np.linalg.eigh(arr)
    vals = func(np.maximum(vals, EIGEN_FLOOR) if floor else vals)
    return np.matmul(vecs * vals[..., np.newaxis, :], np.swapaxes(vecs, -1, -2))


def _weights(weights, n, name="weights"):
    """``weights`` normalised to sum 1 (None: equal); the one weight check."""
    if weights is None:
        return np.full(n, 1.0 / n)
    w = np.asarray(weights, dtype=np.float64)
    if w.shape != (n,) or not np.isfinite(w).all() or np.any(w < 0) or w.sum() <= 0:
        raise ValueError(
            f"{name} must be {n} non-negative finite numbers with a positive sum; "
            f"got {weights!r}."
        )
    return w / w.sum()


def log_euclidean_distances(U, P, t=2.0):
    """Log-Euclidean distance between every matrix of ``U`` and of ``P``.

    Parameters
    ----------
    U : array-like of shape (n_motions, m, m) or (m, m)
        SPD matrices (shrink dependence matrices first).
    P : array-like of shape (n_templates, m, m) or (m, m)
        SPD templates.
    t : float, default=2.0
        Order of the entrywise norm of ``log U - log P``; 2 is the Frobenius
        norm, the usual log-Euclidean distance.

    Returns
    -------
    D : ndarray of shape (n_motions, n_templates)
        ``||log U_i - log P_j||_t``.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.distances import log_euclidean_distances
    >>> log_euclidean_distances(np.eye(2) * np.e, np.eye(2)).round(6)
    array([[1.414214]])
    """
    U, P, t = _check_pair(U, P, t)
    lu = spd_function(U, np.log)
    lp = spd_function(P, np.log)
    if t != 2:
        return tnorm_distances(lu, lp, t)
    lu, lp = lu.reshape(U.shape[0], -1), lp.reshape(P.shape[0], -1)
    sq = (lu**2).sum(1)[:, np.newaxis] + (lp**2).sum(1)[np.newaxis] - 2.0 * lu @ lp.T
    return np.sqrt(np.maximum(sq, 0.0))


def riemann_distances(U, P, t=2.0):
    """Affine-invariant Riemannian distance between matrices of ``U`` and ``P``.

    Parameters
    ----------
    U : array-like of shape (n_motions, m, m) or (m, m)
        SPD matrices.
    P : array-like of shape (n_templates, m, m) or (m, m)
        SPD templates.
    t : float, default=2.0
        Order of the norm of the log-eigenvalues; 2 is the usual
        affine-invariant distance, every ``t`` is affine-invariant.

    Returns
    -------
    D : ndarray of shape (n_motions, n_templates)
        ``(sum_k |log lambda_k(P_j^{-1/2} U_i P_j^{-1/2})|^t)^(1/t)``.

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.distances import riemann_distances
    >>> riemann_distances(np.diag([np.e, 1.0]), np.eye(2))
    array([[1.]])
    """
    U, P, t = _check_pair(U, P, t)
    U = spd_function(U, lambda v: v)  # floor the eigenvalues of U as well
    isq = spd_function(P, lambda v: 1.0 / np.sqrt(v))
    out = np.empty((U.shape[0], P.shape[0]))
    for j in range(P.shape[0]):
        vals = np.linalg.eigvalsh(isq[j] @ U @ isq[j])
        out[:, j] = _norm(np.log(np.maximum(vals, EIGEN_FLOOR)), t, axis=1)
    return out


def arithmetic_mean(M, weights=None):
    """Weighted arithmetic mean of a stack of arrays (eq. 9 for one class).

    Parameters
    ----------
    M : array-like of shape (n, ...)
        Dependence matrices or any per-motion arrays.
    weights : array-like of shape (n,), default=None
        Non-negative weights (normalised to sum 1); None weighs equally.

    Returns
    -------
    mean : ndarray of shape M.shape[1:]

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.distances import arithmetic_mean
    >>> arithmetic_mean(np.array([np.eye(2), np.ones((2, 2))]), [3.0, 1.0])
    array([[1.  , 0.25],
           [0.25, 1.  ]])
    """
    M = np.asarray(M, dtype=np.float64)
    return np.tensordot(_weights(weights, M.shape[0]), M, axes=1)


def log_euclidean_mean(M, weights=None):
    """Weighted log-Euclidean Frechet mean ``exp(sum_i w_i log M_i)``.

    Parameters
    ----------
    M : array-like of shape (n, m, m)
        SPD matrices.
    weights : array-like of shape (n,), default=None
        Non-negative weights (normalised to sum 1); None weighs equally.

    Returns
    -------
    mean : ndarray of shape (m, m)

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.distances import log_euclidean_mean
    >>> log_euclidean_mean(np.array([np.eye(2), 4 * np.eye(2)]))
    array([[2., 0.],
           [0., 2.]])
    """
    M = _as_stack(M, "M")
    w = _weights(weights, M.shape[0])
    logs = spd_function(M, np.log)
    return spd_function(np.tensordot(w, logs, axes=1), np.exp, floor=False)


def riemann_mean(M, weights=None, *, max_iter=50, tol=1e-10):
    """Weighted affine-invariant Frechet (Karcher) mean by fixed-point steps.

    Starting at the log-Euclidean mean ``G``, each step is
    ``G <- G^{1/2} exp(sum_i w_i log(G^{-1/2} M_i G^{-1/2})) G^{1/2}``, until
    the Frobenius norm of the tangent step is below ``tol``.

    Parameters
    ----------
    M : array-like of shape (n, m, m)
        SPD matrices.
    weights : array-like of shape (n,), default=None
        Non-negative weights (normalised to sum 1); None weighs equally.
    max_iter : int, default=50
        Most fixed-point steps.
    tol : float, default=1e-10
        Stopping tolerance on the norm of the mean tangent vector.

    Returns
    -------
    mean : ndarray of shape (m, m)

    Examples
    --------
    >>> import numpy as np
    >>> from skcopula.distances import riemann_mean
    >>> riemann_mean(np.array([np.diag([1.0, 4.0]), np.diag([4.0, 1.0])]))
    array([[2., 0.],
           [0., 2.]])
    """
    M = _as_stack(M, "M")
    w = _weights(weights, M.shape[0])
    G = log_euclidean_mean(M, w)
    if M.shape[0] == 1:
        return G
    for _ in range(max_iter):
        vals, vecs = np.linalg.eigh(G)
        vals = np.maximum(vals, EIGEN_FLOOR)
        sq = (vecs * np.sqrt(vals)) @ vecs.T
        isq = (vecs / np.sqrt(vals)) @ vecs.T
        tangent = np.tensordot(w, spd_function(isq @ M @ isq, np.log), axes=1)
        G = sq @ spd_function(tangent, np.exp, floor=False) @ sq
        if np.linalg.norm(tangent) < tol:
            break
    return (G + G.T) / 2.0


# --------------------------------------------------------------------------
# The metric table: per-block distance, mean, and how blocks combine


def _summed(distance):
    """Distance of block stacks: the weighted sum of per-block distances."""

    def blocks(U, P, t, block_weights):
        return sum(
            w * distance(U[:, b], P[:, b], t)
            for b, w in enumerate(block_weights)
            if w > 0
        )

    blocks.__doc__ = f"Weighted sum over blocks of :func:`{distance.__name__}`."
    return blocks


def _minkowski(U, P, t, block_weights):
    """``(sum_b w_b sum_ij |U_b - P_b|^t)^(1/t)`` over the blocks, stably."""
    per_block = np.stack(
        [tnorm_distances(U[:, b], P[:, b], t) for b in range(U.shape[1])], axis=-1
    )
    w = np.asarray(block_weights, dtype=np.float64)
    if math.isinf(t):
        return np.where(w > 0, per_block, 0.0).max(axis=-1)
    if t == 2:
        return np.sqrt((w * per_block * per_block).sum(axis=-1))
    # sum_b w_b d_b^t = sum_b (w_b^(1/t) d_b)^t: a t-norm of scaled distances.
    return _norm(per_block * np.power(w, 1.0 / t), t, axis=-1)


METRICS = {
    "tnorm": (arithmetic_mean, _summed(tnorm_distances)),
    "minkowski": (arithmetic_mean, _minkowski),
    "log_euclidean": (log_euclidean_mean, _summed(log_euclidean_distances)),
    "riemann": (riemann_mean, _summed(riemann_distances)),
}
"""The metrics of the template estimators: ``{name: (mean, distance)}``.

``mean(M, weights)`` is the template of one block of one class: the
weighted arithmetic mean (eq. 9) or the Frechet mean of the SPD geometry.
``distance(U, P, t, block_weights)`` takes stacks of blocks ``(n,
n_blocks, ...)`` and templates ``(n_templates, n_blocks, ...)`` and returns
``(n, n_templates)``:

``"tnorm"``
    ``sum_b w_b D_t(U_b, P_b)``: eq. 10 per block, weighted sum over blocks.
``"minkowski"``
    ``(sum_b w_b sum_ij |U_b - P_b|^t)^(1/t)``: one t-norm over all blocks
    (with ``t = 2`` the weighted Euclidean distance, as for marginals).
``"log_euclidean"``, ``"riemann"``
    ``sum_b w_b`` of the SPD distance of order ``t`` per block, with the
    matching Frechet mean (``t = 2`` is the usual distance).

A new metric is one entry here.
"""


def dependence_distances(U, P, *, metric="tnorm", t=2.0):
    """Distance between dependence matrices under a named metric.

    Parameters
    ----------
    U : array-like of shape (n_motions, m, m) or (m, m)
        Dependence matrices of the observed motions.
    P : array-like of shape (n_templates, m, m) or (m, m)
        Templates.
    metric : str, default="tnorm"
        A name of :data:`METRICS`. The SPD metrics need positive-definite
        matrices (shrink them first).
    t : float, default=2.0
        Order of the distance (see :data:`METRICS`).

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
    if not isinstance(metric, str) or metric not in METRICS:
        raise ValueError(f"metric must be one of {list(METRICS)}; got {metric!r}.")
    U = _as_stack(U, "U", finite=False, square=False)
    P = _as_stack(P, "P", finite=False, square=False)
    t = _check_t(t)
    return METRICS[metric][1](U[:, np.newaxis], P[:, np.newaxis], t, [1.0])
